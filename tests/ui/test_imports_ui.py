"""Importing from the window: a large file is read off the GUI thread; a card already there is refused."""

from __future__ import annotations

import json
from pathlib import Path

from pytestqt.qtbot import QtBot

from compass_gui.survey.workspace import LARGE_IMPORT_BYTES
from compass_gui.ui.main_window import MainWindow
from tests.survey.test_imports import CARD
from tests.ui.helpers import read_next_message


def _large_survey(path: Path) -> int:
    entries = [
        {"phase": "residual", "entered": "2026-05-01T10:00:00", "compass": (k * 7.3) % 360,
         "deviation": 1.0, "source": "direct", "inputs": {}, "forces": [], "note": "x" * 40}
        for k in range(2500)
    ]  # fmt: skip
    document = {
        "format": "compass_gui survey",
        "version": 1,
        "vessel": {"name": "MV Big Swing"},
        "compass": {"serial": "B-1"},
        "kind": "full",
        "status": "finished",
        "started": "2026-05-01T09:00:00",
        "finished": "2026-05-01T12:00:00",
        "log": entries,
    }
    path.write_text(json.dumps(document), encoding="utf-8")
    return len(entries)


def test_a_large_import_is_read_off_the_gui_thread(
    window: MainWindow, qtbot: QtBot, tmp_path: Path
) -> None:
    path = tmp_path / "big.json"
    count = _large_survey(path)
    assert path.stat().st_size > LARGE_IMPORT_BYTES
    seen: list[bool] = []
    window.tasks.busy_changed.connect(lambda busy, label: seen.append(busy))
    assert window.import_file(str(path))
    assert window.tasks.busy  # the window is free while the file is read
    assert window.busy_label.text().startswith("Reading big.json")
    qtbot.waitUntil(lambda: not window.tasks.busy, timeout=20000)
    log = window.workspace.log
    (vessel,) = [v for v in log.vessels() if v.name == "MV Big Swing"]
    (compass,) = log.compasses(vessel.id)
    (survey,) = log.surveys(compass.id)
    assert len(log.observations(survey.id)) == count
    assert seen == [True, False]


def test_a_card_already_in_the_log_is_refused_from_the_window(
    window: MainWindow, tmp_path: Path
) -> None:
    path = tmp_path / "card.json"
    path.write_text(json.dumps(CARD), encoding="utf-8")
    assert window.import_file(str(path))
    texts = read_next_message()
    assert not window.import_file(str(path))
    assert texts and "already in the compass log" in texts[0] and "card.json" in texts[0]
