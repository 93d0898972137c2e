# expect: 4:1 bridge flexural stiffness missing for the span: give E and I, or EI
# I given without E
name: Paper footbridge, 30 m span
bridge:
  span: 30 m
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
