"""A damaged compass log is found at start and set aside, never deleted.

The damage shows as SQLite's "file is not a database" or "database disk image
is malformed", as a ``PRAGMA quick_check`` that is not "ok", or as a journal
(``-wal``) whose header is not a journal's: SQLite would silently ignore such
a journal and the readings in it would be lost without a word. The file and
its ``-wal`` and ``-shm`` are renamed with the date and time, and the program
starts on a fresh log; :class:`RecoveryReport` says what happened.
"""

from __future__ import annotations

import datetime as dt
import os
import sqlite3
import struct
from dataclasses import dataclass
from pathlib import Path

from compass_gui.core.i18n import QT_TRANSLATE_NOOP, format_text, translate
from compass_gui.store.messages import Text

__all__ = ["RecoveryReport", "damaged_name", "quick_check", "set_aside", "wal_problem"]

_SIDE_FILES = ("-wal", "-shm")
_WAL_MAGIC = (0x377F0682, 0x377F0683)
_WAL_VERSION = 3007000


@dataclass(frozen=True)
class RecoveryReport:
    """What was done with a damaged log: why, and where its files went."""

    original: Path  # the log's path, where the fresh log now is
    reason: str | Text  # in words, e.g. "database disk image is malformed" (SQLite's) or ours
    set_aside: tuple[Path, ...]  # the damaged database first, then its -wal and -shm
    when: dt.datetime

    @property
    def damaged(self) -> Path:
        """The damaged database file, renamed."""
        return self.set_aside[0]

    def describe(self) -> str:
        """What happened, in the language installed."""
        extra = [p.name for p in self.set_aside[1:]]
        values = {
            "original": self.original,
            "reason": self.reason.translated() if isinstance(self.reason, Text) else self.reason,
            "damaged": self.damaged.name,
            "folder": self.damaged.parent,
        }
        if not extra:
            return format_text(
                translate(
                    "Recovery",
                    "The compass log {original} was damaged ({reason}). It was set aside as "
                    "{damaged} in {folder}, nothing was deleted, and a new, empty compass log "
                    "was started.",
                ),
                **values,
            )
        journals = (
            format_text(
                translate("Recovery", "{first} and {second}"), first=extra[0], second=extra[1]
            )
            if len(extra) == 2
            else extra[0]
        )
        return format_text(
            translate(
                "Recovery",
                "The compass log {original} was damaged ({reason}). It was set aside as "
                "{damaged} (with {journals}) in {folder}, nothing was deleted, and a new, empty "
                "compass log was started.",
            ),
            journals=journals,
            **values,
        )


def wal_problem(database: Path) -> str | Text:
    """Why the log's ``-wal`` journal cannot be read ('' if it can, or there is none).

    Called before SQLite opens the log: SQLite treats a journal with a bad
    header as empty, and the changes in it would be lost without a word.
    """
    wal = database.with_name(database.name + "-wal")
    try:
        with open(wal, "rb") as journal:
            header = journal.read(32)
    except FileNotFoundError:
        return ""
    except OSError as error:
        return Text(
            QT_TRANSLATE_NOOP("InputError", "its journal {name} cannot be read ({why})"),
            name=wal.name,
            why=error.strerror,
        )
    if len(header) < 32:
        return ""  # cut short while being started: nothing was committed in it
    magic, version = struct.unpack(">II", header[:8])
    if magic not in _WAL_MAGIC or version != _WAL_VERSION:
        return Text(
            QT_TRANSLATE_NOOP("InputError", "its journal {name} is not an SQLite journal"),
            name=wal.name,
        )
    expected = struct.unpack(">II", header[24:32])
    if _wal_checksum(header[:24], big_endian=magic & 1 == 1) != expected:
        return Text(QT_TRANSLATE_NOOP("InputError", "its journal {name} is damaged"), name=wal.name)
    return ""


def _wal_checksum(data: bytes, *, big_endian: bool) -> tuple[int, int]:
    """SQLite's WAL checksum (walChecksumBytes) over ``data``."""
    words = struct.unpack((">" if big_endian else "<") + f"{len(data) // 4}I", data)
    s0 = s1 = 0
    for i in range(0, len(words), 2):
        s0 = (s0 + words[i] + s1) & 0xFFFFFFFF
        s1 = (s1 + words[i + 1] + s0) & 0xFFFFFFFF
    return s0, s1


def quick_check(connection: sqlite3.Connection) -> str:
    """'' if ``PRAGMA quick_check`` finds the database sound, else its first findings."""
    rows = [str(row[0]) for row in connection.execute("PRAGMA quick_check(5)").fetchall()]
    return "" if rows == ["ok"] else "; ".join(rows)


def damaged_name(database: Path, when: dt.datetime) -> Path:
    """``compass-log.damaged-20261213-231500.sqlite3`` beside ``database``, not yet taken."""
    stem, suffix = database.stem, database.suffix
    stamp = when.strftime("%Y%m%d-%H%M%S")
    for n in range(1, 1000):
        name = f"{stem}.damaged-{stamp}{'' if n == 1 else f'-{n}'}{suffix}"
        candidate = database.with_name(name)
        if not any(
            candidate.with_name(candidate.name + side).exists() for side in ("", *_SIDE_FILES)
        ):
            return candidate
    raise FileExistsError(f"too many damaged logs set aside at {stamp} in {database.parent}")


def set_aside(
    database: Path, reason: str | Text, when: dt.datetime | None = None
) -> RecoveryReport:
    """Rename the damaged log and its -wal and -shm (never delete them); say so in a report.

    OSError if a file cannot be renamed; files already renamed stay renamed.
    """
    when = when or dt.datetime.now()
    target = damaged_name(database, when)
    moved = []
    for side in ("", *_SIDE_FILES):
        source = database.with_name(database.name + side)
        if source.exists():
            destination = target.with_name(target.name + side)
            os.rename(source, destination)
            moved.append(destination)
    _sync_folder(database.parent)
    return RecoveryReport(database, reason, tuple(moved), when)


def _sync_folder(folder: Path) -> None:
    """Make the renames durable (POSIX; Windows has no directory handles to sync)."""
    if os.name != "posix":
        return
    try:
        fd = os.open(folder, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)
