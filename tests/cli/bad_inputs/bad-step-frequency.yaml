# expect: 16:19 analysis.step_frequency expected 'resonant', 'worst' or a frequency
# a step-frequency rule that does not exist
name: Paper footbridge, 30 m span
bridge:
  span: 30 m
  E: 2.05e5 MPa
  I: 0.02524986 m^4
  mass: 1.103 t/m
  damping: 1 %
pedestrian:
  weight: 0.70 kN
load_cases: [stationary]
methods: [allen-murray]
analysis:
  preset: paper
  step_frequency: fastest
criteria:
  - en1990
