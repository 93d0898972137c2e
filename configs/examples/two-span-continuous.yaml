# Two equal continuous spans of the paper's 30 m section (Table 4): a two-span steel-concrete
# footbridge, pinned at the left abutment, on rollers at the pier and the right abutment.
# Its lowest mode has the frequency of one simply supported 30 m span (3.78 Hz) with a node at
# the pier; the second (symmetric) mode is at about 5.9 Hz.
name: Two-span continuous footbridge, 2 x 30 m
bridge:
  spans: [30 m, 30 m]
  supports: [pinned, roller, roller]
  E: 205 GPa
  I: 0.02524986 m^4
  mass: 1.103 t/m
  damping: 1 %
load_cases: [stationary, moving]
methods: [gsdf, mdf, spectrum, allen-murray]
criteria: [en1990, setra:max, hivoss:CL1]
