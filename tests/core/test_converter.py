"""Compass ↔ magnetic ↔ true: the three agree with each other and with the simulated ship."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from compass_gui.core import DeviationModel, InputError, Ship
from compass_gui.core.converter import convert
from tests.core.strategies import ships

SHIP = Ship.example("compensated")
MODEL = DeviationModel(SHIP.coefficients())


@settings(max_examples=60, deadline=None)
@given(ships(), st.floats(0.0, 359.99), st.floats(-30.0, 30.0))
def test_any_heading_goes_round_to_itself(ship: Ship, compass: float, variation: float) -> None:
    model = DeviationModel(ship.coefficients())
    from_compass = convert(model, variation, compass=compass)
    for back in (
        convert(model, variation, magnetic=from_compass.magnetic_deg),
        convert(model, variation, true=from_compass.true_deg),
    ):
        miss = (back.compass_deg - from_compass.compass_deg + 180.0) % 360.0 - 180.0
        assert abs(miss) < 1e-9
        assert back.deviation_deg == pytest.approx(from_compass.deviation_deg, abs=1e-9)


def test_the_deviation_is_the_ships() -> None:
    # the simulated needle on magnetic 123°: the converter finds its compass heading
    reading = SHIP.readings_by_magnetic(np.array([123.0]))
    headings = convert(MODEL, 2.5, magnetic=123.0)
    assert headings.compass_deg == pytest.approx(float(reading.compass_deg[0]), abs=1e-9)
    assert headings.true_deg == pytest.approx(125.5)


def test_true_is_magnetic_plus_variation_east_positive() -> None:
    headings = convert(DeviationModel(SHIP.coefficients()), -3.0, compass=358.0)
    assert headings.true_deg == pytest.approx((headings.magnetic_deg - 3.0) % 360.0)
    assert 0.0 <= headings.compass_deg < 360.0 and 0.0 <= headings.true_deg < 360.0


@pytest.mark.parametrize(
    ("given", "message"),
    [
        ({}, "exactly one"),
        ({"compass": 10.0, "true": 12.0}, "exactly one"),
    ],
)
def test_exactly_one_heading_is_given(given: dict[str, float], message: str) -> None:
    with pytest.raises(InputError, match=message):
        convert(MODEL, 0.0, **given)


@pytest.mark.parametrize("variation", [float("nan"), float("inf"), 200.0])
def test_a_variation_that_is_no_angle_is_refused(variation: float) -> None:
    with pytest.raises(InputError, match="variation"):
        convert(MODEL, variation, compass=10.0)
