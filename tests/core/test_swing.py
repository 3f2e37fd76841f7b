"""Fitting a swing from any headings: recovery of simulated ships, warnings, suspect readings."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings

from compass_gui.core import GeometryError, Observation, Ship, fit_swing
from compass_gui.core.errors import InputError, UnstableCompassError
from tests.core.strategies import ships, spread_headings

DEG = 180.0 / math.pi


def _swing(
    ship: Ship, headings: list[float] | np.ndarray, **noise: float
) -> tuple[list[Observation], float]:
    readings = ship.readings_by_compass(np.asarray(headings), **noise)
    observations = [
        Observation(float(c), float(d), float(f))
        for c, d, f in zip(
            readings.compass_deg, readings.deviation_deg, readings.force, strict=True
        )
    ]
    return observations, readings.shore_force


@settings(max_examples=60, deadline=None)
@given(ships(), spread_headings(min_count=5, max_count=24))
def test_fit_recovers_the_ship_from_any_headings(ship: Ship, headings: list[float]) -> None:
    observations, _ = _swing(ship, headings)
    fit = fit_swing(observations)
    error_deg = np.max(np.abs(fit.coefficients.as_array() - ship.coefficients().as_array())) * DEG
    assert error_deg < 0.01
    assert fit.lam is None
    assert not fit.suspects


@settings(max_examples=60, deadline=None)
@given(ships(), spread_headings(min_count=5, max_count=24))
def test_joint_fit_recovers_lambda(ship: Ship, headings: list[float]) -> None:
    observations, shore = _swing(ship, headings)
    fit = fit_swing(observations, shore)
    assert fit.lam == pytest.approx(ship.lam, abs=1e-9)
    error_deg = np.max(np.abs(fit.coefficients.as_array() - ship.coefficients().as_array())) * DEG
    assert error_deg < 0.01


def test_noisy_swing_standard_errors_are_honest() -> None:
    """Over many noisy swings, the errors scatter as the reported std says."""
    rng = np.random.default_rng(7)
    ship = Ship.random(rng)
    truth = ship.coefficients().as_array() * DEG
    z_scores = []
    for _ in range(200):
        observations, _ = _swing(
            ship, np.arange(0.0, 360.0, 30.0), deviation_noise_deg=0.4, rng=rng
        )
        fit = fit_swing(observations)
        assert fit.std_deg is not None
        error = fit.coefficients.as_array() * DEG - truth
        z_scores.append(error / np.array(list(fit.std_deg.values())))
    spread = np.std(np.array(z_scores), axis=0)
    # t-distributed with 7 dof: std ≈ 1.18; far from 1 would mean wrong errors
    assert np.all((spread > 0.9) & (spread < 1.5))


def test_a_blunder_is_flagged_and_the_others_are_not() -> None:
    ship = Ship.random(np.random.default_rng(3))
    observations, _ = _swing(
        ship, np.arange(0.0, 360.0, 30.0), deviation_noise_deg=0.2, rng=np.random.default_rng(4)
    )
    bad = observations[4]
    observations[4] = Observation(bad.compass_deg, bad.deviation_deg + 4.0, bad.force)  # type: ignore[operator]
    fit = fit_swing(observations)
    flagged = [r.compass_deg for r in fit.suspects]
    assert flagged == [bad.compass_deg]
    assert any("suspect reading on 120.0°" in w for w in fit.warnings)


def test_clean_noise_raises_no_flags() -> None:
    rng = np.random.default_rng(11)
    ship = Ship.random(rng)
    flags = 0
    for _ in range(100):
        observations, _ = _swing(
            ship, np.arange(0.0, 360.0, 45.0), deviation_noise_deg=0.5, rng=rng
        )
        flags += len(fit_swing(observations).suspects)
    assert flags <= 8  # of 800 readings


def test_gap_and_poor_geometry_are_warned() -> None:
    ship = Ship.random(np.random.default_rng(5))
    observations, _ = _swing(ship, [0.0, 20.0, 40.0, 60.0, 80.0, 100.0, 120.0])
    fit = fit_swing(observations)
    text = " ".join(fit.warnings)
    assert "no observations between 120° and 000°" in text
    assert "poor geometry" in text


def test_a_good_swing_has_no_geometry_warning() -> None:
    ship = Ship.random(np.random.default_rng(5))
    observations, _ = _swing(ship, np.arange(0.0, 360.0, 45.0) + 3.0)
    fit = fit_swing(observations)
    assert not [w for w in fit.warnings if "geometry" in w or "between" in w]


def test_exactly_five_headings_fit_but_cannot_be_checked() -> None:
    ship = Ship.random(np.random.default_rng(2))
    observations, _ = _swing(ship, [0.0, 72.0, 144.0, 216.0, 288.0])
    fit = fit_swing(observations)
    assert fit.dof == 0
    assert fit.std_deg is None
    assert any("no redundancy" in w for w in fit.warnings)
    assert np.allclose(fit.coefficients.as_array(), ship.coefficients().as_array(), atol=1e-10)


def test_fewer_headings_than_unknowns() -> None:
    ship = Ship.random(np.random.default_rng(2))
    observations, _ = _swing(ship, [0.0, 90.0, 180.0, 270.0, 0.0, 90.0])
    with pytest.raises(GeometryError, match="fewer headings than unknowns.*got 4"):
        fit_swing(observations)


def test_residual_deviation_beyond_tolerance_is_warned() -> None:
    ship = Ship.random(np.random.default_rng(8), compensated=False)
    observations, _ = _swing(ship, np.arange(0.0, 360.0, 45.0))
    fit = fit_swing(observations, tolerance_deg=3.0)
    assert any("beyond the 3° tolerance" in w for w in fit.warnings)
    assert not any("tolerance" in w for w in fit_swing(observations, tolerance_deg=30.0).warnings)


def test_classical_only_with_all_eight_headings() -> None:
    ship = Ship.random(np.random.default_rng(9))
    eight, _ = _swing(ship, np.arange(0.0, 360.0, 45.0))
    assert fit_swing(eight).classical is not None
    assert fit_swing(eight[:7]).classical is None


def test_observations_that_fit_no_compass() -> None:
    observations = [
        Observation(h, 80.0 * math.sin(math.radians(h))) for h in np.arange(0.0, 360.0, 45.0)
    ]
    with pytest.raises(UnstableCompassError, match="no compass"):
        fit_swing(observations)


def test_observation_validation() -> None:
    with pytest.raises(InputError):
        Observation(400.0, 1.0)
    with pytest.raises(InputError):
        Observation(10.0, math.nan)
    with pytest.raises(InputError, match="positive"):
        Observation(10.0, 1.0, 0.0)
    with pytest.raises(InputError, match="shore_force"):
        fit_swing([Observation(h, 0.0, 1.0) for h in range(0, 360, 45)], shore_force=0.0)


def _misfit(fit: object) -> list[str]:
    return [w for w in fit.warnings if "do not fit a deviation curve" in w]  # type: ignore[attr-defined]


def test_readings_that_scatter_as_assumed_raise_no_misfit_warning() -> None:
    # 0.4° of noise against the assumed 0.5°: the χ² test stays quiet on every seed tried
    ship = Ship.example("compensated")
    for seed in range(20):
        observations, _ = _swing(
            ship, np.arange(0.0, 360.0, 22.5), deviation_noise_deg=0.4,
            rng=np.random.default_rng(seed),
        )  # fmt: skip
        assert not _misfit(fit_swing(observations)), seed


def test_readings_that_do_not_fit_a_curve_are_named_with_their_likely_causes() -> None:
    ship = Ship.example("compensated")
    observations, _ = _swing(ship, np.arange(0.0, 360.0, 30.0))
    # three deviations entered with the wrong sign (E for W): no curve goes through them
    wrong = [
        Observation(o.compass_deg, -o.deviation_deg - 1.5 if i in (1, 5, 8) else o.deviation_deg)
        for i, o in enumerate(observations)
    ]
    fit = fit_swing(wrong)
    (warning,) = _misfit(fit)
    assert (
        "99 %" in warning and "wrong way (E/W)" in warning and "mistyped compass heading" in warning
    )
    assert fit.sigma_deg is not None and f"scatter {fit.sigma_deg:.2f}°" in warning


def test_a_lambda_no_compass_has_is_refused_by_the_fit() -> None:
    ship = Ship.example("compensated")
    observations, shore = _swing(ship, np.arange(0.0, 360.0, 45.0))
    with pytest.raises(InputError, match="no compass has"):
        fit_swing(observations, shore / 3.0)
    fit = fit_swing(observations, shore * 1.6)
    assert any("outside the usual 0.6–1.1" in w for w in fit.warnings)
