"""The compass log: records, history, never losing a reading, one program at a time."""

from __future__ import annotations

import datetime as dt
import os
import signal
import sqlite3
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from compass_gui.core import ExactCoefficients
from compass_gui.core.json_fields import Field
from compass_gui.core.record_json import (
    card_from_document,
    card_to_document,
    survey_from_document,
    survey_to_document,
)
from compass_gui.core.records import Card, Compass, LogObservation, Survey, Vessel
from compass_gui.core.settings import CARD_AGE_LIMIT_DAYS, PALETTE, TABLE_STEP
from compass_gui.store import CompassLog, HasRecordsError, LogLockedError, RecordNotFoundError
from compass_gui.store.schema import SCHEMA_VERSION, SchemaTooNewError
from compass_gui.survey.demo import seed_demo

TODAY = dt.date(2026, 12, 13)


def _vessel_with_compass(log: CompassLog) -> tuple[Vessel, Compass]:
    vessel = log.add_vessel(Vessel("Nordic Star", "9074729", "SVXY"))
    return vessel, log.add_compass(
        Compass(vessel.id, "standard", "Cassens & Plath", "Reflecta 1", "12345")
    )


def test_a_new_log_is_created_with_the_current_schema(tmp_path: Path) -> None:
    with CompassLog.open(tmp_path) as log:
        assert log.created
    connection = sqlite3.connect(tmp_path / "compass-log.sqlite3")
    assert connection.execute("PRAGMA user_version").fetchone()[0] == SCHEMA_VERSION
    assert connection.execute("PRAGMA journal_mode").fetchone()[0] == "wal"
    connection.close()
    with CompassLog.open(tmp_path) as again:
        assert not again.created


def test_a_log_from_a_newer_program_is_refused(tmp_path: Path) -> None:
    CompassLog.open(tmp_path).close()
    connection = sqlite3.connect(tmp_path / "compass-log.sqlite3")
    connection.execute(f"PRAGMA user_version = {SCHEMA_VERSION + 1}")
    connection.close()
    with pytest.raises(SchemaTooNewError, match="newer compass-gui"):
        CompassLog.open(tmp_path)
    # the lock was released on the way out: the second refusal is the schema again, not the lock
    with pytest.raises(SchemaTooNewError):
        CompassLog.open(tmp_path)


def test_vessels_and_compasses(log: CompassLog) -> None:
    vessel, compass = _vessel_with_compass(log)
    assert log.vessels() == [vessel]
    renamed = log.update_vessel(
        Vessel("Nordic Star II", vessel.imo, vessel.call_sign, id=vessel.id)
    )
    assert log.vessel(vessel.id).name == "Nordic Star II" == renamed.name
    spare = log.add_compass(Compass(vessel.id, "spare", serial="777"))
    assert [c.position for c in log.compasses(vessel.id)] == ["standard", "spare"]
    log.delete_compass(spare.id)  # nothing recorded on it: goes without asking
    assert log.compasses(vessel.id) == [compass]
    with pytest.raises(RecordNotFoundError):
        log.compass(spare.id)


def test_cards_are_never_overwritten(log: CompassLog) -> None:
    _, compass = _vessel_with_compass(log)
    first = log.add_card(
        Card(compass.id, dt.date(2025, 5, 1), "full", ExactCoefficients.from_degrees(B=1.0), 0.9)
    )
    second = log.add_card(
        Card(
            compass.id,
            dt.date(2026, 5, 1),
            "update",
            ExactCoefficients.from_degrees(B=1.0),
            0.9,
            previous_id=first.id,
        )
    )
    assert [c.id for c in log.cards(compass.id)] == [first.id, second.id]
    assert log.current_card(compass.id) == second
    assert log.card(first.id) == first
    assert second.coefficients == ExactCoefficients.from_degrees(B=1.0)  # exact, not rounded


def test_deleting_what_has_records_needs_confirmation(log: CompassLog) -> None:
    vessel, compass = _vessel_with_compass(log)
    log.add_survey(Survey(compass.id, "full", dt.datetime(2026, 1, 1, 9, 0)))
    with pytest.raises(HasRecordsError, match="1 survey"):
        log.delete_vessel(vessel.id)
    with pytest.raises(HasRecordsError):
        log.delete_compass(compass.id)
    assert log.vessels() == [vessel]
    log.delete_vessel(vessel.id, with_records=True)
    assert log.vessels() == []


def test_observations_in_order_and_withdrawn_not_lost(log: CompassLog) -> None:
    _, compass = _vessel_with_compass(log)
    survey = log.add_survey(Survey(compass.id, "full", dt.datetime(2026, 1, 1, 9, 0)))
    first = log.add_observation(
        LogObservation(
            survey.id, "residual", dt.datetime(2026, 1, 1, 9, 5), 0.0, 1.5, forces=(40.1, 40.3)
        )
    )
    second = log.add_observation(
        LogObservation(survey.id, "residual", dt.datetime(2026, 1, 1, 9, 10), 45.0, 2.0)
    )
    log.withdraw_observation(first.id)
    assert log.observations(survey.id) == [second]
    everything = log.observations(survey.id, include_withdrawn=True)
    assert [o.id for o in everything] == [first.id, second.id]
    assert everything[0].force == pytest.approx(40.2)


def test_survey_state_is_kept_for_resuming(log: CompassLog) -> None:
    _, compass = _vessel_with_compass(log)
    survey = log.add_survey(Survey(compass.id, "update", dt.datetime(2026, 1, 1, 9, 0)))
    log.save_survey_state(survey.id, {"page": "observation", "heading": "063"})
    assert log.open_surveys(compass.id) == [log.survey(survey.id)]
    assert log.survey(survey.id).state["heading"] == "063"
    log.finish_survey(survey.id)
    assert log.open_surveys(compass.id) == []


def test_settings_are_typed_with_defaults(log: CompassLog) -> None:
    assert log.setting(TABLE_STEP) == 10
    log.set_setting(TABLE_STEP, 15)
    assert log.setting(TABLE_STEP) == 15
    with pytest.raises(ValueError, match="table_step"):
        log.set_setting(TABLE_STEP, 12)
    with pytest.raises(ValueError, match="palette"):
        log.set_setting(PALETTE, "disco")
    log._db.execute("INSERT OR REPLACE INTO setting VALUES ('card_age_limit_days', '\"garbage\"')")
    assert log.setting(CARD_AGE_LIMIT_DAYS) == 365  # a bad stored value falls back to the default


def test_demo_seed_and_export_import_round_trip(log: CompassLog, tmp_path: Path) -> None:
    demo = seed_demo(log, TODAY)
    assert demo.demo and "Demonstration" in demo.name
    (compass,) = log.compasses(demo.id)
    cards = log.cards(compass.id)
    assert [c.kind for c in cards] == ["full", "update", "update"]
    exported = card_to_document(log.issued_card(cards[0].id))
    assert len(exported["observations"]) == 8
    with CompassLog.open(tmp_path / "other") as other:
        imported = other.import_card(card_from_document(Field(exported)))
        assert imported.coefficients == cards[0].coefficients
        assert imported.lam == cards[0].lam
        # the demonstration shows a card's conditions filled in, and they travel with the file
        assert cards[0].conditions.field_h_ut == 17.3 and cards[0].conditions.delta_source
        assert imported.conditions == cards[0].conditions
        (vessel,) = other.vessels()
        assert vessel.name == demo.name and not vessel.demo
        assert len(other.card_observations(imported)) == 8
        survey = other.import_survey(
            survey_from_document(Field(survey_to_document(log.survey_record(cards[0].survey_id))))
        )
        assert len(other.observations(survey.id)) == len(log.observations(cards[0].survey_id))
        # importing again goes to the same vessel and compass, as a new card
        again = other.import_card(card_from_document(Field(exported)))
        assert again.compass_id == imported.compass_id and again.id != imported.id


def test_a_failed_import_changes_nothing(log: CompassLog) -> None:
    seed_demo(log, TODAY)
    before = [(v, log.compasses(v.id)) for v in log.vessels()]
    document = card_from_document(
        Field(
            {
                "vessel": {"name": "New ship"},
                "compass": {"serial": "9"},
                "date": "2026-01-01",
                "coefficients": {"A": 0, "B": 1, "C": 0, "D": 0, "E": 0},
            }
        )
    )
    original_add_card = log.add_card

    def failing_add_card(card: Card) -> Card:
        raise sqlite3.OperationalError("disk I/O error")

    log.add_card = failing_add_card  # type: ignore[method-assign]
    with pytest.raises(sqlite3.OperationalError):
        log.import_card(document)
    log.add_card = original_add_card  # type: ignore[method-assign]
    assert [(v, log.compasses(v.id)) for v in log.vessels()] == before


def test_a_second_program_on_the_same_log_is_refused(tmp_path: Path) -> None:
    with CompassLog.open(tmp_path):
        with pytest.raises(LogLockedError, match="open in another compass-gui"):
            CompassLog.open(tmp_path)
        done = subprocess.run(
            [
                sys.executable,
                "-c",
                f"from compass_gui.store import CompassLog; CompassLog.open({str(tmp_path)!r})",
            ],
            capture_output=True,
            text=True,
            timeout=60,
            check=False,
        )
        assert done.returncode != 0 and "LogLockedError" in done.stderr
    CompassLog.open(tmp_path).close()  # free again once closed


@pytest.mark.skipif(sys.platform == "win32", reason="SIGKILL is POSIX")
def test_an_observation_survives_killing_the_process_right_after_it_was_entered(
    tmp_path: Path,
) -> None:
    script = textwrap.dedent(
        f"""
        import datetime as dt, os, signal
        from compass_gui.core.records import Compass, LogObservation, Survey, Vessel
        from compass_gui.store import CompassLog
        log = CompassLog.open({str(tmp_path)!r})
        vessel = log.add_vessel(Vessel("Killed in the act"))
        compass = log.add_compass(Compass(vessel.id))
        survey = log.add_survey(Survey(compass.id, "full", dt.datetime(2026, 12, 13, 3, 0)))
        log.add_observation(LogObservation(survey.id, "residual", dt.datetime(2026, 12, 13, 3, 5), 135.0, -2.5, "transit", {{"true_bearing": 140.0}}, (41.2,)))
        os.kill(os.getpid(), signal.SIGKILL)
        """
    )
    done = subprocess.run(
        [sys.executable, "-c", script], capture_output=True, text=True, timeout=60, check=False
    )
    assert done.returncode == -signal.SIGKILL, done.stderr
    with CompassLog.open(tmp_path) as log:  # the lock died with the process
        (vessel,) = log.vessels()
        (compass,) = log.compasses(vessel.id)
        (survey,) = log.surveys(compass.id)
        (observation,) = log.observations(survey.id)
        assert (observation.compass_deg, observation.deviation_deg, observation.forces) == (
            135.0,
            -2.5,
            (41.2,),
        )
        assert observation.inputs == {"true_bearing": 140.0}
    assert not os.path.exists(tmp_path / "compass-log.sqlite3-journal")
