"""The records of the log: what a single-heading update established, and what a record refuses."""

from __future__ import annotations

import datetime as dt
import math

import pytest

from compass_gui.core import InputError
from compass_gui.core.coefficients import ExactCoefficients
from compass_gui.core.records import Card, Compass, UpdateRecord, Vessel, check_imo


def _record(**changes: object) -> UpdateRecord:
    values: dict[str, object] = dict(
        compass_deg=63.0, deviation_deg=2.0, force=40.0, shore_force=44.0, found_B_deg=3.0,
        found_C_deg=-1.0, delta_B_deg=-2.0, delta_C_deg=1.0, adjusted=False, source="transit",
        table_change_deg=2.3, tolerance_deg=1.0,
    )  # fmt: skip
    values.update(changes)
    return UpdateRecord(**values)  # type: ignore[arg-type]


@pytest.mark.parametrize(
    ("changes", "verdict", "extends"),
    [
        ({"table_change_deg": 0.4}, "within", True),
        ({}, "not_adjusted", False),
        ({"adjusted": True}, "unchecked", False),
        ({"adjusted": True, "check_confirmed": True}, "restored", True),
        ({"adjusted": True, "check_confirmed": False}, "check_failed", False),
        ({"table_change_deg": 0.4, "check_confirmed": False}, "check_failed", False),
    ],
)
def test_only_a_compass_known_within_tolerance_is_extended(
    changes: dict[str, object], verdict: str, extends: bool
) -> None:
    record = _record(**changes)
    assert record.verdict == verdict
    assert record.extends_validity is extends
    text = record.describe()
    assert ("NOT" in text or "NEEDS" in text) is (not extends)


def test_a_record_of_an_older_program_judges_by_the_first_order_change() -> None:
    # no table change or tolerance kept: √(ΔB² + ΔC²) against the 1° default
    record = _record(table_change_deg=None, tolerance_deg=None)
    assert record.off_by_deg == pytest.approx(math.hypot(-2.0, 1.0))
    assert record.verdict == "not_adjusted"


def test_a_record_goes_to_json_and_back() -> None:
    record = _record(adjusted=True, check_compass_deg=150.0, check_deviation_deg=0.5,
                     check_confirmed=True)  # fmt: skip
    assert UpdateRecord.from_dict(record.as_dict()) == record


@pytest.mark.parametrize(
    "damage",
    [
        {"adjusted": "yes"},
        {"compass": float("nan")},
        {"force": -1.0},
        {"found": {"B": True, "C": 0}},
        {"check": {"compass": 1, "deviation": 2, "confirmed": "maybe"}},
        {"check": [1, 2]},
    ],
)
def test_a_damaged_record_is_refused_not_misread(damage: dict[str, object]) -> None:
    data = _record().as_dict() | damage
    with pytest.raises((TypeError, ValueError)):
        UpdateRecord.from_dict(data)


def test_a_card_refuses_what_no_card_can_hold() -> None:
    with pytest.raises(InputError, match="kind"):
        Card(1, dt.date(2026, 1, 1), "guess", ExactCoefficients())  # type: ignore[arg-type]
    for lam in (0.0, 2.0, float("nan"), -0.5):
        with pytest.raises(InputError, match="lambda"):
            Card(1, dt.date(2026, 1, 1), "full", ExactCoefficients(), lam)


def test_vessels_compasses_and_imo_numbers() -> None:
    assert check_imo("IMO 9074729") == "9074729" and check_imo("") == ""
    with pytest.raises(InputError, match="check digit"):
        check_imo("9074728")
    with pytest.raises(InputError, match="needs a name"):
        Vessel("  ")
    assert Compass(1, "steering", serial="7").label == "Steering compass, S/N 7"
