# expect: 13:19 analysis.step_frequency a fixed step frequency has no meaning for method
# the spectrum method with a fixed step frequency
name: Paper footbridge, 30 m span
bridge:
  span: 30 m
  E: 2.05e5 MPa
  I: 0.02524986 m^4
  mass: 1.103 t/m
  damping: 1 %
methods: [gsdf, spectrum]
load_cases: [stationary]
analysis:
  step_frequency: 1.9 Hz
