# The 55 kg LEO-MEO microsatellite of IAC-04-IAF-W.P.03 (Marson, Carna, Tromboni, "Microsatellite
# in LEO to MEO orbits: mission analysis and control stability", IAC 2004) at its 400 km worst
# case: does the orbit hold for the five years the study assumes (2005-2009)? How long does it stay
# above 300 km? Schema: cases/README.md ("lifetime").
#
# From the paper: 55 kg (sec. A.1), C_D = 2 and S = 0.337 m^2 (sec. D.1), 400 km circular,
# equatorial (its worst case for drag, sec. B.2), 2005, monthly mean F10.7 2005-2009 (Table 2)
# and Ap = 15 (sec. B.1).
# ASSUMED: NRLMSISE-00 with the paper's monthly F10.7 (the paper's US 1976 density has no solar
# activity); gravity J2..J6; the history every 10 days; "stays above 300 km" as the mean perigee
# altitude reaching 300 km (the analysis's re-entry altitude), within the 5 years of the table;
# the rule is those five years, so "complies" reads "falls to 300 km within the study's span".
name: Microsatellite LEO-MEO at 400 km, 2005-2009 (IAC 2004)
description: Averaged and numerical decay of the 55 kg microsatellite from 400 km over the study's five years, to 300 km
epoch: 2005-01-01T00:00:00Z
orbit:
  circular: {altitude: 400 km, inclination: 0 deg}
spacecraft: {mass: 55 kg, drag_area: 0.337 m^2, drag_coefficient: 2.0}
forces:
  gravity: {model: zonal, degree: 6}
  drag: true
environment:
  atmosphere: nrlmsise00
  space_weather:
    monthly_f107:
      2005: [80, 79, 78, 77, 77, 76, 76, 75, 74, 73, 73, 72]
      2006: [72, 71, 71, 70, 70, 70, 70, 70, 70, 70, 68, 68]
      2007: [70, 70, 72, 72, 74, 75, 76, 77, 78, 79, 80, 81]
      2008: [82, 84, 86, 88, 90, 90, 92, 94, 96, 96, 98, 100]
      2009: [100, 102, 104, 106, 108, 110, 112, 114, 116, 118, 120, 120]
    ap: 15
analyses:
  - lifetime: {method: averaged, stop_altitude: 300 km, max_duration: 4.99 years, rule: 5 years, step: 10 days}
output:
  formats: [text, json, csv]
