# expect: 10:3 bridge.span duplicate key 'span' (first given on line 5)
# a key given twice (PyYAML would keep the last silently)
name: Paper footbridge, 30 m span
bridge:
  span: 30 m
  E: 2.05e5 MPa
  I: 0.02524986 m^4
  mass: 1.103 t/m
  damping: 1 %
  span: 31 m
pedestrian:
  weight: 0.70 kN
load_cases: [stationary]
methods: [allen-murray]
analysis:
  preset: paper
criteria:
  - en1990
