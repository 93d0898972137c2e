# expect: 13:14 analysis.time_step a time step applies to integrator: newmark only
# a time step with the exact integrator
name: Paper footbridge, 30 m span
bridge:
  span: 30 m
  E: 2.05e5 MPa
  I: 0.02524986 m^4
  mass: 1.103 t/m
  damping: 1 %
methods: [allen-murray]
analysis:
  integrator: exact
  time_step: 1 ms
