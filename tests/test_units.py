"""Units at the edge (footcheck.units)."""

import pytest

from footcheck import units as u


@pytest.mark.parametrize(
    ("text", "dim", "si"),
    [
        ("205 GPa", u.MODULUS, 205e9),
        ("2.05e5 MPa", u.MODULUS, 2.05e11),
        ("1.103 t/m", u.MASS_PER_LENGTH, 1103.0),
        ("0.7 kN", u.FORCE, 700.0),
        ("1 %", u.RATIO, 0.01),
        ("90 deg", u.ANGLE, 1.5707963267948966),
        ("0.02524986 m^4", u.SECOND_MOMENT, 0.02524986),
        ("3.78 Hz", u.FREQUENCY, 3.78),
        ("0.5 m/s^2", u.ACCELERATION, 0.5),
        (30, u.LENGTH, 30.0),
        ("30", u.LENGTH, 30.0),
    ],
)
def test_to_si(text, dim, si):
    assert u.to_si(text, dim) == pytest.approx(si)


@pytest.mark.parametrize("bad", ["3 kg", "abc", "1 m/s2", True, [1, 2], None])
def test_rejects(bad):
    with pytest.raises(u.UnitError):
        u.to_si(bad, u.MODULUS)
