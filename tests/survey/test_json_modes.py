"""Exported JSON gets the user's normal permissions, not mkstemp's 0600."""

from __future__ import annotations

import json
import os
import stat
from pathlib import Path

import pytest

from compass_gui.survey.workspace import write_json_atomically

pytestmark = pytest.mark.skipif(os.name != "posix", reason="POSIX permissions")


def _mode(path: Path) -> int:
    return stat.S_IMODE(path.stat().st_mode)


@pytest.mark.parametrize(("mask", "expected"), [(0o022, 0o644), (0o002, 0o664), (0o077, 0o600)])
def test_a_new_export_gets_the_mode_open_would_give(
    umask: None, tmp_path: Path, mask: int, expected: int
) -> None:
    os.umask(mask)
    target = tmp_path / "card.json"
    write_json_atomically(target, {"a": 1})
    assert _mode(target) == expected
    with open(tmp_path / "plain", "w", encoding="utf-8"):
        pass
    assert _mode(target) == _mode(tmp_path / "plain")
    assert json.loads(target.read_text(encoding="utf-8")) == {"a": 1}
    assert os.umask(mask) == mask
    assert sorted(p.name for p in tmp_path.iterdir()) == ["card.json", "plain"]


def test_a_replaced_export_keeps_its_mode(umask: None, tmp_path: Path) -> None:
    os.umask(0o022)
    target = tmp_path / "card.json"
    target.write_text("{}", encoding="utf-8")
    target.chmod(0o640)
    write_json_atomically(target, {"b": 2})
    assert _mode(target) == 0o640
    assert json.loads(target.read_text(encoding="utf-8")) == {"b": 2}
