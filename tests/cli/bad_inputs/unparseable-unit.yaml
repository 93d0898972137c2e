# expect: 17:26 criteria.0.limit cannot read '1 m/s2' as acceleration
# 's2' is not a unit (write m/s^2)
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
  - {name: owner, limit: 1 m/s2}
