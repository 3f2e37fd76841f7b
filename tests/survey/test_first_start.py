"""A new log stays new until its demonstration vessel is committed."""

from __future__ import annotations

import sqlite3
from pathlib import Path

import pytest

from compass_gui.store import CompassLog, StoreError
from compass_gui.store.faults import inject_fault
from compass_gui.store.log import DATABASE_NAME
from compass_gui.survey.demo import DEMO_NAME
from compass_gui.survey.workspace import open_workspace


def test_a_first_start_that_fails_while_seeding_leaves_a_log_that_gets_the_demo(
    tmp_path: Path,
) -> None:
    # the demonstration is written, then its commit fails (as a crash would lose it)
    with inject_fault("disk I/O error", on="commit", times=1) as fault:
        # let the schema's commits through; fail the one that would commit the demonstration
        fault.times = 0
        real = CompassLog.mark_initialised

        def fail_then(log: CompassLog) -> None:
            real(log)
            fault.times = 1

        CompassLog.mark_initialised = fail_then  # type: ignore[method-assign]
        try:
            with pytest.raises(StoreError):
                open_workspace(tmp_path)
        finally:
            CompassLog.mark_initialised = real  # type: ignore[method-assign]
        assert fault.raised == 1
    raw = sqlite3.connect(tmp_path / DATABASE_NAME)
    assert raw.execute("SELECT count(*) FROM vessel").fetchone() == (0,)  # rolled back whole
    raw.close()
    workspace = open_workspace(tmp_path)
    try:
        vessels = workspace.log.vessels()
        assert [v.name for v in vessels] == [DEMO_NAME]
        assert not workspace.log.is_new
    finally:
        workspace.log.close()
    # and only once: the next start adds nothing
    again = open_workspace(tmp_path)
    try:
        assert len(again.log.vessels()) == 1
    finally:
        again.log.close()
