# The paper's 30 m footbridge, Allen-Murray only, checked against a strict owner's limit:
# a_max = 0.42 m/s^2 > 0.1 m/s^2, so the check fails and footcheck exits 1.
name: Paper footbridge, 30 m span (strict limit)
bridge:
  span: 30 m
  E: 2.05e5 MPa
  I: 0.02524986 m^4
  mass: 1.103 t/m
  damping: 1 %
load_cases: [stationary]
methods: [allen-murray]
criteria:
  - {name: strict, limit: 0.1 m/s^2}
