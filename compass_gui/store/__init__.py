"""The compass log: an embedded SQLite database of vessels, compasses, cards and surveys.

``StoreError`` is what callers catch: every failure of the log is one. The
log's own errors (:class:`LogError` and its kinds) say in words what failed,
why and which file; they are sqlite3 errors too, so ``except StoreError``
catches them and SQLite's untranslated ones alike.
"""

from sqlite3 import Error as StoreError

from compass_gui.store.backups import BackupInfo
from compass_gui.store.faults import (
    ForeignDatabaseError,
    LogDamagedError,
    LogError,
    LogReadError,
    LogReadOnlyError,
    LogRefusedError,
    LogWriteError,
)
from compass_gui.store.lock import LogLockedError
from compass_gui.store.log import CompassLog, HasRecordsError, RecordNotFoundError
from compass_gui.store.recovery import RecoveryReport

__all__ = [
    "BackupInfo",
    "CompassLog",
    "ForeignDatabaseError",
    "HasRecordsError",
    "LogDamagedError",
    "LogError",
    "LogLockedError",
    "LogReadError",
    "LogReadOnlyError",
    "LogRefusedError",
    "LogWriteError",
    "RecordNotFoundError",
    "RecoveryReport",
    "StoreError",
]
