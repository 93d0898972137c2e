# expect: 8:9 bridge.span must be positive, got -30
# expect: 11:3 bridge.mas did you mean 'mass'?
# expect: 12:12 bridge.damping damping ratio must lie in (0, 1), got 2
# expect: 20:5 criteria.0 unknown criterion 'en1991'
# several problems in one file: every one is reported, one line each, in file order
name: Paper footbridge, 30 m span
bridge:
  span: -30 m
  E: 2.05e5 MPa
  I: 0.02524986 m^4
  mas: 1.103 t/m
  damping: 2
pedestrian:
  weight: 0.70 kN
load_cases: [stationary]
methods: [allen-murray]
analysis:
  preset: paper
criteria:
  - en1991
