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


class LogError(sqlite3.Error):
    """A failure of the compass log, told in words; ``reason`` is the why alone."""

    def __init__(
        self, message: str, *, path: Path | None, reason: str, code: str = "", action: str = ""
    ) -> None:
        super().__init__(message)
        self.path = path
        self.reason = reason  # e.g. "the disk is full"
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
    def at_open(cls, path: Path, why: str) -> LogReadOnlyError:
        return cls(
            f"the compass log {path} is read-only ({why}); make it writable or start with "
            "--data-dir on another folder",
            path=path,
            reason="the compass log is read-only",
            code="SQLITE_READONLY",
            action="write",
        )


class LogDamagedError(LogError, sqlite3.DatabaseError):
    """The log's file is damaged or is not a database at all."""


class LogRefusedError(LogError, sqlite3.IntegrityError):
    """The change would break one of the log's rules (a constraint)."""


class ForeignDatabaseError(LogError, sqlite3.DatabaseError):
    """The file is an SQLite database, but someone else's: refused, left as it is."""


# SQLite's primary result code → the reason in words and what the user can do.
_REASONS: dict[str, tuple[str, str]] = {
    "SQLITE_FULL": ("the disk is full", "free some space and try again"),
    "SQLITE_READONLY": (
        "the compass log is read-only",
        "make it writable, or start with --data-dir on another folder",
    ),
    "SQLITE_IOERR": (
        "the disk could not be {written}",
        "check that the disk is still there and works, then try again",
    ),
    "SQLITE_BUSY": ("another program is using the compass log", "close it and try again"),
    "SQLITE_LOCKED": ("another program is using the compass log", "close it and try again"),
    "SQLITE_CORRUPT": (
        "the compass log is damaged",
        "restart compass-gui: it sets the damaged log aside and offers the latest backup",
    ),
    "SQLITE_NOTADB": (
        "the file is not a compass log (not an SQLite database)",
        "restart compass-gui: it sets the file aside and offers the latest backup",
    ),
    "SQLITE_CANTOPEN": (
        "the file could not be opened",
        "check that its folder exists and can be written",
    ),
    "SQLITE_PERM": ("the operating system refused access", "check the file's permissions"),
    "SQLITE_AUTH": ("the operating system refused access", "check the file's permissions"),
    "SQLITE_NOMEM": ("the computer ran out of memory", "close other programs and try again"),
    "SQLITE_TOOBIG": ("the record is too large", "shorten it"),
    "SQLITE_NOLFS": ("the file is too large for this system", ""),
    "SQLITE_MISUSE": ("the compass log is closed", ""),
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
    where = f"the compass log {path}" if path else "the compass log"
    what = f"could not save to {where}" if action == "write" else f"could not read {where}"
    if code == "SQLITE_CONSTRAINT" or isinstance(error, sqlite3.IntegrityError):
        reason = f"the change breaks a rule of the log ({error})"
        return LogRefusedError(
            f"{what}: {reason}; nothing of this change was saved",
            path=path,
            reason=reason,
            code=code or "SQLITE_CONSTRAINT",
            action=action,
        )
    reason, advice = _REASONS.get(code, (str(error), ""))
    reason = reason.format(written="written" if action == "write" else "read")
    tail = "; nothing of this change was saved" if action == "write" else ""
    message = f"{what}: {reason}{tail}" + (f" — {advice}" if advice else "")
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
    translated = cls(message, path=path, reason=reason, code=code, action=action)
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
