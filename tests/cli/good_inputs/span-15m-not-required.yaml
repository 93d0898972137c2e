# The paper's 15 m footbridge (configs/paper/span-15m.yaml), f1 = 6.7 Hz > 5 Hz: EN 1990
# requires no comfort check, the check is reported "not-required" and footcheck exits 0.
name: Paper footbridge, 15 m span
bridge:
  span: 15 m
  E: 2.05e5 MPa
  I: 0.003734776 m^4
  mass: 0.829 t/m
  damping: 1 %
load_cases: [stationary]
methods: [allen-murray]
criteria: [en1990]
