"""A full disk during a survey: nothing typed is lost, nothing half-written, and it goes on when space returns."""

from __future__ import annotations

import datetime as dt
import json
from pathlib import Path

import pytest

from compass_gui.core import Ship
from compass_gui.core.records import Card, Compass, Vessel
from compass_gui.store import CompassLog, StoreError
from compass_gui.store.faults import inject_fault
from compass_gui.survey.entries import ObservationEntry
from compass_gui.survey.full import FullCompensationFlow

SHIP = Ship.example("compensated")


@pytest.fixture
def flow(tmp_path: Path) -> FullCompensationFlow:
    log = CompassLog.open(tmp_path)
    vessel = log.add_vessel(Vessel("Full Disk"))
    compass = log.add_compass(Compass(vessel.id))
    log.add_card(Card(compass.id, dt.date(2026, 1, 1), "full", SHIP.coefficients(), SHIP.lam))
    started = FullCompensationFlow.start(log, compass.id)
    yield started
    log.close()


def _swing(flow: FullCompensationFlow) -> None:
    """The residual swing on eight headings, Airy's sequence skipped: ready to finish."""
    readings = SHIP.readings_by_compass([float(h) for h in range(0, 360, 45)])
    flow.set_field("observer", "A. Adjuster")
    flow.skip_airy()
    for heading, deviation in zip(readings.compass_deg, readings.deviation_deg, strict=True):
        flow.set_entry(
            "swing",
            ObservationEntry("direct", {"compass": f"{heading}", "deviation": f"{deviation:.6f}"}),
        )
        flow.add_swing()


def _stored_state(flow: FullCompensationFlow) -> dict[str, object]:
    return flow.log.survey(flow.survey.id).state


def test_typing_on_a_full_disk_keeps_the_text_and_saves_it_later(
    flow: FullCompensationFlow,
) -> None:
    with inject_fault("database or disk is full", times=1000):
        flow.set_field("observer", "A. Adjuster")  # a keystroke: no exception
        flow.set_entry("swing", ObservationEntry("direct", {"compass": "045", "deviation": "1.5E"}))
        assert "disk is full" in flow.unsaved
    assert flow.field("observer") == "A. Adjuster"  # kept in the flow, on screen
    assert _stored_state(flow)["fields"].get("observer", "") == ""  # not on disk yet
    flow.set_field("place", "Roads")  # the disk has room again: everything is written
    assert flow.unsaved == ""
    stored = _stored_state(flow)
    assert stored["fields"]["observer"] == "A. Adjuster" and stored["fields"]["place"] == "Roads"
    assert stored["entries"]["swing"]["texts"]["compass"] == "045"


def test_an_observation_on_a_full_disk_is_refused_whole_and_the_entry_stays(
    flow: FullCompensationFlow,
) -> None:
    flow.set_entry("swing", ObservationEntry("direct", {"compass": "045", "deviation": "1.5E"}))
    with (
        inject_fault("database or disk is full", times=1000),
        pytest.raises(StoreError, match="disk is full"),
    ):
        flow.add_swing()
    assert flow.observations("residual") == []  # nothing half-written
    assert flow.entry("swing").text("compass") == "045"  # still as typed
    flow.add_swing()  # room again: the same entry goes in
    assert [o.compass_deg for o in flow.observations("residual")] == [45.0]
    integrity = flow.log._db.execute("PRAGMA integrity_check").fetchone()[0]
    assert integrity == "ok"


def test_finishing_on_a_full_disk_leaves_the_survey_open_and_cardless(
    flow: FullCompensationFlow,
) -> None:
    _swing(flow)
    cards_before = len(flow.log.cards(flow.compass.id))
    # the card and the survey's end are written, then the commit fails: neither stays
    with (
        inject_fault("database or disk is full", on="commit", times=1),
        pytest.raises(StoreError),
    ):
        flow.finish()
    assert len(flow.log.cards(flow.compass.id)) == cards_before
    assert flow.log.survey(flow.survey.id).status == "open"
    card = flow.finish()
    assert flow.log.survey(flow.survey.id).status == "finished" and card.survey_id == flow.survey.id
    assert json.dumps(card.coefficients.degrees())  # a real card


def test_a_finished_survey_leaves_a_backup(flow: FullCompensationFlow) -> None:
    _swing(flow)
    before = len(flow.log.backups())
    card = flow.finish()
    backups = flow.log.backups()
    assert len(backups) == before + 1
    with CompassLog.open(flow.log.folder / "restored", lock=False) as other:
        other.restore(backups[0])
        assert [c.id for c in other.cards(flow.compass.id)][-1] == card.id
