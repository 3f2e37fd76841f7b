"""The compass log: vessels, compasses, cards and surveys in SQLite.

* WAL journal with ``synchronous=FULL``: every write is committed and on disk
  when the call returns, so an observation survives a crash or a power cut
  the moment it has been entered.
* Cards are never overwritten: a new card supersedes the old one, both stay.
  Observations are never deleted by the program: a wrong one is withdrawn.
* One program per log: :class:`LogLock` refuses a second one.
* Every SQLite failure is told in words (:mod:`compass_gui.store.faults`); a
  read-only log is refused at open, a damaged one set aside (never deleted),
  and rolling backups are kept in ``backups/`` (:mod:`compass_gui.store.backups`).

The log speaks in the value objects of :mod:`compass_gui.core.records`;
no row leaves this module.
"""

from __future__ import annotations

import datetime as dt
import errno
import json
import math
import os
import sqlite3
import threading
from collections.abc import Iterator, Sequence
from concurrent.futures import Future
from contextlib import contextmanager, suppress
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any, NamedTuple, TypeVar

from compass_gui.core.card_check import card_seal, check_card
from compass_gui.core.coefficients import ExactCoefficients
from compass_gui.core.errors import CompassError, InputError, error_text
from compass_gui.core.i18n import QT_TRANSLATE_NOOP, Translator, english, format_text, translate
from compass_gui.core.json_fields import Field, loads, short_repr
from compass_gui.core.position import TIME_EXAMPLE, Position, parse_utc
from compass_gui.core.record_json import read_conditions
from compass_gui.core.records import (
    CARD_KINDS,
    CHECK_SOURCES,
    RESIDUAL_TOLERANCE_LIMITS,
    Card,
    CardConditions,
    CardKind,
    Compass,
    CompassCheck,
    Correctors,
    IssuedCard,
    LogObservation,
    Survey,
    SurveyRecord,
    UpdateRecord,
    Vessel,
    main_observations,
)
from compass_gui.core.settings import LOG_INITIALISED, Setting
from compass_gui.core.swing import Observation
from compass_gui.store.backups import (
    BackupInfo,
    check_backup,
    list_backups,
    open_backup,
    prune_backups,
    restore_into,
    write_backup,
)
from compass_gui.store.faults import (
    ForeignDatabaseError,
    LogConnection,
    LogDamagedError,
    LogError,
    LogReadOnlyError,
    error_code,
    is_damage,
)
from compass_gui.store.lock import LOCK_NAME, LogLock
from compass_gui.store.messages import Text, Translatable
from compass_gui.store.recovery import RecoveryReport, quick_check, set_aside, wal_problem
from compass_gui.store.schema import migrate

__all__ = [
    "DATABASE_NAME",
    "LOCK_NAME",
    "CardRow",
    "CompassLog",
    "HasRecordsError",
    "LogOutline",
    "RecordCount",
    "RecordNotFoundError",
]

DATABASE_NAME = "compass-log.sqlite3"
T = TypeVar("T", int, float, str)


class RecordNotFoundError(Translatable, LookupError):
    """No such vessel, compass, card or survey in the log."""

    def __init__(self, template: str, /, **values: object) -> None:
        super().__init__(self._words(template, values))


class HasRecordsError(Translatable, RuntimeError):
    """Deleting would take cards, surveys or checks with it, and that was not confirmed."""

    def __init__(self, what: str | Text, count: RecordCount) -> None:
        self.count = count
        template = QT_TRANSLATE_NOOP(
            "InputError", "{what} has {records}; deleting it would delete them too"
        )
        super().__init__(self._words(template, {"what": what, "records": count}))


# what the log holds, as named when it is not there: the record's kind → the words
_RECORDS = {
    "vessel": QT_TRANSLATE_NOOP("InputError", "vessel {id}"),
    "compass": QT_TRANSLATE_NOOP("InputError", "compass {id}"),
    "card": QT_TRANSLATE_NOOP("InputError", "card {id}"),
    "survey": QT_TRANSLATE_NOOP("InputError", "survey {id}"),
    "check": QT_TRANSLATE_NOOP("InputError", "check {id}"),
    "observation": QT_TRANSLATE_NOOP("InputError", "observation {id}"),
}
_UNSTORED = {
    "vessel": QT_TRANSLATE_NOOP("InputError", "the vessel has not been stored yet"),
    "compass": QT_TRANSLATE_NOOP("InputError", "the compass has not been stored yet"),
    "card": QT_TRANSLATE_NOOP("InputError", "the card has not been stored yet"),
    "survey": QT_TRANSLATE_NOOP("InputError", "the survey has not been stored yet"),
    "check": QT_TRANSLATE_NOOP("InputError", "the check has not been stored yet"),
}
_NOT_IN_LOG = QT_TRANSLATE_NOOP("InputError", "{what} is not in the compass log")


def _not_found(kind: str, record_id: int) -> RecordNotFoundError:
    return RecordNotFoundError(_NOT_IN_LOG, what=Text(_RECORDS[kind], id=record_id))


@dataclass(frozen=True)
class RecordCount:
    """What hangs on a vessel or a compass."""

    compasses: int = 0
    cards: int = 0
    surveys: int = 0
    observations: int = 0
    checks: int = 0  # the compass error book's checks

    @property
    def has_records(self) -> bool:
        # a book of checks alone is a record too: deleting it must be confirmed like a card
        return bool(self.cards or self.surveys or self.checks)

    def describe(self) -> str:
        """``2 cards, 1 survey``, in the language installed."""
        return self._words(translate)

    def translated(self) -> str:
        return self._words(translate)

    def __str__(self) -> str:
        return self._words(english)

    def _words(self, translate: Translator) -> str:
        """Said with ``translate`` (the installed language, or English); the calls are lupdate's."""
        said = [
            (self.compasses, translate("Log", "%n compass(es)", None, self.compasses)),
            (self.cards, translate("Log", "%n card(s)", None, self.cards)),
            (self.surveys, translate("Log", "%n survey(s)", None, self.surveys)),
            (self.observations, translate("Log", "%n observation(s)", None, self.observations)),
            (self.checks, translate("Log", "%n check(s) of the compass error", None, self.checks)),
        ]
        parts = [text for count, text in said if count]
        return ", ".join(parts) if parts else translate("Log", "nothing recorded")


class CardRow(NamedTuple):
    """A card as the navigator lists it: read without its coefficients, records or seal.

    Nothing here is checked (that is done when the card itself is read to be
    shown): a card the log cannot read whole is listed all the same, with the
    date and kind :meth:`CompassLog.card` would give it. (A named tuple: there
    are thousands of them, made and compared at every refresh.)
    """

    id: int
    compass_id: int
    issued: dt.date
    kind: CardKind
    number: int  # its place among its compass's cards, by date of issue then entry, from 1

    @property
    def key(self) -> int:
        return self.id


@dataclass(frozen=True)
class LogOutline:
    """Every vessel, compass and card of the log, in the navigator's order, read in three queries."""

    vessels: tuple[Vessel, ...]  # by name, the demonstration last
    compasses: tuple[Compass, ...]  # by vessel; on each, standard, steering, spare
    cards: tuple[CardRow, ...]  # by compass; on each, oldest first


# what a card whose date of issue cannot be read is listed with (as CompassLog._card gives it)
_NO_DATE = dt.date(1900, 1, 1)
_DEGREES_EXPECTED = QT_TRANSLATE_NOOP("InputError", "expected a number of degrees, got {value}")
_POSITIVE_READING = QT_TRANSLATE_NOOP(
    "InputError", "a deflector reading is a positive number, not {value}"
)
_JSON_EXPECTED = QT_TRANSLATE_NOOP("InputError", "expected JSON text, got {value}")
_KINDS: frozenset[str] = frozenset(CARD_KINDS)
_COMPASS_ORDER = (
    "CASE position WHEN 'standard' THEN 0 WHEN 'steering' THEN 1 ELSE 2 END, serial, id"
)


def _issued(stored: Any) -> dt.date:
    try:
        return dt.date.fromisoformat(stored)
    except (TypeError, ValueError):
        return _NO_DATE


def _close(one: float | None, other: float | None) -> bool:
    if one is None or other is None:
        return one is other
    return abs(one - other) < 1e-12


def _stored_conditions(stored: object) -> CardConditions:
    """A card's conditions column; InputError naming the field (``conditions.field_h_ut: …``) if unreadable."""
    if not isinstance(stored, str | bytes):
        raise InputError("conditions", _JSON_EXPECTED, value=type(stored).__name__)
    try:
        value = loads(stored)
    except InputError as error:  # not JSON at all (or NaN in it): the column is the field
        raise error.with_field("conditions") from None
    return read_conditions(Field(value, "conditions"))


def _stored_tolerance(stored: object) -> float | None:
    """A card's residual tolerance column; None where none was recorded or it cannot be read.

    Never a reason to refuse the card: a value that is not a number, or not a
    tolerance, is taken as not recorded, and the printed card then says it
    judges by today's setting (report.card).
    """
    if isinstance(stored, bool) or not isinstance(stored, int | float):
        return None
    low, high = RESIDUAL_TOLERANCE_LIMITS
    number = float(stored)
    return number if math.isfinite(number) and low <= number <= high else None


def _utc_text(when: dt.datetime | None) -> str | None:
    """An observation's time as the log keeps it: ISO UTC with Z, to the second (or finer, if given)."""
    if when is None:
        return None
    return when.astimezone(dt.UTC).isoformat().replace("+00:00", "Z")


def _stored_position(lat: object, lon: object) -> Position | None:
    """An observation's ``lat`` and ``lon`` columns; InputError naming the column if unreadable."""
    if lat is None and lon is None:
        return None
    for name, value, other in (("lat", lat, "lon"), ("lon", lon, "lat")):
        if value is None:
            raise InputError(
                name,
                QT_TRANSLATE_NOOP("InputError", "is missing, though {other} is given"),
                other=other,
            )
        # text or a blob in a REAL column: SQLite keeps what it cannot convert as it is
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise InputError(name, _DEGREES_EXPECTED, value=short_repr(value))
    assert isinstance(lat, int | float) and isinstance(lon, int | float)  # checked just above
    try:
        return Position(float(lat), float(lon))
    except InputError as error:  # Position says latitude / longitude: name the column
        raise error.with_field("lat" if error.field == "latitude" else "lon") from None


def _stored_time(stored: object) -> dt.datetime | None:
    """An observation's ``observed`` column (ISO UTC); InputError naming it if unreadable.

    A time without its zone is refused, not taken as UTC: the log never writes
    one, so it is not ours, and a wrong hour is 15° of the sun's hour angle.
    """
    if stored is None:
        return None
    if not isinstance(stored, str):
        raise InputError(
            "observed",
            QT_TRANSLATE_NOOP("InputError", "expected a time like {example}, got {value}"),
            example=TIME_EXAMPLE,
            value=short_repr(stored),
        )
    return parse_utc(stored, "observed", assume_utc=False)


def _where_and_when(row: sqlite3.Row) -> tuple[Position | None, dt.datetime | None, str]:
    """An observation's position and time, each None if it cannot be read, and why not ('' if both can).

    The reading itself (heading, deviation, deflector) does not depend on
    them and stays in use: what cannot be read is left out and said so,
    never guessed and never a traceback.
    """
    problems: list[str] = []
    position: Position | None = None
    observed: dt.datetime | None = None
    try:
        position = _stored_position(row["lat"], row["lon"])
    except InputError as error:
        problems.append(
            format_text(translate("Log", "position left out ({error})"), error=error_text(error))
        )
    try:
        observed = _stored_time(row["observed"])
    except InputError as error:
        problems.append(
            format_text(translate("Log", "time left out ({error})"), error=error_text(error))
        )
    if not problems:
        return position, observed, ""
    return position, observed, _damage_note(problems)


def _damage_note(problems: Sequence[str]) -> str:
    """``[damaged in the compass log: …]``, said in the language installed (never stored)."""
    return format_text(
        translate("Log", "[damaged in the compass log: {problems}]"), problems="; ".join(problems)
    )


# --- the compass error book's rows ---------------------------------------------------------

_CHECK_SOURCE_SET: frozenset[str] = frozenset(CHECK_SOURCES)


def _stored_degrees(value: object, name: str) -> float:
    """A check's heading or deviation column: a finite number; InputError naming the column."""
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise InputError(name, _DEGREES_EXPECTED, value=short_repr(value))
    number = float(value)
    if not math.isfinite(number):
        raise InputError(
            name,
            QT_TRANSLATE_NOOP("InputError", "{value} is not a number"),
            value=short_repr(value),
        )
    return number


def _stored_flag(value: object, name: str) -> bool:
    """An INTEGER 0/1 column (automatic, excluded); InputError naming it for anything else."""
    if isinstance(value, int) and not isinstance(value, bool) and value in (0, 1):
        return bool(value)
    raise InputError(
        name,
        QT_TRANSLATE_NOOP("InputError", "expected 0 or 1, got {value}"),
        value=short_repr(value),
    )


def _stored_text(value: object, name: str) -> str:
    if not isinstance(value, str):
        raise InputError(
            name,
            QT_TRANSLATE_NOOP("InputError", "expected text, got {value}"),
            value=short_repr(value),
        )
    return value


def _stored_inputs(stored: object) -> dict[str, Any]:
    """A check's ``inputs`` column: a JSON object (NaN refused); InputError naming the column."""
    if not isinstance(stored, str | bytes):
        raise InputError("inputs", _JSON_EXPECTED, value=short_repr(stored))
    try:
        value = loads(stored)
    except InputError as error:
        raise error.with_field("inputs") from None
    if not isinstance(value, dict):
        raise InputError(
            "inputs",
            QT_TRANSLATE_NOOP("InputError", "expected a JSON object, got {value}"),
            value=short_repr(value),
        )
    return value


def _stored_forces(stored: object) -> tuple[float, ...]:
    """A check's ``forces`` column: a JSON list of positive readings; InputError naming the column."""
    if not isinstance(stored, str | bytes):
        raise InputError("forces", _JSON_EXPECTED, value=short_repr(stored))
    try:
        value = loads(stored)
    except InputError as error:
        raise error.with_field("forces") from None
    if not isinstance(value, list):
        raise InputError(
            "forces",
            QT_TRANSLATE_NOOP("InputError", "expected a list of readings, got {value}"),
            value=short_repr(value),
        )
    forces = []
    for item in value:
        if isinstance(item, bool) or not isinstance(item, int | float) or not item > 0:
            raise InputError("forces", _POSITIVE_READING, value=short_repr(item))
        forces.append(float(item))
    return tuple(forces)


def _stored_shore_force(stored: object) -> float | None:
    if stored is None:
        return None
    if isinstance(stored, bool) or not isinstance(stored, int | float):
        raise InputError(
            "shore_force",
            QT_TRANSLATE_NOOP("InputError", "expected a number, got {value}"),
            value=short_repr(stored),
        )
    if not (math.isfinite(stored) and stored > 0):
        raise InputError("shore_force", _POSITIVE_READING, value=short_repr(stored))
    return float(stored)


def _stored_check(row: sqlite3.Row | dict[str, Any]) -> tuple[CompassCheck, list[InputError]]:
    """A check of the book from its row, and what of it could not be read ([] if all could).

    Two kinds of column. What the check *is* — its compass, time, heading,
    deviation and source — cannot be left out or guessed: a check without its
    heading or deviation is no check, a wrong one would move B and C, and
    CompassCheck needs a time. Such a row raises InputError naming the column,
    and the book refuses that one check (:meth:`CompassLog.unreadable_checks`
    lists it; the row itself is kept untouched). What *accompanies* it — the
    position, the reduction's inputs, the deflector readings, the observer,
    the note — is left out when it cannot be read and said so in the note, as
    an observation's position and time are (migration 4): the check itself
    stays in the book and in use. A flag that cannot be read is taken the
    cautious way: not automatic, and excluded from the estimate until the
    officer includes it again.
    """
    compass_id = row["compass_id"]
    if isinstance(compass_id, bool) or not isinstance(compass_id, int):
        raise InputError(
            "compass_id",
            QT_TRANSLATE_NOOP("InputError", "expected a compass's id, got {value}"),
            value=short_repr(compass_id),
        )
    observed = _stored_time(row["observed"])
    if observed is None:
        raise InputError("observed", QT_TRANSLATE_NOOP("InputError", "is missing"))
    compass_deg = _stored_degrees(row["compass_deg"], "compass_deg")
    deviation_deg = _stored_degrees(row["deviation_deg"], "deviation_deg")
    source = row["source"]
    if not isinstance(source, str) or source not in _CHECK_SOURCE_SET:
        raise InputError(
            "source",
            QT_TRANSLATE_NOOP("InputError", "expected one of {sources}, got {value}"),
            sources=", ".join(CHECK_SOURCES),
            value=short_repr(source),
        )

    problems: list[InputError] = []
    told: list[str] = []

    def kept(read: Any, value: Any, default: Any, what: str) -> Any:
        try:
            return read(value)
        except InputError as error:
            problems.append(error)
            told.append(format_text(translate("Log", what), error=error_text(error)))
            return default

    position = kept(
        lambda _: _stored_position(row["lat"], row["lon"]),
        None,
        None,
        QT_TRANSLATE_NOOP("Log", "position left out ({error})"),
    )
    inputs = kept(
        _stored_inputs, row["inputs"], {}, QT_TRANSLATE_NOOP("Log", "inputs left out ({error})")
    )
    forces = kept(
        _stored_forces,
        row["forces"],
        (),
        QT_TRANSLATE_NOOP("Log", "deflector readings left out ({error})"),
    )
    shore = kept(
        _stored_shore_force,
        row["shore_force"],
        None,
        QT_TRANSLATE_NOOP("Log", "shore reading left out ({error})"),
    )
    observer = kept(
        lambda v: _stored_text(v, "observer"),
        row["observer"],
        "",
        QT_TRANSLATE_NOOP("Log", "observer left out ({error})"),
    )
    note = kept(
        lambda v: _stored_text(v, "note"),
        row["note"],
        "",
        QT_TRANSLATE_NOOP("Log", "note left out ({error})"),
    )
    automatic = kept(
        lambda v: _stored_flag(v, "automatic"),
        row["automatic"],
        False,
        QT_TRANSLATE_NOOP("Log", "taken as typed ({error})"),
    )
    excluded = kept(
        lambda v: _stored_flag(v, "excluded"),
        row["excluded"],
        True,
        QT_TRANSLATE_NOOP("Log", "excluded ({error})"),
    )
    if problems:
        note = f"{note} {_damage_note(told)}".strip()
    try:
        check = CompassCheck(
            compass_id,
            observed,
            compass_deg,
            deviation_deg,
            source,
            inputs,
            position,
            forces,
            shore,
            observer,
            automatic,
            excluded,
            note,
            row["id"],
        )
    except InputError as error:  # a heading of 400°, a deviation of 95°: refused, the column named
        column = {"compass heading": "compass_deg", "deviation": "deviation_deg"}
        raise error.with_field(column.get(error.field, error.field)) from None
    return check, problems


def _now() -> str:
    return dt.datetime.now().isoformat(timespec="seconds")


class CompassLog:
    """An open compass log. Use :meth:`open`; close it when done (or use ``with``)."""

    def __init__(
        self,
        connection: sqlite3.Connection,
        folder: Path,
        lock: LogLock | None,
        created: bool,
        recovery: RecoveryReport | None = None,
    ) -> None:
        self._db = connection
        self.folder = folder
        self._lock = lock
        self.created = created  # True if this open made the database file
        self.recovery = recovery  # what was done with a damaged log at this open, if anything
        # one backup or restore at a time: the one on its own thread, and the user's
        self._backing_up = threading.Lock()
        self._background: Future[BackupInfo] | None = None

    @property
    def path(self) -> Path:
        """The database file."""
        return self.folder / DATABASE_NAME

    # --- opening and closing ---------------------------------------------------

    @classmethod
    def open(cls, folder: Path | str, *, lock: bool = True) -> CompassLog:
        """Open (or create) the log in ``folder``, checked before anything is read from it.

        Refused with the reason: LogLockedError (another program has it),
        LogReadOnlyError (it cannot be written), ForeignDatabaseError (the file
        is someone else's SQLite database), SchemaTooNewError. A damaged log is
        renamed with its -wal and -shm (never deleted), a fresh log is started
        (marked set up: no demonstration over real data) and :attr:`recovery`
        says what was done.
        """
        folder = Path(folder)
        path = folder / DATABASE_NAME
        _check_writable(folder, path)
        created = not path.exists()
        held = LogLock(path) if lock else None
        if held:
            try:
                held.acquire()
            except PermissionError as error:
                raise LogReadOnlyError.at_open(path, _why_read_only(folder, path, error)) from None
        connection: sqlite3.Connection | None = None
        recovery = None
        try:
            try:
                connection = _connect(path)
            except _Damaged as damage:
                recovery = _set_aside(path, damage)
                if held:
                    held.relock()  # the old descriptor locks the renamed file
                try:
                    connection = _connect(path)
                except _Damaged as again:
                    raise again.as_error(path) from None
                created = True
            log = cls(connection, folder, held, created, recovery)
            if recovery is not None:
                log.mark_initialised()
        except BaseException:
            if connection is not None:
                connection.close()
            if held:
                held.release()
            raise
        return log

    def close(self) -> None:
        """Close the connection, then let go of the lock (in that order: see store/lock.py).

        A backup still running on its own thread is finished first: the lock
        is not let go while a copy is being read.
        """
        if self._background is not None:
            with suppress(Exception):  # its failure is told by its Future, not here
                self._background.result()
        try:
            self._db.close()
        finally:
            if self._lock:
                self._lock.release()
                self._lock = None

    def __enter__(self) -> CompassLog:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    @contextmanager
    def transaction(self) -> Iterator[sqlite3.Connection]:
        """All or nothing: the writes inside commit together or not at all.

        A failed COMMIT (a full disk) is rolled back too, so the log is left as
        before the transaction and the next one starts clean.
        """
        if self._db.in_transaction:
            yield self._db  # nested: the outer transaction decides
            return
        self._db.execute("BEGIN IMMEDIATE")
        try:
            yield self._db
            self._db.execute("COMMIT")
        except BaseException:
            self._rollback()
            raise

    def _rollback(self) -> None:
        """Undo the open transaction; after some failures SQLite has already done it."""
        if not self._db.in_transaction:
            return
        with suppress(sqlite3.Error):  # the failure that brought us here is the one to tell
            self._db.execute("ROLLBACK")

    def check(self) -> str:
        """'' if ``PRAGMA integrity_check`` finds the log sound, else its first findings."""
        rows = [str(r[0]) for r in self._db.execute("PRAGMA integrity_check(5)").fetchall()]
        return "" if rows == ["ok"] else "; ".join(rows)

    # --- backups -------------------------------------------------------------------

    def backup(self, *, now: dt.datetime | None = None) -> BackupInfo:
        """Copy the log into ``<folder>/backups/`` (checked), keeping the last ten.

        Call it between transactions (RuntimeError inside one). A copy that
        holds the same as the newest backup replaces it. LogError if the copy
        cannot be written or does not check out: the log itself is never
        touched, and the older backups stay. Waits for a backup running on
        its own thread (:meth:`backup_in_background`).
        """
        with self._backing_up:
            return write_backup(self._db, self.folder, now=now)

    def backup_in_background(self) -> Future[BackupInfo]:
        """The same backup, made on a thread of its own while the program goes on.

        It reads the log through a read-only connection of its own (WAL: it
        sees the log as it was when the copy began, and never holds up a
        write). The Future gives the BackupInfo, or the LogError or OSError
        that the backup met; :meth:`close` waits for it.
        """
        future: Future[BackupInfo] = Future()
        future.set_running_or_notify_cancel()

        def run() -> None:
            try:
                with self._backing_up:
                    source = open_backup(self.path)
                    try:
                        future.set_result(write_backup(source, self.folder))
                    finally:
                        source.close()
            except BaseException as error:  # told to whoever waits on the Future
                future.set_exception(error)

        self._background = future
        threading.Thread(target=run, name="compass-log backup", daemon=False).start()
        return future

    def backups(self) -> list[BackupInfo]:
        """The backups, newest first, each read with a read-only connection."""
        return list_backups(self.folder)

    def restore(self, backup: BackupInfo | Path) -> BackupInfo | None:
        """Put a backup's content into the log (the connection and the lock stay).

        The backup is checked first (LogDamagedError, nothing changed, if it
        is damaged or not a compass log). The log as it is now is backed up
        before it is replaced, so a restore can be undone: that backup is
        returned (None if the log held no vessel, nothing to keep).
        """
        path = backup.path if isinstance(backup, BackupInfo) else Path(backup)
        with self._backing_up:
            check_backup(path)
            safety = None
            (vessels,) = self._db.execute("SELECT count(*) FROM vessel").fetchone()
            if vessels:
                safety = write_backup(self._db, self.folder, prune=False, dedupe=False)
            restore_into(path, self._db)
            migrate(self._db)
            prune_backups(self.folder)
            return safety

    def _one(self, sql: str, args: Sequence[Any], what: Text) -> sqlite3.Row:
        cursor = self._db.execute(sql, args)
        cursor.row_factory = sqlite3.Row
        row = cursor.fetchone()
        if row is None:
            raise RecordNotFoundError(_NOT_IN_LOG, what=what)
        return row

    def _all(self, sql: str, args: Sequence[Any] = ()) -> list[sqlite3.Row]:
        cursor = self._db.execute(sql, args)
        cursor.row_factory = sqlite3.Row
        return cursor.fetchall()

    # --- vessels -----------------------------------------------------------------

    @staticmethod
    def _vessel(row: sqlite3.Row) -> Vessel:
        return Vessel(row["name"], row["imo"], row["call_sign"], bool(row["demo"]), row["id"])

    def vessels(self) -> list[Vessel]:
        return [
            self._vessel(r)
            for r in self._all("SELECT * FROM vessel ORDER BY demo, name COLLATE NOCASE, id")
        ]

    def vessel(self, vessel_id: int | None) -> Vessel:
        vessel_id = self._id(vessel_id, "vessel")
        return self._vessel(
            self._one(
                "SELECT * FROM vessel WHERE id = ?",
                (vessel_id,),
                Text(_RECORDS["vessel"], id=vessel_id),
            )
        )

    def add_vessel(self, vessel: Vessel) -> Vessel:
        cursor = self._db.execute(
            "INSERT INTO vessel (name, imo, call_sign, demo, created) VALUES (?, ?, ?, ?, ?)",
            (vessel.name.strip(), vessel.imo, vessel.call_sign.strip(), int(vessel.demo), _now()),
        )
        return replace(vessel, name=vessel.name.strip(), id=cursor.lastrowid)

    def update_vessel(self, vessel: Vessel) -> Vessel:
        self.vessel(self._id(vessel.id, "vessel"))
        self._db.execute(
            "UPDATE vessel SET name = ?, imo = ?, call_sign = ? WHERE id = ?",
            (vessel.name.strip(), vessel.imo, vessel.call_sign.strip(), vessel.id),
        )
        return self.vessel(vessel.id)

    def vessel_records(self, vessel_id: int | None) -> RecordCount:
        vessel_id = self._id(vessel_id, "vessel")
        (compasses,) = self._db.execute(
            "SELECT count(*) FROM compass WHERE vessel_id = ?", (vessel_id,)
        ).fetchone()
        totals = [self.compass_records(c.id) for c in self.compasses(vessel_id)]
        return RecordCount(
            compasses,
            sum(t.cards for t in totals),
            sum(t.surveys for t in totals),
            sum(t.observations for t in totals),
            sum(t.checks for t in totals),
        )

    def delete_vessel(self, vessel_id: int | None, *, with_records: bool = False) -> None:
        """Delete a vessel; with cards or surveys only if ``with_records`` confirms it."""
        vessel_id = self._id(vessel_id, "vessel")
        vessel = self.vessel(vessel_id)
        count = self.vessel_records(vessel_id)
        if count.has_records and not with_records:
            raise HasRecordsError(
                Text(QT_TRANSLATE_NOOP("InputError", "vessel {name}"), name=vessel.name), count
            )
        with self.transaction():
            self._db.execute("DELETE FROM vessel WHERE id = ?", (vessel_id,))

    # --- compasses -----------------------------------------------------------------

    @staticmethod
    def _compass(row: sqlite3.Row) -> Compass:
        return Compass(
            row["vessel_id"], row["position"], row["maker"], row["model"], row["serial"], row["id"]
        )

    def compasses(self, vessel_id: int | None) -> list[Compass]:
        vessel_id = self._id(vessel_id, "vessel")
        return [
            self._compass(r)
            for r in self._all(
                f"SELECT * FROM compass WHERE vessel_id = ? ORDER BY {_COMPASS_ORDER}", (vessel_id,)
            )
        ]

    def compass(self, compass_id: int | None) -> Compass:
        compass_id = self._id(compass_id, "compass")
        return self._compass(
            self._one(
                "SELECT * FROM compass WHERE id = ?",
                (compass_id,),
                Text(_RECORDS["compass"], id=compass_id),
            )
        )

    def add_compass(self, compass: Compass) -> Compass:
        self.vessel(self._id(compass.vessel_id, "vessel"))
        cursor = self._db.execute(
            "INSERT INTO compass (vessel_id, position, maker, model, serial, created) VALUES (?, ?, ?, ?, ?, ?)",
            (
                compass.vessel_id,
                compass.position,
                compass.maker.strip(),
                compass.model.strip(),
                compass.serial.strip(),
                _now(),
            ),
        )
        return self.compass(cursor.lastrowid)

    def update_compass(self, compass: Compass) -> Compass:
        self.compass(self._id(compass.id, "compass"))
        self._db.execute(
            "UPDATE compass SET position = ?, maker = ?, model = ?, serial = ? WHERE id = ?",
            (
                compass.position,
                compass.maker.strip(),
                compass.model.strip(),
                compass.serial.strip(),
                compass.id,
            ),
        )
        return self.compass(compass.id)

    def compass_records(self, compass_id: int | None) -> RecordCount:
        compass_id = self._id(compass_id, "compass")
        (cards,) = self._db.execute(
            "SELECT count(*) FROM card WHERE compass_id = ?", (compass_id,)
        ).fetchone()
        (surveys,) = self._db.execute(
            "SELECT count(*) FROM survey WHERE compass_id = ?", (compass_id,)
        ).fetchone()
        (observations,) = self._db.execute(
            "SELECT count(*) FROM observation JOIN survey ON survey.id = observation.survey_id WHERE survey.compass_id = ?",
            (compass_id,),
        ).fetchone()
        (checks,) = self._db.execute(
            "SELECT count(*) FROM compass_check WHERE compass_id = ?", (compass_id,)
        ).fetchone()
        return RecordCount(0, cards, surveys, observations, checks)

    def delete_compass(self, compass_id: int | None, *, with_records: bool = False) -> None:
        """Delete a compass; with cards or surveys only if ``with_records`` confirms it."""
        compass_id = self._id(compass_id, "compass")
        compass = self.compass(compass_id)
        count = self.compass_records(compass_id)
        if count.has_records and not with_records:
            raise HasRecordsError(compass.label, count)
        with self.transaction():
            self._db.execute("DELETE FROM compass WHERE id = ?", (compass_id,))

    # --- cards -------------------------------------------------------------------

    @staticmethod
    def _card(row: sqlite3.Row) -> Card:
        """The card of a row; one the log cannot read whole comes back marked damaged, never as a traceback."""
        try:
            return CompassLog._whole_card(row)
        except (ValueError, TypeError, KeyError, OverflowError, AttributeError) as error:
            try:
                issued = dt.date.fromisoformat(row["issued"])
            except (TypeError, ValueError):
                issued = dt.date(1900, 1, 1)
            return Card(
                compass_id=row["compass_id"],
                issued=issued,
                kind=row["kind"] if row["kind"] in CARD_KINDS else "imported",
                coefficients=ExactCoefficients(),
                notes=translate("Log", "(damaged in the compass log)"),
                previous_id=row["previous_id"],
                survey_id=row["survey_id"],
                id=row["id"],
                damage=format_text(
                    translate("Log", "a stored value cannot be read ({error})"),
                    error=error_text(error),
                ),
            )

    @staticmethod
    def _whole_card(row: sqlite3.Row) -> Card:
        update = json.loads(row["update_record"]) if row["update_record"] else None
        return Card(
            compass_id=row["compass_id"],
            issued=dt.date.fromisoformat(row["issued"]),
            kind=row["kind"],
            coefficients=ExactCoefficients(
                row["coef_a"], row["coef_b"], row["coef_c"], row["coef_d"], row["coef_e"]
            ),
            lam=row["lambda"],
            correctors=Correctors.from_dict(json.loads(row["correctors"])),
            observer=row["observer"],
            place=row["place"],
            valid_until=dt.date.fromisoformat(row["valid_until"]) if row["valid_until"] else None,
            notes=row["notes"],
            previous_id=row["previous_id"],
            survey_id=row["survey_id"],
            update=UpdateRecord.from_dict(update) if update else None,
            conditions=_stored_conditions(row["conditions"]),
            residual_tolerance_deg=_stored_tolerance(row["residual_tolerance_deg"]),
            id=row["id"],
            seal=tuple(json.loads(row["seal"])) if row["seal"] else (),
        )

    def cards(self, compass_id: int | None) -> list[Card]:
        """Every card of a compass, oldest first."""
        compass_id = self._id(compass_id, "compass")
        return [
            self._card(r)
            for r in self._all(
                "SELECT * FROM card WHERE compass_id = ? ORDER BY issued, id", (compass_id,)
            )
        ]

    def card(self, card_id: int | None) -> Card:
        card_id = self._id(card_id, "card")
        return self._card(
            self._one(
                "SELECT * FROM card WHERE id = ?", (card_id,), Text(_RECORDS["card"], id=card_id)
            )
        )

    def current_card(self, compass_id: int | None) -> Card | None:
        """The card in force: the newest by date of issue (then by entry)."""
        compass_id = self._id(compass_id, "compass")
        rows = self._all(
            "SELECT * FROM card WHERE compass_id = ? ORDER BY issued DESC, id DESC LIMIT 1",
            (compass_id,),
        )
        return self._card(rows[0]) if rows else None

    def outline(self) -> LogOutline:
        """Every vessel, compass and card as the navigator lists them: three SELECTs, nothing parsed.

        The cards come as :class:`CardRow` (id, date, kind, number), in the
        order and with the numbers :meth:`cards` and :meth:`issued_card` give
        them, without reading their coefficients, tables or records.
        """
        vessels = tuple(
            self._vessel(r)
            for r in self._all("SELECT * FROM vessel ORDER BY demo, name COLLATE NOCASE, id")
        )
        compasses = tuple(
            self._compass(r)
            for r in self._all(f"SELECT * FROM compass ORDER BY vessel_id, {_COMPASS_ORDER}")
        )
        rows = self._db.execute(
            "SELECT id, compass_id, issued, kind FROM card ORDER BY compass_id, issued, id"
        ).fetchall()
        cards: list[CardRow] = []
        compass_id, number = None, 0
        for card_id, card_compass, issued, kind in rows:
            number = number + 1 if card_compass == compass_id else 1
            compass_id = card_compass
            cards.append(
                CardRow(
                    card_id,
                    card_compass,
                    _issued(issued),
                    kind if kind in _KINDS else "imported",
                    number,
                )
            )
        return LogOutline(vessels, compasses, tuple(cards))

    def add_card(self, card: Card) -> Card:
        """Store a new card, checked and sealed with its tables; it supersedes the compass's current one, which stays."""
        self.compass(self._id(card.compass_id, "compass"))
        check_card(card, "the new card")
        conditions = json.dumps(card.conditions.as_dict(), ensure_ascii=False)
        # read back as it will be when the card is shown: what cannot be read is refused now,
        # with its reason, not found damaged later
        _stored_conditions(conditions)
        c = card.coefficients
        cursor = self._db.execute(
            """INSERT INTO card (compass_id, survey_id, previous_id, kind, issued, valid_until, observer, place,
                   coef_a, coef_b, coef_c, coef_d, coef_e, lambda, correctors, update_record, notes, created, seal,
                   conditions, residual_tolerance_deg)
               VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)""",
            (
                card.compass_id,
                card.survey_id,
                card.previous_id,
                card.kind,
                card.issued.isoformat(),
                card.valid_until.isoformat() if card.valid_until else None,
                card.observer,
                card.place,
                c.A,
                c.B,
                c.C,
                c.D,
                c.E,
                card.lam,
                json.dumps(card.correctors.as_dict()),
                json.dumps(card.update.as_dict()) if card.update else None,
                card.notes,
                _now(),
                json.dumps(card_seal(card.coefficients)),
                conditions,
                card.residual_tolerance_deg,
            ),
        )
        return self.card(cursor.lastrowid)

    def card_observations(self, card: Card) -> list[Observation]:
        """The swing the card was made from (for the plot), if any; InputError for an unreadable reading."""
        if card.survey_id is None:
            return []
        survey = self.survey(card.survey_id)
        return main_observations(self.observations(card.survey_id), survey.kind)

    def issued_card(self, card_id: int | None) -> IssuedCard:
        """The card with its vessel, compass, swing, number among its compass's cards and the one before.

        Not checked here (the workspace checks it before anything shows it).
        A swing that cannot be read (a reading stored as NaN) marks the card
        damaged rather than failing, so that the check tells it.
        """
        card_id = self._id(card_id, "card")
        card = self.card(card_id)
        compass = self.compass(card.compass_id)
        vessel = self.vessel(compass.vessel_id)
        cards = self.cards(compass.id)
        index = next(i for i, c in enumerate(cards) if c.id == card.id)
        previous = (index, cards[index - 1].issued.isoformat()) if index > 0 else None
        observations: tuple[Observation, ...] = ()
        try:
            observations = tuple(self.card_observations(card))
        except CompassError as error:
            if not card.damage:
                damage = format_text(
                    translate("Log", "the swing it was made from cannot be read ({error})"),
                    error=error_text(error),
                )
                card = replace(card, damage=damage)
        # the card in force is the newest by date of issue, then by entry: the last of cards()
        is_current = index == len(cards) - 1
        return IssuedCard(
            vessel, compass, card, observations, index + 1, previous, is_current=is_current
        )

    # --- surveys and observations ---------------------------------------------------

    @staticmethod
    def _survey(row: sqlite3.Row) -> Survey:
        return Survey(
            compass_id=row["compass_id"],
            kind=row["kind"],
            started=dt.datetime.fromisoformat(row["started"]),
            status=row["status"],
            place=row["place"],
            observer=row["observer"],
            state=json.loads(row["state"]),
            finished=dt.datetime.fromisoformat(row["finished"]) if row["finished"] else None,
            id=row["id"],
        )

    def surveys(self, compass_id: int | None) -> list[Survey]:
        compass_id = self._id(compass_id, "compass")
        return [
            self._survey(r)
            for r in self._all(
                "SELECT * FROM survey WHERE compass_id = ? ORDER BY started, id", (compass_id,)
            )
        ]

    def open_surveys(self, compass_id: int | None = None, kind: str | None = None) -> list[Survey]:
        """Surveys left open (to resume), newest first."""
        sql = "SELECT * FROM survey WHERE status = 'open'"
        args: list[Any] = []
        if compass_id is not None:
            sql += " AND compass_id = ?"
            args.append(compass_id)
        if kind is not None:
            sql += " AND kind = ?"
            args.append(kind)
        return [self._survey(r) for r in self._all(sql + " ORDER BY started DESC, id DESC", args)]

    def survey(self, survey_id: int | None) -> Survey:
        survey_id = self._id(survey_id, "survey")
        return self._survey(
            self._one(
                "SELECT * FROM survey WHERE id = ?",
                (survey_id,),
                Text(_RECORDS["survey"], id=survey_id),
            )
        )

    def add_survey(self, survey: Survey) -> Survey:
        self.compass(self._id(survey.compass_id, "compass"))
        cursor = self._db.execute(
            "INSERT INTO survey (compass_id, kind, status, started, finished, place, observer, state) VALUES (?, ?, ?, ?, ?, ?, ?, ?)",
            (
                survey.compass_id,
                survey.kind,
                survey.status,
                survey.started.isoformat(timespec="seconds"),
                survey.finished.isoformat(timespec="seconds") if survey.finished else None,
                survey.place,
                survey.observer,
                json.dumps(survey.state),
            ),
        )
        return self.survey(cursor.lastrowid)

    def save_survey_state(
        self,
        survey_id: int | None,
        state: dict[str, Any],
        *,
        place: str | None = None,
        observer: str | None = None,
    ) -> None:
        """Keep where the wizard is, so that it can resume after anything.

        One UPDATE (one commit) per call: it runs at every keystroke. A place
        or observer of None keeps what the survey has.
        """
        survey_id = self._id(survey_id, "survey")
        cursor = self._db.execute(
            "UPDATE survey SET state = ?, place = COALESCE(?, place), observer = COALESCE(?, observer) WHERE id = ?",
            (json.dumps(state), place, observer, survey_id),
        )
        if cursor.rowcount == 0:
            raise _not_found("survey", survey_id)

    def finish_survey(self, survey_id: int | None, status: str = "finished") -> None:
        survey_id = self._id(survey_id, "survey")
        if status not in ("finished", "abandoned"):
            raise ValueError(f"a survey ends finished or abandoned, not {status!r}")
        self.survey(survey_id)
        self._db.execute(
            "UPDATE survey SET status = ?, finished = ? WHERE id = ?", (status, _now(), survey_id)
        )

    @staticmethod
    def _observation(row: sqlite3.Row) -> LogObservation:
        position, observed, damage = _where_and_when(row)
        # LogObservation has no damage of its own (a Card has): the note, printed and shown
        # with the reading, is where the reader is told what was left out
        note = f"{row['note']} {damage}".strip() if damage else row["note"]
        return LogObservation(
            survey_id=row["survey_id"],
            phase=row["phase"],
            entered=dt.datetime.fromisoformat(row["entered"]),
            compass_deg=row["compass_deg"],
            deviation_deg=row["deviation_deg"],
            source=row["source"],
            inputs=json.loads(row["inputs"]),
            forces=tuple(json.loads(row["forces"])),
            note=note,
            withdrawn=bool(row["withdrawn"]),
            position=position,
            observed=observed,
            id=row["id"],
        )

    def observations(
        self, survey_id: int, *, include_withdrawn: bool = False
    ) -> list[LogObservation]:
        """A survey's observations in the order they were entered."""
        sql = "SELECT * FROM observation WHERE survey_id = ?"
        if not include_withdrawn:
            sql += " AND withdrawn = 0"
        return [self._observation(r) for r in self._all(sql + " ORDER BY id", (survey_id,))]

    def add_observation(self, observation: LogObservation) -> LogObservation:
        """Record an observation; it is on disk when this returns."""
        self.survey(self._id(observation.survey_id, "survey"))
        position, observed = observation.position, _utc_text(observation.observed)
        lat, lon = (position.lat_deg, position.lon_deg) if position is not None else (None, None)
        # read back as they will be read: what cannot be is refused now, with its reason,
        # not found damaged later (a time outside 1900–2100)
        _stored_position(lat, lon)
        _stored_time(observed)
        cursor = self._db.execute(
            """INSERT INTO observation (survey_id, phase, entered, compass_deg, deviation_deg, source, inputs, forces, note, withdrawn,
                   lat, lon, observed)
               VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)""",
            (
                observation.survey_id,
                observation.phase,
                observation.entered.isoformat(timespec="seconds"),
                observation.compass_deg,
                observation.deviation_deg,
                observation.source,
                json.dumps(observation.inputs),
                json.dumps(list(observation.forces)),
                observation.note,
                int(observation.withdrawn),
                lat,
                lon,
                observed,
            ),
        )
        return replace(observation, id=cursor.lastrowid)

    def withdraw_observation(self, observation_id: int) -> None:
        """Take an observation out of the computation; it stays in the log."""
        cursor = self._db.execute(
            "UPDATE observation SET withdrawn = 1 WHERE id = ?", (observation_id,)
        )
        if cursor.rowcount == 0:
            raise _not_found("observation", observation_id)

    # --- the compass error book --------------------------------------------------------

    def add_check(self, check: CompassCheck) -> CompassCheck:
        """Record a check of the compass error; it is on disk when this returns.

        One INSERT, committed by itself (autocommit, WAL, ``synchronous=FULL``),
        so a check typed survives a crash or a power cut the moment the call
        returns. Everything is read back first exactly as the book will read
        it: what it could not read is refused now with its reason (InputError,
        nothing written), never found damaged later.
        """
        compass_id = self._id(check.compass_id, "compass")
        self.compass(compass_id)
        if check.id is not None:
            raise InputError(
                "check",
                QT_TRANSLATE_NOOP("InputError", "is already in the compass log (check {id})"),
                id=check.id,
            )
        position = check.position
        lat, lon = (position.lat_deg, position.lon_deg) if position is not None else (None, None)
        try:
            inputs = json.dumps(check.inputs, ensure_ascii=False, allow_nan=False)
        except (TypeError, ValueError) as error:  # NaN, a set, an object: not JSON
            raise InputError(
                "inputs",
                QT_TRANSLATE_NOOP("InputError", "cannot be kept in the log ({error})"),
                error=str(error),
            ) from None
        try:
            forces = json.dumps([float(f) for f in check.forces], allow_nan=False)
        except (TypeError, ValueError):
            raise InputError(
                "forces",
                QT_TRANSLATE_NOOP("InputError", "{value} are not readings"),
                value=short_repr(check.forces),
            ) from None
        row: dict[str, Any] = {
            "id": None,
            "compass_id": compass_id,
            "observed": _utc_text(check.observed),
            "compass_deg": check.compass_deg,
            "deviation_deg": check.deviation_deg,
            "source": check.source,
            "inputs": inputs,
            "lat": lat,
            "lon": lon,
            "forces": forces,
            "shore_force": check.shore_force,
            "observer": check.observer,
            "automatic": int(check.automatic),
            "excluded": int(check.excluded),
            "note": check.note,
        }
        _, problems = _stored_check(row)  # raises for what the check itself cannot be
        if problems:
            raise problems[0]
        cursor = self._db.execute(
            """INSERT INTO compass_check (compass_id, observed, compass_deg, deviation_deg, source, inputs,
                   lat, lon, forces, shore_force, observer, automatic, excluded, note, entered)
               VALUES (:compass_id, :observed, :compass_deg, :deviation_deg, :source, :inputs,
                   :lat, :lon, :forces, :shore_force, :observer, :automatic, :excluded, :note, :entered)""",
            {**row, "entered": _utc_text(dt.datetime.now(dt.UTC).replace(microsecond=0))},
        )
        return replace(check, compass_id=compass_id, id=cursor.lastrowid)

    def _check_rows(self, compass_id: int | None, since: dt.datetime | None) -> list[sqlite3.Row]:
        compass_id = self._id(compass_id, "compass")
        self.compass(compass_id)
        sql = "SELECT * FROM compass_check WHERE compass_id = ?"
        args: list[Any] = [compass_id]
        if since is not None:
            if since.tzinfo is None:
                raise ValueError("since must carry its zone (UTC)")
            # the index narrows by text; a second's slack because "…:30.5Z" sorts before "…:30Z"
            # (the exact comparison is made on the times read)
            sql += " AND observed >= ?"
            args.append(_utc_text(since - dt.timedelta(seconds=1)) or "")
        return self._all(sql, args)

    def checks(
        self, compass_id: int | None, since: dt.datetime | None = None
    ) -> list[CompassCheck]:
        """The compass's checks (observed at or after ``since``, if given), newest first.

        Excluded checks are in it (marked): the book keeps everything. A check
        whose own values cannot be read is left out here and listed by
        :meth:`unreadable_checks`; one whose position, inputs or readings
        cannot be read is here without them, its note saying so.
        """
        found: list[CompassCheck] = []
        for row in self._check_rows(compass_id, since):
            try:
                check, _ = _stored_check(row)
            except InputError:
                continue
            if since is None or check.observed >= since:
                found.append(check)
        found.sort(key=lambda c: (c.observed, c.id or 0), reverse=True)
        return found

    def unreadable_checks(self, compass_id: int | None) -> list[tuple[int, str]]:
        """The checks of the compass that cannot be read as checks: (id, why), by id.

        They stay in the log untouched (a backup, or a later program, may read
        them); the book says how many it could not show.
        """
        problems: list[tuple[int, str]] = []
        for row in self._check_rows(compass_id, None):
            try:
                _stored_check(row)
            except InputError as error:
                problems.append((int(row["id"]), str(error)))
        return sorted(problems)

    def compass_check(self, check_id: int | None) -> CompassCheck:
        """One check; RecordNotFoundError if absent, InputError naming the column if unreadable."""
        check_id = self._id(check_id, "check")
        row = self._one(
            "SELECT * FROM compass_check WHERE id = ?",
            (check_id,),
            Text(_RECORDS["check"], id=check_id),
        )
        try:
            check, _ = _stored_check(row)
        except InputError as error:
            raise InputError(
                f"check {check_id}",
                QT_TRANSLATE_NOOP("InputError", "cannot be read in the compass log ({error})"),
                error=error,
            ) from None
        return check

    def set_check_excluded(self, check_id: int | None, excluded: bool) -> CompassCheck:
        """Leave a check out of the estimate (or take it in again); it stays in the book.

        One UPDATE, committed when this returns.
        """
        check = self.compass_check(check_id)
        self._db.execute(
            "UPDATE compass_check SET excluded = ? WHERE id = ?", (int(excluded), check.id)
        )
        return replace(check, excluded=bool(excluded))

    # --- import and export ------------------------------------------------------------

    def survey_record(self, survey_id: int | None) -> SurveyRecord:
        """The survey with its vessel, compass and every observation, withdrawn ones marked so.

        The report lists the withdrawn readings (marked) and the export keeps
        them: nothing entered is lost; the computations leave them out.
        """
        survey_id = self._id(survey_id, "survey")
        survey = self.survey(survey_id)
        compass = self.compass(survey.compass_id)
        vessel = self.vessel(compass.vessel_id)
        return SurveyRecord(
            vessel, compass, survey, tuple(self.observations(survey_id, include_withdrawn=True))
        )

    def _find(self, vessel: Vessel, compass: Compass) -> tuple[Vessel | None, Compass | None]:
        """The vessel (by IMO number, else by name) and compass (by serial, else position) of a document, if known."""
        found = None
        for known in self.vessels():
            if known.demo:
                continue
            if (vessel.imo and known.imo == vessel.imo) or (
                not vessel.imo and known.name.casefold() == vessel.name.casefold()
            ):
                found = known
                break
        if found is None:
            return None, None
        for known_compass in self.compasses(found.id):
            same_serial = compass.serial and known_compass.serial == compass.serial
            same_place = not compass.serial and known_compass.position == compass.position
            if same_serial or same_place:
                return found, known_compass
        return found, None

    def _find_or_add(self, vessel: Vessel, compass: Compass) -> tuple[Vessel, Compass]:
        found, found_compass = self._find(vessel, compass)
        if found is None:
            found = self.add_vessel(vessel)
        if found_compass is None:
            found_compass = self.add_compass(replace(compass, vessel_id=found.id))
        return found, found_compass

    def already_imported(self, document: IssuedCard | SurveyRecord) -> Card | Survey | None:
        """The card (same date, kind, coefficients and λ) or survey (same kind, start and readings) already in the log."""
        _, compass = self._find(document.vessel, document.compass)
        if compass is None:
            return None
        if isinstance(document, IssuedCard):
            new = document.card
            for card in self.cards(compass.id):
                same = (card.issued, card.kind) == (new.issued, new.kind) and _close(
                    card.lam, new.lam
                )
                # the export writes degrees at full precision: equal to rounding, not to the bit
                difference = card.coefficients.as_array() - new.coefficients.as_array()
                if same and float(abs(difference).max()) < 1e-12:
                    return card
            return None
        for survey in self.surveys(compass.id):
            if (survey.kind, survey.started) == (document.survey.kind, document.survey.started):
                logged = self.observations(survey.key, include_withdrawn=True)
                if len(logged) == len(document.log):
                    return survey
        return None

    def import_card(self, document: IssuedCard) -> Card:
        """Add an imported card (and its vessel and compass if new) in one transaction.

        The swing it was made from — or the old card's table it was converted
        from — is kept as its observations, so the views show it beside the curve.
        """
        with self.transaction():
            vessel, compass = self._find_or_add(document.vessel, document.compass)
            survey_id = None
            points = document.observations or document.table
            source = "imported" if document.observations else "old table"
            if points:
                started = dt.datetime.combine(document.card.issued, dt.time(12, 0))
                survey = self.add_survey(
                    Survey(
                        compass.id,
                        "full",
                        started,
                        "finished",
                        document.card.place,
                        document.card.observer,
                        finished=started,
                    )
                )
                survey_id = survey.id
                for o in points:
                    self.add_observation(
                        LogObservation(
                            survey_id,
                            "residual",
                            started,
                            o.compass_deg,
                            o.deviation_deg,
                            source,
                            forces=(o.force,) if o.force else (),
                        )
                    )
            previous = self.current_card(compass.id)
            return self.add_card(
                replace(
                    document.card,
                    compass_id=compass.id,
                    survey_id=survey_id,
                    previous_id=previous.id if previous else None,
                )
            )

    def import_survey(self, document: SurveyRecord) -> Survey:
        """Add an imported survey with every observation, in one transaction."""
        with self.transaction():
            _, compass = self._find_or_add(document.vessel, document.compass)
            survey = self.add_survey(replace(document.survey, compass_id=compass.id))
            for o in document.log:
                self.add_observation(replace(o, survey_id=survey.id))
            return survey

    # --- settings ------------------------------------------------------------------------

    @property
    def is_new(self) -> bool:
        """True until :meth:`mark_initialised` has been committed (the demonstration is seeded then).

        A crash during the first start leaves the log new, so the next start
        seeds it again rather than leaving it without the demonstration.
        """
        return not self.setting(LOG_INITIALISED)

    def mark_initialised(self) -> None:
        self.set_setting(LOG_INITIALISED, 1)

    def setting(self, setting: Setting[T]) -> T:
        row = self._db.execute("SELECT value FROM setting WHERE key = ?", (setting.key,)).fetchone()
        return setting.decode(row[0] if row else None)

    def set_setting(self, setting: Setting[T], value: T) -> None:
        checked = setting.check(value)
        self._db.execute(
            "INSERT INTO setting (key, value) VALUES (?, ?) ON CONFLICT(key) DO UPDATE SET value = excluded.value",
            (setting.key, json.dumps(checked)),
        )

    # --- helpers -------------------------------------------------------------------------

    @staticmethod
    def _id(value: int | None, what: str) -> int:
        if value is None:
            raise RecordNotFoundError(_UNSTORED[what])
        return value


# --- opening, checked ---------------------------------------------------------------------


class _Damaged(Exception):
    """The log at hand is damaged; ``connection`` (if any) is still open on it."""

    def __init__(self, reason: str | Text, connection: sqlite3.Connection | None) -> None:
        super().__init__(str(reason))
        self.reason = reason
        self.connection = connection

    def as_error(self, path: Path) -> LogDamagedError:
        if self.connection is not None:
            self.connection.close()
        return LogDamagedError(
            QT_TRANSLATE_NOOP("InputError", "the compass log {path} is damaged ({reason})"),
            path=path,
            reason=self.reason,
            code="SQLITE_CORRUPT",
            action="read",
        )


def _sqlite_words(error: BaseException) -> str:
    """SQLite's own words for a failure (the translated error keeps them as its cause)."""
    return str(error.__cause__ or error) if isinstance(error, LogError) else str(error)


_READ_ONLY_DISK = QT_TRANSLATE_NOOP("InputError", "it is on a read-only disk or file system")


def _why_read_only(folder: Path, path: Path, error: BaseException | None = None) -> str | Text:
    """Why the log cannot be written, in words (SQLite's own, if nothing else explains it)."""
    try:
        if os.statvfs(folder).f_flag & os.ST_RDONLY:
            return Text(_READ_ONLY_DISK)
    except (AttributeError, OSError):
        pass
    if not os.access(folder, os.W_OK):
        return Text(
            QT_TRANSLATE_NOOP(
                "InputError",
                "its folder {folder} does not let this user create files, "
                "and the log needs its -wal and -shm journal files beside it",
            ),
            folder=folder,
        )
    if path.exists() and not os.access(path, os.W_OK):
        return Text(QT_TRANSLATE_NOOP("InputError", "the file does not let this user write to it"))
    if error is not None:
        return _sqlite_words(error)
    return Text(QT_TRANSLATE_NOOP("InputError", "it cannot be written"))


def _check_writable(folder: Path, path: Path) -> None:
    """Refuse a log that cannot be written before anything is opened, with the reason."""
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        if error.errno == errno.EROFS:
            raise LogReadOnlyError.at_open(path, Text(_READ_ONLY_DISK)) from None
        if error.errno in (errno.EACCES, errno.EPERM):
            why = Text(
                QT_TRANSLATE_NOOP("InputError", "its folder {folder} cannot be created ({why})"),
                folder=folder,
                why=error.strerror,
            )
            raise LogReadOnlyError.at_open(path, why) from None
        raise
    if os.name != "posix":
        return
    writable = os.access(folder, os.W_OK) and (not path.exists() or os.access(path, os.W_OK))
    with suppress(OSError):
        writable = writable and not os.statvfs(folder).f_flag & os.ST_RDONLY
    if not writable:
        raise LogReadOnlyError.at_open(path, _why_read_only(folder, path))


def _connect(path: Path) -> sqlite3.Connection:
    """Connect, set the log up, prove it can be written and is sound; _Damaged if it is not."""
    problem = wal_problem(path)
    if problem:
        raise _Damaged(problem, None)  # before SQLite would ignore the journal
    connection = sqlite3.connect(
        path, isolation_level=None, check_same_thread=True, timeout=10.0, factory=LogConnection
    )
    try:
        _check_ours(connection, path)  # before anything is written to someone else's file
        try:
            connection.execute("PRAGMA foreign_keys = ON")
            connection.execute("PRAGMA journal_mode = WAL")
            connection.execute("PRAGMA synchronous = FULL")
            # a write lock: proves the log and its journal files can be written
            connection.execute("BEGIN IMMEDIATE")
            connection.execute("ROLLBACK")
        except sqlite3.Error as error:
            if is_damage(error):
                raise
            if error_code(error) in ("SQLITE_READONLY", "SQLITE_CANTOPEN", "SQLITE_PERM"):
                raise LogReadOnlyError.at_open(
                    path, _why_read_only(path.parent, path, error)
                ) from error
            raise
        problem = quick_check(connection)
        if problem:
            raise _Damaged(problem, connection)
        migrate(connection)
    except _Damaged:
        raise
    except sqlite3.Error as error:
        if is_damage(error):
            raise _Damaged(_sqlite_words(error), connection) from error
        connection.close()
        raise
    except BaseException:
        connection.close()
        raise
    return connection


def _check_ours(connection: sqlite3.Connection, path: Path) -> None:
    """ForeignDatabaseError if the file is someone else's SQLite database (tables, no schema version).

    Refused rather than set aside: it is not damaged, and it is not ours to move.
    """
    tables = [
        row[0]
        for row in connection.execute(
            "SELECT name FROM sqlite_master WHERE type = 'table' AND name NOT LIKE 'sqlite_%'"
        )
    ]
    (version,) = connection.execute("PRAGMA user_version").fetchone()
    if version == 0 and tables:
        raise ForeignDatabaseError(
            QT_TRANSLATE_NOOP(
                "InputError",
                "the file {path} is an SQLite database but not a compass log (it has the "
                "tables {tables}); move it out of {folder} or start with --data-dir on another "
                "folder",
            ),
            path=path,
            reason=Text(QT_TRANSLATE_NOOP("InputError", "the file is another program's database")),
            code="",
            action="read",
            tables=", ".join(sorted(tables)[:5]),
            folder=path.parent,
        )


def _set_aside(path: Path, damage: _Damaged) -> RecoveryReport:
    """Rename the damaged files (SQLite still has them open), then close SQLite's connection.

    Renaming first means that SQLite, closing, finds no journal under the old
    name to delete: the set-aside journal stays whole.
    """
    try:
        try:
            return set_aside(path, damage.reason)
        finally:
            if damage.connection is not None:
                damage.connection.close()
    except OSError as error:
        raise LogDamagedError(
            QT_TRANSLATE_NOOP(
                "InputError",
                "the compass log {path} is damaged ({reason}) and could not be set aside "
                "({why}); move it and its -wal and -shm out of {folder}, then start again",
            ),
            path=path,
            reason=damage.reason,
            code="SQLITE_CORRUPT",
            action="read",
            why=error.strerror,
            folder=path.parent,
        ) from None
