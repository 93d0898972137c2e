# expect: 4:1 bridge the time history would need
# found when analysing: a 0.1 mm span has f1 in the MHz
name: Paper footbridge, 30 m span
bridge:
  span: 0.1 mm
  E: 2.05e5 MPa
  I: 0.02524986 m^4
  mass: 1.103 t/m
  damping: 1 %
methods: [gsdf]
