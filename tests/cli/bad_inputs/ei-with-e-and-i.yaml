# expect: 4:1 bridge give either EI or E and I, not both
# EI given as well as E and I
name: Paper footbridge, 30 m span
bridge:
  span: 30 m
  E: 2.05e5 MPa
  I: 0.02524986 m^4
  mass: 1.103 t/m
  damping: 1 %
  EI: 5.18e9 N*m^2
pedestrian:
  weight: 0.70 kN
load_cases: [stationary]
methods: [allen-murray]
analysis:
  preset: paper
criteria:
  - en1990
