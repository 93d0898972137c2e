"""Allen-Murray Eq. (3): a = alpha_i P / (M zeta)."""

import pytest

from footcheck.solvers.allen_murray import allen_murray_acceleration


def test_equation_3():
    # 30 m paper bridge: P_2 = 0.2 x 700 N, M = 1103 x 30 kg, zeta = 0.01 -> 0.4231 m/s^2
    assert allen_murray_acceleration(140.0, 33090.0, 0.01) == pytest.approx(140 / 330.9)


def test_equals_gsdf_steady_resonance():
    # with m_bar = M/2, alpha P / (2 zeta m_bar) = alpha P / (zeta M)
    m_bar = 16545.0
    assert allen_murray_acceleration(140.0, 2 * m_bar, 0.01) == pytest.approx(140 / (2 * 0.01 * m_bar))
