# expect: 12:20 analysis.response_points [40.0] m lie beyond the bridge end 30 m
# a response point off the bridge
name: Paper footbridge, 30 m span
bridge:
  span: 30 m
  E: 2.05e5 MPa
  I: 0.02524986 m^4
  mass: 1.103 t/m
  damping: 1 %
methods: [allen-murray]
analysis:
  response_points: [15 m, 40 m]
