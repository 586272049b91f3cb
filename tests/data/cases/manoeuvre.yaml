# An along-track burn of 10 m/s on a two-body circular orbit of radius 7000 km (altitude above
# the 6378.1363 km equatorial radius: 621.8637 km), one hour after the start, Isp 220 s.
name: Along-track impulsive manoeuvre
epoch: 2005-01-01T00:00:00Z
orbit:
  circular: {altitude: 621.8637 km, inclination: 30 deg}
spacecraft: {mass: 100 kg}
forces: {gravity: {model: point_mass}}
propagation:
  propagator: numerical
  duration: 3 h
  step: 10 min
  eop: none
  events:
    - {manoeuvre: {at: 1 h, delta_v: [0, 10, 0], frame: rsw, isp: 220 s}, name: raise}
analyses:
  - propagate: {frames: [gcrf], geodetic: false, elements: true}
