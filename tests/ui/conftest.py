"""A main window on a fresh, temporary compass log — never the user's."""

from __future__ import annotations

import datetime as dt
import shutil
from collections.abc import Iterator
from pathlib import Path

import pytest
import shiboken6
from pytestqt.qtbot import QtBot

from compass_gui.app import build_window
from compass_gui.store.log import DATABASE_NAME
from compass_gui.survey.workspace import open_workspace
from compass_gui.ui import language
from compass_gui.ui.language import install_language, latest_window
from compass_gui.ui.main_window import MainWindow


@pytest.fixture(autouse=True)
def english(qapp: object) -> Iterator[None]:
    """Every test starts in English (with its plural forms), and leaves English behind."""
    install_language("en")
    yield
    install_language("en")
    language._windows.clear()


@pytest.fixture
def data_dir(tmp_path: Path) -> Path:
    return tmp_path / "compass-data"


@pytest.fixture(scope="session")
def seeded_log(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A log with its demonstration, made once: seeding it anew for every test cost half a second."""
    folder = tmp_path_factory.mktemp("seeded")
    open_workspace(folder).log.close()  # closed: the WAL is folded into the database file
    return folder / DATABASE_NAME


@pytest.fixture
def window(
    qtbot: QtBot, data_dir: Path, seeded_log: Path, request: pytest.FixtureRequest
) -> Iterator[MainWindow]:
    """The main window on a copy of the seeded log (``@pytest.mark.fresh_log``: on a new one)."""
    if request.node.get_closest_marker("fresh_log") is None:
        data_dir.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(seeded_log, data_dir / DATABASE_NAME)
    main = build_window(data_dir)
    main.show()  # closed below, not by qtbot: a language switch may have replaced (deleted) it
    qtbot.waitExposed(main)
    yield main
    workspace = main.workspace
    for shown in {latest_window(main), main}:
        if shiboken6.isValid(shown):  # a language switch deleted the window it replaced
            shown.tasks.wait()
            shown.close()
    workspace.log.close()


@pytest.fixture
def today() -> dt.date:
    return dt.date.today()
