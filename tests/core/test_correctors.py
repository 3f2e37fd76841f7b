"""The corrector rules against the physics of the simulator."""

from __future__ import annotations

import math

import numpy as np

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
