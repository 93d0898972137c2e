# expect: 13:11 methods.0 unknown method 'allen-muray'; did you mean 'allen-murray'? valid methods:
# a misspelt method
name: Paper footbridge, 30 m span
bridge:
  span: 30 m
  E: 2.05e5 MPa
  I: 0.02524986 m^4
  mass: 1.103 t/m
  damping: 1 %
pedestrian:
  weight: 0.70 kN
load_cases: [stationary]
methods: [allen-muray]
analysis:
  preset: paper
criteria:
  - en1990
