"""The single-heading update: exact by eq. (8), against the simulator."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from compass_gui.core import ExactCoefficients, InputError, Ship, single_heading_update
from compass_gui.core.errors import UnstableCompassError
from tests.core.strategies import ships

DEG = 180.0 / math.pi


@settings(max_examples=100, deadline=None)
@given(ships(), st.floats(0.0, 360.0, exclude_max=True), st.floats(-4.0, 4.0), st.floats(-4.0, 4.0))
def test_update_recovers_b_and_c_on_any_heading(
    ship: Ship, heading: float, drift_b: float, drift_c: float
) -> None:
    """The card is the ship before a storm; the storm moved B and C; one heading finds them."""
    card = ship.coefficients()
    storm = ship.with_correctors(
        dP=math.radians(drift_b) * ship.lam * ship.H, dQ=math.radians(drift_c) * ship.lam * ship.H
    )
    r = storm.readings_by_compass(np.array([heading]))
    result = single_heading_update(
        card, ship.lam, heading, float(r.deviation_deg[0]), float(r.force[0]), r.shore_force
    )
    now = storm.coefficients()
    assert abs(result.B_deg - now.B * DEG) < 0.01
    assert abs(result.C_deg - now.C * DEG) < 0.01
    assert result.delta_B_deg == pytest.approx(-drift_b, abs=0.01)
    assert result.delta_C_deg == pytest.approx(-drift_c, abs=0.01)


def test_moving_the_correctors_by_delta_restores_the_card() -> None:
    ship = Ship(
        a=-0.05,
        e=-0.15,
        b=0.004,
        d=0.006,
        c=0.01,
        f=-0.01,
        P=0.4,
        Q=-0.2,
        H=18.0,
        Z=45.0,
        deflector_scale=2.3,
    )
    card = ship.coefficients()
    storm = ship.with_correctors(dP=1.1, dQ=-0.7)
    r = storm.readings_by_compass(np.array([37.0]))
    result = single_heading_update(
        card, ship.lam, 37.0, float(r.deviation_deg[0]), float(r.force[0]), r.shore_force
    )
    assert not result.within_tolerance
    restored = storm.with_correctors(
        dP=math.radians(result.delta_B_deg) * ship.lam * ship.H,
        dQ=math.radians(result.delta_C_deg) * ship.lam * ship.H,
    )
    check = restored.readings_by_compass(np.arange(0.0, 360.0, 30.0))
    card_table = ship.readings_by_compass(np.arange(0.0, 360.0, 30.0))
    assert np.max(np.abs(check.deviation_deg - card_table.deviation_deg)) < 1e-8


def test_no_change_means_within_tolerance() -> None:
    ship = Ship.random(np.random.default_rng(4))
    r = ship.readings_by_compass(np.array([200.0]))
    result = single_heading_update(
        ship.coefficients(),
        ship.lam,
        200.0,
        float(r.deviation_deg[0]),
        float(r.force[0]),
        r.shore_force,
    )
    assert result.within_tolerance
    assert result.table_change_deg < 1e-9
    assert not result.significant


def test_simplified_formula_errs_in_the_second_order() -> None:
    """Eq. (12) drops second-order terms: its error grows about fourfold when B, C double."""
    errors = []
    for size in (2.0, 4.0):
        card = ExactCoefficients.from_degrees(B=size, C=size)
        ship_b, ship_c = card.B, card.C
        worst = 0.0
        for heading in np.arange(0.0, 360.0, 15.0):
            ship = Ship(P=ship_b * 20.0, Q=ship_c * 20.0, H=20.0, Z=0.0)
            r = ship.readings_by_compass(np.array([heading]))
            result = single_heading_update(
                card, 1.0, heading, float(r.deviation_deg[0]), float(r.force[0]), r.shore_force
            )
            assert result.B_deg == pytest.approx(size, abs=1e-9)
            worst = max(
                worst, abs(result.simplified_B_deg - size), abs(result.simplified_C_deg - size)
            )
        errors.append(worst)
    assert errors[0] < 0.1
    assert 3.0 < errors[1] / errors[0] < 5.0


def test_seed_errors_are_reported() -> None:
    result = single_heading_update(ExactCoefficients(), 1.0, 0.0, 0.0, 40.0, 40.0)
    # on 000: m_B comes from the forces (1.73 % → 0.99°), m_C from δ (0.5°)
    assert result.m_B_deg == pytest.approx(math.degrees(math.sqrt(3) * 0.01), abs=1e-6)
    assert result.m_C_deg == pytest.approx(0.5, abs=1e-9)
    assert result.M_deg == pytest.approx(1.11, abs=0.01)


@pytest.mark.parametrize(
    ("args", "field"),
    [
        ((0.0, 0.0, 1.0, 40.0, 40.0), "lambda"),
        ((-0.9, 0.0, 1.0, 40.0, 40.0), "lambda"),
        ((0.9, 0.0, 1.0, 0.0, 40.0), "force"),
        ((0.9, 0.0, 1.0, 40.0, 0.0), "shore_force"),
        ((0.9, 0.0, 1.0, math.nan, 40.0), "force"),
    ],
)
def test_bad_inputs_are_named(args: tuple[float, ...], field: str) -> None:
    with pytest.raises(InputError) as caught:
        single_heading_update(ExactCoefficients(), *args)
    assert caught.value.field == field


def test_impossible_readings() -> None:
    with pytest.raises(UnstableCompassError, match="check the deviation's sign"):
        single_heading_update(ExactCoefficients(), 0.9, 90.0, 5.0, 100.0, 40.0)
