"""Rolling backups of the compass log, made with SQLite's online backup API.

``<data dir>/backups/compass-log-20261213-231500Z.sqlite3`` (UTC, so that a
ship's clock moved across time zones cannot reorder them): written under a
temporary name, checked with ``quick_check``, then moved into place; only then
are the oldest pruned, so that the last ten good ones are always kept. A copy
identical to the one before replaces it rather than pushing an older state
out. Backups are plain rollback-journal databases, readable with a read-only
connection. The live log is only ever read through SQLite connections: opening
and closing a descriptor of it with ``open()`` would drop SQLite's locks.
"""

from __future__ import annotations

import datetime as dt
import errno
import os
import re
import sqlite3
from dataclasses import dataclass
from pathlib import Path
from urllib.parse import quote

from compass_gui.core.i18n import QT_TRANSLATE_NOOP, translate
from compass_gui.store.faults import (
    LogConnection,
    LogDamagedError,
    LogError,
    LogReadOnlyError,
    LogWriteError,
    error_code,
    is_damage,
)
from compass_gui.store.faults import translate as log_error
from compass_gui.store.messages import Text
from compass_gui.store.recovery import quick_check

__all__ = [
    "BACKUP_FOLDER",
    "KEEP_BACKUPS",
    "BackupInfo",
    "check_backup",
    "list_backups",
    "open_backup",
    "prune_backups",
    "read_backup",
    "restore_into",
    "write_backup",
]

BACKUP_FOLDER = "backups"
KEEP_BACKUPS = 10
_NAME = re.compile(r"^compass-log-(\d{8})-(\d{6})Z(?:-(\d+))?\.sqlite3$")
_PARTIAL = re.compile(r"^\.compass-log-\d{8}-\d{6}Z(?:-\d+)?\.sqlite3\.partial(-journal)?$")


@dataclass(frozen=True)
class BackupInfo:
    """One backup: when it was taken, how large it is and what it holds."""

    path: Path
    taken: dt.datetime  # aware, UTC
    size: int  # bytes
    cards: int | None = None  # None if it cannot be read
    vessels: int | None = None
    problem: str = ""  # why it cannot be read, in words of the language installed ('' if it can)

    @property
    def usable(self) -> bool:
        return not self.problem

    @property
    def taken_local(self) -> dt.datetime:
        """When it was taken, in this computer's time zone (naive, for showing)."""
        return self.taken.astimezone().replace(tzinfo=None)

    def describe(self) -> str:
        """``the backup of 2026-12-13 23:15:00 (3 cards)``, in the language installed."""
        when = self.taken_local.strftime("%Y-%m-%d %H:%M:%S")
        if self.cards is None:
            return translate("Backup", "the backup of {when}").format(when=when)
        cards = translate("Backup", "%n card(s)", None, self.cards)
        return translate("Backup", "the backup of {when} ({cards})").format(when=when, cards=cards)


def backup_folder(folder: Path) -> Path:
    return Path(folder) / BACKUP_FOLDER


def _order(path: Path) -> tuple[str, str, int] | None:
    match = _NAME.match(path.name)
    return (match[1], match[2], int(match[3] or 1)) if match else None


def _taken(path: Path) -> dt.datetime:
    day, time, _ = _order(path)  # type: ignore[misc]
    return dt.datetime.strptime(day + time, "%Y%m%d%H%M%S").replace(tzinfo=dt.UTC)


def _backup_files(folder: Path) -> list[Path]:
    """The backups in ``folder``'s backup folder, oldest first (only files named as ours)."""
    try:
        entries = list(backup_folder(folder).iterdir())
    except FileNotFoundError:
        return []
    return sorted((p for p in entries if _order(p) and p.is_file()), key=_order)  # type: ignore[arg-type]


def open_backup(path: Path) -> LogConnection:
    """A read-only connection to a backup (it never changes the file)."""
    uri = f"file:{quote(str(Path(path).resolve()))}?mode=ro"
    return sqlite3.connect(uri, uri=True, factory=LogConnection)


def read_backup(path: Path) -> BackupInfo:
    """What ``path`` holds, read with a read-only connection; ``problem`` if it cannot be read."""
    path = Path(path)
    size = path.stat().st_size
    try:
        connection = open_backup(path)
        try:
            (vessels,) = connection.execute("SELECT count(*) FROM vessel").fetchone()
            (cards,) = connection.execute("SELECT count(*) FROM card").fetchone()
        finally:
            connection.close()
    except sqlite3.Error as error:
        reason = error.reason_text if isinstance(error, LogError) else str(error)
        problem = Text(QT_TRANSLATE_NOOP("InputError", "cannot be read ({reason})"), reason=reason)
        return BackupInfo(path, _taken(path), size, problem=problem.translated())
    return BackupInfo(path, _taken(path), size, int(cards), int(vessels))


def list_backups(folder: Path) -> list[BackupInfo]:
    """The backups of the log in ``folder``, newest first."""
    return [read_backup(p) for p in reversed(_backup_files(folder))]


def _new_name(folder: Path, now: dt.datetime) -> Path:
    """A name that sorts after every backup taken in the same second.

    Never a freed lower number: a backup replaced by an identical newer one
    leaves a gap, and a name in it would sort the newest backup before older ones.
    """
    stamp = now.astimezone(dt.UTC).strftime("%Y%m%d-%H%M%S")
    base = backup_folder(folder)
    day, time = stamp.split("-")
    taken = [
        order[2]
        for order in map(_order, _backup_files(folder))
        if order and order[:2] == (day, time)
    ]
    n = max(taken, default=0) + 1
    return base / f"compass-log-{stamp}Z{'' if n == 1 else f'-{n}'}.sqlite3"


def write_backup(
    source: sqlite3.Connection,
    folder: Path,
    *,
    now: dt.datetime | None = None,
    prune: bool = True,
    dedupe: bool = True,
    keep: int = KEEP_BACKUPS,
) -> BackupInfo:
    """Copy the open log ``source`` into a new, checked backup; then prune the oldest.

    LogError (nothing left behind but the backups there were) if the copy
    cannot be written or does not check out.
    """
    if source.in_transaction:
        raise RuntimeError("a backup is made between transactions, not inside one")
    now = now or dt.datetime.now(dt.UTC)
    if now.tzinfo is None:
        now = now.astimezone()
    base = backup_folder(folder)
    try:
        base.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise _os_error(error, base) from error
    final = _new_name(folder, now)
    partial = final.with_name(f".{final.name}.partial")
    try:
        problem = _copy(source, partial)
        if problem:
            raise LogDamagedError(
                QT_TRANSLATE_NOOP(
                    "InputError",
                    "the backup {final} does not check out ({problem}); the older backups were kept",
                ),
                path=final,
                reason=Text(
                    QT_TRANSLATE_NOOP("InputError", "the copy does not check out ({problem})"),
                    problem=problem,
                ),
                code="SQLITE_CORRUPT",
                action="write",
                final=final,
                problem=problem,
            )
        _fsync(partial)
        os.replace(partial, final)
        _fsync(base)
    except OSError as error:
        raise _os_error(error, final) from error
    finally:
        for leftover in (partial, partial.with_name(partial.name + "-journal")):
            leftover.unlink(missing_ok=True)  # our own half-written copy, never a backup
    if dedupe:
        _drop_duplicate_of(final)
    if prune:
        prune_backups(folder, keep)
    return read_backup(final)


def _copy(source: sqlite3.Connection, partial: Path) -> str:
    """Copy ``source`` into the file ``partial``; '' if the copy checks out, else why not."""
    try:
        target = sqlite3.connect(partial, isolation_level=None, factory=LogConnection)
        try:
            # a temporary file, synced once before it is moved into place: no journal, no syncs
            target.execute("PRAGMA synchronous = OFF")
            target.execute("PRAGMA journal_mode = OFF")
            source.backup(target)
            target.execute("PRAGMA journal_mode = DELETE")  # a plain file: read-only opens work
            return quick_check(target)
        finally:
            target.close()
    except sqlite3.Error as error:
        if is_damage(error):  # reading the log itself failed
            raise log_error(error, getattr(source, "path", None), "read") from error
        reason = log_error(error, partial, "write").reason_text
        cls = LogReadOnlyError if "read-only" in str(reason) else LogWriteError
        raise cls(
            QT_TRANSLATE_NOOP(
                "InputError",
                "could not write a backup in {folder}: {reason}; the compass log itself is unchanged",
            ),
            path=partial,
            reason=reason,
            code=error_code(error),
            action="write",
            folder=partial.parent,
        ) from error


def _drop_duplicate_of(newest: Path) -> None:
    """If the backup before ``newest`` holds exactly the same, drop it: one state, one backup."""
    files = _backup_files(newest.parent.parent)
    if len(files) < 2 or files[-1] != newest:
        return
    previous = files[-2]
    try:
        if previous.stat().st_size != newest.stat().st_size:
            return
        if previous.read_bytes() == newest.read_bytes():
            previous.unlink()
    except OSError:
        return


def prune_backups(folder: Path, keep: int = KEEP_BACKUPS) -> list[Path]:
    """Delete all but the newest ``keep`` backups (only files named as backups); return them."""
    base = backup_folder(folder)
    files = _backup_files(folder)
    gone = files[: max(len(files) - keep, 0)]
    try:
        leftovers = [p for p in base.iterdir() if _PARTIAL.match(p.name)]
    except FileNotFoundError:
        leftovers = []
    for path in [*gone, *leftovers]:
        path.unlink(missing_ok=True)
    return gone


def check_backup(path: Path) -> None:
    """LogDamagedError saying why, if the backup ``path`` cannot be restored."""
    from compass_gui.store.schema import SCHEMA_VERSION

    path = Path(path)

    def refuse(why: str | Text) -> LogDamagedError:
        return LogDamagedError(
            QT_TRANSLATE_NOOP(
                "InputError",
                "the backup {path} cannot be restored: {why}; the compass log was not changed",
            ),
            path=path,
            reason=why,
            code="SQLITE_CORRUPT",
            action="read",
            why=why,
        )

    if not path.is_file():
        raise refuse(Text(QT_TRANSLATE_NOOP("InputError", "the file is not there any more")))
    try:
        source = open_backup(path)
        try:
            problem = quick_check(source)
            tables = {r[0] for r in source.execute("SELECT name FROM sqlite_master")}
            (version,) = source.execute("PRAGMA user_version").fetchone()
        finally:
            source.close()
    except sqlite3.Error as error:
        raise refuse(log_error(error, path, "read").reason_text) from error
    if problem:
        raise refuse(
            Text(QT_TRANSLATE_NOOP("InputError", "it is damaged ({problem})"), problem=problem)
        )
    if not {"vessel", "card"} <= tables:
        raise refuse(Text(QT_TRANSLATE_NOOP("InputError", "it is not a compass log")))
    if version > SCHEMA_VERSION:
        raise refuse(Text(QT_TRANSLATE_NOOP("InputError", "it was written by a newer compass-gui")))


def restore_into(path: Path, target: sqlite3.Connection) -> None:
    """Copy the backup ``path`` into the open log ``target`` (its connection and lock stay).

    Checked first (:func:`check_backup`). The copy is one transaction on the
    log: it is all there or not at all.
    """
    if target.in_transaction:
        raise RuntimeError("a backup is restored between transactions, not inside one")
    check_backup(path)
    source = open_backup(path)
    try:
        source.backup(target)
    except sqlite3.Error as error:
        raise log_error(error, getattr(target, "path", None), "write") from error
    finally:
        source.close()


def _fsync(path: Path) -> None:
    if os.name != "posix" and path.is_dir():
        return
    fd = os.open(path, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


def _os_error(error: OSError, path: Path) -> LogError:
    reasons = {
        errno.ENOSPC: QT_TRANSLATE_NOOP("InputError", "the disk is full"),
        errno.EROFS: QT_TRANSLATE_NOOP("InputError", "the disk is read-only"),
        errno.EACCES: QT_TRANSLATE_NOOP("InputError", "access was refused"),
    }
    known = reasons.get(error.errno or 0)
    reason: str | Text = Text(known) if known else (error.strerror or str(error))
    return LogWriteError(
        QT_TRANSLATE_NOOP(
            "InputError",
            "could not write the backup {path}: {reason}; the compass log itself is unchanged",
        ),
        path=path,
        reason=reason,
        code="",
        action="write",
    )
