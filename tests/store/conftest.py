"""The fixtures the store tests share."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest

from compass_gui.store.log import CompassLog


@pytest.fixture
def log(tmp_path: Path) -> Iterator[CompassLog]:
    """A new, empty compass log in the test's own folder, closed after the test."""
    opened = CompassLog.open(tmp_path / "data")
    yield opened
    opened.close()
