"""The exact model against the ship simulator (Poisson's equations), and its tables."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from compass_gui.core import (
    ApproximateCoefficients,
    DeviationModel,
    ExactCoefficients,
    Ship,
    UnstableCompassError,
    table_headings,
)
from compass_gui.core.errors import InputError
from tests.core.strategies import ships

ALL = np.arange(0.0, 360.0, 2.5)


@settings(max_examples=80, deadline=None)
@given(ships())
def test_model_by_magnetic_heading_is_the_physics(ship: Ship) -> None:
    model = DeviationModel(ship.coefficients())
    readings = ship.readings_by_magnetic(ALL)
    deviation, h = model.deviation_by_magnetic(ALL)
    assert np.max(np.abs(deviation - readings.deviation_deg)) < 1e-9
    # the deflector reads k·H′ = k·λH·h
    assert np.allclose(ship.lam * h * readings.shore_force, readings.force, rtol=1e-12)


@settings(max_examples=80, deadline=None)
@given(ships())
def test_model_by_compass_heading_is_the_physics(ship: Ship) -> None:
    model = DeviationModel(ship.coefficients())
    readings = ship.readings_by_compass(ALL)
    deviation, h = model.deviation_by_compass(ALL)
    assert np.max(np.abs(deviation - readings.deviation_deg)) < 1e-9
    assert np.allclose(ship.lam * h * readings.shore_force, readings.force, rtol=1e-12)


@settings(max_examples=60, deadline=None)
@given(ships())
def test_equations_1_and_4_hold_to_machine_precision(ship: Ship) -> None:
    c = ship.coefficients()
    readings = ship.readings_by_magnetic(ALL)
    z = np.radians(readings.compass_deg)
    d = np.radians(readings.deviation_deg)
    two = 2 * z + d
    eq1 = np.sin(d) - (
        c.A * np.cos(d) + c.B * np.sin(z) + c.C * np.cos(z) + c.D * np.sin(two) + c.E * np.cos(two)
    )
    assert np.max(np.abs(eq1)) < 1e-13
    h = readings.force / (ship.lam * readings.shore_force)
    eq4 = h - (
        np.cos(d)
        + c.A * np.sin(d)
        + c.B * np.cos(z)
        - c.C * np.sin(z)
        + c.D * np.cos(two)
        - c.E * np.sin(two)
    )
    assert np.max(np.abs(eq4)) < 1e-13


def test_the_seeds_misprinted_D_does_not_fit_the_physics() -> None:
    """D = (a − e)/2λ satisfies eq. (1); the seed's printed (a + e)/2λ does not."""
    ship = Ship(a=-0.05, e=-0.20, b=0.004, d=0.006, c=0.01, f=-0.01, P=0.5, Q=-0.3, H=20.0, Z=40.0)
    lam = 1 + (ship.a + ship.e) / 2
    right = ship.coefficients()
    assert pytest.approx((ship.a - ship.e) / (2 * lam)) == right.D
    misprinted = ExactCoefficients(
        right.A, right.B, right.C, (ship.a + ship.e) / (2 * lam), right.E
    )
    observed = ship.readings_by_compass(ALL).deviation_deg
    assert np.max(np.abs(DeviationModel(right).deviation_by_compass(ALL)[0] - observed)) < 1e-9
    assert np.max(np.abs(DeviationModel(misprinted).deviation_by_compass(ALL)[0] - observed)) > 5.0


@settings(max_examples=60, deadline=None)
@given(ships())
def test_tables_both_ways_are_inverse(ship: Ship) -> None:
    model = DeviationModel(ship.coefficients())
    headings = table_headings(10.0)
    by_compass = model.table_by_compass(headings)
    back = model.table_by_magnetic(by_compass.magnetic_deg)
    diff = np.angle(np.exp(1j * np.radians(back.compass_deg - headings)))
    assert np.max(np.abs(np.degrees(diff))) < 1e-9
    assert np.allclose(back.deviation_deg, by_compass.deviation_deg, atol=1e-9)


def test_table_columns_follow_the_conventions() -> None:
    """Easterly deviation: magnetic = compass + δ; compass = magnetic − δ."""
    model = DeviationModel(ExactCoefficients.from_degrees(B=4.0))
    by_compass = model.table_by_compass(np.array([90.0]))
    assert by_compass.deviation_deg[0] > 3.9  # B is easterly on east
    assert by_compass.magnetic_deg[0] == pytest.approx(90.0 + by_compass.deviation_deg[0])
    by_magnetic = model.table_by_magnetic(np.array([90.0]))
    assert by_magnetic.compass_deg[0] == pytest.approx(90.0 - by_magnetic.deviation_deg[0])


def test_pure_coefficients_give_the_textbook_curve() -> None:
    """Small pure coefficients: δ ≈ A + B sin ζ' + C cos ζ' + D sin 2ζ' + E cos 2ζ'."""
    for name, curve in {
        "A": lambda z: np.ones_like(z),
        "B": np.sin,
        "C": np.cos,
        "D": lambda z: np.sin(2 * z),
        "E": lambda z: np.cos(2 * z),
    }.items():
        model = DeviationModel(ExactCoefficients.from_degrees(**{name: 0.01}))
        deviation, _ = model.deviation_by_compass(ALL)
        assert np.allclose(deviation, 0.01 * curve(np.radians(ALL)), atol=1e-6), name


@pytest.mark.parametrize(
    "degrees",
    [
        {"B": 60.0},  # permanent force stronger than the earth's: the needle follows the ship
        {"C": -58.0},
        {"B": 45.0, "C": 45.0},
        {"D": 60.0},  # |β| ≥ |α|: the ellipse runs the wrong way
        {"E": 58.0},
    ],
)
def test_unstable_compass_is_refused(degrees: dict[str, float]) -> None:
    with pytest.raises(UnstableCompassError, match="no compass could settle"):
        DeviationModel(ExactCoefficients.from_degrees(**degrees))


@settings(max_examples=40, deadline=None)
@given(st.floats(0.0, 2 * math.pi), st.floats(0.0, 0.95))
def test_stability_boundary_matches_a_monotonic_compass(direction: float, fraction: float) -> None:
    """Just inside the boundary, compass heading still increases with magnetic heading."""
    radius = fraction  # |𝔅 + iℭ| < 1 with no soft iron is stable
    model = DeviationModel(
        ExactCoefficients(B=radius * math.cos(direction), C=radius * math.sin(direction))
    )
    magnetic = np.arange(0.0, 360.0, 0.25)
    compass = np.unwrap(np.radians(model.compass_from_magnetic(magnetic)))
    assert np.all(np.diff(compass) > 0.0)
    with pytest.raises(UnstableCompassError):
        DeviationModel(
            ExactCoefficients(B=1.01 * math.cos(direction), C=1.01 * math.sin(direction))
        )


@settings(max_examples=40, deadline=None)
@given(ships())
def test_harmonics_and_back(ship: Ship) -> None:
    model = DeviationModel(ship.coefficients())
    harmonics = model.harmonics()
    # the harmonics are the Fourier coefficients of the curve: check by a dense sum
    z = np.arange(0.0, 360.0, 0.5)
    deviation, _ = model.deviation_by_compass(z)
    assert harmonics.B_deg == pytest.approx(
        2 * np.mean(deviation * np.sin(np.radians(z))), abs=1e-9
    )
    assert harmonics.E_deg == pytest.approx(
        2 * np.mean(deviation * np.cos(np.radians(2 * z))), abs=1e-9
    )
    again = DeviationModel.from_harmonics(harmonics)
    assert np.max(np.abs(again.coefficients.as_array() - model.coefficients.as_array())) < 1e-12


def test_approximate_and_exact_differ_in_the_second_order() -> None:
    """0.1–0.3° of table error at 5–15° deviations (DOMAIN.md)."""
    exact = ExactCoefficients.from_degrees(A=0.5, B=8.0, C=-6.0, D=4.0, E=0.3)
    model = DeviationModel(exact)
    harmonics = model.harmonics()
    assert abs(harmonics.B_deg - 8.0) > 0.05
    z = np.arange(0.0, 360.0, 1.0)
    table_error = np.max(np.abs(harmonics.deviation_deg(z) - model.deviation_by_compass(z)[0]))
    assert 0.1 < table_error < 0.6


def test_old_card_harmonics_that_no_compass_has_are_refused() -> None:
    with pytest.raises(UnstableCompassError, match="approximate coefficients"):
        DeviationModel.from_harmonics(ApproximateCoefficients(0.0, 80.0, 0.0, 0.0, 0.0))


def test_table_headings() -> None:
    assert table_headings(15).size == 24
    assert table_headings(7).tolist()[-1] == 357.0
    assert 45.0 in table_headings(10, intercardinals=True)
    assert table_headings(10, intercardinals=True).size == 40
    for bad in (0, -5, 91, float("nan"), True):
        with pytest.raises(InputError, match="step"):
            table_headings(bad)  # type: ignore[arg-type]


def test_directive_force_and_largest_deviation() -> None:
    model = DeviationModel(ExactCoefficients.from_degrees(B=10.0))
    largest, where = model.max_deviation()
    assert largest == pytest.approx(10.0, abs=0.1)  # at compass ≈ 090
    assert 80.0 < where < 100.0
    assert model.min_directive_force() == pytest.approx(1 - math.radians(10.0), abs=1e-5)
