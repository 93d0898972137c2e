"""Units at the edge: parse a plain SI number or a string with units into an SI float.

The one place where units are known. Inside footcheck every quantity is a float in SI
(m, kg, s, N, Pa, Hz, rad, m/s^2; ratios as fractions). Parsing uses pint.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import pint


@dataclass(frozen=True)
class Dimension:
    """A physical dimension accepted by a spec field, with the SI unit it is stored in."""

    name: str
    si_unit: str

    @property
    def dimensionality(self):
        return _registry().Quantity(1, self.si_unit).dimensionality


LENGTH = Dimension("length", "m")
SECOND_MOMENT = Dimension("second moment of area", "m**4")
MODULUS = Dimension("elastic modulus", "Pa")
FLEXURAL_STIFFNESS = Dimension("flexural stiffness", "N*m**2")
MASS_PER_LENGTH = Dimension("mass per unit length", "kg/m")
MASS = Dimension("mass", "kg")
FORCE = Dimension("force", "N")
FREQUENCY = Dimension("frequency", "Hz")
TIME = Dimension("time", "s")
SPEED = Dimension("speed", "m/s")
ACCELERATION = Dimension("acceleration", "m/s**2")
RATIO = Dimension("ratio", "dimensionless")
ANGLE = Dimension("angle", "radian")


@lru_cache(maxsize=1)
def _registry() -> pint.UnitRegistry:
    return pint.UnitRegistry()


class UnitError(ValueError):
    """A value that is not a number or a quantity of the expected dimension."""


def to_si(value: object, dim: Dimension) -> float:
    """Convert ``value`` (number in SI, or string like ``"205 GPa"``) to a float in ``dim.si_unit``.

    Raises
    ------
    UnitError
        If the value is not a number / quantity string, or has another dimension.
    """
    if isinstance(value, bool):
        raise UnitError(f"expected {dim.name} (number or string with units), got a boolean")
    if isinstance(value, int | float):
        return float(value)
    if not isinstance(value, str):
        raise UnitError(
            f"expected {dim.name} (number in {dim.si_unit} or string with units), "
            f"got {type(value).__name__}"
        )
    text = value.strip()
    try:  # a bare number written as a string is a number in SI
        number = float(text)
    except ValueError:
        number = None
    if number is not None:
        return _finite_or_raise(number, value)
    try:
        q = _registry().Quantity(text)
    except (pint.errors.PintError, ValueError, TypeError, SyntaxError, AttributeError) as exc:
        raise UnitError(f"cannot read {value!r} as {dim.name}: {exc}") from None
    if not isinstance(q, pint.Quantity):  # a bare number string
        return float(q)
    target = _registry().Quantity(1, dim.si_unit)
    if q.dimensionality != target.dimensionality:
        raise UnitError(
            f"{value!r} has the wrong dimension for {dim.name}: it is {q.dimensionality}, "
            f"expected that of {dim.si_unit}"
        )
    return _finite_or_raise(float(q.to(dim.si_unit).magnitude), value)


def _finite_or_raise(x: float, value: object) -> float:
    if not math.isfinite(x):
        raise UnitError(f"{value!r} is not finite")
    return x
