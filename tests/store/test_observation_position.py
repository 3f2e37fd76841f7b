"""The log keeps where and when each observation was made: stored, read back, migrated, hostile values told."""

from __future__ import annotations

import datetime as dt
import json
import sqlite3
from pathlib import Path

import pytest

from compass_gui.core.errors import InputError
from compass_gui.core.json_fields import Field, loads
from compass_gui.core.position import Position
from compass_gui.core.record_json import survey_from_document, survey_to_document
from compass_gui.core.records import Compass, LogObservation, Survey, Vessel
from compass_gui.store import CompassLog
from compass_gui.store.log import DATABASE_NAME
from compass_gui.store.schema import SCHEMA_VERSION
from tests.store.old_logs import old_log

ENTERED = dt.datetime(2026, 12, 14, 3, 6)
OBSERVED = dt.datetime(2026, 12, 14, 2, 5, 30, tzinfo=dt.UTC)
GDYNIA = Position(54.535, 18.5833)


def _survey(log: CompassLog) -> Survey:
    vessel = log.add_vessel(Vessel("MV Kept", "9074729"))
    compass = log.add_compass(Compass(vessel.id, "standard", serial="7"))
    return log.add_survey(Survey(compass.id, "full", ENTERED))


def _reading(survey: Survey, heading: float, **kw: object) -> LogObservation:
    return LogObservation(survey.id, "residual", ENTERED, heading, 1.5, "sun", **kw)  # type: ignore[arg-type]


def _raw(log: CompassLog, observation_id: int | None) -> tuple[object, ...]:
    return tuple(
        log._db.execute(
            "SELECT lat, lon, observed FROM observation WHERE id = ?", (observation_id,)
        ).fetchone()
    )


def test_position_and_time_come_back_as_they_were_stored(log: CompassLog) -> None:
    survey = _survey(log)
    with_both = log.add_observation(_reading(survey, 45.0, position=GDYNIA, observed=OBSERVED))
    without = log.add_observation(_reading(survey, 90.0))
    south_west = Position(-33.8688, -151.2093)
    only_position = log.add_observation(_reading(survey, 135.0, position=south_west))
    back = {o.id: o for o in log.observations(survey.key)}
    assert back[with_both.id] == with_both and back[with_both.id].observed == OBSERVED
    assert back[with_both.id].position == GDYNIA and back[with_both.id].note == ""
    assert back[without.id].position is None and back[without.id].observed is None
    assert back[only_position.id].position == south_west and back[only_position.id].observed is None
    # in the column: degrees and ISO UTC with Z; NULL where not given
    assert _raw(log, with_both.id) == (54.535, 18.5833, "2026-12-14T02:05:30Z")
    assert _raw(log, without.id) == (None, None, None)


def test_a_time_with_another_zone_is_kept_in_utc(log: CompassLog) -> None:
    survey = _survey(log)
    plus_one = dt.datetime(2026, 12, 14, 3, 5, 30, tzinfo=dt.timezone(dt.timedelta(hours=1)))
    stored = log.add_observation(_reading(survey, 45.0, observed=plus_one))
    assert _raw(log, stored.id)[2] == "2026-12-14T02:05:30Z"
    (back,) = log.observations(survey.key)
    assert back.observed == OBSERVED and back.observed.utcoffset() == dt.timedelta(0)
    fine = dt.datetime(2026, 12, 14, 2, 5, 30, 250000, tzinfo=dt.UTC)  # nothing is rounded away
    stored = log.add_observation(_reading(survey, 90.0, observed=fine))
    assert _raw(log, stored.id)[2] == "2026-12-14T02:05:30.250000Z"
    assert log.observations(survey.key)[-1].observed == fine


def test_a_time_the_log_could_not_read_back_is_refused_and_nothing_is_written(
    log: CompassLog,
) -> None:
    survey = _survey(log)
    with pytest.raises(InputError, match=r"^observed: .*1900–2100"):
        log.add_observation(_reading(survey, 45.0, observed=dt.datetime(1850, 1, 1, tzinfo=dt.UTC)))
    assert log.observations(survey.key, include_withdrawn=True) == []


def test_an_exported_survey_is_imported_with_positions_and_times(
    log: CompassLog, tmp_path: Path
) -> None:
    survey = _survey(log)
    log.add_observation(_reading(survey, 45.0, position=GDYNIA, observed=OBSERVED))
    log.add_observation(_reading(survey, 90.0))
    document = json.loads(json.dumps(survey_to_document(log.survey_record(survey.id))))
    assert document["log"][0]["position"] == {"lat": 54.535, "lon": 18.5833}
    assert document["log"][0]["observed"] == "2026-12-14T02:05:30Z"
    with CompassLog.open(tmp_path / "other") as other:
        imported = other.import_survey(survey_from_document(Field(loads(json.dumps(document)))))
        first, second = other.observations(imported.key)
        assert (first.position, first.observed) == (GDYNIA, OBSERVED)
        assert (second.position, second.observed) == (None, None)


def _schema_3_log(folder: Path) -> int:
    """A compass log as the program before migration 4 wrote it: one survey with one observation."""
    raw = old_log(folder, 3, now := "2025-06-01T12:00:00")
    raw.execute("INSERT INTO survey (compass_id, kind, started) VALUES (1, 'full', ?)", (now,))
    cursor = raw.execute(
        """INSERT INTO observation (survey_id, phase, entered, compass_deg, deviation_deg, note)
           VALUES (1, 'residual', ?, 45.0, -1.2, 'old reading')""",
        (now,),
    )
    raw.commit()
    raw.close()
    assert cursor.lastrowid is not None
    return cursor.lastrowid


def test_a_log_of_schema_3_migrates_and_its_observations_have_no_position(tmp_path: Path) -> None:
    observation_id = _schema_3_log(tmp_path / "old")
    assert SCHEMA_VERSION >= 4  # and every migration after 4 runs on it too
    with CompassLog.open(tmp_path / "old") as log:
        (old,) = log.observations(1)
        assert old.id == observation_id and (old.compass_deg, old.deviation_deg) == (45.0, -1.2)
        assert old.position is None and old.observed is None and old.note == "old reading"
        # and a new observation on the migrated log keeps its position and time
        new = log.add_observation(
            LogObservation(1, "residual", ENTERED, 90.0, 0.5, position=GDYNIA, observed=OBSERVED)
        )
        assert log.observations(1)[-1] == new
    raw = sqlite3.connect(tmp_path / "old" / DATABASE_NAME)
    assert raw.execute("PRAGMA user_version").fetchone()[0] == SCHEMA_VERSION
    columns = {row[1]: row[2] for row in raw.execute("PRAGMA table_info(observation)")}
    assert (columns["lat"], columns["lon"], columns["observed"]) == ("REAL", "REAL", "TEXT")
    raw.close()


@pytest.mark.parametrize(
    ("column", "value", "field", "kept"),
    [
        ("lat", 95.0, "lat", "observed"),
        ("lat", -90.5, "lat", "observed"),
        ("lon", 200.0, "lon", "observed"),
        ("lat", float("inf"), "lat", "observed"),
        ("lat", "north", "lat", "observed"),  # text in a REAL column: SQLite keeps it as text
        ("lon", b"\x00\xff", "lon", "observed"),
        ("lon", None, "lon", "observed"),  # half a position is none
        ("observed", "2026-12-14T02:05:30", "observed", "position"),  # no zone: not guessed
        ("observed", "yesterday", "observed", "position"),
        ("observed", "2026-02-30T02:05:30Z", "observed", "position"),
        ("observed", "1850-01-01T00:00:00Z", "observed", "position"),
        ("observed", b"2026-12-14T02:05:30Z", "observed", "position"),  # a blob, not text
    ],
)
def test_a_hostile_stored_value_is_left_out_and_told_and_the_reading_is_kept(
    log: CompassLog, column: str, value: object, field: str, kept: str
) -> None:
    survey = _survey(log)
    sound = log.add_observation(_reading(survey, 45.0, position=GDYNIA, observed=OBSERVED))
    hurt = log.add_observation(
        _reading(survey, 90.0, position=GDYNIA, observed=OBSERVED, note="by the sun")
    )
    log._db.execute(f"UPDATE observation SET {column} = ? WHERE id = ?", (value, hurt.id))
    first, second = log.observations(survey.key)
    assert first == sound
    # the reading stays whole and in use; only what cannot be read is left out, and said so
    assert (second.id, second.compass_deg, second.deviation_deg) == (hurt.id, 90.0, 1.5)
    assert second.note.startswith("by the sun [damaged in the compass log: ")
    assert f"({field}: " in second.note
    if kept == "observed":
        assert second.position is None and second.observed == OBSERVED
        assert "position left out" in second.note
    else:
        assert second.observed is None and second.position == GDYNIA
        assert "time left out" in second.note
    # nothing else stops: the survey is exported, and the stored value is never overwritten
    document = survey_to_document(log.survey_record(survey.id))
    assert "damaged in the compass log" in document["log"][1]["note"]
    stored = log._db.execute(
        f"SELECT {column} FROM observation WHERE id = ?", (hurt.id,)
    ).fetchone()[0]
    assert stored == value


def test_both_unreadable_are_told_together(log: CompassLog) -> None:
    survey = _survey(log)
    hurt = log.add_observation(_reading(survey, 90.0, position=GDYNIA, observed=OBSERVED))
    log._db.execute("UPDATE observation SET lat = 'x', observed = 'soon' WHERE id = ?", (hurt.id,))
    (back,) = log.observations(survey.key)
    assert back.position is None and back.observed is None
    assert "position left out (lat: " in back.note and "time left out (observed: " in back.note


def test_a_swing_with_an_unreadable_position_still_makes_its_card(log: CompassLog) -> None:
    """The card is made from headings and deviations: a lost latitude does not refuse it."""
    from compass_gui.core import ExactCoefficients
    from compass_gui.core.records import Card

    survey = _survey(log)
    for heading in range(0, 360, 45):
        log.add_observation(_reading(survey, float(heading), position=GDYNIA, observed=OBSERVED))
    card = log.add_card(
        Card(
            survey.compass_id,
            dt.date(2026, 12, 14),
            "full",
            ExactCoefficients.from_degrees(B=1.5),
            survey_id=survey.id,
        )
    )
    log._db.execute("UPDATE observation SET lat = 95 WHERE survey_id = ?", (survey.id,))
    issued = log.issued_card(card.id)
    assert not issued.card.damage and len(issued.observations) == 8
