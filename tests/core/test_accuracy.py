"""Error analysis: the seed's eqs. (16)–(18) and Fig. 1, checked by Monte Carlo."""

from __future__ import annotations

import math

import numpy as np
import pytest

from compass_gui.core import (
    ExactCoefficients,
    InputError,
    InstrumentErrors,
    monte_carlo_update_errors,
    update_errors,
)

FIG1 = InstrumentErrors(deviation_deg=0.5, force_rel=0.01, shore_rel=0.01, lambda_rel=0.01)
HEADINGS = np.arange(0.0, 360.0, 15.0)


def test_seed_figure_1() -> None:
    """m_δ = 0.5°, relative errors 1 %: m_B, m_C between 0.5° and 0.99°, M_δ = 1.1°."""
    curve = update_errors(np.arange(0.0, 360.0, 1.0), FIG1)
    assert curve.m_B_deg.min() == pytest.approx(0.5, abs=1e-9)
    assert curve.m_B_deg.max() == pytest.approx(0.99, abs=0.005)
    assert curve.m_C_deg.min() == pytest.approx(0.5, abs=1e-9)
    assert np.allclose(curve.M_deg, 1.1, atol=0.015)
    # eq. (18) by hand: √(0.00873² + 3·0.01²) rad = 1.111°
    assert curve.M_deg[0] == pytest.approx(math.degrees(math.sqrt(math.radians(0.5) ** 2 + 3e-4)))
    # δ rules B on east/west, the forces on north/south
    assert curve.m_B_deg[90] == pytest.approx(0.5)
    assert curve.m_B_deg[0] == pytest.approx(0.99, abs=0.005)


def test_full_form_keeps_the_force_ratio() -> None:
    weak = update_errors(0.0, FIG1, force_ratio=0.8)
    assert weak.m_B_deg[0] == pytest.approx(0.8 * update_errors(0.0, FIG1).m_B_deg[0])


def test_best_and_worst_headings() -> None:
    poor_deflector = InstrumentErrors(
        deviation_deg=0.3, force_rel=0.02, shore_rel=0.02, lambda_rel=0.01
    )
    curve = update_errors(HEADINGS, poor_deflector)
    # with a poor deflector the intercardinals balance the two sources best
    assert curve.best_heading() in (45.0, 135.0, 225.0, 315.0)
    assert curve.worst_heading() in (0.0, 90.0, 180.0, 270.0)


@pytest.mark.parametrize(
    "card", [ExactCoefficients(), ExactCoefficients.from_degrees(0.4, 2.0, -3.0, 3.0, 0.3)]
)
def test_monte_carlo_agrees_with_the_analytic_curve(card: ExactCoefficients) -> None:
    trials = 200_000
    simulated = monte_carlo_update_errors(
        HEADINGS, FIG1, trials, coefficients=card, rng=np.random.default_rng(5)
    )
    analytic = update_errors(HEADINGS, FIG1, coefficients=card)
    # sampling error of an RMS from N normal draws: σ/√(2N); allow 4 of them plus
    # the second-order terms a linear propagation leaves out (< 0.1 % here)
    tolerance = analytic.m_B_deg * (4 / math.sqrt(2 * trials) + 0.001)
    assert np.all(np.abs(simulated.m_B_deg - analytic.m_B_deg) < tolerance)
    assert np.all(
        np.abs(simulated.m_C_deg - analytic.m_C_deg)
        < analytic.m_C_deg * (4 / math.sqrt(2 * trials) + 0.001)
    )


def test_the_seeds_small_angle_form_misses_the_effect_of_d() -> None:
    """With D = 3°, eq. (16) as printed underestimates m_B on east by about D (5 %)."""
    card = ExactCoefficients.from_degrees(D=3.0)
    simulated = monte_carlo_update_errors(
        np.array([90.0]), FIG1, 200_000, coefficients=card, rng=np.random.default_rng(2)
    )
    seed_form = update_errors(90.0, FIG1)
    exact_form = update_errors(90.0, FIG1, coefficients=card)
    assert simulated.m_B_deg[0] / seed_form.m_B_deg[0] == pytest.approx(
        1 + np.radians(3.0), abs=0.01
    )
    assert simulated.m_B_deg[0] == pytest.approx(exact_form.m_B_deg[0], rel=0.01)


def test_monte_carlo_detects_a_wrong_analytic_curve() -> None:
    """The check has teeth: a 10 % error in m_δ is far outside the sampling error."""
    simulated = monte_carlo_update_errors(
        np.array([90.0]), FIG1, 100_000, rng=np.random.default_rng(1)
    )
    wrong = update_errors(90.0, InstrumentErrors(0.55, 0.01, 0.01, 0.01))
    assert abs(simulated.m_B_deg[0] - wrong.m_B_deg[0]) > 0.03


def test_instrument_errors_are_checked() -> None:
    with pytest.raises(InputError, match="sigma.force_rel"):
        InstrumentErrors(force_rel=-0.01)
    with pytest.raises(InputError):
        InstrumentErrors(deviation_deg=math.nan)
    with pytest.raises(InputError, match="trials"):
        monte_carlo_update_errors(HEADINGS, FIG1, 1)
