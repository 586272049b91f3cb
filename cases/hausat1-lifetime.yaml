# HAUSAT-1, the 1 kg CubeSat of Chang et al., "Design and Development of HAUSAT-1 Picosatellite
# System (CubeSat)": how long its 600 x 650 km, 98 deg orbit lasts and whether it meets the
# 25-year disposal guideline (IADC; ISO 24113). Schema: cases/README.md ("lifetime").
#
# From the paper: 1 kg, 10 x 10 x 10 cm cube (Table III), perigee 600 km, apogee 650 km, 98 deg
# (abstract, Table III), launch in the third quarter of 2004.
# ASSUMED (the paper gives none of these):
# - epoch 2004-09-01 (the planned launch quarter); RAAN and argument of perigee 0;
# - drag area 0.01 m^2, one face of the cube to the flow: the ballistic coefficient the lifetime
#   issue names (a cube tumbling at random shows 1.5 faces on average, 0.015 m^2: a shorter life);
#   C_D = 2.2 (free-molecular flat plate);
# - NRLMSISE-00; the observed indices of the shipped CelesTrak file to its end (2026), its monthly
#   predictions to 2041-10, then the median (50 %) solar cycle of the record's five complete cycles;
# - gravity J2..J6, Sun and Moon (analytic series: decades beyond the DE421 extract); no SRP.
name: HAUSAT-1 CubeSat orbital lifetime (25-year rule)
description: Averaged (semi-analytic) lifetime of the 1 kg HAUSAT-1 CubeSat from its 600 x 650 km orbit, against the 25-year rule
epoch: 2004-09-01T00:00:00Z
orbit:
  keplerian:
    semi_major_axis: 7003.1363 km     # (perigee 600 km + apogee 650 km) / 2 + 6378.1363 km
    eccentricity: 0.0035698           # 25 km / 7003.1363 km
    inclination: 98 deg
    raan: 0 deg
    argument_of_periapsis: 0 deg
    true_anomaly: 0 deg
spacecraft: {mass: 1 kg, drag_area: 0.01 m^2, drag_coefficient: 2.2}
forces:
  gravity: {model: zonal, degree: 6}
  drag: true
  third_body: [sun, moon]
  ephemeris: analytic
environment:
  atmosphere: nrlmsise00
  space_weather: {scenario: percentile}
analyses:
  - lifetime: {method: averaged, rule: 25 years, step: 30 days}
output:
  formats: [text, json, csv]
