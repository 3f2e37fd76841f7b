"""A damaged log is set aside (never deleted) and a fresh one started; backups roll; one program per log."""

from __future__ import annotations

import datetime as dt
import os
import sqlite3
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from compass_gui.core.records import Vessel
from compass_gui.core.settings import LOG_INITIALISED
from compass_gui.store import (
    CompassLog,
    ForeignDatabaseError,
    LogDamagedError,
    LogLockedError,
    StoreError,
)
from compass_gui.store.backups import KEEP_BACKUPS, backup_folder
from compass_gui.store.log import DATABASE_NAME
from compass_gui.survey.demo import seed_demo
from compass_gui.survey.workspace import open_workspace

TODAY = dt.date(2026, 12, 13)
T0 = dt.datetime(2026, 12, 13, 8, 0, tzinfo=dt.UTC)


def _cards(log: CompassLog) -> list[tuple[int, str]]:
    """Every card of the log as (compass, date): enough to tell two logs' contents apart."""
    return [
        (compass.id, card.issued.isoformat())
        for vessel in log.vessels()
        for compass in log.compasses(vessel.id)
        for card in log.cards(compass.id)
    ]


@pytest.fixture
def real_log(tmp_path: Path) -> tuple[Path, list[tuple[int, str]]]:
    """A closed log with the demonstration's cards and one backup of it."""
    folder = tmp_path / "data"
    with CompassLog.open(folder) as log:
        seed_demo(log, TODAY)
        log.mark_initialised()
        cards = _cards(log)
        log.backup(now=T0)
    assert len(cards) >= 3
    return folder, cards


def _files(folder: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in folder.iterdir() if p.is_file()}


def _damage_random(db: Path) -> None:
    db.write_bytes(os.urandom(64 * 1024))


def _damage_truncated(db: Path) -> None:
    data = db.read_bytes()
    db.write_bytes(data[: len(data) // 2])


def _damage_zero_page(db: Path) -> None:
    connection = sqlite3.connect(db)
    (page_size,) = connection.execute("PRAGMA page_size").fetchone()
    (page_count,) = connection.execute("PRAGMA page_count").fetchone()
    connection.close()
    page = page_count // 2  # a page in the middle (1-based numbers; never the header page)
    with open(db, "r+b") as file:
        file.seek((page - 1) * page_size)
        file.write(bytes(page_size))


def _damage_wal(db: Path) -> None:
    db.with_name(db.name + "-wal").write_bytes(os.urandom(40_000))


@pytest.mark.parametrize(
    "damage",
    [_damage_random, _damage_truncated, _damage_zero_page, _damage_wal],
    ids=["random-bytes", "truncated", "zeroed-page", "garbage-wal"],
)
def test_a_damaged_log_is_set_aside_a_fresh_one_opens_and_the_backup_brings_the_cards_back(
    real_log: tuple[Path, list[tuple[int, str]]], damage
) -> None:
    folder, cards = real_log
    db = folder / DATABASE_NAME
    damage(db)
    (folder / "compass-log.sqlite3-shm").write_bytes(b"left over shared memory")
    before = _files(folder)

    with CompassLog.open(folder) as log:
        report = log.recovery
        assert report is not None
        assert report.original == db
        assert report.damaged.name.startswith("compass-log.damaged-")
        assert report.damaged.name.endswith(".sqlite3")
        # the files, renamed whole: nothing deleted, nothing changed (the -shm is SQLite's
        # scratch index, rebuilt from the journal when it connects; it holds no data)
        after = _files(folder)
        moved = {
            DATABASE_NAME + p.name.removeprefix(report.damaged.name): p for p in report.set_aside
        }
        assert set(before) <= set(moved) | {"compass-log.lock"}
        for name, path in moved.items():
            if name.endswith("-shm"):
                continue
            assert after[path.name] == before.get(name, b""), name  # an -wal SQLite made is empty
        assert report.damaged.name in report.describe() and str(folder) in report.describe()
        # a fresh log, set up, without the demonstration over the user's real data
        assert log.vessels() == [] and not log.is_new and log.setting(LOG_INITIALISED)
        assert log.created
        (backup,) = log.backups()
        assert backup.cards == len(cards)
        assert log.restore(backup) is None  # the fresh log held nothing to keep
        assert _cards(log) == cards
    with CompassLog.open(folder) as again:  # and the restored log is sound and stays
        assert again.recovery is None and _cards(again) == cards


def test_a_fresh_log_after_damage_gets_no_demonstration_and_no_backup_at_start(
    real_log: tuple[Path, list[tuple[int, str]]],
) -> None:
    folder, _ = real_log
    _damage_random(folder / DATABASE_NAME)
    workspace = open_workspace(folder, TODAY)
    try:
        assert workspace.recovery is not None
        assert workspace.tree() == []
        # the backup of the real data is still the latest: an empty log did not push it out
        latest = workspace.latest_backup()
        assert latest is not None and latest.cards and latest.taken == T0
    finally:
        workspace.log.close()


def test_a_foreign_sqlite_database_is_refused_with_the_reason_and_left_alone(
    tmp_path: Path,
) -> None:
    db = tmp_path / DATABASE_NAME
    foreign = sqlite3.connect(db)
    foreign.execute("CREATE TABLE invoices (id INTEGER PRIMARY KEY, total REAL)")
    foreign.commit()
    foreign.close()
    before = db.read_bytes()
    with pytest.raises(ForeignDatabaseError, match="not a compass log.*invoices") as refused:
        CompassLog.open(tmp_path)
    assert isinstance(refused.value, StoreError) and "--data-dir" in str(refused.value)
    assert db.read_bytes() == before
    assert sorted(p.name for p in tmp_path.iterdir()) == [DATABASE_NAME]


def test_a_damaged_log_that_cannot_be_set_aside_is_refused_with_the_reason(
    real_log: tuple[Path, list[tuple[int, str]]], monkeypatch: pytest.MonkeyPatch
) -> None:
    folder, _ = real_log
    _damage_random(folder / DATABASE_NAME)

    def refuse(*_: object) -> None:
        raise PermissionError(13, "Permission denied")

    monkeypatch.setattr(os, "rename", refuse)
    with pytest.raises(LogDamagedError, match="could not be set aside"):
        CompassLog.open(folder)
    monkeypatch.undo()
    CompassLog.open(folder).close()  # the lock was let go


# --- backups ------------------------------------------------------------------------------------


def test_the_last_ten_backups_are_kept_and_only_backups_are_pruned(tmp_path: Path) -> None:
    with CompassLog.open(tmp_path) as log:
        seed_demo(log, TODAY)
        notes = backup_folder(tmp_path) / "notes.txt"
        notes.parent.mkdir()
        notes.write_text("the mate's notes")
        made = []
        for n in range(KEEP_BACKUPS + 3):
            log.add_vessel(Vessel(f"Vessel {n}"))  # a change, so each backup differs
            made.append(log.backup(now=T0 + dt.timedelta(minutes=n)))
        kept = log.backups()
    assert [b.path for b in kept] == [b.path for b in reversed(made[-KEEP_BACKUPS:])]
    assert all(not b.path.exists() for b in made[:3])
    assert notes.read_text() == "the mate's notes"
    assert (tmp_path / DATABASE_NAME).exists()
    assert not [p for p in backup_folder(tmp_path).iterdir() if p.name.startswith(".")]


def test_a_backup_of_an_unchanged_log_replaces_the_one_before(tmp_path: Path) -> None:
    with CompassLog.open(tmp_path) as log:
        seed_demo(log, TODAY)
        first = log.backup(now=T0)
        second = log.backup(now=T0 + dt.timedelta(hours=1))
        assert [b.path for b in log.backups()] == [second.path]
        assert not first.path.exists()


def test_a_backup_is_a_sound_log_with_the_same_cards(tmp_path: Path) -> None:
    with CompassLog.open(tmp_path / "live") as log:
        seed_demo(log, TODAY)
        cards = _cards(log)
        info = log.backup(now=T0)
    assert info.path.name == "compass-log-20261213-080000Z.sqlite3"
    assert info.taken == T0 and info.size == info.path.stat().st_size and info.usable
    assert (info.cards, info.vessels) == (len(cards), 1)
    check = sqlite3.connect(info.path)
    assert check.execute("PRAGMA integrity_check").fetchone() == ("ok",)
    assert check.execute("PRAGMA journal_mode").fetchone() == ("delete",)  # a plain file
    check.close()
    copy = tmp_path / "copy"
    copy.mkdir()
    (copy / DATABASE_NAME).write_bytes(info.path.read_bytes())
    with CompassLog.open(copy) as restored:
        assert restored.recovery is None and _cards(restored) == cards


def test_restore_round_trip_and_undo(tmp_path: Path) -> None:
    with CompassLog.open(tmp_path) as log:
        seed_demo(log, TODAY)
        before = _cards(log)
        kept = log.backup(now=T0)
        (vessel,) = log.vessels()
        log.delete_vessel(vessel.id, with_records=True)
        log.add_vessel(Vessel("Made after the backup"))
        safety = log.restore(kept)
        assert _cards(log) == before
        assert [v.name for v in log.vessels()] == [vessel.name]
        assert log._db.execute("PRAGMA journal_mode").fetchone() == ("wal",)
        assert log._db.execute("PRAGMA integrity_check").fetchone() == ("ok",)
        # the log as it was before the restore was kept: restoring it undoes the restore
        assert safety is not None and safety.vessels == 1 and safety.cards == 0
        log.restore(safety)
        assert [v.name for v in log.vessels()] == ["Made after the backup"]
        log.add_vessel(Vessel("Still writable"))  # the connection and lock stayed
    with CompassLog.open(tmp_path), pytest.raises(LogLockedError):  # the lock works as before
        CompassLog.open(tmp_path)


def test_a_damaged_backup_is_not_restored_and_changes_nothing(tmp_path: Path) -> None:
    with CompassLog.open(tmp_path) as log:
        seed_demo(log, TODAY)
        info = log.backup(now=T0)
        _damage_zero_page(info.path)
        cards = _cards(log)
        with pytest.raises(LogDamagedError, match="cannot be restored"):
            log.restore(info)
        assert _cards(log) == cards
        assert [b.path for b in log.backups()] == [info.path]  # no safety copy for nothing


def test_the_workspace_backs_up_at_start_but_not_a_new_log(tmp_path: Path) -> None:
    workspace = open_workspace(tmp_path, TODAY)
    assert workspace.backups() == []  # only the demonstration: nothing of the user's yet
    workspace.log.close()
    workspace = open_workspace(tmp_path, TODAY)
    try:
        (start,) = workspace.backups()
        assert start.cards and not workspace.start_backup_problem
    finally:
        workspace.log.close()


# --- one program per log ----------------------------------------------------------------------------


@pytest.mark.skipif(sys.platform == "win32", reason="Windows keeps the separate lock file")
def test_deleting_the_files_beside_the_log_does_not_let_a_second_program_in(
    tmp_path: Path,
) -> None:
    with CompassLog.open(tmp_path) as log:
        log.add_vessel(Vessel("Held"))
        for path in tmp_path.iterdir():
            if path.is_file() and path.name != DATABASE_NAME:
                path.unlink()
        with pytest.raises(LogLockedError, match="open in another compass-gui"):
            CompassLog.open(tmp_path)
        assert [v.name for v in log.vessels()] == ["Held"]  # the refusal broke nothing


@pytest.mark.skipif(sys.platform == "win32", reason="Windows keeps the separate lock file")
def test_another_process_holding_the_log_keeps_it_after_the_files_beside_it_are_deleted(
    tmp_path: Path,
) -> None:
    script = textwrap.dedent(
        f"""
        import sys
        from compass_gui.store import CompassLog
        log = CompassLog.open({str(tmp_path)!r})
        print("holding", flush=True)
        sys.stdin.readline()
        log.close()
        """
    )
    with subprocess.Popen(
        [sys.executable, "-c", script], stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True
    ) as holder:
        assert holder.stdin is not None and holder.stdout is not None
        try:
            assert holder.stdout.readline().strip() == "holding"
            for path in tmp_path.iterdir():
                if path.is_file() and path.name != DATABASE_NAME:
                    path.unlink()
            assert sorted(p.name for p in tmp_path.iterdir()) == [DATABASE_NAME]
            with pytest.raises(LogLockedError):
                CompassLog.open(tmp_path)
        finally:
            holder.stdin.write("\n")
            holder.stdin.flush()
            holder.wait(timeout=60)
    CompassLog.open(tmp_path).close()  # free once the holder has closed it
