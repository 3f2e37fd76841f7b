"""A full disk while typing in a wizard: a message, no traceback, and nothing typed is lost."""

from __future__ import annotations

from PySide6.QtCore import Qt
from PySide6.QtWidgets import QLineEdit
from pytestqt.qtbot import QtBot

from compass_gui.store.faults import inject_fault
from compass_gui.ui.main_window import MainWindow
from compass_gui.ui.navigator import NavigatorItem
from compass_gui.ui.palettes import PALETTES


def test_typing_on_a_full_disk_says_so_and_saves_when_it_can(
    window: MainWindow, qtbot: QtBot
) -> None:
    log = window.workspace.log
    vessel = log.vessels()[0]
    compass = log.compasses(vessel.id)[0]
    window.refresh(NavigatorItem("compass", vessel.id, compass.id))
    wizard = window.start_wizard("update")
    assert wizard is not None
    qtbot.waitExposed(wizard)
    page = wizard.currentPage()
    observer = page.findChildren(QLineEdit)[0]
    with inject_fault("database or disk is full", times=10_000):
        observer.setFocus()
        qtbot.keyClicks(observer, "Second officer")  # every keystroke tries to save
        assert "Not saved" in page.problem.text() and "disk is full" in page.problem.text()
        assert observer.text() == "Second officer"
    qtbot.keyClick(observer, Qt.Key.Key_Space)  # room again: the next keystroke saves it all
    assert "Not saved" not in page.problem.text()
    assert log.survey(wizard.flow.survey.id).state["fields"]["observer"] == "Second officer "
    wizard.reject()


def test_a_window_action_on_a_full_disk_says_what_was_not_saved(window: MainWindow) -> None:

    from tests.ui.helpers import read_next_message

    texts = read_next_message()
    with inject_fault("database or disk is full", times=10):
        window.set_palette("night")  # the colours change; the setting could not be kept
    assert texts and "disk is full" in texts[0]
    assert window.palettes.colours is PALETTES["night"]
