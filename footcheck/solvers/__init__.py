"""Solvers: one small interface (:class:`~footcheck.solvers.base.Solver`), one registry."""
