# expect: 11:13 load_cases allen-murray treat only the stationary case
# only the moving case for a stationary-only method
name: Paper footbridge, 30 m span
bridge:
  span: 30 m
  E: 2.05e5 MPa
  I: 0.02524986 m^4
  mass: 1.103 t/m
  damping: 1 %
methods: [allen-murray]
load_cases: [moving]
