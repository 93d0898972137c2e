# expect: 12:14 load_cases.0 Input should be 'stationary' or 'moving'
# a load case that does not exist
name: Paper footbridge, 30 m span
bridge:
  span: 30 m
  E: 2.05e5 MPa
  I: 0.02524986 m^4
  mass: 1.103 t/m
  damping: 1 %
pedestrian:
  weight: 0.70 kN
load_cases: [standing]
methods: [allen-murray]
analysis:
  preset: paper
criteria:
  - en1990
