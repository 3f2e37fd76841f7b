"""Files are written whole, with the permissions a plain open() would give them."""

from __future__ import annotations

import os
import stat
from pathlib import Path

import pytest

from compass_gui import atomic_files
from compass_gui.atomic_files import write_atomically


def _mode(path: Path) -> int:
    return stat.S_IMODE(path.stat().st_mode)


def test_without_proc_the_umask_is_read_and_put_back(
    umask: None, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Where /proc/self/status cannot be read, os.umask is read by setting it back at once."""
    monkeypatch.setattr(atomic_files, "_umask_from_proc", lambda: None)
    os.umask(0o027)
    target = tmp_path / "new.json"
    write_atomically(target, lambda temporary: temporary.write_text("{}", encoding="utf-8"))
    assert _mode(target) == 0o640
    assert os.umask(0o027) == 0o027  # as it was


def test_a_failed_write_leaves_the_old_file_and_no_other(tmp_path: Path) -> None:
    target = tmp_path / "card.json"
    target.write_text("old", encoding="utf-8")

    def fail(temporary: Path) -> None:
        temporary.write_text("half", encoding="utf-8")
        raise OSError("No space left on device")

    with pytest.raises(OSError, match="No space"):
        write_atomically(target, fail)
    assert target.read_text(encoding="utf-8") == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["card.json"]
