# expect: 10:1 pedestrian every dynamic load factor is zero
# a walker with no force
name: Paper footbridge, 30 m span
bridge:
  span: 30 m
  E: 2.05e5 MPa
  I: 0.02524986 m^4
  mass: 1.103 t/m
  damping: 1 %
pedestrian:
  harmonics: [{dlf: 0}, {dlf: 0, phase: 90 deg}]
methods: [allen-murray]
