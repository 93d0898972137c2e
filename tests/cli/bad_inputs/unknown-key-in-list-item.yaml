# expect: 17:19 criteria.0.limt did you mean 'limit'?
# a misspelt key inside a user criterion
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
  - {name: owner, limt: 1 m/s^2}
