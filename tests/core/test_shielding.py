"""λ from deflector readings: the seed's mean, the exact fit, and what they need."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings

from compass_gui.core import InputError, Observation, Ship, fit_lambda, shore_reading
from tests.core.strategies import ships, spread_headings

EIGHT = np.arange(0.0, 360.0, 45.0)


def _observations(
    ship: Ship, headings: np.ndarray, *, deviations: bool = True
) -> tuple[list[Observation], float]:
    r = ship.readings_by_compass(headings)
    return [
        Observation(float(c), float(d) if deviations else None, float(f))
        for c, d, f in zip(r.compass_deg, r.deviation_deg, r.force, strict=True)
    ], r.shore_force


@settings(max_examples=60, deadline=None)
@given(ships(), spread_headings(min_count=5, max_count=16))
def test_exact_lambda_from_swing_alone(ship: Ship, headings: list[float]) -> None:
    observations, shore = _observations(ship, np.asarray(headings))
    fit = fit_lambda(observations, shore)
    assert fit.method == "joint"
    assert fit.lam == pytest.approx(ship.lam, abs=1e-9)


@settings(max_examples=60, deadline=None)
@given(ships(), spread_headings(min_count=1, max_count=8))
def test_exact_lambda_with_the_card_needs_no_deviations(ship: Ship, headings: list[float]) -> None:
    observations, shore = _observations(ship, np.asarray(headings), deviations=False)
    fit = fit_lambda(observations, shore, ship.coefficients())
    assert fit.method == "card"
    assert fit.lam == pytest.approx(ship.lam, abs=1e-9)


def test_seed_mean_is_close_for_a_compensated_compass_and_worse_for_a_large_one() -> None:
    """The mean's methodical error: ~0.1 % at ≤ 3° deviations, more beyond."""
    small = Ship(a=-0.08, e=-0.12, c=0.0, P=0.2, Q=-0.15, H=20.0, Z=40.0)  # deviations ≲ 1.5°
    observations, shore = _observations(small, EIGHT)
    fit = fit_lambda(observations, shore)
    assert abs(fit.mean_error_rel) < 0.0015
    large = Ship(a=-0.08, e=-0.12, P=3.0, Q=-2.5, H=20.0, Z=40.0)  # B, C ≈ 10°
    observations, shore = _observations(large, EIGHT)
    assert abs(fit_lambda(observations, shore).mean_error_rel) > 3 * abs(fit.mean_error_rel)


def test_noisy_readings_give_an_honest_error_and_the_08_percent_verdict() -> None:
    rng = np.random.default_rng(1)
    ship = Ship.random(rng)
    r = ship.readings_by_compass(EIGHT, deviation_noise_deg=0.3, force_noise_rel=0.004, rng=rng)
    observations = [
        Observation(float(c), float(d), float(f))
        for c, d, f in zip(r.compass_deg, r.deviation_deg, r.force, strict=True)
    ]
    fit = fit_lambda(observations, r.shore_force, ship.coefficients())
    assert fit.relative_std is not None and fit.relative_std < 0.004
    assert abs(fit.lam - ship.lam) < 4 * fit.lambda_std  # type: ignore[operator]
    assert fit.adequate
    r = ship.readings_by_compass(EIGHT, force_noise_rel=0.05, rng=rng)
    observations = [
        Observation(float(c), None, float(f)) for c, f in zip(r.compass_deg, r.force, strict=True)
    ]
    assert not fit_lambda(observations, r.shore_force, ship.coefficients()).adequate


def test_deviation_missing_without_a_card() -> None:
    ship = Ship.random(np.random.default_rng(2))
    observations, shore = _observations(ship, EIGHT, deviations=False)
    with pytest.raises(InputError, match="deviation on 000° is missing"):
        fit_lambda(observations, shore)


def test_uneven_headings_warn_about_the_mean() -> None:
    ship = Ship.random(np.random.default_rng(2))
    observations, shore = _observations(ship, np.array([0.0, 30.0, 60.0]), deviations=False)
    fit = fit_lambda(observations, shore, ship.coefficients())
    assert any("eight evenly spread" in w for w in fit.warnings)


def test_shore_readings_are_averaged_with_their_spread() -> None:
    shore = shore_reading([40.0, 41.0, 42.0])
    assert shore.mean == 41.0
    assert shore.spread == pytest.approx(1.0)
    assert shore.count == 3
    assert shore_reading(40.0).spread is None
    for bad in ([], [40.0, 0.0], [float("nan")]):
        with pytest.raises(InputError):
            shore_reading(bad)


def test_no_forces() -> None:
    with pytest.raises(InputError, match="no deflector readings"):
        fit_lambda([Observation(0.0, 1.0)], 40.0)


def test_readings_beyond_any_deflector_are_refused_without_overflow() -> None:
    with pytest.raises(InputError, match="no deflector reading"):
        shore_reading([1e308, 1e308])  # the mean would overflow
    with pytest.raises(InputError, match="times the shore reading"):
        fit_lambda([Observation(0.0, 1.0, 1e308)], 1e-308)
    with pytest.raises(InputError, match="times the shore reading"):
        fit_lambda([Observation(0.0, 1.0, 0.1)], 44.0)  # a reading of another instrument
