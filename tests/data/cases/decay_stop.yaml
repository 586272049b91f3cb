# A fast re-entry: a 10 kg, 1 m^2 sphere (Cd 2.2, ballistic coefficient 4.5 kg/m^2) from a 200 km
# circular orbit in the exponential atmosphere decays in a few hours; the descent
# through 150 km (geodetic) stops the propagation and is reported in the events table.
name: Decay to 150 km, stop event
epoch: 2005-01-01T00:00:00Z
orbit:
  circular: {altitude: 200 km, inclination: 51.6 deg}
spacecraft: {mass: 10 kg, drag_area: 1 m^2, drag_coefficient: 2.2}
forces: {gravity: {model: egm96, degree: 2, order: 0}, drag: true}
environment: {atmosphere: exponential}
propagation:
  propagator: numerical
  duration: 1 day
  step: 60 s
  position_tolerance: 1 mm
  eop: none
  events:
    - ascending_node
    - {altitude: 150 km, direction: decreasing, stop: true, name: re-entry}
analyses: [propagate]
