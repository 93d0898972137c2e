"""MDF against the reference paper's five bridges (Tables 4, 6 and 7).

Reference: "Evaluating the vertical vibration response of footbridges using a response
spectrum approach". E = 2.05e5 MPa (Section 2), m and I from Table 4, damping 1 % in all
modes (Section 2.4), P = 0.70 kN with the Table 2 harmonics, walking speed from Table 3.

Step frequencies (the paper does not print them; reconstructed with the GSDF closed
form): f_s = f1/i for the resonant harmonic on 20 m (f1/3), 30 m (f1/2), 35 m (f1/2);
f_s = 2.2 Hz (top of the range) on 15 m and 25 m. V1: walker on the spot at mid-span
for ln(1000)/(zeta omega_1) s from rest; V2: crossing at v(f_s) (Table 3, linear
interpolation with linear extrapolation), t_d = L/v.

Tolerances: Table 6 is printed to 3 digits (+-0.005 Hz on ~5 Hz = 0.1 %) and the paper's
MDF model is not exact EB theory (30 m: 3.781 Hz exact vs 3.79 printed, 0.24 %): 0.5 %.
Table 7 has 3 digits (+-0.0005 on ~0.4 = 0.13 %) plus the unknown details of the
paper's time stepping (Newmark): 1.5 %. Against our GSDF closed-form values (4 digits,
same load and step-frequency choices) the MDF must agree within 1 % (measured <= 0.13 %).
These move to tests/validation/ later.
"""

import pytest

from footcheck.fe.beam import BeamModel, assemble, mesh_beam
from footcheck.fe.modal import modal_analysis
from footcheck.fe.response import mdf_response
from footcheck.loads.walking import murray_table2

E = 2.05e11  # Pa, paper Section 2
# span (m): (mass kg/m, I m^4) from Table 4; step-frequency rule; Table 6 MDF f1 (Hz);
# Table 7 MDF V1, V2 (m/s^2); GSDF closed form V1, V2 (m/s^2)
BRIDGES = {
    15: (829.0, 0.003734776, 2.2, 6.71, 0.362, 0.335, 0.3619, 0.3348),
    20: (938.0, 0.008064, 3, 5.21, 0.387, 0.345, 0.3888, 0.3441),
    25: (1013.0, 0.0152703, 2.2, 4.42, 0.517, 0.432, 0.5201, 0.4309),
    30: (1103.0, 0.02524986, 2, 3.79, 0.429, 0.375, 0.4307, 0.3754),
    35: (1228.0, 0.038357, 2, 3.24, 0.332, 0.305, 0.3315, 0.3049),
}


def bridge(span: float) -> BeamModel:
    m, i = BRIDGES[span][:2]
    return BeamModel.uniform(span, E * i, m, "pinned")


def f1(span: float) -> float:
    return modal_analysis(
        assemble(mesh_beam(bridge(span), elements_per_span=32)), n_modes=1
    ).frequencies[0]


def step_frequency(span: float) -> float:
    rule = BRIDGES[span][2]
    return rule if isinstance(rule, float) else f1(span) / rule


@pytest.mark.parametrize("span", list(BRIDGES))
def test_table6_fundamental_frequency(span):
    assert f1(span) == pytest.approx(BRIDGES[span][3], rel=5e-3)


@pytest.mark.parametrize("span", list(BRIDGES))
@pytest.mark.parametrize(("case", "col"), [("stationary", 0), ("moving", 1)])
def test_table7_peak_acceleration(span, case, col):
    r = mdf_response(bridge(span), murray_table2(), step_frequency(span), case)
    paper, gsdf = BRIDGES[span][4 + col], BRIDGES[span][6 + col]
    assert r.peak_acceleration == pytest.approx(paper, rel=1.5e-2)
    assert r.peak_acceleration == pytest.approx(gsdf, rel=1e-2)
