"""The single-heading update as a plain flow: no window, the simulator as the ship."""

from __future__ import annotations

import datetime as dt
import math
from pathlib import Path

import numpy as np
import pytest

from compass_gui.core import InputError, Ship
from compass_gui.core.records import Card, Compass, Vessel
from compass_gui.store import CompassLog
from compass_gui.survey.entries import ObservationEntry
from compass_gui.survey.flow import FlowError
from compass_gui.survey.update import UpdateFlow

NOW = dt.datetime(2026, 12, 13, 6, 30)
SHIP = Ship.example("compensated")


def _compass_with_card(
    log: CompassLog, lam: float | None = SHIP.lam, valid_until: dt.date = dt.date(2026, 12, 1)
) -> int:
    vessel = log.add_vessel(Vessel("Test ship"))
    compass = log.add_compass(Compass(vessel.id, serial="T-1"))
    log.add_card(
        Card(
            compass.id,
            dt.date(2025, 12, 1),
            "full",
            SHIP.coefficients(),
            lam,
            valid_until=valid_until,
        )
    )
    return compass.id


def _drive(flow: UpdateFlow, ship: Ship, heading: float) -> None:
    reading = ship.readings_by_compass(np.array([heading]))
    flow.set_field("observer", "Second officer")
    flow.set_field("place", "Leading line")
    flow.leave("start")
    flow.set_field("shore_readings", f"{reading.shore_force:.6f}")
    flow.leave("shore")
    flow.set_entry(
        "update",
        ObservationEntry(
            "direct",
            {
                "compass": f"{heading}",
                "deviation": f"{reading.deviation_deg[0]:.8f}",
                "readings": f"{reading.force[0]:.8f}",
            },
        ),
    )
    flow.leave("observation")


def _decide(
    log: CompassLog, compass_id: int, storm: Ship, heading: float, adjusted: str
) -> UpdateFlow:
    """An update on ``storm`` beyond tolerance, the correctors moved (``"yes"``) or not (``"no"``)."""
    flow = UpdateFlow.start(log, compass_id, now=NOW)
    _drive(flow, storm, heading)
    flow.leave("result")
    flow.set_field("adjusted", adjusted)
    flow.leave("adjust")
    return flow


def test_storm_moved_b_and_c_then_restored(log: CompassLog) -> None:
    compass_id = _compass_with_card(log)
    storm = SHIP.with_correctors(
        dP=math.radians(2.0) * SHIP.lam * SHIP.H, dQ=math.radians(-1.0) * SHIP.lam * SHIP.H
    )
    flow = UpdateFlow.start(log, compass_id, now=NOW)
    _drive(flow, storm, 63.0)
    assert flow.page == "result"
    numbers = flow.summary_numbers()
    assert numbers["B"] == pytest.approx(storm.coefficients().degrees()["B"], abs=1e-6)
    assert numbers["delta_B"] == pytest.approx(-2.0, abs=1e-6)
    assert numbers["delta_C"] == pytest.approx(1.0, abs=1e-6)
    b, c = flow.advice()
    assert (b.strengthen, c.strengthen) == ("forward", "port")
    assert flow.leave("result") == "adjust"
    with pytest.raises(InputError, match="correctors were moved"):
        flow.leave("adjust")
    flow.set_field("adjusted", "yes")
    flow.leave("adjust")
    # after restoring, a check on another heading agrees with the card
    check = SHIP.readings_by_compass(np.array([200.0]))
    flow.set_entry(
        "check",
        ObservationEntry(
            "direct", {"compass": "200", "deviation": f"{check.deviation_deg[0]:.6f}"}
        ),
    )
    flow.leave("check")
    assert flow.check_confirms() is True
    card = flow.finish()
    assert card.kind == "update" and card.update is not None and card.update.adjusted
    assert card.coefficients == SHIP.coefficients()
    assert card.valid_until == NOW.date() + dt.timedelta(days=365)
    assert "restored" in card.notes and "confirms" in card.notes
    assert log.survey(card.survey_id).status == "finished"


def test_within_tolerance_skips_the_adjustment(log: CompassLog) -> None:
    compass_id = _compass_with_card(log)
    flow = UpdateFlow.start(log, compass_id, now=NOW)
    _drive(flow, SHIP.with_correctors(dP=math.radians(0.2) * SHIP.lam * SHIP.H), 300.0)
    assert flow.result().within_tolerance
    assert flow.leave("result") == "check"
    assert flow.back() == "result"
    flow.go_to("check")
    flow.leave("check")  # no check observation: fine
    card = flow.finish()
    assert not card.update.adjusted and "Within tolerance" in card.notes
    assert card.update.verdict == "within" and card.update.extends_validity
    assert card.valid_until == NOW.date() + dt.timedelta(days=365)


def test_not_adjusting_issues_a_table_with_b_and_c_as_found(log: CompassLog) -> None:
    compass_id = _compass_with_card(log)
    storm = SHIP.with_correctors(dQ=math.radians(3.0) * SHIP.lam * SHIP.H)
    flow = _decide(log, compass_id, storm, 10.0, "no")
    card = flow.finish()
    assert card.coefficients.degrees()["C"] == pytest.approx(
        storm.coefficients().degrees()["C"], abs=1e-6
    )
    # the card tells the truth: the compass needs adjusting, and the validity stays
    record = card.update
    assert record is not None and record.verdict == "not_adjusted"
    assert not record.extends_validity
    assert card.valid_until == dt.date(2026, 12, 1)  # the card it updates expires then
    assert "Within tolerance" not in card.notes and "within tolerance" not in card.notes
    assert "NEEDS ADJUSTING" in card.notes
    # by how much, against which tolerance: a 3° C off the card, 1° allowed
    assert record.table_change_deg == pytest.approx(3.0, abs=0.2)  # exact, not first-order
    assert f"{record.table_change_deg:.1f}° (tolerance 1°)" in card.notes


def test_an_unadjusted_update_may_get_a_short_provisional_validity(log: CompassLog) -> None:
    from compass_gui.core.settings import PROVISIONAL_VALIDITY_DAYS

    log.set_setting(PROVISIONAL_VALIDITY_DAYS, 14)
    compass_id = _compass_with_card(log)
    storm = SHIP.with_correctors(dQ=math.radians(3.0) * SHIP.lam * SHIP.H)
    flow = _decide(log, compass_id, storm, 10.0, "no")
    card = flow.finish()
    # the card it updates expired on 2026-12-01: a provisional validity never extends it
    assert card.valid_until == dt.date(2026, 12, 1)
    # on a card valid for months yet, the provisional validity shortens it to two weeks
    later = _decide(
        log, _compass_with_card(log, valid_until=dt.date(2027, 6, 1)), storm, 10.0, "no"
    )
    assert later.new_card().valid_until == NOW.date() + dt.timedelta(days=14)


def test_restored_without_a_check_is_not_extended(log: CompassLog) -> None:
    compass_id = _compass_with_card(log)
    storm = SHIP.with_correctors(dP=math.radians(2.0) * SHIP.lam * SHIP.H)
    flow = _decide(log, compass_id, storm, 63.0, "yes")
    flow.leave("check")  # no check observation
    card = flow.finish()
    assert card.update is not None and card.update.verdict == "unchecked"
    assert card.valid_until == dt.date(2026, 12, 1)
    assert "NOT yet confirmed" in card.notes


def test_a_check_that_does_not_confirm_is_not_extended(log: CompassLog) -> None:
    compass_id = _compass_with_card(log)
    storm = SHIP.with_correctors(dP=math.radians(4.0) * SHIP.lam * SHIP.H)
    flow = _decide(log, compass_id, storm, 63.0, "yes")
    # the correctors were not really moved: 4° of B still on 090°, beyond twice M_δ (2.2°)
    check = storm.readings_by_compass(np.array([90.0]))
    flow.set_entry(
        "check",
        ObservationEntry("direct", {"compass": "90", "deviation": f"{check.deviation_deg[0]:.6f}"}),
    )
    flow.leave("check")
    assert flow.check_confirms() is False
    card = flow.finish()
    assert card.update is not None and card.update.verdict == "check_failed"
    assert card.valid_until == dt.date(2026, 12, 1)
    assert "does NOT confirm" in card.notes


def test_bad_entries_block_with_messages(log: CompassLog) -> None:
    flow = UpdateFlow.start(log, _compass_with_card(log), now=NOW)
    assert "Observer" in flow.problem("start")
    flow.set_field("observer", "Me")
    flow.leave("start")
    assert "at least one reading" in flow.problem("shore")
    flow.set_field("shore_readings", "41,2 abc")
    assert "cannot read 'abc'" in flow.problem("shore")
    flow.set_field("shore_readings", "41.2 41.4")
    flow.leave("shore")
    flow.set_entry(
        "update", ObservationEntry("direct", {"compass": "400", "deviation": "1", "readings": "40"})
    )
    assert "outside 0–360" in flow.problem("observation")
    flow.set_entry(
        "update",
        ObservationEntry("direct", {"compass": "045", "deviation": "abc", "readings": "40"}),
    )
    assert flow.problem("observation").startswith("Deviation: cannot read 'abc'")
    flow.set_entry("update", ObservationEntry("direct", {"compass": "045", "deviation": "1"}))
    assert "Deflector readings" in flow.problem("observation")
    flow.set_entry(
        "update",
        ObservationEntry("transit", {"compass": "045", "true_bearing": "100", "variation": "3E"}),
    )
    assert flow.problem("observation").startswith("Compass bearing: is missing")
    # a deviation far from the card's prediction is accepted but flagged
    flow.set_entry(
        "update",
        ObservationEntry("direct", {"compass": "045", "deviation": "12", "readings": "40"}),
    )
    check = flow.check_observation()
    assert check.ok and "check this reading" in check.warning
    flow.set_field("m_force", "lots")
    assert "cannot read 'lots'" in flow.problem("observation")


def test_requirements(log: CompassLog) -> None:
    vessel = log.add_vessel(Vessel("Bare"))
    compass = log.add_compass(Compass(vessel.id))
    with pytest.raises(FlowError, match="no card yet"):
        UpdateFlow.start(log, compass.id)
    with pytest.raises(FlowError, match="no λ"):
        UpdateFlow.start(log, _compass_with_card(log, lam=None))


def test_resume_after_a_crash_loses_nothing(tmp_path: Path) -> None:
    log = CompassLog.open(tmp_path)
    compass_id = _compass_with_card(log)
    flow = UpdateFlow.start(log, compass_id, now=NOW)
    flow.set_field("observer", "Second officer")
    flow.leave("start")
    flow.set_field("shore_readings", "41.2 41.4")
    flow.leave("shore")
    flow.set_entry(
        "update",
        ObservationEntry("transit", {"compass": "063", "true_bearing": "70.5", "variation": "2E"}),
    )
    log.close()  # the laptop's battery dies here
    log = CompassLog.open(tmp_path)
    survey = UpdateFlow.resumable(log, compass_id)
    assert survey is not None
    again = UpdateFlow.resume(log, survey.id, now=NOW)
    assert again.page == "observation"
    assert again.field("observer") == "Second officer"
    assert again.shore_readings().values == (41.2, 41.4)
    assert again.entry("update").texts["true_bearing"] == "70.5"
    log.close()


def drive_to_readings_that_fit_no_compass(flow: UpdateFlow) -> None:
    """A deflector reading three times the shore reading: no settled compass gives that."""
    flow.set_field("observer", "Me")
    flow.leave("start")
    flow.set_field("shore_readings", "40")
    flow.leave("shore")
    flow.set_entry(
        "update",
        ObservationEntry("direct", {"compass": "090", "deviation": "5", "readings": "120"}),
    )
    flow.leave("observation")


def test_readings_that_fit_no_compass_block_the_result_with_the_reason(log: CompassLog) -> None:
    flow = UpdateFlow.start(log, _compass_with_card(log), now=NOW)
    drive_to_readings_that_fit_no_compass(flow)
    assert "more than any settled compass" in flow.problem("result")
    assert flow.next_page("result") == "adjust"
    with pytest.raises(InputError):
        flow.leave("result")
