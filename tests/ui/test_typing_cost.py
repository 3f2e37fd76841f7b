"""Typing costs nothing: a keystroke writes one statement and refills no row of the readings."""

from __future__ import annotations

from PySide6.QtCore import Qt
from pytestqt.qtbot import QtBot

from compass_gui.ui.main_window import MainWindow
from tests.ui.test_wizards import _fill, _new_compass, _next, _page, _start, _type


def test_keystrokes_on_the_swing_page_refill_no_row_and_write_one_statement_each(
    window: MainWindow, qtbot: QtBot
) -> None:
    _new_compass(window)
    wizard = _start(window, "full")
    _type(qtbot, _page(wizard, "start").observer, "X")
    _next(qtbot, wizard)
    for box in _page(wizard, "checklist").boxes.values():
        box.setChecked(True)
    _next(qtbot, wizard)
    qtbot.mouseClick(_page(wizard, "airy").skip_button, Qt.MouseButton.LeftButton)
    _next(qtbot, wizard)
    _next(qtbot, wizard)
    page = _page(wizard, "swing")
    for heading in ("000", "045", "090", "135"):
        _fill(qtbot, page.editor, compass=heading, deviation="1.5E")
        qtbot.keyClick(page.editor.edits["deviation"], Qt.Key.Key_Return)
    assert page.list.rowCount() == 4
    filled = page.list.rows_filled
    assert filled == 4  # each reading was written once, when it was added

    writes: list[str] = []
    page.flow.log._db.set_trace_callback(
        lambda sql: (
            writes.append(sql) if sql.lstrip().upper().startswith(("INSERT", "UPDATE")) else None
        )
    )
    try:
        edit = page.editor.edits["compass"]
        edit.setFocus()
        qtbot.keyClicks(edit, "180")
        edit = page.editor.edits["deviation"]
        edit.setFocus()
        qtbot.keyClicks(edit, "2.5W")
    finally:
        page.flow.log._db.set_trace_callback(None)
    keystrokes = len("180") + len("2.5W")
    assert len(writes) == keystrokes  # one statement per keystroke
    assert page.list.rows_filled == filled  # and no row of the list refilled
    # adding the reading writes just its own row
    qtbot.keyClick(page.editor.edits["deviation"], Qt.Key.Key_Return)
    assert page.list.rowCount() == 5 and page.list.rows_filled == filled + 1
    wizard.close()
