"""The real update wizard: one statement per keystroke, one computation of the update, Back as the flow goes."""

from __future__ import annotations

import datetime as dt
import math
from typing import Any

import numpy as np
import pytest
from PySide6.QtCore import Qt
from PySide6.QtWidgets import QLineEdit, QWidget, QWizard
from pytestqt.qtbot import QtBot

import compass_gui.survey.update as update_module
from compass_gui.core import Ship
from compass_gui.core.records import Card
from compass_gui.ui.main_window import MainWindow
from compass_gui.ui.wizards.common import FlowWizard
from tests.ui.helpers import when_modal
from tests.ui.test_wizards import _new_compass, _next, _page, _start, _tick

SHIP = Ship.example("compensated")


def _card() -> Card:
    return Card(
        None,
        dt.date.today() - dt.timedelta(days=300),
        "full",
        SHIP.coefficients(),
        SHIP.lam,
        valid_until=dt.date.today() + dt.timedelta(days=65),
    )


class _Writes:
    def __init__(self) -> None:
        self.count = 0

    def __call__(self, statement: str) -> None:
        if statement.lstrip().upper().startswith(("UPDATE", "INSERT")):
            self.count += 1


def _type_counted(qtbot: QtBot, edit: QLineEdit, text: str, writes: _Writes) -> list[int]:
    """Type ``text`` into an empty field key by key; the statements written at each key."""
    assert edit.text() == ""
    edit.setFocus()
    counts = []
    for char in text:
        before = writes.count
        qtbot.keyClicks(edit, char)
        counts.append(writes.count - before)
    return counts


def _to_check(
    qtbot: QtBot, wizard: FlowWizard, ship: Ship, heading: float, writes: _Writes
) -> list[int]:
    """Start → shore → observation → result (→ adjust, moved) → check, typing key by key."""
    reading = ship.readings_by_compass(np.array([heading]))
    keys = _type_counted(qtbot, _page(wizard, "start").observer, "Second officer", writes)
    keys += _type_counted(qtbot, wizard.currentPage().place, "Leading line", writes)
    _next(qtbot, wizard)
    keys += _type_counted(
        qtbot, _page(wizard, "shore").readings, f"{reading.shore_force:.6f}", writes
    )
    _next(qtbot, wizard)
    editor = _page(wizard, "observation").editor
    for name, text in (
        ("compass", f"{heading:05.1f}"),
        ("deviation", f"{reading.deviation_deg[0]:.6f}"),
        ("readings", f"{reading.force[0]:.6f}"),
    ):
        keys += _type_counted(qtbot, editor.edits[name], text, writes)
    _next(qtbot, wizard)
    _page(wizard, "result")
    _next(qtbot, wizard)
    if wizard.currentPage().page_name == "adjust":
        _tick(qtbot, wizard.currentPage().moved)
        _next(qtbot, wizard)
    _page(wizard, "check")
    return keys


def test_each_keystroke_is_one_statement_and_the_update_is_computed_once(
    window: MainWindow, qtbot: QtBot, monkeypatch: pytest.MonkeyPatch
) -> None:
    calls = [0]
    original = update_module.single_heading_update

    def counting(*args: Any, **kwargs: Any) -> Any:
        calls[0] += 1
        return original(*args, **kwargs)

    monkeypatch.setattr(update_module, "single_heading_update", counting)
    _new_compass(window, _card())
    storm = SHIP.with_correctors(dP=math.radians(2.2) * SHIP.lam * SHIP.H)
    writes = _Writes()
    window.workspace.log._db.set_trace_callback(writes)
    try:
        wizard = _start(window, "update")
        keys = _to_check(qtbot, wizard, storm, 63.0, writes)
        check = SHIP.readings_by_compass(np.array([150.0]))
        editor = wizard.currentPage().editor
        keys += _type_counted(qtbot, editor.edits["compass"], "150", writes)
        keys += _type_counted(
            qtbot, editor.edits["deviation"], f"{check.deviation_deg[0]:.4f}", writes
        )
        _next(qtbot, wizard)
        _page(wizard, "finish")
        with qtbot.waitSignal(wizard.card_made):
            qtbot.mouseClick(
                wizard.button(QWizard.WizardButton.FinishButton), Qt.MouseButton.LeftButton
            )
    finally:
        window.workspace.log._db.set_trace_callback(None)
    assert len(keys) > 50 and set(keys) == {1}  # before: 2 a keystroke
    assert calls[0] == 1  # before: 37


def _resume(window: MainWindow) -> FlowWizard:
    when_modal(lambda box: next(b for b in box.buttons() if "Resume" in b.text()).click())
    return _start(window, "update")


@pytest.mark.parametrize(("change_deg", "before_check"), [(0.2, "result"), (3.0, "adjust")])
def test_back_after_a_resume_goes_the_flow_s_way(
    window: MainWindow, qtbot: QtBot, change_deg: float, before_check: str
) -> None:
    _new_compass(window, _card())
    ship = SHIP.with_correctors(dP=math.radians(change_deg) * SHIP.lam * SHIP.H)
    wizard = _start(window, "update")
    _to_check(qtbot, wizard, ship, 63.0, _Writes())
    wizard.close()

    wizard = _resume(window)
    _page(wizard, "check")  # a resumed wizard opens on the saved page
    back: QWidget = wizard.back_button
    assert back.isVisible() and back.isEnabled()
    qtbot.mouseClick(back, Qt.MouseButton.LeftButton)
    assert _page(wizard, before_check) and wizard.flow.page == before_check
    if before_check == "adjust":
        qtbot.mouseClick(back, Qt.MouseButton.LeftButton)
    _page(wizard, "result")
    qtbot.mouseClick(back, Qt.MouseButton.LeftButton)
    page = _page(wizard, "observation")
    assert page.editor.edits["compass"].text() == "063.0"  # what was typed, shown again
    for _ in ("shore", "start"):
        qtbot.mouseClick(back, Qt.MouseButton.LeftButton)
    _page(wizard, "start")
    assert not back.isVisible()  # nothing before the first page
    for _ in ("start", "shore", "observation", "result"):
        _next(qtbot, wizard)  # and forward again, the same way
    if before_check == "adjust":
        _page(wizard, "adjust")
        _tick(qtbot, wizard.currentPage().moved)
        _next(qtbot, wizard)
    _page(wizard, "check")
    assert window.workspace.log.survey(wizard.flow.survey.id).state["page"] == "check"
    wizard.reject()
