"""Backups taken in the same second keep their order, even when one was replaced."""

from __future__ import annotations

import datetime as dt
from pathlib import Path

from compass_gui.core.records import Vessel
from compass_gui.store import CompassLog

NOW = dt.datetime(2026, 12, 14, 0, 30, 0, tzinfo=dt.UTC)


def test_the_newest_backup_of_a_second_is_listed_first(tmp_path: Path) -> None:
    with CompassLog.open(tmp_path) as log:
        log.add_vessel(Vessel("One"))
        log.backup(now=NOW)
        log.backup(now=NOW)  # the same content: replaces the first, leaving its name free
        log.add_vessel(Vessel("Two"))
        newest = log.backup(now=NOW)
        listed = log.backups()
        assert listed[0].path == newest.path and listed[0].vessels == 2
        assert [b.vessels for b in listed] == [2, 1]
