"""Build the main window again after a language switch, carrying over what it showed and held.

Every label of the program is set once, when its widget is built, so the
new language is shown by building the window again: what it shows comes from
the compass log. What is not in the log yet is carried over here:

- the window's geometry, its panels (dock state), the tab and the selection;
- the contents of its input fields — line edits, combo boxes, check boxes and
  spin boxes, matched by their order in the window, which the new window
  builds in the same order (only if the kinds match one for one);
- an open wizard: built again on its flow, which already holds every field
  as typed (the resume of an unfinished survey relies on the same), on the
  page it was on;
- the manual, if it was open, at the section it showed.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import shiboken6
from PySide6.QtCore import QByteArray
from PySide6.QtWidgets import (
    QAbstractSpinBox,
    QCheckBox,
    QComboBox,
    QDoubleSpinBox,
    QLineEdit,
    QSpinBox,
    QWidget,
)

if TYPE_CHECKING:
    from compass_gui.ui.main_window import MainWindow

__all__ = ["FieldState", "field_states", "rebuild_window", "restore_fields"]


@dataclass(frozen=True)
class FieldState:
    """What one input field of a window holds."""

    kind: str
    value: Any


def _fields(window: QWidget) -> list[QWidget]:
    """The window's own input fields in the order they were built (not those of its dialogs)."""
    found: list[QWidget] = []
    for widget in window.findChildren(QWidget):
        if widget.window() is not window:
            continue  # a wizard's or a dialog's
        if isinstance(widget, QLineEdit) and isinstance(
            widget.parent(), QAbstractSpinBox | QComboBox
        ):
            continue  # the spin box's or combo box's own editor: the box carries its value
        if isinstance(widget, QLineEdit | QComboBox | QCheckBox | QAbstractSpinBox):
            found.append(widget)
    return found


def field_states(window: QWidget) -> list[FieldState]:
    """What every input field of ``window`` holds, in order."""
    states = []
    for widget in _fields(window):
        if isinstance(widget, QLineEdit):
            states.append(FieldState("line", widget.text()))
        elif isinstance(widget, QComboBox):
            value = widget.currentText() if widget.isEditable() else widget.currentIndex()
            states.append(FieldState("combo", value))
        elif isinstance(widget, QCheckBox):
            states.append(FieldState("check", widget.isChecked()))
        elif isinstance(widget, QSpinBox | QDoubleSpinBox):
            states.append(FieldState("spin", widget.value()))
        else:
            states.append(FieldState("other", None))
    return states


def _kind(widget: QWidget) -> str:
    if isinstance(widget, QLineEdit):
        return "line"
    if isinstance(widget, QComboBox):
        return "combo"
    if isinstance(widget, QCheckBox):
        return "check"
    if isinstance(widget, QSpinBox | QDoubleSpinBox):
        return "spin"
    return "other"


def restore_fields(window: QWidget, states: list[FieldState]) -> bool:
    """Put ``states`` back into the fields of ``window``; False (nothing done) if they do not match."""
    fields = _fields(window)
    if [_kind(w) for w in fields] != [s.kind for s in states]:
        return False
    for widget, state in zip(fields, states, strict=True):
        if isinstance(widget, QLineEdit) and widget.text() != state.value:
            widget.setText(state.value)
        elif isinstance(widget, QComboBox):
            if widget.isEditable():
                widget.setCurrentText(state.value)
            elif 0 <= state.value < widget.count():
                widget.setCurrentIndex(state.value)
        elif isinstance(widget, QCheckBox):
            widget.setChecked(state.value)
        elif isinstance(widget, QSpinBox | QDoubleSpinBox):
            widget.setValue(state.value)
    return True


def rebuild_window(old: MainWindow) -> MainWindow:
    """A new main window in the language installed now, showing what ``old`` showed; ``old`` closed."""
    from compass_gui.ui.main_window import MainWindow
    from compass_gui.ui.palettes import PaletteManager

    old.tasks.wait()  # a card being printed in the old window's language is finished first
    geometry: QByteArray = old.saveGeometry()
    docks: QByteArray = old.saveState()
    tab = old.tabs.currentIndex()
    selected = old.selected
    states = field_states(old)
    wizard = old.wizard if old.wizard is not None and shiboken6.isValid(old.wizard) else None
    flow = wizard.flow if wizard is not None and wizard.isVisible() else None
    manual = _open_manual_section()

    new = MainWindow(old.workspace, PaletteManager(old.palettes.colours.name))
    new.restoreGeometry(geometry)
    new.restoreState(docks)
    if selected is not None:
        new.refresh(selected)
    new.tabs.setCurrentIndex(tab)
    restore_fields(new, states)
    if old.isVisible():
        new.show()

    if wizard is not None:
        wizard.card_made.disconnect()
        wizard.finished.disconnect()
        wizard.hide()
        wizard.deleteLater()  # its flow lives on in the new wizard; nothing to ask or record
    old.wizard = None
    old.hide()
    old.deleteLater()  # the log stays open: it belongs to the workspace, which the new window has

    if flow is not None:
        new.adopt_wizard(flow)
    if manual is not None:
        from compass_gui.ui.manual import reload_manual

        reload_manual(manual)
    return new


def _open_manual_section() -> str | None:
    """The section the manual shows, if its window is open (None if not)."""
    import sys

    if "compass_gui.ui.manual" not in sys.modules:
        return None
    from compass_gui.ui.manual import open_section

    return open_section()
