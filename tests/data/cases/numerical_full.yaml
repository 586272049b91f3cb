# A complete numerical case: every key given (in mixed units), so no default is applied.
name: Numerical, EGM96 8x8, drag, SRP, Sun and Moon
epoch: 2005-01-01T00:00:00Z
orbit:
  circular: {altitude: 500 km, inclination: 97.4 deg, raan: 0 deg, argument_of_latitude: 0 deg}
  gm: 3.986004415e14 m^3/s^2
spacecraft:
  mass: 55 kg
  drag_area: 0.25 m^2
  drag_coefficient: 2.0
  srp_area: 5000 cm^2
  reflectivity_coefficient: 1.5
forces:
  gravity: {model: egm96, degree: 8, order: 8}
  drag: true
  srp: {shadow: cylindrical, moon_shadow: true, solar_pressure: 4.56e-6 N/m^2, earth_radius: 6378137 m}
  third_body: [sun, moon]
  relativity: true
  ephemeris: analytic
environment:
  atmosphere: simple_exponential
  rho0: 3.614e-13 kg/m^3
  h0: 700 km
  scale_height: 88.667
propagation:
  propagator: numerical
  equations: cowell
  position_tolerance: 1 mm
  eop: none
  duration: 2 h
  step: 60
analyses:
  - propagate: {frames: [gcrf], geodetic: false, elements: true}
output:
  formats: [json]
