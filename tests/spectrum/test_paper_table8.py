"""Validation against the reference paper, Section 2.5: Table 8 (response-spectrum row) and
Table 7 (GSDF V1 and V2 rows).

Source: shared/paper/response-spectrum-footbridges.txt. Bridges: Table 4 (mass m, I),
E = 2.05e5 MPa (Section 2), GSDF mass m L / 2 and f1 = (pi / 2 L^2) sqrt(E I / m) (Table 5),
damping 1 % (Section 2.4), P = 0.70 kN (Section 2.1), DLFs of Table 2.

Tolerances
----------
Table 8: 4 %. The paper reads its spectrum predictions off the plotted Fig. 3 (Eq. 5),
so they carry a plot-reading error of a few per cent; the paper's own MDF and GSDF rows
(Table 7) for the 15 m span are 0.362 / 0.361 against 0.374 in Table 8 (3.3 %), which is
the size of the difference to expect.
Table 7: 1.5 %. The pseudo force at f1 divided by m L / 2 *is* the GSDF time-history
peak, which the paper prints to 3 significant figures (<= 0.18 % rounding) without stating
its Newmark step or load duration (the acceptance bound of the GSDF validation).
"""

import math

import numpy as np
import pytest
from paper_bridges import SPANS, TABLE7, TABLE8_SPECTRUM

from footcheck.spectrum import moving_pseudo_force_spectrum, pseudo_force_spectrum

E = 2.05e11  # Pa
TABLE4 = {  # span (m): (mass kg/m, I m^4)
    15: (829.0, 0.003734776),
    20: (938.0, 0.008064),
    25: (1013.0, 0.0152703),
    30: (1103.0, 0.02524986),
    35: (1228.0, 0.038357),
}
ZETA = 0.01


def f1(span: int) -> float:
    m, i = TABLE4[span]
    return math.pi / (2 * span**2) * math.sqrt(E * i / m)


def modal_mass(span: int) -> float:
    return TABLE4[span][0] * span / 2


@pytest.fixture(scope="module")
def spectrum():
    # the paper's procedure: one spectrum (here the 1 % curve of Fig. 3), read at f1
    return pseudo_force_spectrum(damping_ratios=[ZETA])


def test_frequencies_match_table6():
    # sanity of the bridge data: Table 6 GSDF column
    expected = {15: 6.71, 20: 5.21, 25: 4.42, 30: 3.78, 35: 3.24}
    for span in SPANS:
        assert f1(span) == pytest.approx(expected[span], abs=0.006)


@pytest.mark.parametrize("span", SPANS)
def test_table8_response_spectrum_row(spectrum, span):
    a = spectrum.acceleration(f1(span), ZETA, modal_mass(span))
    assert a == pytest.approx(TABLE8_SPECTRUM[span], rel=0.04)


@pytest.mark.parametrize("span", SPANS)
def test_table7_gsdf_v1_row(spectrum, span):
    a = spectrum.acceleration(f1(span), ZETA, modal_mass(span))
    assert a == pytest.approx(TABLE7[("gsdf", "stationary")][span], rel=0.015)


def test_table7_gsdf_v2_row_from_moving_spectra():
    # V2 needs the span: one moving spectrum per bridge, evaluated at its own f1
    got = {}
    for span in SPANS:
        sp = moving_pseudo_force_spectrum(span, [f1(span)], [ZETA])
        got[span] = sp.acceleration(f1(span), ZETA, modal_mass(span))
    expected = TABLE7[("gsdf", "moving")]
    np.testing.assert_allclose([got[s] for s in SPANS], [expected[s] for s in SPANS], rtol=0.015)
