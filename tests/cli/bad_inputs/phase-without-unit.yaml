# expect: 13:25 pedestrian.harmonics.1.phase phase 90 rad exceeds 2 pi; give degrees with their unit
# degrees written without their unit
name: Paper footbridge, 30 m span
bridge:
  span: 30 m
  E: 2.05e5 MPa
  I: 0.02524986 m^4
  mass: 1.103 t/m
  damping: 1 %
pedestrian:
  harmonics:
    - {dlf: 0.5}
    - {dlf: 0.2, phase: 90}
methods: [allen-murray]
