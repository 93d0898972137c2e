# expect: 9:12 bridge.damping damping ratio must lie in (0, 1), got 1.5
# a damping ratio of 150 %
name: Paper footbridge, 30 m span
bridge:
  span: 30 m
  E: 2.05e5 MPa
  I: 0.02524986 m^4
  mass: 1.103 t/m
  damping: 1.5
pedestrian:
  weight: 0.70 kN
load_cases: [stationary]
methods: [allen-murray]
analysis:
  preset: paper
criteria:
  - en1990
