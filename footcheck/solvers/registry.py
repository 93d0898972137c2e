"""The explicit registry of methods: name -> solver instance.

Add a method by writing a class that follows :class:`footcheck.solvers.base.Solver`
and naming it here. An unknown name is an input error that lists these keys.
"""

from __future__ import annotations

from footcheck.solvers.allen_murray import AllenMurraySolver
from footcheck.solvers.base import Solver
from footcheck.solvers.gsdf import GsdfSolver
from footcheck.solvers.mdf import MdfSolver
from footcheck.solvers.spectrum import SpectrumSolver

SOLVERS: dict[str, Solver] = {
    "gsdf": GsdfSolver(),
    "mdf": MdfSolver(),
    "spectrum": SpectrumSolver(),
    "allen-murray": AllenMurraySolver(),
}


class UnknownMethod(KeyError):
    pass


def get_solver(name: str) -> Solver:
    """The solver registered as ``name``; raises :class:`UnknownMethod` listing valid names."""
    try:
        return SOLVERS[name]
    except KeyError:
        raise UnknownMethod(
            f"unknown method {name!r}; valid methods: {', '.join(SOLVERS)}"
        ) from None
