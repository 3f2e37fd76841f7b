"""The compass log's failures in plain words, in one place, and a way for tests to cause them.

The log connects with ``factory=LogConnection``. Its statements, scripts,
commits and row fetches turn any ``sqlite3.Error`` into a :class:`LogError`
that says what failed, why, and which file. Each LogError is also an instance
of the sqlite3 class it replaces (:class:`LogWriteError` is an
``sqlite3.OperationalError``), so ``except StoreError`` — ``sqlite3.Error`` —
keeps catching every failure of the store.

Tests inject faults with :func:`inject_fault`: the next matching statement
raises the given SQLite error before it runs, and the error goes through the
same translation as a real one.
"""

from __future__ import annotations

import re
import sqlite3
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any, ClassVar
from urllib.parse import unquote, urlsplit

from compass_gui.core.i18n import QT_TRANSLATE_NOOP
from compass_gui.store.messages import Text, Translatable

__all__ = [
    "Fault",
    "ForeignDatabaseError",
    "LogConnection",
    "LogDamagedError",
    "LogError",
    "LogReadError",
    "LogReadOnlyError",
    "LogRefusedError",
    "LogWriteError",
    "inject_fault",
    "translate",
]


class LogError(Translatable, sqlite3.Error):
    """A failure of the compass log, told in words; ``reason`` is the why alone.

    ``message`` is a template marked ``QT_TRANSLATE_NOOP("InputError", ...)``
    with its ``values``; ``reason`` is English text (``reason_text`` the same,
    translatable where it is shown: a :class:`Text`, or SQLite's own words).
    """

    def __init__(
        self,
        message: str,
        *,
        path: Path | None,
        reason: str | Text,
        code: str = "",
        action: str = "",
        **values: object,
    ) -> None:
        # {path} and {reason} in the template are the path and the reason
        super().__init__(self._words(message, {"path": path, "reason": reason, **values}))
        self.path = path
        self.reason = str(reason)  # e.g. "the disk is full"
        self.reason_text: str | Text = reason
        self.code = code  # SQLite's name for it, e.g. "SQLITE_FULL"
        self.action = action  # "write" or "read"
        self.sqlite_errorname = code


class LogWriteError(LogError, sqlite3.OperationalError):
    """Saving to the log failed (disk full, disk error, another program…); nothing of it was saved."""


class LogReadError(LogError, sqlite3.OperationalError):
    """Reading the log failed (disk error, another program…)."""


class LogReadOnlyError(LogWriteError):
    """The log cannot be written: a read-only file, folder, disk or file system."""

    @classmethod
    def at_open(cls, path: Path, why: str | Text) -> LogReadOnlyError:
        return cls(
            QT_TRANSLATE_NOOP(
                "InputError",
                "the compass log {path} is read-only ({why}); make it writable or start with "
                "--data-dir on another folder",
            ),
            path=path,
            reason=Text(_READ_ONLY),
            code="SQLITE_READONLY",
            action="write",
            why=why,
        )


class LogDamagedError(LogError, sqlite3.DatabaseError):
    """The log's file is damaged or is not a database at all."""


class LogRefusedError(LogError, sqlite3.IntegrityError):
    """The change would break one of the log's rules (a constraint)."""


class ForeignDatabaseError(LogError, sqlite3.DatabaseError):
    """The file is an SQLite database, but someone else's: refused, left as it is."""


_READ_ONLY = QT_TRANSLATE_NOOP("InputError", "the compass log is read-only")
_BUSY = QT_TRANSLATE_NOOP("InputError", "another program is using the compass log")
_CLOSE_IT = QT_TRANSLATE_NOOP("InputError", "close it and try again")
_REFUSED = QT_TRANSLATE_NOOP("InputError", "the operating system refused access")
_PERMISSIONS = QT_TRANSLATE_NOOP("InputError", "check the file's permissions")

# SQLite's primary result code → the reason in words and what the user can do (templates
# marked for translation in the context "InputError"). The disk error has a reason for
# writing and one for reading.
_REASONS: dict[str, tuple[str, str]] = {
    "SQLITE_FULL": (
        QT_TRANSLATE_NOOP("InputError", "the disk is full"),
        QT_TRANSLATE_NOOP("InputError", "free some space and try again"),
    ),
    "SQLITE_READONLY": (
        _READ_ONLY,
        QT_TRANSLATE_NOOP(
            "InputError", "make it writable, or start with --data-dir on another folder"
        ),
    ),
    "SQLITE_IOERR": (
        QT_TRANSLATE_NOOP("InputError", "the disk could not be written"),
        QT_TRANSLATE_NOOP(
            "InputError", "check that the disk is still there and works, then try again"
        ),
    ),
    "SQLITE_BUSY": (_BUSY, _CLOSE_IT),
    "SQLITE_LOCKED": (_BUSY, _CLOSE_IT),
    "SQLITE_CORRUPT": (
        QT_TRANSLATE_NOOP("InputError", "the compass log is damaged"),
        QT_TRANSLATE_NOOP(
            "InputError",
            "restart compass-gui: it sets the damaged log aside and offers the latest backup",
        ),
    ),
    "SQLITE_NOTADB": (
        QT_TRANSLATE_NOOP("InputError", "the file is not a compass log (not an SQLite database)"),
        QT_TRANSLATE_NOOP(
            "InputError",
            "restart compass-gui: it sets the file aside and offers the latest backup",
        ),
    ),
    "SQLITE_CANTOPEN": (
        QT_TRANSLATE_NOOP("InputError", "the file could not be opened"),
        QT_TRANSLATE_NOOP("InputError", "check that its folder exists and can be written"),
    ),
    "SQLITE_PERM": (_REFUSED, _PERMISSIONS),
    "SQLITE_AUTH": (_REFUSED, _PERMISSIONS),
    "SQLITE_NOMEM": (
        QT_TRANSLATE_NOOP("InputError", "the computer ran out of memory"),
        QT_TRANSLATE_NOOP("InputError", "close other programs and try again"),
    ),
    "SQLITE_TOOBIG": (
        QT_TRANSLATE_NOOP("InputError", "the record is too large"),
        QT_TRANSLATE_NOOP("InputError", "shorten it"),
    ),
    "SQLITE_NOLFS": (QT_TRANSLATE_NOOP("InputError", "the file is too large for this system"), ""),
    "SQLITE_MISUSE": (QT_TRANSLATE_NOOP("InputError", "the compass log is closed"), ""),
}
_READ_FAILED = {"SQLITE_IOERR": QT_TRANSLATE_NOOP("InputError", "the disk could not be read")}

# what failed: (action, whether the log's path is known) → the words
_WHAT = {
    ("write", True): QT_TRANSLATE_NOOP("InputError", "could not save to the compass log {path}"),
    ("write", False): QT_TRANSLATE_NOOP("InputError", "could not save to the compass log"),
    ("read", True): QT_TRANSLATE_NOOP("InputError", "could not read the compass log {path}"),
    ("read", False): QT_TRANSLATE_NOOP("InputError", "could not read the compass log"),
}
# the whole message: (action, with advice) → the template
_MESSAGE = {
    ("write", True): QT_TRANSLATE_NOOP(
        "InputError", "{what}: {reason}; nothing of this change was saved — {advice}"
    ),
    ("write", False): QT_TRANSLATE_NOOP(
        "InputError", "{what}: {reason}; nothing of this change was saved"
    ),
    ("read", True): QT_TRANSLATE_NOOP("InputError", "{what}: {reason} — {advice}"),
    ("read", False): "{what}: {reason}",
}

# Errors raised without a code (made in Python, or injected by a test): known by their text.
_BY_MESSAGE: tuple[tuple[str, str], ...] = (
    ("database or disk is full", "SQLITE_FULL"),
    ("readonly database", "SQLITE_READONLY"),
    ("disk i/o error", "SQLITE_IOERR"),
    ("database is locked", "SQLITE_BUSY"),
    ("database table is locked", "SQLITE_LOCKED"),
    ("malformed", "SQLITE_CORRUPT"),
    ("file is not a database", "SQLITE_NOTADB"),
    ("unable to open database file", "SQLITE_CANTOPEN"),
    ("closed database", "SQLITE_MISUSE"),
    ("constraint failed", "SQLITE_CONSTRAINT"),
    ("out of memory", "SQLITE_NOMEM"),
)

_DAMAGE = ("SQLITE_CORRUPT", "SQLITE_NOTADB")


def error_code(error: BaseException) -> str:
    """SQLite's primary code name for ``error`` ("SQLITE_FULL"), from the error or its text."""
    if isinstance(error, LogError):
        return error.code
    name = getattr(error, "sqlite_errorname", None) or ""
    if name:
        for primary in (*_REASONS, "SQLITE_CONSTRAINT"):
            if name == primary or name.startswith(primary + "_"):
                return primary
        return str(name)
    text = str(error).lower()
    return next((code for words, code in _BY_MESSAGE if words in text), "")


def is_damage(error: BaseException) -> bool:
    """True if ``error`` says the file is damaged or is not a database."""
    return isinstance(error, LogDamagedError) or error_code(error) in _DAMAGE


def translate(error: sqlite3.Error, path: Path | None, action: str = "write") -> LogError:
    """``error`` as a :class:`LogError` saying what failed and why, naming ``path``."""
    if isinstance(error, LogError):
        return error
    code = error_code(error)
    writing = "write" if action == "write" else "read"
    what = Text(_WHAT[writing, bool(path)], path=path) if path else Text(_WHAT[writing, False])
    if code == "SQLITE_CONSTRAINT" or isinstance(error, sqlite3.IntegrityError):
        broken = Text(
            QT_TRANSLATE_NOOP("InputError", "the change breaks a rule of the log ({error})"),
            error=str(error),
        )
        return LogRefusedError(
            _MESSAGE["write", False],
            path=path,
            reason=broken,
            code=code or "SQLITE_CONSTRAINT",
            action=action,
            what=what,
        )
    words, advice = _REASONS.get(code, ("", ""))
    if writing == "read":
        words = _READ_FAILED.get(code, words)
    reason: str | Text = Text(words) if words else str(error)  # SQLite's own words if unknown
    values: dict[str, object] = {"what": what}
    if advice:
        values["advice"] = Text(advice)
    message = _MESSAGE[writing, bool(advice)]
    cls: type[LogError]
    if code in _DAMAGE:
        cls = LogDamagedError
    elif code == "SQLITE_READONLY":
        cls = LogReadOnlyError
    elif isinstance(error, sqlite3.OperationalError) or type(error) in (
        sqlite3.Error,
        sqlite3.DatabaseError,
    ):
        cls = LogWriteError if action == "write" else LogReadError
    else:
        cls = _mixed(type(error))
    translated = cls(message, path=path, reason=reason, code=code, action=action, **values)
    translated.sqlite_errorcode = getattr(error, "sqlite_errorcode", None)  # type: ignore[assignment]  # None for errors made in Python
    return translated


_MIXED: dict[type[sqlite3.Error], type[LogError]] = {}


def _mixed(base: type[sqlite3.Error]) -> type[LogError]:
    """A LogError that is also a ``base`` (ProgrammingError…), so nobody's except changes meaning."""
    if base not in _MIXED:
        _MIXED[base] = type(f"Log{base.__name__}", (LogError, base), {})
    return _MIXED[base]


# --- the connection -------------------------------------------------------------------------------

_WRITES = {"INSERT", "UPDATE", "DELETE", "REPLACE", "CREATE", "DROP", "ALTER", "VACUUM"}
_COMMITS = {"COMMIT", "END"}
_READS = {"SELECT", "WITH", "EXPLAIN", "VALUES"}


def _kind(sql: str) -> str:
    """ "write", "commit", "begin", "read" or "other" for a statement (by its first word)."""
    text = re.sub(r"^(\s|--[^\n]*\n|/\*.*?\*/)*", "", sql, flags=re.S)
    verb = text.split(None, 1)[0].upper() if text else ""
    if verb in _WRITES:
        return "write"
    if verb in _COMMITS:
        return "commit"
    if verb == "BEGIN":
        return "begin"
    if verb in _READS or (verb == "PRAGMA" and "=" not in text):
        return "read"
    if verb == "PRAGMA":
        return "write"
    return "other"


@dataclass
class Fault:
    """An error the next ``times`` matching statements raise instead of running."""

    message: str = "database or disk is full"
    on: str = "write"  # "write" (INSERT, UPDATE…), "commit", "begin", "read" or "any"
    times: int = 1
    error: type[sqlite3.Error] = sqlite3.OperationalError
    raised: int = 0

    def matches(self, kind: str) -> bool:
        return self.times > 0 and (self.on == "any" or self.on == kind)


class LogConnection(sqlite3.Connection):
    """An SQLite connection whose failures are :class:`LogError` naming the log's file."""

    faults: ClassVar[list[Fault]] = []  # see inject_fault

    def __init__(self, database: Any, *args: Any, **kwargs: Any) -> None:
        super().__init__(database, *args, **kwargs)
        text = str(database)
        self.path = Path(unquote(urlsplit(text).path)) if text.startswith("file:") else Path(text)

    def _fault(self, kind: str) -> None:
        for fault in LogConnection.faults:
            if fault.matches(kind):
                fault.times -= 1
                fault.raised += 1
                raise fault.error(fault.message)

    def cursor(self, factory: Any = None) -> sqlite3.Cursor:  # type: ignore[override]  # the stubs overload on the factory's type
        return super().cursor(factory or LogCursor)

    def execute(self, sql: str, parameters: Any = (), /) -> sqlite3.Cursor:
        return self.cursor().execute(sql, parameters)

    def executemany(self, sql: str, parameters: Any, /) -> sqlite3.Cursor:
        return self.cursor().executemany(sql, parameters)

    def executescript(self, script: str, /) -> sqlite3.Cursor:
        return self.cursor().executescript(script)

    def commit(self) -> None:
        try:
            self._fault("commit")
            super().commit()
        except sqlite3.Error as error:
            raise translate(error, self.path, "write") from error

    def rollback(self) -> None:
        try:
            super().rollback()
        except sqlite3.Error as error:
            raise translate(error, self.path, "write") from error


class LogCursor(sqlite3.Cursor):
    """A cursor of a :class:`LogConnection`: its failures are translated too."""

    @property
    def _path(self) -> Path | None:
        return getattr(self.connection, "path", None)

    def execute(self, sql: str, parameters: Any = (), /) -> LogCursor:
        kind = _kind(sql)
        try:
            if isinstance(self.connection, LogConnection):
                self.connection._fault(kind)
            super().execute(sql, parameters)
        except sqlite3.Error as error:
            raise translate(error, self._path, "read" if kind == "read" else "write") from error
        return self

    def executemany(self, sql: str, parameters: Any, /) -> LogCursor:
        kind = _kind(sql)
        try:
            if isinstance(self.connection, LogConnection):
                self.connection._fault(kind)
            super().executemany(sql, parameters)
        except sqlite3.Error as error:
            raise translate(error, self._path, "write") from error
        return self

    def executescript(self, script: str, /) -> LogCursor:
        try:
            if isinstance(self.connection, LogConnection):
                self.connection._fault(_kind(script))
                if re.search(r"\bCOMMIT\b", script, flags=re.I):
                    self.connection._fault("commit")
            super().executescript(script)
        except sqlite3.Error as error:
            raise translate(error, self._path, "write") from error
        return self

    def fetchone(self) -> Any:
        try:
            return super().fetchone()
        except sqlite3.Error as error:
            raise translate(error, self._path, "read") from error

    def fetchmany(self, size: int | None = None) -> list[Any]:
        try:
            return super().fetchmany(self.arraysize if size is None else size)
        except sqlite3.Error as error:
            raise translate(error, self._path, "read") from error

    def fetchall(self) -> list[Any]:
        try:
            return super().fetchall()
        except sqlite3.Error as error:
            raise translate(error, self._path, "read") from error

    def __next__(self) -> Any:
        try:
            return super().__next__()
        except sqlite3.Error as error:
            raise translate(error, self._path, "read") from error


@contextmanager
def inject_fault(
    message: str = "database or disk is full",
    *,
    on: str = "write",
    times: int = 1,
    error: type[sqlite3.Error] = sqlite3.OperationalError,
) -> Iterator[Fault]:
    """For tests: the next ``times`` statements of kind ``on`` (every connection) raise ``error``."""
    fault = Fault(message, on, times, error)
    LogConnection.faults.append(fault)
    try:
        yield fault
    finally:
        LogConnection.faults.remove(fault)
