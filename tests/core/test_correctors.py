"""The corrector rules against the physics of the simulator."""

from __future__ import annotations

import math

import numpy as np
import pytest

from compass_gui.core import Ship
from compass_gui.core.correctors import advice


def _deviation(ship: Ship, magnetic: float) -> float:
    return float(ship.readings_by_magnetic(np.array([magnetic])).deviation_deg[0])


def test_easterly_deviation_on_east_is_corrected_red_end_forward() -> None:
    ship = Ship(P=0.8, H=20.0)  # +B: easterly on east
    assert _deviation(ship, 90.0) > 0
    rule = advice("B", -_deviation(ship, 90.0))
    assert rule.strengthen == "forward"
    # a magnet laid red end forward below the compass: its moment points forward, its field at
    # the compass (on the magnet's perpendicular bisector) points aft: it lowers P
    moment_forward_field_at_compass = -1.0
    corrected = ship.with_correctors(dP=moment_forward_field_at_compass * 0.8)
    assert abs(_deviation(corrected, 90.0)) < 1e-9


def test_easterly_deviation_on_north_is_corrected_red_end_starboard() -> None:
    ship = Ship(Q=0.6, H=20.0)  # +C: easterly on north
    assert _deviation(ship, 0.0) > 0
    rule = advice("C", -_deviation(ship, 0.0))
    assert rule.strengthen == "starboard" and rule.weaken == "port"
    corrected = ship.with_correctors(dQ=-0.6)  # red end starboard: field to port
    assert abs(_deviation(corrected, 0.0)) < 1e-9


def test_increasing_is_the_other_way_and_spheres_move_closer_to_reduce_d() -> None:
    assert advice("B", +1.0).strengthen == "aft"
    assert advice("C", +1.0).strengthen == "port"
    assert advice("D", -1.0).spheres == "closer to"
    assert "reduce D by 1.0°" in advice("D", -1.0).describe()
    assert advice("B", 0.01).negligible
    assert math.isclose(advice("C", -2.5).change_deg, -2.5)


@pytest.mark.parametrize("coefficient", ["B", "C", "D"])
@pytest.mark.parametrize("change", [-1.25, 0.75])
def test_the_advice_in_words_says_what_the_advice_holds(coefficient: str, change: float) -> None:
    """Each sentence is written whole (for translation): it must say the advice's own directions."""
    given = advice(coefficient, change)
    text = given.describe()
    assert text.startswith(("reduce" if change < 0 else "increase") + f" {coefficient} by ")
    assert f"{abs(change):.1f}°" in text
    if coefficient == "D":
        assert given.spheres in text
    else:
        assert given.corrector in text
        assert f"laid red end {given.strengthen} (raise" in text
        assert f"those laid red end {given.weaken};" in text
        assert ("lower" if change < 0 else "raise") + " its reading" in text
