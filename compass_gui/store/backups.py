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

from compass_gui.store.faults import (
    LogConnection,
    LogDamagedError,
    LogError,
    LogReadOnlyError,
    LogWriteError,
    error_code,
    is_damage,
    translate,
)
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
    problem: str = ""  # why it cannot be read, in words ('' if it can)

    @property
    def usable(self) -> bool:
        return not self.problem

    @property
    def taken_local(self) -> dt.datetime:
        """When it was taken, in this computer's time zone (naive, for showing)."""
        return self.taken.astimezone().replace(tzinfo=None)

    def describe(self) -> str:
        when = self.taken_local.strftime("%Y-%m-%d %H:%M:%S")
        if self.cards is None:
            return f"the backup of {when}"
        cards = f"{self.cards} card{'' if self.cards == 1 else 's'}"
        return f"the backup of {when} ({cards})"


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
        reason = error.reason if isinstance(error, LogError) else str(error)
        return BackupInfo(path, _taken(path), size, problem=f"cannot be read ({reason})")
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
                f"the backup {final} does not check out ({problem}); the older backups were kept",
                path=final,
                reason=f"the copy does not check out ({problem})",
                code="SQLITE_CORRUPT",
                action="write",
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
            raise translate(error, getattr(source, "path", None), "read") from error
        reason = translate(error, partial, "write").reason
        cls = LogReadOnlyError if "read-only" in reason else LogWriteError
        raise cls(
            f"could not write a backup in {partial.parent}: {reason}; "
            "the compass log itself is unchanged",
            path=partial,
            reason=reason,
            code=error_code(error),
            action="write",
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

    def refuse(why: str) -> LogDamagedError:
        return LogDamagedError(
            f"the backup {path} cannot be restored: {why}; the compass log was not changed",
            path=path,
            reason=why,
            code="SQLITE_CORRUPT",
            action="read",
        )

    if not path.is_file():
        raise refuse("the file is not there any more")
    try:
        source = open_backup(path)
        try:
            problem = quick_check(source)
            tables = {r[0] for r in source.execute("SELECT name FROM sqlite_master")}
            (version,) = source.execute("PRAGMA user_version").fetchone()
        finally:
            source.close()
    except sqlite3.Error as error:
        raise refuse(translate(error, path, "read").reason) from error
    if problem:
        raise refuse(f"it is damaged ({problem})")
    if not {"vessel", "card"} <= tables:
        raise refuse("it is not a compass log")
    if version > SCHEMA_VERSION:
        raise refuse("it was written by a newer compass-gui")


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
        raise translate(error, getattr(target, "path", None), "write") from error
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
        errno.ENOSPC: "the disk is full",
        errno.EROFS: "the disk is read-only",
        errno.EACCES: "access was refused",
    }
    reason = reasons.get(error.errno or 0, error.strerror or str(error))
    return LogWriteError(
        f"could not write the backup {path}: {reason}; the compass log itself is unchanged",
        path=path,
        reason=reason,
        code="",
        action="write",
    )
