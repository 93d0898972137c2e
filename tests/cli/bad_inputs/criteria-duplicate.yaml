# expect: 11:11 criteria criterion listed twice: en1990
# the same criterion twice
name: Paper footbridge, 30 m span
bridge:
  span: 30 m
  E: 2.05e5 MPa
  I: 0.02524986 m^4
  mass: 1.103 t/m
  damping: 1 %
methods: [allen-murray]
criteria: [en1990, setra:max, en1990]
