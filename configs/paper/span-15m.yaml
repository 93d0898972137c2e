# The paper's 15 m footbridge: two simply supported steel girders with a 10 cm
# concrete slab (paper, Section 2 and Tables 1 and 4; after Figueiredo et al.).
# Paper results: Table 6 f1 = 6.71 Hz; Table 7 and Table 8 peak accelerations.
name: Paper footbridge, 15 m span
bridge:
  span: 15 m
  E: 2.05e5 MPa          # paper, Section 2
  I: 0.003734776 m^4     # paper, Table 4 (composite section)
  mass: 0.829 t/m         # paper, Table 4
  damping: 1 %           # paper, Section 2.4 (all modes)
pedestrian:
  weight: 0.70 kN        # paper, Section 2.1; harmonics and speeds default to Tables 2 and 3
load_cases: [stationary, moving]   # V1 and V2
methods: [gsdf, mdf, spectrum, allen-murray]
analysis:
  preset: paper          # docs/modelling-choices.md
criteria:
  - en1990
  - setra:max
  - hivoss:CL1
