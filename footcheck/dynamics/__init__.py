"""Linear single-degree-of-freedom dynamics: closed forms and time stepping (SI units)."""
