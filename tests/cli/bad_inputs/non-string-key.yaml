# expect: 18:1 - keys must be strings, got a list
# a flow sequence used as a key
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
methods: [allen-murray]
analysis:
  preset: paper
criteria:
  - en1990
[span]: 30 m
