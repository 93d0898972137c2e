# expect: 10:7 bridge.segments.0 its span gives EI only, so the segment needs E and I together
# a segment gives I where the bridge gives EI only: no E to multiply it by
name: Paper footbridge, 30 m span
bridge:
  span: 30 m
  EI: 5.176e9 N*m^2
  mass: 1.103 t/m
  damping: 1 %
  segments:
    - {start: 10 m, end: 20 m, I: 0.03 m^4}
methods: [allen-murray]
