"""Error analysis: the seed's eqs. (16)–(18) and Fig. 1, checked by Monte Carlo."""

from __future__ import annotations

import math

import numpy as np
import pytest

from compass_gui.core import (
    ExactCoefficients,
    InputError,
    InstrumentErrors,
    UpdateErrors,
    monte_carlo_update_errors,
    update_errors,
)
from compass_gui.core.coefficients import DEG_PER_RAD
from compass_gui.core.model import DeviationModel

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


def reference_monte_carlo(
    compass_deg: np.ndarray,
    errors: InstrumentErrors,
    trials: int,
    card: ExactCoefficients,
    rng: np.random.Generator,
) -> UpdateErrors:
    """The Monte Carlo as it was before it worked in blocks: eq. (8) heading by heading.

    Kept as the reference the faster one must reproduce, draw for draw.
    """
    compass = np.atleast_1d(np.asarray(compass_deg, dtype=float))
    true_delta, true_h = DeviationModel(card).deviation_by_compass(compass)
    true_delta = np.radians(true_delta)
    m_delta = math.radians(errors.deviation_deg)
    sum_b = np.zeros(compass.size)
    sum_c = np.zeros(compass.size)
    done = 0
    while done < trials:
        count = min(250_000, trials - done)
        noise = rng.standard_normal((4, count))
        d_delta = m_delta * noise[0]
        relative = (1.0 + errors.force_rel * noise[1]) / (
            (1.0 + errors.shore_rel * noise[2]) * (1.0 + errors.lambda_rel * noise[3])
        )
        for k in range(compass.size):
            kk = math.radians(compass[k])
            delta = true_delta[k] + d_delta
            q = true_h[k] * relative
            sd, cd = np.sin(delta), np.cos(delta)
            s2k, c2k = math.sin(2 * kk), math.cos(2 * kk)
            s2 = s2k * cd + c2k * sd
            c2 = c2k * cd - s2k * sd
            delta1 = sd - card.A * cd - card.D * s2 - card.E * c2
            delta2 = q - cd - card.A * sd - card.D * c2 + card.E * s2
            sk, ck = math.sin(kk), math.cos(kk)
            miss_b = delta1 * sk + delta2 * ck - card.B
            miss_c = delta1 * ck - delta2 * sk - card.C
            sum_b[k] += float(miss_b @ miss_b)
            sum_c[k] += float(miss_c @ miss_c)
        done += count
    return UpdateErrors(
        compass, np.sqrt(sum_b / trials) * DEG_PER_RAD, np.sqrt(sum_c / trials) * DEG_PER_RAD
    )


@pytest.mark.parametrize(
    ("card", "errors", "headings", "trials"),
    [
        (ExactCoefficients(), FIG1, HEADINGS, 300_001),  # two chunks and a ragged end
        (
            ExactCoefficients.from_degrees(0.4, 2.0, -3.0, 3.0, 0.3),
            InstrumentErrors(0.3, 0.02, 0.015, 0.005),
            HEADINGS,
            260_000,
        ),
        (  # large errors, a strongly magnetic ship, one heading
            ExactCoefficients.from_degrees(-1.5, 12.0, 8.0, -6.0, 4.0),
            InstrumentErrors(3.0, 0.05, 0.04, 0.03),
            np.array([63.0]),
            5_000,
        ),
        (  # many headings: the blocks get shorter, the result must not change
            ExactCoefficients.from_degrees(0.2, -2.0, 1.0, 1.0, -0.5),
            FIG1,
            np.arange(0.0, 360.0, 2.0),
            10_007,
        ),
        (ExactCoefficients(), InstrumentErrors(0.0, 0.01, 0.0, 0.0), HEADINGS, 2),
    ],
)
def test_monte_carlo_in_blocks_gives_the_same_numbers_for_the_same_seed(
    card: ExactCoefficients,
    errors: InstrumentErrors,
    headings: np.ndarray,
    trials: int,
) -> None:
    """Same draws in the same order: the same m_B, m_C to rounding as the reference."""
    fast = monte_carlo_update_errors(
        headings, errors, trials, coefficients=card, rng=np.random.default_rng(11)
    )
    slow = reference_monte_carlo(headings, errors, trials, card, np.random.default_rng(11))
    assert np.array_equal(fast.compass_deg, slow.compass_deg)
    np.testing.assert_allclose(fast.m_B_deg, slow.m_B_deg, rtol=1e-12, atol=1e-13)
    np.testing.assert_allclose(fast.m_C_deg, slow.m_C_deg, rtol=1e-12, atol=1e-13)


def test_monte_carlo_reports_progress_per_chunk() -> None:
    seen: list[float] = []
    monte_carlo_update_errors(
        HEADINGS, FIG1, 600_000, rng=np.random.default_rng(3), progress=seen.append
    )
    assert seen == pytest.approx([250_000 / 600_000, 500_000 / 600_000, 1.0])
