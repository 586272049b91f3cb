# A user gravity file: EGM96 truncated to degree 4 (tests/data/gravity/README.md), relative to
# this file's folder; the same orbit with the shipped model at 4x4 must propagate identically.
name: User gravity file, degree 4
epoch: 2005-01-01T00:00:00Z
orbit:
  circular: {altitude: 500 km, inclination: 97.4 deg}
forces:
  gravity: {file: ../gravity/egm96_degree4.gfc, degree: 4, order: 4}
propagation:
  propagator: numerical
  duration: 2 h
  step: 10 min
  position_tolerance: 1 mm
  eop: none
analyses:
  - propagate: {frames: [gcrf], geodetic: false, elements: false}
