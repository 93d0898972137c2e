# The paper's 30 m footbridge (configs/paper/span-30m.yaml), Allen-Murray only, checked
# against a generous owner's limit: a_max = 0.42 m/s^2 <= 1.0 m/s^2, so footcheck exits 0.
name: Paper footbridge, 30 m span (owner's limit)
bridge:
  span: 30 m
  E: 2.05e5 MPa
  I: 0.02524986 m^4
  mass: 1.103 t/m
  damping: 1 %
load_cases: [stationary]
methods: [allen-murray]
criteria:
  - {name: owner, limit: 1.0 m/s^2, source: client brief}
