# Mass model of the 55 kg LEO/MEO microsatellite of the IAC 2004 paper
# ("Microsatellite in LEO to MEO orbits: mission analysis and control stability", IAC-04-IAF-W.P.03): sec. A.1 (case 46.8 x 46.8 x 68.0 cm, 55 kg),
# sec. A.2 (component masses; structure 28.32 kg), sec. A.4 (components as uniform boxes, structure
# spread over the case, centre of mass (22.04, 24.66, 33.14) cm in the frame of Fig. 2).
#
# ILLUSTRATIVE: the paper lists the masses but not every component's size and position. The sizes
# and centres below are a plausible layout chosen so that the combined centre of mass equals the
# paper's within 0.1 mm (it is (22.0402, 24.6602, 33.1401) cm); the payload centre was solved for.
# Do not read the individual positions as the paper's.
#
# Body axes: origin at a corner of the case, the case in the positive octant (x, y along the
# 46.8 cm edges, z along the 68.0 cm edge). `box` = edges along x, y, z; `centre` = the box centre.
# kind: box_shell = mass spread over the six faces by area; solid_box = uniform density.
# One component per line, flow style (tests/unit/spacecraft/test_microsat_mass_model.cpp reads it).
body: {box: [46.8 cm, 46.8 cm, 68.0 cm], corner: [0 cm, 0 cm, 0 cm]}
components:
  - {name: structure, kind: box_shell, mass: 28.32 kg, box: [46.8 cm, 46.8 cm, 68.0 cm], centre: [23.4 cm, 23.4 cm, 34.0 cm]}
  - {name: reaction wheel, kind: solid_box, mass: 5.9 kg, box: [20 cm, 12 cm, 20 cm], centre: [23.4 cm, 30.0 cm, 50.0 cm]}
  - {name: magnetic torquer x, kind: solid_box, mass: 1.6 kg, box: [30 cm, 4 cm, 4 cm], centre: [23.4 cm, 3.0 cm, 62.0 cm]}
  - {name: magnetic torquer y, kind: solid_box, mass: 1.6 kg, box: [4 cm, 30 cm, 4 cm], centre: [3.0 cm, 23.4 cm, 62.0 cm]}
  - {name: magnetic torquer z, kind: solid_box, mass: 1.6 kg, box: [4 cm, 4 cm, 30 cm], centre: [3.0 cm, 3.0 cm, 40.0 cm]}
  - {name: battery pack 1, kind: solid_box, mass: 1.14 kg, box: [15 cm, 10 cm, 8 cm], centre: [10.0 cm, 40.0 cm, 5.0 cm]}
  - {name: battery pack 2, kind: solid_box, mass: 1.14 kg, box: [15 cm, 10 cm, 8 cm], centre: [36.0 cm, 40.0 cm, 5.0 cm]}
  - {name: on-board computer 1, kind: solid_box, mass: 1.2 kg, box: [20 cm, 15 cm, 3 cm], centre: [34.0 cm, 9.0 cm, 20.0 cm]}
  - {name: on-board computer 2, kind: solid_box, mass: 0.9 kg, box: [20 cm, 15 cm, 3 cm], centre: [34.0 cm, 9.0 cm, 25.0 cm]}
  - {name: payload, kind: solid_box, mass: 11.6 kg, box: [30 cm, 28 cm, 20 cm], centre: [20.74 cm, 30.99 cm, 21.08 cm]}
