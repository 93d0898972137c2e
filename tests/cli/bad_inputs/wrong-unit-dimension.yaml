# expect: 6:6 bridge.E '3 kg' has the wrong dimension for elastic modulus
# a mass where a modulus is expected
name: Paper footbridge, 30 m span
bridge:
  span: 30 m
  E: 3 kg
  I: 0.02524986 m^4
  mass: 1.103 t/m
  damping: 1 %
pedestrian:
  weight: 0.70 kN
load_cases: [stationary]
methods: [allen-murray]
analysis:
  preset: paper
criteria:
  - en1990
