"""Issue 13: the single-heading update started from the compass error book, prefilled from a check."""

from __future__ import annotations

import datetime as dt
import math

import numpy as np
import pytest

from compass_gui.core import Ship
from compass_gui.core.book import estimate_from_checks
from compass_gui.core.position import Position
from compass_gui.core.records import Card, Compass, CompassCheck, Vessel
from compass_gui.core.single import single_heading_update
from compass_gui.store import CompassLog
from compass_gui.survey.auto_checks import check_from_entry
from compass_gui.survey.entries import ObservationEntry, read_entry
from compass_gui.survey.update import UpdateFlow, best_check_for_update, check_entry
from compass_gui.survey.workspace import Workspace

NOW = dt.datetime(2026, 12, 13, 6, 30)
THEN = dt.datetime(2026, 12, 12, 22, 15, tzinfo=dt.UTC)
SHIP = Ship.example("compensated")
STORM = SHIP.with_correctors(
    dP=math.radians(2.0) * SHIP.lam * SHIP.H, dQ=math.radians(-1.0) * SHIP.lam * SHIP.H
)
HERE = Position(54.5, 18.6)


def _compass_with_card(log: CompassLog) -> int:
    vessel = log.add_vessel(Vessel("Test ship"))
    compass = log.add_compass(Compass(vessel.key, serial="T-1"))
    log.add_card(
        Card(
            compass.key,
            dt.date(2025, 12, 1),
            "full",
            SHIP.coefficients(),
            SHIP.lam,
            valid_until=dt.date(2026, 12, 1),
        )
    )
    return compass.key


def _check(
    compass_id: int,
    heading: float,
    observed: dt.datetime = THEN,
    *,
    deflector: bool = True,
    ship: Ship = STORM,
) -> CompassCheck:
    reading = ship.readings_by_compass(np.array([heading]))
    return CompassCheck(
        compass_id,
        observed,
        heading,
        round(float(reading.deviation_deg[0]), 4),
        position=HERE,
        forces=(round(float(reading.force[0]), 4),) if deflector else (),
        shore_force=round(float(reading.shore_force), 4) if deflector else None,
    )


def test_the_newest_check_with_both_readings_is_chosen_else_the_newest() -> None:
    with_both = _check(1, 63.0, THEN - dt.timedelta(hours=3))
    newer = _check(1, 90.0, THEN, deflector=False)
    older_both = _check(1, 10.0, THEN - dt.timedelta(hours=5))
    excluded = CompassCheck(**{**_check(1, 20.0, THEN).__dict__, "excluded": True})
    assert best_check_for_update([newer, with_both, older_both, excluded]) is with_both
    assert best_check_for_update([older_both, with_both]) is with_both  # whatever the order
    assert best_check_for_update([newer, excluded]) is newer
    assert best_check_for_update([excluded]) is None
    assert best_check_for_update([]) is None


def test_the_workspace_offers_the_book_check_for_the_update(log: CompassLog) -> None:
    compass_id = _compass_with_card(log)
    workspace = Workspace(log, today=NOW.date())
    assert workspace.update_prefill(compass_id) is None
    stored = log.add_check(_check(compass_id, 63.0, THEN - dt.timedelta(hours=1)))
    log.add_check(_check(compass_id, 90.0, THEN, deflector=False))
    chosen = workspace.update_prefill(compass_id)
    assert chosen is not None and chosen.id == stored.id


def test_prefilled_and_next_pressed_unchanged_gives_the_books_single_check_estimate(
    log: CompassLog,
) -> None:
    compass_id = _compass_with_card(log)
    check = log.add_check(_check(compass_id, 63.0))
    flow = UpdateFlow.start_from_check(log, compass_id, check, now=NOW)
    # as typed: the shore page, the observation page, and the note
    assert flow.field("shore_readings") == f"{check.shore_force:g}"
    entry = flow.entry("update")
    assert entry.source == "direct"
    assert entry.texts["compass"] == "63"
    assert float(entry.texts["deviation"]) == check.deviation_deg
    assert float(entry.texts["readings"]) == check.forces[0]
    assert entry.texts["time"] == "2026-12-12 22:15:00Z"
    assert entry.texts["position"] == "54°30.0'N 018°36.0'E"
    assert flow.prefilled_from == "2026-12-12 22:15:00Z"
    assert flow.field("prefill_note") == (
        "prefilled from the compass error book, check of 2026-12-12 22:15:00Z"
    )
    # kept in the survey's state: a resumed flow has it too
    resumed = UpdateFlow.resume(log, flow.survey.key, now=NOW)
    assert isinstance(resumed, UpdateFlow) and resumed.entry("update") == entry
    # nothing is recorded until Next
    assert log.observations(flow.survey.key) == []
    flow.set_field("observer", "Second officer")
    flow.leave("start")
    assert log.observations(flow.survey.key) == []
    flow.leave("shore")
    assert [o.phase for o in log.observations(flow.survey.key)] == ["shore"]
    assert flow.leave("observation") == "result"
    (observed,) = flow.observations("update")
    assert observed.observed == THEN and observed.position == HERE
    result = flow.result()
    assert check.force is not None and check.shore_force is not None
    expected = single_heading_update(
        SHIP.coefficients(),
        SHIP.lam,
        check.compass_deg,
        check.deviation_deg,
        check.force,
        check.shore_force,
        errors=flow.instrument_errors(),
        tolerance_deg=flow.tolerance_deg,
    )
    assert result.B_deg == pytest.approx(expected.B_deg, abs=1e-12)
    assert result.C_deg == pytest.approx(expected.C_deg, abs=1e-12)
    # the book's own estimate from that check alone says the same
    book = estimate_from_checks(SHIP.coefficients(), SHIP.lam, [check])
    assert result.B_deg == pytest.approx(book.B_deg, abs=1e-9)
    assert result.C_deg == pytest.approx(book.C_deg, abs=1e-9)
    assert result.delta_B_deg == pytest.approx(-2.0, abs=1e-3)


def test_a_check_without_a_deflector_reading_leaves_the_readings_to_the_officer(
    log: CompassLog,
) -> None:
    compass_id = _compass_with_card(log)
    check = log.add_check(_check(compass_id, 120.0, deflector=False))
    flow = UpdateFlow.start_from_check(log, compass_id, check, now=NOW)
    assert flow.field("shore_readings") == ""
    assert "readings" not in flow.entry("update").texts
    flow.set_field("observer", "Second officer")
    flow.leave("start")
    assert "Shore readings" in flow.problem("shore")
    flow.set_field("shore_readings", "44.4")
    flow.leave("shore")
    assert "eflector readings" in flow.problem("observation")
    assert flow.observations("update") == []


def test_the_books_typed_inputs_are_replayed(log: CompassLog) -> None:
    compass_id = _compass_with_card(log)
    typed = ObservationEntry(
        "gyro",
        {
            "compass": "045",
            "gyro_heading": "047.5",
            "gyro_error": "0.5 low",
            "variation": "1E",
            "readings": "41.2 41.4",
            "time": "21:05",
        },
    )
    now = dt.datetime(2026, 12, 12, 21, 30, tzinfo=dt.UTC)
    read = read_entry(typed, now_utc=now)
    check = log.add_check(check_from_entry(typed, read, compass_id=compass_id, now_utc=now))
    entry = check_entry(check)
    assert entry.source == "gyro"
    assert {k: entry.texts[k] for k in ("compass", "gyro_heading", "gyro_error", "variation")} == {
        "compass": "045",
        "gyro_heading": "047.5",
        "gyro_error": "0.5 low",
        "variation": "1E",
    }
    assert entry.texts["time"] == "2026-12-12 21:05:00Z"  # in full: not today's 21:05
    assert entry.texts["readings"] == "41.2 41.4"
    replayed = read_entry(entry, now_utc=dt.datetime(2026, 12, 14, 8, 0, tzinfo=dt.UTC))
    assert replayed.deviation_deg == pytest.approx(check.deviation_deg, abs=1e-12)


def test_inputs_that_cannot_be_replayed_give_the_deviation_typed_directly() -> None:
    # typed inputs that no longer give the check's deviation, and an automatic check from the gyro
    wrong = CompassCheck(
        1,
        THEN,
        45.0,
        2.5,
        source="gyro",
        inputs={"typed": {"compass": "045", "gyro_heading": "050", "variation": "1E"}},
    )
    entry = check_entry(wrong)
    assert entry.source == "direct"
    assert entry.texts == {"compass": "45", "deviation": "2.5", "time": "2026-12-12 22:15:00Z"}
    automatic = CompassCheck(
        1,
        THEN,
        300.0,
        -1.25,
        source="gyro",
        inputs={"true_heading": 303.75, "variation": 5.0, "variation_source": "wmm"},
        automatic=True,
    )
    entry = check_entry(automatic)
    assert entry.source == "gyro"
    assert entry.texts["gyro_heading"] == "303.75" and entry.texts["gyro_error"] == "0"
    assert entry.texts["variation_source"] == "wmm"
    assert read_entry(entry).deviation_deg == pytest.approx(-1.25)
