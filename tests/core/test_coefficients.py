"""The coefficient forms, and the classical eight-heading formulas on a textbook case."""

from __future__ import annotations

import math

import numpy as np
import pytest

from compass_gui.core import (
    ApproximateCoefficients,
    DeviationModel,
    ExactCoefficients,
    ShieldingConstants,
    classical_eight,
    exact_from_poisson,
)
from compass_gui.core.errors import InputError


def test_textbook_eight_headings_by_hand() -> None:
    """Deviations N +2, NE +4, E +5, SE +2, S −1, SW −3, W −4, NW −1 (degrees).

    Worked by hand with s = sin 45° = 0.70711:
    A = (2 + 4 + 5 + 2 − 1 − 3 − 4 − 1)/8 = 4/8 = 0.5
    B = (4s + 5 + 2s + 3s + 4 + 1s)/4 = (10s + 9)/4 = 4.0178
    C = (2 + 4s − 2s + 1 + 3s − 1s)/4 = (3 + 4s)/4 = 1.4571
    D = (4 − 2 − 3 + 1)/4 = 0
    E = (2 − 5 − 1 + 4)/4 = 0
    """
    result = classical_eight([2, 4, 5, 2, -1, -3, -4, -1])
    s = math.sqrt(0.5)
    assert result.A_deg == pytest.approx(0.5)
    assert result.B_deg == pytest.approx((10 * s + 9) / 4)
    assert result.B_deg == pytest.approx(4.0178, abs=5e-5)
    assert result.C_deg == pytest.approx(1.4571, abs=5e-5)
    assert result.D_deg == pytest.approx(0.0, abs=1e-12)
    assert result.E_deg == pytest.approx(0.0, abs=1e-12)


def test_classical_formulas_recover_a_five_term_curve_exactly() -> None:
    true = ApproximateCoefficients(1.0, 2.0, -3.0, 0.5, -0.25)
    deviations = true.deviation_deg(np.arange(0.0, 360.0, 45.0))
    assert np.allclose(classical_eight(deviations).as_array(), true.as_array())


def test_classical_needs_eight() -> None:
    with pytest.raises(InputError, match="eight"):
        classical_eight([1, 2, 3])


def test_classical_is_the_harmonics_of_the_exact_curve_to_second_order() -> None:
    exact = ExactCoefficients.from_degrees(A=0.3, B=2.0, C=-1.5, D=1.0, E=0.2)
    model = DeviationModel(exact)
    deviations, _ = model.deviation_by_compass(np.arange(0.0, 360.0, 45.0))
    classical = classical_eight(deviations)
    # differs from the true harmonics only by aliasing of harmonics ≥ 6 (tiny here)
    assert np.allclose(classical.as_array(), model.harmonics().as_array(), atol=2e-3)


def test_degrees_are_times_180_over_pi() -> None:
    c = ExactCoefficients(B=0.05)
    assert c.degrees()["B"] == pytest.approx(2.8648, abs=1e-4)
    assert pytest.approx(0.05) == ExactCoefficients.from_degrees(B=c.degrees()["B"]).B


def test_coefficients_must_be_finite() -> None:
    with pytest.raises(InputError):
        ExactCoefficients(B=math.nan)
    with pytest.raises(InputError):
        ApproximateCoefficients(A_deg=math.inf)


def test_m_n_u_v() -> None:
    c = ExactCoefficients(A=0.01, D=0.05, E=0.004)
    k = ShieldingConstants.from_coefficients(c)
    assert pytest.approx((0.006, 1.05, 0.014, 0.95)) == (k.M, k.N, k.U, k.V)
    assert k.as_dict()["M"] == pytest.approx(math.degrees(0.006))


def test_poisson_parameters_give_the_domain_formulas() -> None:
    c, lam = exact_from_poisson(
        a=-0.1, b=0.01, c=0.02, d=0.03, e=-0.2, f=-0.01, P=1.0, Q=-2.0, H=20.0, Z=40.0
    )
    assert lam == pytest.approx(0.85)
    assert pytest.approx((0.03 - 0.01) / 1.7) == c.A
    assert pytest.approx((1.0 + 0.8) / 17.0) == c.B
    assert pytest.approx((-2.0 - 0.4) / 17.0) == c.C
    assert pytest.approx((-0.1 + 0.2) / 1.7) == c.D
    assert pytest.approx((0.03 + 0.01) / 1.7) == c.E
