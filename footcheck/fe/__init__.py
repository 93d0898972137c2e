"""Beam finite-element core of the MDF method (vertical bending, SI units)."""
