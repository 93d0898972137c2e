# expect: 12:3 analysis.mdf start_elements (64) exceeds max_elements (16)
# an impossible mesh range
name: Paper footbridge, 30 m span
bridge:
  span: 30 m
  E: 2.05e5 MPa
  I: 0.02524986 m^4
  mass: 1.103 t/m
  damping: 1 %
methods: [mdf]
analysis:
  mdf: {start_elements: 64, max_elements: 16}
