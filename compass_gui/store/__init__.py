"""The compass log: an embedded SQLite database of vessels, compasses, cards and surveys."""

from sqlite3 import Error as StoreError

from compass_gui.store.lock import LogLockedError
from compass_gui.store.log import CompassLog, HasRecordsError, RecordNotFoundError

__all__ = ["CompassLog", "HasRecordsError", "LogLockedError", "RecordNotFoundError", "StoreError"]
