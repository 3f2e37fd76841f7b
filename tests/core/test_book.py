"""The compass error book: B and C from the watch's checks, against the ship simulator."""

from __future__ import annotations

import datetime as dt
import math
from collections.abc import Sequence

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from compass_gui.core import ExactCoefficients, Ship, single_heading_update
from compass_gui.core.accuracy import InstrumentErrors
from compass_gui.core.angles import angle_difference
from compass_gui.core.book import (
    BookEstimate,
    BookSigma,
    book_verdict,
    estimate_from_checks,
)
from compass_gui.core.errors import GeometryError, InputError, UnstableCompassError
from compass_gui.core.records import CompassCheck
from tests.core.strategies import ships

DEG = 180.0 / math.pi
WATCH = dt.datetime(2026, 3, 2, 8, 0, tzinfo=dt.UTC)
SHIP = Ship.example("compensated")


def drifted(ship: Ship, b_deg: float = 0.0, c_deg: float = 0.0) -> Ship:
    """The ship after a storm moved B and C (its fore-and-aft and athwartship magnetism)."""
    scale = ship.lam * ship.H
    return ship.with_correctors(dP=math.radians(b_deg) * scale, dQ=math.radians(c_deg) * scale)


def checks_on(
    ship: Ship,
    headings: Sequence[float],
    *,
    deflector: Sequence[int] = (),
    deviation_noise: Sequence[float] | None = None,
    force_noise: Sequence[float] | None = None,
    shore_noise: float = 0.0,
    **extra: bool,
) -> list[CompassCheck]:
    """Checks as the book holds them, from the simulator (noise added as given, in degrees/relative)."""
    r = ship.readings_by_compass(np.array(headings, dtype=float))
    shore = r.shore_force * (1.0 + shore_noise)
    out = []
    for i in range(len(headings)):
        deviation = float(r.deviation_deg[i]) + (deviation_noise[i] if deviation_noise else 0.0)
        forces: tuple[float, ...] = ()
        if i in deflector:
            forces = (float(r.force[i]) * (1.0 + (force_noise[i] if force_noise else 0.0)),)
        out.append(
            CompassCheck(
                None,
                WATCH + dt.timedelta(hours=4 * i),
                float(r.compass_deg[i]),
                deviation,
                forces=forces,
                shore_force=shore if forces else None,
                **extra,
            )
        )
    return out


# --- exact without noise --------------------------------------------------------


@settings(max_examples=60, deadline=None)
@given(
    ships(max_bc_deg=8.0),
    st.floats(0.0, 360.0, exclude_max=True),
    st.floats(25.0, 155.0),
    st.floats(-4.0, 4.0),
    st.floats(-4.0, 4.0),
)
def test_two_headings_without_noise_give_b_and_c_exactly(
    ship: Ship, first: float, apart: float, drift_b: float, drift_c: float
) -> None:
    """Eq. (3) is exact: two deviation checks on different headings are two exact equations."""
    storm = drifted(ship, drift_b, drift_c)
    truth = storm.coefficients()
    estimate = estimate_from_checks(
        ship.coefficients(), None, checks_on(storm, [first, (first + apart) % 360.0])
    )
    assert estimate.B_deg == pytest.approx(truth.B * DEG, abs=1e-9)
    assert estimate.C_deg == pytest.approx(truth.C * DEG, abs=1e-9)
    assert estimate.delta_B_deg == pytest.approx((truth.B - ship.coefficients().B) * DEG, abs=1e-9)
    assert max(map(abs, estimate.residuals_deg)) < 1e-9
    assert estimate.used == 2 and estimate.dof == 0


def test_many_noise_free_checks_with_deflector_readings_are_exact_too() -> None:
    storm = drifted(SHIP, 2.5, -1.5)
    checks = checks_on(storm, [10, 75, 160, 200, 290], deflector=(1, 3))
    estimate = estimate_from_checks(SHIP.coefficients(), SHIP.lam, checks)
    truth = storm.coefficients()
    assert estimate.B_deg == pytest.approx(truth.B * DEG, abs=1e-9)
    assert estimate.C_deg == pytest.approx(truth.C * DEG, abs=1e-9)
    assert estimate.forces_used == 2 and estimate.dof == 5
    assert estimate.chi2 is not None and estimate.chi2 < 1e-12
    new_card = estimate.coefficients(SHIP.coefficients())
    card = SHIP.coefficients()
    assert (new_card.A, new_card.D, new_card.E) == (card.A, card.D, card.E)
    assert math.isclose(new_card.B, truth.B, abs_tol=1e-12)


@settings(max_examples=60, deadline=None)
@given(
    ships(max_bc_deg=8.0),
    st.floats(0.0, 360.0, exclude_max=True),
    st.floats(-4.0, 4.0),
    st.floats(-4.0, 4.0),
)
def test_one_deflector_check_is_the_single_heading_update(
    ship: Ship, heading: float, drift_b: float, drift_c: float
) -> None:
    """Deviation and force on one heading: two equations, eq. (8), and its errors (16)."""
    storm = drifted(ship, drift_b, drift_c)
    card = ship.coefficients()
    (check,) = checks_on(storm, [heading], deflector=(0,))
    assert check.force is not None and check.shore_force is not None
    estimate = estimate_from_checks(card, ship.lam, [check])
    update = single_heading_update(
        card, ship.lam, check.compass_deg, check.deviation_deg, check.force, check.shore_force
    )
    assert estimate.B_deg == pytest.approx(update.B_deg, abs=1e-9)
    assert estimate.C_deg == pytest.approx(update.C_deg, abs=1e-9)
    assert estimate.std_B_deg == pytest.approx(update.m_B_deg, abs=1e-9)
    assert estimate.std_C_deg == pytest.approx(update.m_C_deg, abs=1e-9)
    assert estimate.table_change_deg == pytest.approx(update.table_change_deg, abs=1e-9)
    assert estimate.within_tolerance == update.within_tolerance
    # the sign convention: the book's delta is estimate − card, eq. (9)'s ΔB is card − now
    assert estimate.delta_B_deg == pytest.approx(-update.delta_B_deg, abs=1e-9)


# --- the standard errors ----------------------------------------------------------


def test_the_standard_errors_are_what_the_errors_of_the_estimates_are() -> None:
    """A seeded Monte Carlo of 2000 books: z = (estimate − truth)/std has mean 0 and spread 1.

    Each trial draws every check's δ error, every deflector reading's error, one
    shore reading's error (shared by the deflector checks) and one λ error (the
    card's, shared by all). With n = 2000 the sample spread of a unit normal
    has σ ≈ 1/√(2n) = 0.016 and the mean 1/√n = 0.022: the bounds are about 3.5σ
    (0.94–1.06 and ±0.08), so a wrong error model (a shared error taken as
    independent, a missing p₁ or p₂) fails while the seeded draw passes.
    """
    sigma = BookSigma(deviation_deg=0.5, force_rel=0.01, shore_rel=0.01, lambda_rel=0.01)
    storm = drifted(SHIP, 2.0, -1.0)
    truth = storm.coefficients()
    card = SHIP.coefficients()
    headings = [20.0, 95.0, 170.0, 250.0, 300.0]
    deflector = (1, 3, 4)
    rng = np.random.default_rng(20260302)
    trials = 2000
    z_b, z_c, err_b, err_c, corr = [], [], [], [], []
    clean = storm.readings_by_compass(np.array(headings))
    for _ in range(trials):
        deviation_noise = rng.normal(0.0, sigma.deviation_deg, len(headings))
        force_noise = rng.normal(0.0, sigma.force_rel, len(headings))
        shore_noise = rng.normal(0.0, sigma.shore_rel)
        lam = SHIP.lam * (1.0 + rng.normal(0.0, sigma.lambda_rel))
        checks = [
            CompassCheck(
                None,
                WATCH,
                float(clean.compass_deg[i]),
                float(clean.deviation_deg[i] + deviation_noise[i]),
                forces=(float(clean.force[i] * (1.0 + force_noise[i])),) if i in deflector else (),
                shore_force=clean.shore_force * (1.0 + shore_noise) if i in deflector else None,
            )
            for i in range(len(headings))
        ]
        e = estimate_from_checks(card, lam, checks, sigma)
        err_b.append(e.B_deg - truth.B * DEG)
        err_c.append(e.C_deg - truth.C * DEG)
        z_b.append(err_b[-1] / e.std_B_deg)
        z_c.append(err_c[-1] / e.std_C_deg)
        corr.append(e.corr_BC)
    for z in (np.array(z_b), np.array(z_c)):
        assert abs(float(z.mean())) < 0.08
        assert 0.94 < float(z.std(ddof=1)) < 1.06
    # the correlation too: σ of a sample correlation ≈ (1 − ρ²)/√n = 0.022
    sample = float(np.corrcoef(err_b, err_c)[0, 1])
    assert sample == pytest.approx(float(np.mean(corr)), abs=0.07)


def test_the_change_of_the_table_has_the_standard_error_it_claims() -> None:
    """The largest change of the table, drift well beyond the noise: its error is ±table_change_std."""
    sigma = BookSigma()
    storm = drifted(SHIP, 3.0, 1.0)
    card = SHIP.coefficients()
    headings = [0.0, 60.0, 130.0, 210.0, 280.0]
    clean = storm.readings_by_compass(np.array(headings))
    true = estimate_from_checks(card, None, checks_on(storm, headings)).table_change_deg
    rng = np.random.default_rng(7)
    z = []
    for _ in range(600):
        noise = rng.normal(0.0, sigma.deviation_deg, len(headings))
        checks = [
            CompassCheck(None, WATCH, float(h), float(d + n))
            for h, d, n in zip(clean.compass_deg, clean.deviation_deg, noise, strict=True)
        ]
        e = estimate_from_checks(card, None, checks, sigma)
        z.append((e.table_change_deg - true) / e.table_change_std_deg)
    # n = 600: the spread's own σ is 0.03; the max over headings is a little non-linear
    assert abs(float(np.mean(z))) < 0.15
    assert 0.88 < float(np.std(z, ddof=1)) < 1.12


# --- the verdict -------------------------------------------------------------------


def test_a_drift_beyond_the_tolerance_is_flagged() -> None:
    storm = drifted(SHIP, 3.0)
    checks = checks_on(storm, [30, 110, 200, 290])
    verdict = book_verdict(SHIP.coefficients(), SHIP.lam, checks)
    e = verdict.estimate
    assert e is not None
    assert e.significant and not e.within_tolerance and e.well_fixed
    assert e.table_change_deg - 2.0 * e.table_change_std_deg > e.tolerance_deg
    assert verdict.card_is_off
    assert verdict.message.startswith("B has moved +3.0° ± 0.")
    # exact, not first order: the table by compass heading changes a little less than ΔB
    assert 2.8 < e.table_change_deg < 3.0
    assert f"the card is off by up to {e.table_change_deg:.1f}° (tolerance 1°)" in verdict.message
    assert " and C " not in verdict.message.split(" since the card")[0]  # only B moved
    assert e.next_heading_deg is None and e.advice == ""


def test_both_coefficients_named_when_both_moved() -> None:
    checks = checks_on(drifted(SHIP, 2.5, -2.0), [30, 110, 200, 290])
    verdict = book_verdict(SHIP.coefficients(), None, checks)
    assert verdict.card_is_off
    assert verdict.message.startswith("B has moved +2.5° ± 0.") and " and C -2.0° ± 0." in (
        verdict.message
    )


def test_a_small_drift_agrees_with_the_card() -> None:
    checks = checks_on(drifted(SHIP, 0.3), [30, 110, 200, 290])
    verdict = book_verdict(SHIP.coefficients(), SHIP.lam, checks)
    assert verdict.estimate is not None and verdict.estimate.within_tolerance
    assert not verdict.estimate.significant and not verdict.card_is_off
    assert verdict.message.startswith("The book agrees with the card (B ")
    assert verdict.advice == "" and verdict.next_heading_deg is None


def test_beyond_the_tolerance_but_not_significantly_asks_for_another_check() -> None:
    """Two checks at σ 0.5° cannot tell 1.4° from 1°: not yet off, and where to look."""
    checks = checks_on(drifted(SHIP, 1.4), [30, 120])
    verdict = book_verdict(SHIP.coefficients(), None, checks)
    e = verdict.estimate
    assert e is not None and e.well_fixed and not e.within_tolerance and not e.significant
    assert not verdict.card_is_off
    assert verdict.message.startswith("The card may be off by up to 1.4° ± ")
    assert e.next_heading_deg is not None and verdict.next_heading_deg == e.next_heading_deg
    assert e.advice.startswith(f"Check on {e.next_heading_deg:03.0f}°")


def test_two_checks_three_degrees_apart_ask_for_a_heading_ninety_degrees_away() -> None:
    checks = checks_on(drifted(SHIP, 4.0), [40.0, 43.0])
    verdict = book_verdict(SHIP.coefficients(), SHIP.lam, checks)
    e = verdict.estimate
    assert e is not None and not e.well_fixed and e.geometry > 10.0
    assert not verdict.card_is_off  # a poor estimate does not condemn the card
    assert e.next_heading_deg is not None
    away = abs(angle_difference(e.next_heading_deg, 41.5))
    assert abs(abs(away) - 90.0) < 15.0  # 90° away (either side)
    assert verdict.message.startswith("Too few well-spread checks to fix B and C (2 checks")
    assert f"check on {e.next_heading_deg:03.0f}° next" in verdict.message
    assert e.advice.startswith(f"Check on {e.next_heading_deg:03.0f}°")
    # the check advised fixes them: it is the best of all headings, as searched
    advised = checks + checks_on(drifted(SHIP, 4.0), [e.next_heading_deg])
    better = estimate_from_checks(SHIP.coefficients(), SHIP.lam, advised)
    assert better.well_fixed
    assert max(better.std_B_deg, better.std_C_deg) < 0.5 * max(e.std_B_deg, e.std_C_deg)
    for other in (0.0, 41.5, 90.0, 180.0):
        worse = estimate_from_checks(
            SHIP.coefficients(), SHIP.lam, checks + checks_on(drifted(SHIP, 4.0), [other])
        )
        assert max(worse.std_B_deg, worse.std_C_deg) >= max(better.std_B_deg, better.std_C_deg)


def test_one_check_gives_no_estimate_and_names_the_heading() -> None:
    checks = checks_on(drifted(SHIP, 2.0), [40.0])
    with pytest.raises(GeometryError, match="cannot separate B and C"):
        estimate_from_checks(SHIP.coefficients(), SHIP.lam, checks)
    verdict = book_verdict(SHIP.coefficients(), SHIP.lam, checks)
    assert verdict.estimate is None and not verdict.card_is_off
    assert verdict.message.startswith("Too few checks to fix B and C (1 check, on 040°): check on")
    assert verdict.next_heading_deg is not None
    assert abs(abs(angle_difference(verdict.next_heading_deg, 40.0)) - 90.0) <= 5.0
    assert verdict.advice.startswith("Check on ")


def test_checks_on_opposite_headings_cannot_separate_b_and_c() -> None:
    checks = checks_on(drifted(SHIP, 2.0), [0.0, 180.0, 0.0])
    with pytest.raises(GeometryError):
        estimate_from_checks(SHIP.coefficients(), None, checks)
    verdict = book_verdict(SHIP.coefficients(), None, checks)
    assert verdict.next_heading_deg is not None
    assert abs(abs(angle_difference(verdict.next_heading_deg, 0.0)) - 90.0) <= 5.0


def test_no_checks() -> None:
    verdict = book_verdict(SHIP.coefficients(), SHIP.lam, [])
    assert verdict.estimate is None and verdict.next_heading_deg is None
    assert verdict.message == (
        "No checks to use yet: check the compass error on two headings about 90° apart "
        "(or on one with a deflector reading)"
    )
    excluded = checks_on(SHIP, [10.0, 100.0], excluded=True)
    assert book_verdict(SHIP.coefficients(), None, excluded).message.startswith(
        "No checks to use yet (2 excluded): "
    )


# --- which checks -------------------------------------------------------------------


def test_excluded_checks_are_left_out_and_automatic_ones_used() -> None:
    storm = drifted(SHIP, 2.0)
    good = checks_on(storm, [30, 110, 200])
    automatic = checks_on(storm, [290], automatic=True)
    (wrong,) = checks_on(storm, [250], deviation_noise=[-8.0], excluded=True)
    card = SHIP.coefficients()
    with_all = estimate_from_checks(card, None, [*good, wrong, *automatic])
    without = estimate_from_checks(card, None, [*good, *automatic])
    assert with_all == without
    assert with_all.used == 4 and 250.0 not in with_all.headings_deg
    assert 290.0 in with_all.headings_deg
    assert with_all.B_deg == pytest.approx(storm.coefficients().B * DEG, abs=1e-9)
    verdict = book_verdict(card, None, [*good, wrong, *automatic])
    assert len(verdict.checks) == 5  # the book as judged, excluded ones included


def test_a_wrong_check_is_named_and_the_errors_follow_the_scatter() -> None:
    """A sign entered the wrong way: χ² refutes the a-priori errors, the check is named."""
    storm = drifted(SHIP, 1.0)
    headings = [10, 60, 100, 150, 200, 250, 300, 340]
    noise = [0.0] * len(headings)
    noise[3] = -2.0 * float(storm.readings_by_compass(np.array([150.0])).deviation_deg[0])
    checks = checks_on(storm, headings, deviation_noise=noise)
    e = estimate_from_checks(SHIP.coefficients(), None, checks)
    assert e.a_posteriori and e.chi2 is not None and e.dof == 6
    assert any("scatter" in w and "χ²" in w for w in e.warnings)
    a_priori = estimate_from_checks(SHIP.coefficients(), None, checks, BookSigma(deviation_deg=5.0))
    assert not a_priori.a_posteriori
    assert "The check on 150.0° at 2026-03-02 20:00:00Z lies" in e.advice
    worst = max(range(len(headings)), key=lambda i: abs(e.standardised[i] or 0.0))
    assert worst == 3


def test_noise_within_its_errors_keeps_the_a_priori_errors() -> None:
    rng = np.random.default_rng(3)
    headings = [10, 60, 100, 150, 200, 250, 300, 340]
    checks = checks_on(SHIP, headings, deviation_noise=list(rng.normal(0.0, 0.5, 8)))
    e = estimate_from_checks(SHIP.coefficients(), None, checks)
    assert not e.a_posteriori and e.warnings == ()
    # a-priori: the noise drawn does not change the standard errors
    other = checks_on(SHIP, headings, deviation_noise=list(rng.normal(0.0, 0.5, 8)))
    assert estimate_from_checks(SHIP.coefficients(), None, other).std_B_deg == pytest.approx(
        e.std_B_deg, rel=1e-3
    )


def test_deflector_readings_without_lambda_are_left_out_with_a_warning() -> None:
    storm = drifted(SHIP, 2.0)
    checks = checks_on(storm, [30, 120], deflector=(0, 1))
    e = estimate_from_checks(SHIP.coefficients(), None, checks)
    assert e.forces_used == 0
    assert e.warnings == (
        "2 deflector readings left out: the card has no λ; their deviations are used",
    )
    with_lambda = estimate_from_checks(SHIP.coefficients(), SHIP.lam, checks)
    assert with_lambda.forces_used == 2 and with_lambda.std_B_deg < e.std_B_deg


def test_a_shared_lambda_error_is_not_averaged_away() -> None:
    """Deflector checks share λ's error: many on one heading do not beat λ's 1 %."""
    storm = drifted(SHIP, 2.0)
    card = SHIP.coefficients()
    sigma = BookSigma(deviation_deg=0.5, force_rel=0.01, shore_rel=0.0, lambda_rel=0.01)
    many = checks_on(storm, [0.0] * 40, deflector=tuple(range(40)))
    e = estimate_from_checks(card, SHIP.lam, many, sigma)
    # on 000° the force equation fixes B: its error tends to q·1 % (λ's), not to 0
    force, shore = many[0].force, many[0].shore_force
    assert force is not None and shore is not None
    q = force / (SHIP.lam * shore)
    assert e.std_B_deg == pytest.approx(q * math.hypot(0.01, 0.01 / math.sqrt(40)) * DEG, rel=0.01)
    one = estimate_from_checks(card, SHIP.lam, many[:1] + checks_on(storm, [90.0]), sigma)
    assert e.std_B_deg > 0.95 * one.std_B_deg / math.sqrt(2)


# --- refusals ----------------------------------------------------------------------


def test_sigma_and_arguments_are_checked() -> None:
    with pytest.raises(InputError, match="sigma.deviation_deg"):
        BookSigma(deviation_deg=0.0)
    with pytest.raises(InputError, match="sigma.force_rel"):
        BookSigma(force_rel=-0.01)
    with pytest.raises(InputError, match="sigma.lambda_rel"):
        BookSigma(lambda_rel=math.nan)
    BookSigma(shore_rel=0.0, lambda_rel=0.0)  # exact shore reading and λ: allowed
    checks = checks_on(SHIP, [0, 90])
    with pytest.raises(InputError, match="lambda"):
        estimate_from_checks(SHIP.coefficients(), 2.5, checks)
    with pytest.raises(InputError, match="tolerance"):
        book_verdict(SHIP.coefficients(), None, checks, tolerance_deg=0.0)


def test_the_defaults_are_the_instrument_errors() -> None:
    errors, sigma = InstrumentErrors(), BookSigma()
    assert (sigma.deviation_deg, sigma.force_rel, sigma.shore_rel, sigma.lambda_rel) == (
        errors.deviation_deg,
        errors.force_rel,
        errors.shore_rel,
        errors.lambda_rel,
    )


def test_checks_no_settled_compass_gives_are_refused() -> None:
    checks = [CompassCheck(None, WATCH, 0.0, 80.0), CompassCheck(None, WATCH, 90.0, -80.0)]
    with pytest.raises(UnstableCompassError):
        book_verdict(ExactCoefficients(), None, checks)


def test_the_estimate_is_a_value() -> None:
    e = estimate_from_checks(SHIP.coefficients(), None, checks_on(SHIP, [0, 90, 200]))
    assert isinstance(e, BookEstimate)
    with pytest.raises(AttributeError):
        e.B_deg = 1.0  # type: ignore[misc]
