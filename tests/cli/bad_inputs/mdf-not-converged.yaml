# expect: 13:3 analysis.mdf peak acceleration not converged
# found when analysing: the mesh may not be refined enough to converge
name: Paper footbridge, 30 m span
bridge:
  span: 30 m
  E: 2.05e5 MPa
  I: 0.02524986 m^4
  mass: 1.103 t/m
  damping: 1 %
methods: [mdf]
load_cases: [stationary]
analysis:
  mdf: {start_elements: 2, max_elements: 2}
