"""The compass error book in the log: checks kept at once, read back whole, migrated, hostile values told."""

from __future__ import annotations

import datetime as dt
import sqlite3
from dataclasses import replace
from pathlib import Path

import pytest

from compass_gui.core.errors import InputError
from compass_gui.core.position import Position
from compass_gui.core.records import Compass, CompassCheck, Vessel
from compass_gui.store import CompassLog, HasRecordsError, RecordNotFoundError
from compass_gui.store.log import DATABASE_NAME
from compass_gui.store.schema import SCHEMA_VERSION
from tests.store.old_logs import old_log

OBSERVED = dt.datetime(2026, 12, 14, 2, 5, 30, tzinfo=dt.UTC)
GDYNIA = Position(54.535, 18.5833)
SUN = {
    "typed": {"source": "celestial", "texts": {"body": "sun", "compass_bearing": "140.0"}},
    "reduction": {"true_bearing": 139.6, "compass_bearing": 140.0, "variation": 6.2},
    "body": {"azimuth": 139.6, "altitude": 12.5},
}


def _compass(log: CompassLog) -> Compass:
    vessel = log.add_vessel(Vessel("MV Booked", "9074729"))
    return log.add_compass(Compass(vessel.id, "standard", serial="B-1"))


def _check(compass: Compass, heading: float = 45.0, **kw: object) -> CompassCheck:
    values: dict[str, object] = {
        "observed": OBSERVED,
        "compass_deg": heading,
        "deviation_deg": -1.5,
    }
    values.update(kw)
    return CompassCheck(compass.id, **values)  # type: ignore[arg-type]


def _full(compass: Compass) -> CompassCheck:
    return _check(
        compass,
        140.0,
        deviation_deg=-6.6,
        source="celestial",
        inputs=SUN,
        position=GDYNIA,
        forces=(41.2, 41.5),
        shore_force=47.0,
        observer="2/O Nowak",
        automatic=False,
        note="sun low",
    )


def test_a_check_comes_back_as_it_was_stored(log: CompassLog) -> None:
    compass = _compass(log)
    stored = log.add_check(_full(compass))
    plain = log.add_check(_check(compass, 270.0, observed=OBSERVED + dt.timedelta(hours=4)))
    assert stored.id is not None and plain.id is not None
    newest, oldest = log.checks(compass.id)
    assert (newest, oldest) == (plain, stored)
    assert oldest.inputs == SUN and oldest.position == GDYNIA and oldest.forces == (41.2, 41.5)
    assert oldest.force == pytest.approx(41.35) and oldest.shore_force == 47.0
    assert (oldest.observer, oldest.note, oldest.automatic, oldest.excluded) == (
        "2/O Nowak",
        "sun low",
        False,
        False,
    )
    assert newest.position is None and newest.inputs == {} and newest.source == "direct"
    raw = log._db.execute(
        "SELECT observed, lat, lon, source, entered FROM compass_check WHERE id = ?", (stored.id,)
    ).fetchone()
    assert raw[:4] == ("2026-12-14T02:05:30Z", 54.535, 18.5833, "celestial")
    assert raw[4].endswith("Z")  # when it was written, UTC
    assert log.compass_check(stored.id) == stored


def test_a_time_in_another_zone_is_kept_in_utc_and_newest_comes_first(log: CompassLog) -> None:
    compass = _compass(log)
    plus_one = OBSERVED.astimezone(dt.timezone(dt.timedelta(hours=1)))
    first = log.add_check(_check(compass, 10.0, observed=plus_one))
    # half a second later: "…:30.500000Z" sorts before "…:30Z" as text; the book is by time
    later = log.add_check(_check(compass, 20.0, observed=OBSERVED + dt.timedelta(seconds=0.5)))
    earlier = log.add_check(_check(compass, 30.0, observed=OBSERVED - dt.timedelta(days=1)))
    assert [c.id for c in log.checks(compass.id)] == [later.id, first.id, earlier.id]
    (back,) = [c for c in log.checks(compass.id) if c.id == first.id]
    assert back.observed == OBSERVED and back.observed.utcoffset() == dt.timedelta(0)


def test_since_takes_the_checks_observed_at_or_after_it(log: CompassLog) -> None:
    compass = _compass(log)
    times = [OBSERVED + dt.timedelta(hours=h) for h in (-30, -1, 0, 0.0001, 5)]
    stored = [log.add_check(_check(compass, 10.0 * i, observed=t)) for i, t in enumerate(times)]
    since = log.checks(compass.id, since=OBSERVED)
    assert [c.id for c in since] == [stored[4].id, stored[3].id, stored[2].id]
    assert log.checks(compass.id, since=OBSERVED + dt.timedelta(days=1)) == []
    with pytest.raises(ValueError, match="zone"):
        log.checks(compass.id, since=dt.datetime(2026, 12, 14))


def test_each_compass_has_its_own_book(log: CompassLog) -> None:
    compass = _compass(log)
    other = log.add_compass(Compass(compass.vessel_id, "steering", serial="S-2"))
    log.add_check(_check(compass))
    assert log.checks(other.id) == []
    with pytest.raises(RecordNotFoundError):
        log.checks(999)


def test_a_check_added_is_read_by_a_second_connection_at_once(
    log: CompassLog, tmp_path: Path
) -> None:
    """SIGKILL safety is the committed statement: nothing waits in a transaction to be lost."""
    compass = _compass(log)
    stored = log.add_check(_full(compass))
    assert not log._db.in_transaction
    raw = sqlite3.connect(tmp_path / "data" / DATABASE_NAME)
    try:
        rows = raw.execute("SELECT id, compass_deg, deviation_deg FROM compass_check").fetchall()
    finally:
        raw.close()
    assert rows == [(stored.id, 140.0, -6.6)]
    # and the log's own reading of it, through a connection of its own
    with CompassLog.open(tmp_path / "data", lock=False) as second:
        assert second.checks(compass.id) == [stored]
    log.set_check_excluded(stored.key, True)
    with CompassLog.open(tmp_path / "data", lock=False) as second:
        assert second.checks(compass.id)[0].excluded


def test_excluding_keeps_the_check_in_the_book(log: CompassLog) -> None:
    compass = _compass(log)
    stored = log.add_check(_full(compass))
    excluded = log.set_check_excluded(stored.key, True)
    assert excluded == replace(stored, excluded=True)
    assert log.checks(compass.id) == [excluded]
    assert log.set_check_excluded(stored.key, False) == stored
    with pytest.raises(RecordNotFoundError):
        log.set_check_excluded(12345, True)


@pytest.mark.parametrize(
    ("change", "field"),
    [
        ({"observed": dt.datetime(1850, 1, 1, tzinfo=dt.UTC)}, "observed"),  # not read back
        ({"inputs": {"azimuth": float("nan")}}, "inputs"),
        ({"inputs": {"when": dt.date(2026, 1, 1)}}, "inputs"),  # not JSON
        ({"forces": (41.0, -2.0)}, "forces"),
        ({"forces": (float("inf"),)}, "forces"),
        ({"shore_force": 0.0}, "shore_force"),
        ({"position": None, "id": 7}, "check"),  # already stored
    ],
)
def test_what_the_book_could_not_read_back_is_refused_and_nothing_is_written(
    log: CompassLog, change: dict[str, object], field: str
) -> None:
    compass = _compass(log)
    with pytest.raises(InputError) as refused:
        log.add_check(replace(_full(compass), **change))  # type: ignore[arg-type]
    assert refused.value.field == field
    assert log.checks(compass.id) == [] and log.compass_records(compass.id).checks == 0


def test_a_check_needs_a_stored_compass(log: CompassLog) -> None:
    with pytest.raises(RecordNotFoundError):
        log.add_check(CompassCheck(None, OBSERVED, 10.0, 1.0))
    with pytest.raises(RecordNotFoundError):
        log.add_check(CompassCheck(42, OBSERVED, 10.0, 1.0))


def test_the_checks_are_counted_and_go_only_with_a_confirmed_deletion(log: CompassLog) -> None:
    compass = _compass(log)
    for heading in (10.0, 100.0, 190.0):
        log.add_check(_check(compass, heading))
    count = log.compass_records(compass.id)
    assert count.checks == 3 and count.has_records
    assert "3 checks of the compass error" in count.describe()
    assert log.vessel_records(compass.vessel_id).checks == 3
    with pytest.raises(HasRecordsError, match="3 checks"):
        log.delete_compass(compass.id)
    assert len(log.checks(compass.id)) == 3
    log.delete_compass(compass.id, with_records=True)
    assert log._db.execute("SELECT count(*) FROM compass_check").fetchone() == (0,)


def _schema_4_log(folder: Path) -> None:
    """A compass log as the program before migration 5 wrote it: a vessel and its compass."""
    raw = old_log(folder, 4)
    raw.commit()
    raw.close()


def test_a_log_of_schema_4_migrates_to_an_empty_book(tmp_path: Path) -> None:
    _schema_4_log(tmp_path / "old")
    assert SCHEMA_VERSION >= 5
    with CompassLog.open(tmp_path / "old") as log:
        assert log.checks(1) == [] and log.compass_records(1).checks == 0
        stored = log.add_check(CompassCheck(1, OBSERVED, 45.0, 0.5, "gyro", observer="C/O"))
        assert log.checks(1) == [stored]
    raw = sqlite3.connect(tmp_path / "old" / DATABASE_NAME)
    try:
        assert raw.execute("PRAGMA user_version").fetchone()[0] == SCHEMA_VERSION
        columns = {row[1]: row[2] for row in raw.execute("PRAGMA table_info(compass_check)")}
        assert columns["observed"] == "TEXT" and columns["compass_deg"] == "REAL"
        assert set(columns) >= {"inputs", "forces", "shore_force", "automatic", "excluded"}
        index = raw.execute("PRAGMA index_info(compass_check_observed)").fetchall()
        assert [row[2] for row in index] == ["compass_id", "observed"]
        foreign = raw.execute("PRAGMA foreign_key_list(compass_check)").fetchall()
        assert [(row[2], row[6]) for row in foreign] == [("compass", "CASCADE")]
    finally:
        raw.close()


# --- hostile stored values ---------------------------------------------------------------


@pytest.mark.parametrize(
    ("column", "value", "told"),
    [
        ("lat", 95.0, "position left out (lat: "),
        ("lon", "east", "position left out (lon: "),
        ("lon", None, "position left out (lon: "),  # half a position is none
        ("inputs", "{not json", "inputs left out (inputs: "),
        ("inputs", "[1, 2]", "inputs left out (inputs: "),
        ("inputs", '{"azimuth": NaN}', "inputs left out (inputs: "),
        ("inputs", b"\x00\xff", "inputs left out (inputs: "),
        ("forces", '{"a": 1}', "deflector readings left out (forces: "),
        ("forces", "[41.0, -3]", "deflector readings left out (forces: "),
        ("forces", "[true]", "deflector readings left out (forces: "),
        ("shore_force", "ashore", "shore reading left out (shore_force: "),
        ("shore_force", float("-inf"), "shore reading left out (shore_force: "),
        ("observer", b"\x01", "observer left out (observer: "),
        ("automatic", 7, "taken as typed (automatic: "),
    ],
)
def test_an_unreadable_companion_is_left_out_and_told_and_the_check_kept(
    log: CompassLog, column: str, value: object, told: str
) -> None:
    compass = _compass(log)
    sound = log.add_check(_full(compass))
    hurt = log.add_check(_full(compass))
    log._db.execute(f"UPDATE compass_check SET {column} = ? WHERE id = ?", (value, hurt.id))
    checks = {c.id: c for c in log.checks(compass.id)}
    assert checks[sound.id] == sound
    back = checks[hurt.id]
    # the check itself stays whole and in use: heading, deviation, time, source
    assert (back.compass_deg, back.deviation_deg, back.observed, back.source) == (
        140.0,
        -6.6,
        OBSERVED,
        "celestial",
    )
    assert not back.excluded
    assert back.note.startswith("sun low [damaged in the compass log: ")
    assert told in back.note
    assert log.unreadable_checks(compass.id) == []
    # the stored value is never overwritten
    stored = log._db.execute(
        f"SELECT {column} FROM compass_check WHERE id = ?", (hurt.id,)
    ).fetchone()[0]
    assert stored == value or (value is None and stored is None)


def test_an_unreadable_exclusion_is_taken_as_excluded(log: CompassLog) -> None:
    """Cautious: a check whose flag cannot be read moves nothing until the officer says so."""
    compass = _compass(log)
    hurt = log.add_check(_full(compass))
    log._db.execute("UPDATE compass_check SET excluded = 'perhaps' WHERE id = ?", (hurt.id,))
    (back,) = log.checks(compass.id)
    assert back.excluded and "excluded (excluded: " in back.note
    assert log.set_check_excluded(hurt.key, False).excluded is False
    assert log.checks(compass.id)[0].note == "sun low"  # written again: readable


@pytest.mark.parametrize(
    ("column", "value"),
    [
        ("observed", "yesterday"),
        ("observed", "2026-12-14T02:05:30"),  # no zone: never guessed
        ("observed", "2026-02-30T02:05:30Z"),
        ("observed", b"2026-12-14T02:05:30Z"),
        ("compass_deg", "north"),
        ("compass_deg", 400.0),
        ("compass_deg", float("inf")),
        ("deviation_deg", 95.0),
        ("deviation_deg", b"\x00"),
        ("source", "moon"),
        ("compass_id", "one"),
    ],
)
def test_a_check_whose_own_values_cannot_be_read_is_refused_alone_and_listed(
    log: CompassLog, column: str, value: object
) -> None:
    """Its heading, deviation, time or source is what it is: never guessed, never a traceback."""
    compass = _compass(log)
    sound = log.add_check(_full(compass))
    hurt = log.add_check(_full(compass))
    log._db.execute("PRAGMA foreign_keys = OFF")  # a compass_id of text: a foreign writer's
    log._db.execute(f"UPDATE compass_check SET {column} = ? WHERE id = ?", (value, hurt.id))
    log._db.execute("PRAGMA foreign_keys = ON")
    if column == "compass_id":
        assert log.checks(compass.id) == [sound]
        return
    assert log.checks(compass.id) == [sound]
    assert log.checks(compass.id, since=OBSERVED - dt.timedelta(days=1)) == [sound]
    ((check_id, why),) = log.unreadable_checks(compass.id)
    assert check_id == hurt.id and why.startswith(f"{column}: ")
    with pytest.raises(InputError, match=rf"^check {hurt.id}: cannot be read"):
        log.compass_check(hurt.id)
    # it still counts as the compass's: deleting the compass asks first
    assert log.compass_records(compass.id).checks == 2
    stored = log._db.execute(
        f"SELECT {column} FROM compass_check WHERE id = ?", (hurt.id,)
    ).fetchone()[0]
    assert stored == value
