# expect: 14:14 analysis.time_step time step 0.5 s is too coarse
# found when analysing: Newmark step too coarse for the load harmonics
name: Paper footbridge, 30 m span
bridge:
  span: 30 m
  E: 2.05e5 MPa
  I: 0.02524986 m^4
  mass: 1.103 t/m
  damping: 1 %
methods: [gsdf]
load_cases: [stationary]
analysis:
  integrator: newmark
  time_step: 0.5 s
