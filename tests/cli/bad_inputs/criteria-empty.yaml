# expect: 11:11 criteria List should have at least 1 item
# no criterion at all
name: Paper footbridge, 30 m span
bridge:
  span: 30 m
  E: 2.05e5 MPa
  I: 0.02524986 m^4
  mass: 1.103 t/m
  damping: 1 %
methods: [allen-murray]
criteria: []
