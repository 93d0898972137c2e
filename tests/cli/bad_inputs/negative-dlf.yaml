# expect: 14:13 pedestrian.harmonics.1.dlf must not be negative, got -0.2
# a negative dynamic load factor in a list of harmonics
name: Paper footbridge, 30 m span
bridge:
  span: 30 m
  E: 2.05e5 MPa
  I: 0.02524986 m^4
  mass: 1.103 t/m
  damping: 1 %
pedestrian:
  weight: 0.70 kN
  harmonics:
    - {dlf: 0.5}
    - {dlf: -0.2}
load_cases: [stationary]
methods: [allen-murray]
analysis:
  preset: paper
criteria:
  - en1990
