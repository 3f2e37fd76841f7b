"""Printed PDFs get the user's normal permissions, not mkstemp's 0600."""

from __future__ import annotations

import os
import stat
from pathlib import Path

import pytest
from matplotlib.figure import Figure

from compass_gui.report.page import Page, write_pdf

pytestmark = pytest.mark.skipif(os.name != "posix", reason="POSIX permissions")


def _one_page() -> list[Figure]:
    sheet = Page()
    sheet.text(20, 20, "A page")
    return [sheet.figure]


def _mode(path: Path) -> int:
    return stat.S_IMODE(path.stat().st_mode)


@pytest.mark.parametrize(("mask", "expected"), [(0o022, 0o644), (0o027, 0o640), (0o077, 0o600)])
def test_a_new_pdf_gets_the_mode_open_would_give(
    umask: None, tmp_path: Path, mask: int, expected: int
) -> None:
    os.umask(mask)
    target = tmp_path / "card.pdf"
    write_pdf(_one_page(), target)
    assert _mode(target) == expected
    with open(tmp_path / "plain", "w", encoding="utf-8"):
        pass
    assert _mode(target) == _mode(tmp_path / "plain")
    assert os.umask(mask) == mask  # the umask is as it was
    assert [p.name for p in tmp_path.iterdir() if p.name.endswith(".tmp")] == []


def test_a_replaced_pdf_keeps_its_mode(umask: None, tmp_path: Path) -> None:
    os.umask(0o022)
    target = tmp_path / "card.pdf"
    target.write_bytes(b"old")
    target.chmod(0o660)
    write_pdf(_one_page(), target)
    assert _mode(target) == 0o660
    assert target.read_bytes().startswith(b"%PDF")
