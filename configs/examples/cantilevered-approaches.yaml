# A 30 m main span with 6 m cantilevered approaches at both ends (the paper's 30 m section).
# The response is read at mid-span and at both cantilever tips.
name: Main span 30 m with 6 m cantilevered approaches
bridge:
  spans: [6 m, 30 m, 6 m]
  supports: [free, pinned, roller, free]
  E: 205 GPa
  I: 0.02524986 m^4
  mass: 1.103 t/m
  added_masses:
    - {name: surfacing and parapets, mass: 0.15 t/m}
  damping: 1 %
load_cases: [stationary, moving]
methods: [gsdf, mdf, spectrum, allen-murray]
criteria: [en1990, setra:max]
