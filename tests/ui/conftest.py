"""A main window on a fresh, temporary compass log — never the user's."""

from __future__ import annotations

import datetime as dt
from collections.abc import Iterator
from pathlib import Path

import pytest
from pytestqt.qtbot import QtBot

from compass_gui.app import build_window
from compass_gui.ui.main_window import MainWindow


@pytest.fixture
def data_dir(tmp_path: Path) -> Path:
    return tmp_path / "compass-data"


@pytest.fixture
def window(qtbot: QtBot, data_dir: Path) -> Iterator[MainWindow]:
    main = build_window(data_dir)
    qtbot.addWidget(main)
    main.show()
    qtbot.waitExposed(main)
    yield main
    main.tasks.wait()
    main.close()
    main.workspace.log.close()


@pytest.fixture
def today() -> dt.date:
    return dt.date.today()
