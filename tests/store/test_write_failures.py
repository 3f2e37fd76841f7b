"""Write failures reach the user as words, leave the log sound, and a read-only log is refused at start.

The full disk and the read-only disk are real where the machine allows it: a
small tmpfs, filled, and a tmpfs remounted read-only (root can mount; as root,
permission bits do not stop writes, so a chmod test runs only as another
user). The same faults are also injected through the log's connection.
"""

from __future__ import annotations

import datetime as dt
import errno
import os
import sqlite3
import subprocess
import sys
from collections.abc import Callable, Iterator
from pathlib import Path

import pytest

from compass_gui.core.records import Vessel
from compass_gui.store import (
    CompassLog,
    LogDamagedError,
    LogReadError,
    LogReadOnlyError,
    LogRefusedError,
    LogWriteError,
    StoreError,
)
from compass_gui.store.backups import backup_folder
from compass_gui.store.faults import inject_fault
from compass_gui.store.log import DATABASE_NAME
from compass_gui.survey.demo import seed_demo

TODAY = dt.date(2026, 12, 13)


@pytest.fixture
def log(tmp_path: Path) -> Iterator[CompassLog]:
    with CompassLog.open(tmp_path / "data") as opened:
        seed_demo(opened, TODAY)
        yield opened


@pytest.fixture
def tmpfs(tmp_path: Path) -> Iterator[Callable[[str], Path]]:
    """mount(size) → a fresh tmpfs folder; every one is unmounted afterwards."""
    mounted: list[Path] = []

    def mount(size: str) -> Path:
        where = tmp_path / f"tmpfs-{len(mounted)}"
        where.mkdir()
        try:
            done = subprocess.run(
                ["mount", "-t", "tmpfs", "-o", f"size={size},mode=0755", "tmpfs", str(where)],
                capture_output=True,
                text=True,
                timeout=30,
                check=False,
            )
        except (OSError, subprocess.TimeoutExpired) as error:
            pytest.skip(f"cannot run mount here ({error})")
        if done.returncode != 0:
            pytest.skip(f"mount is not permitted here ({done.stderr.strip() or done.returncode})")
        mounted.append(where)
        return where

    yield mount
    for where in reversed(mounted):
        done = subprocess.run(["umount", str(where)], capture_output=True, check=False)
        if done.returncode != 0:
            subprocess.run(["umount", "-l", str(where)], capture_output=True, check=False)


def _remount_read_only(where: Path) -> None:
    subprocess.run(["mount", "-o", "remount,ro", str(where)], check=True, capture_output=True)


def _fill(folder: Path) -> Path:
    """Fill the file system of ``folder`` to the last byte; the filler file to delete later."""
    filler = folder / "filler.bin"
    with open(filler, "wb", buffering=0) as out:
        for chunk in (65536, 4096, 512, 1):
            try:
                while True:
                    out.write(b"\0" * chunk)
            except OSError as error:
                assert error.errno == errno.ENOSPC
    return filler


# --- injected through the connection ----------------------------------------------------------


def test_an_injected_full_disk_is_told_in_words_and_the_same_write_succeeds_after(
    log: CompassLog,
) -> None:
    before = log.vessels()
    with (
        inject_fault("database or disk is full", on="write") as fault,
        pytest.raises(StoreError) as failed,
    ):
        log.add_vessel(Vessel("Saved later"))
    assert fault.raised == 1
    error = failed.value
    assert isinstance(error, LogWriteError) and isinstance(error, sqlite3.OperationalError)
    assert error.reason == "the disk is full"
    assert "disk is full" in str(error) and str(log.path) in str(error)
    assert "nothing of this change was saved" in str(error)
    assert log.vessels() == before and log.check() == ""
    log.add_vessel(Vessel("Saved later"))  # the space is back: the same write goes through
    assert "Saved later" in [v.name for v in log.vessels()]


def test_a_failed_commit_is_rolled_back_and_the_log_carries_on(log: CompassLog) -> None:
    before = log.vessels()
    with (
        inject_fault("database or disk is full", on="commit"),
        pytest.raises(LogWriteError),
        log.transaction(),
    ):
        log.add_vessel(Vessel("First of two"))
        log.add_vessel(Vessel("Second of two"))
    assert not log._db.in_transaction  # rolled back, not left hanging
    assert log.vessels() == before and log.check() == ""
    with log.transaction():
        log.add_vessel(Vessel("After the failure"))
    assert "After the failure" in [v.name for v in log.vessels()]


@pytest.mark.parametrize(
    ("message", "on", "kind", "words"),
    [
        ("database or disk is full", "write", LogWriteError, "the disk is full"),
        ("attempt to write a readonly database", "write", LogReadOnlyError, "is read-only"),
        ("disk I/O error", "write", LogWriteError, "the disk could not be written"),
        ("disk I/O error", "read", LogReadError, "the disk could not be read"),
        ("database is locked", "write", LogWriteError, "another program is using"),
        ("database disk image is malformed", "read", LogDamagedError, "is damaged"),
        ("file is not a database", "read", LogDamagedError, "not a compass log"),
    ],
)
def test_each_failure_is_told_in_plain_words_with_the_file(
    log: CompassLog, message: str, on: str, kind: type[Exception], words: str
) -> None:
    error = sqlite3.DatabaseError if "database" in message and on == "read" else None
    with (
        inject_fault(message, on=on, error=error or sqlite3.OperationalError),
        pytest.raises(kind) as failed,
    ):
        if on == "read":
            log.vessels()
        else:
            log.add_vessel(Vessel("Not saved"))
    assert words in str(failed.value) and str(log.path) in str(failed.value)
    assert isinstance(failed.value, StoreError)
    assert (error or sqlite3.OperationalError) in type(failed.value).__mro__


def test_a_broken_rule_is_refused_in_words_and_is_still_an_integrity_error(
    log: CompassLog,
) -> None:
    with pytest.raises(sqlite3.IntegrityError) as failed:
        log._db.execute("INSERT INTO compass (vessel_id, position, created) VALUES (999, 'x', '')")
    assert isinstance(failed.value, LogRefusedError)
    assert "breaks a rule of the log" in str(failed.value)


# --- a real full disk ---------------------------------------------------------------------------


def test_a_real_full_disk_is_told_and_the_log_stays_sound(tmpfs: Callable[[str], Path]) -> None:
    folder = tmpfs("600k")
    big = Vessel("A long name " * 20_000)  # 240 kB: more than any journal space left over
    with CompassLog.open(folder) as log:
        seed_demo(log, TODAY)
        log.backup()
        filler = _fill(folder)
        with pytest.raises(LogWriteError, match="disk is full") as failed:
            log.add_vessel(big)
        assert failed.value.reason == "the disk is full" and str(log.path) in str(failed.value)
        with pytest.raises(LogWriteError, match="disk is full"):
            log.backup()
        assert len(log.backups()) == 1  # the older backup stays; no half copy left behind
        assert not [p for p in backup_folder(folder).iterdir() if p.name.startswith(".")]
        assert log.check() == ""
        filler.unlink()
        log.add_vessel(big)  # the space is back: the same write goes through
        assert log.check() == ""
    with CompassLog.open(folder) as again:
        assert again.recovery is None and big.name.strip() in [v.name for v in again.vessels()]


# --- read-only --------------------------------------------------------------------------------------


def test_a_log_on_a_read_only_file_system_is_refused_at_start_with_the_reason(
    tmpfs: Callable[[str], Path],
) -> None:
    folder = tmpfs("4m")
    with CompassLog.open(folder) as log:
        seed_demo(log, TODAY)
        log.mark_initialised()
    _remount_read_only(folder)
    with pytest.raises(LogReadOnlyError) as refused:
        CompassLog.open(folder)
    message = str(refused.value)
    assert f"the compass log {folder / DATABASE_NAME} is read-only" in message
    assert "read-only disk or file system" in message and "--data-dir" in message
    # the application says the same, in one line, without a traceback, and exits non-zero
    done = subprocess.run(
        [sys.executable, "-m", "compass_gui.app", "--check", "--data-dir", str(folder)],
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
        env={**os.environ, "QT_QPA_PLATFORM": "offscreen"},
    )
    assert done.returncode != 0
    assert "is read-only (it is on a read-only disk or file system)" in done.stderr
    assert "Traceback" not in done.stderr, done.stderr


def test_a_new_log_on_a_read_only_file_system_is_refused_too(
    tmpfs: Callable[[str], Path],
) -> None:
    folder = tmpfs("1m")
    _remount_read_only(folder)
    with pytest.raises(LogReadOnlyError, match="read-only disk"):
        CompassLog.open(folder / "compass-data")
    with pytest.raises(LogReadOnlyError, match="read-only disk"):
        CompassLog.open(folder)


@pytest.mark.skipif(
    not hasattr(os, "geteuid") or os.geteuid() == 0,
    reason="as root, permission bits do not stop writes (the tmpfs tests cover root)",
)
def test_a_log_without_write_permission_is_refused_with_the_reason(tmp_path: Path) -> None:
    CompassLog.open(tmp_path).close()
    db = tmp_path / DATABASE_NAME
    db.chmod(0o444)
    try:
        with pytest.raises(LogReadOnlyError, match="does not let this user write to it"):
            CompassLog.open(tmp_path)
    finally:
        db.chmod(0o644)
    tmp_path.chmod(0o555)
    try:
        with pytest.raises(LogReadOnlyError, match="does not let this user create files"):
            CompassLog.open(tmp_path)
    finally:
        tmp_path.chmod(0o755)
    CompassLog.open(tmp_path).close()
