"""(Helpers, no tests.) Drive each of the three wizards through every page of its way, on simulated ships.

``walk(qtbot, window, kind)`` yields at each page (the wizard on it); the
tests look at the page, then the walk types what the page needs and presses
Next. The update's ship is beyond tolerance, so its way passes the adjust page.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from typing import Any

import numpy as np
from PySide6.QtCore import Qt
from PySide6.QtWidgets import (
    QAbstractButton,
    QAbstractSpinBox,
    QCheckBox,
    QComboBox,
    QGroupBox,
    QLabel,
    QLineEdit,
    QRadioButton,
    QWidget,
)
from pytestqt.qtbot import QtBot

from compass_gui.core import Ship
from compass_gui.core.records import Card
from compass_gui.survey.full import AIRY_SEQUENCE
from compass_gui.ui.main_window import MainWindow
from compass_gui.ui.wizards.common import FlowWizard
from tests.ui.test_wizard_flow import _card
from tests.ui.test_wizards import _airy_steps, _fill, _new_compass, _next, _start, _swing, _type

SHIP = Ship.example("compensated")
STORM = SHIP.with_correctors(
    dP=math.radians(2.2) * SHIP.lam * SHIP.H, dQ=math.radians(-1.4) * SHIP.lam * SHIP.H
)
KINDS = ("full", "lambda", "update")
SWING = [2.0, 44.0, 91.0, 133.0, 178.0, 226.0, 271.0, 316.0]


def card_for(kind: str) -> Card | None:
    """The card the compass needs before the procedure (none for a full compensation)."""
    return None if kind == "full" else _card()


def open_kind(window: MainWindow, kind: str) -> FlowWizard:
    _new_compass(window, card_for(kind))
    return _start(window, kind)


class Walk:
    """A walk through one wizard; :attr:`wizard` may be replaced between pages (a resumed one)."""

    def __init__(self, qtbot: QtBot, wizard: FlowWizard, kind: str) -> None:
        self.qtbot, self.wizard, self.kind = qtbot, wizard, kind

    @property
    def page(self) -> Any:
        return self.wizard.currentPage()

    def __iter__(self) -> Iterator[FlowWizard]:
        steps = {"full": self._full, "lambda": self._lambda, "update": self._update}[self.kind]
        for _ in steps():
            yield self.wizard

    def next(self) -> None:
        _next(self.qtbot, self.wizard)

    def _full(self) -> Iterator[None]:
        qtbot = self.qtbot
        ship = Ship.example("new building")
        yield  # start
        _type(qtbot, self.page.observer, "A. Adjuster")
        self.next()
        yield  # checklist
        for box in self.page.boxes.values():
            box.setChecked(True)
        self.next()
        yield  # airy, before the first step
        r = ship.readings_by_magnetic(np.array([AIRY_SEQUENCE[0].magnetic_deg]))
        _fill(
            qtbot,
            self.page.editor,
            compass=f"{r.compass_deg[0]:.6f}",
            deviation=f"{r.deviation_deg[0]:.6f}",
        )
        qtbot.mouseClick(self.page.observe_button, Qt.MouseButton.LeftButton)
        yield  # airy, the corrector's position asked for
        qtbot.mouseClick(self.page.not_moved_button, Qt.MouseButton.LeftButton)
        ship = _airy_steps(qtbot, self.page, ship, range(1, len(AIRY_SEQUENCE)))
        self.next()
        yield  # shore
        _type(qtbot, self.page.entry, f"{ship.shore_force():.6f}")
        self.next()
        yield  # swing
        _swing(qtbot, self.page, ship, SWING)
        self.next()
        yield  # fit
        self.next()
        yield  # correctors
        self.next()
        yield  # finish

    def _lambda(self) -> Iterator[None]:
        qtbot = self.qtbot
        yield  # start
        _type(qtbot, self.page.observer, "Chief officer")
        self.next()
        yield  # shore
        _type(qtbot, self.page.entry, f"{SHIP.shore_force():.6f}")
        self.next()
        yield  # ship
        readings = SHIP.readings_by_compass(np.arange(0.0, 360.0, 45.0))
        for k in range(8):
            _fill(
                qtbot,
                self.page.editor,
                compass=f"{readings.compass_deg[k]:05.1f}",
                readings=f"{readings.force[k]:.8f}",
            )
            qtbot.keyClick(self.page.editor.edits["readings"], Qt.Key.Key_Return)
        self.next()
        yield  # result
        self.next()
        yield  # finish

    def _update(self) -> Iterator[None]:
        qtbot = self.qtbot
        reading = STORM.readings_by_compass(np.array([63.0]))
        yield  # start
        _type(qtbot, self.page.observer, "Second officer")
        self.next()
        yield  # shore
        _type(qtbot, self.page.readings, f"{reading.shore_force:.6f}")
        self.next()
        yield  # observation
        _fill(
            qtbot,
            self.page.editor,
            compass="063",
            deviation=f"{reading.deviation_deg[0]:.8f}",
            readings=f"{reading.force[0]:.8f}",
        )
        self.next()
        yield  # result
        self.next()
        yield  # adjust
        self.page.moved.setChecked(True)
        self.next()
        yield  # check
        self.next()
        yield  # finish


def walk(qtbot: QtBot, window: MainWindow, kind: str) -> Walk:
    """Open the wizard on a new compass, to go through every page (iterate: one step a page)."""
    return Walk(qtbot, open_kind(window, kind), kind)


def walk_to(qtbot: QtBot, window: MainWindow, kind: str, page: str) -> FlowWizard:
    """The wizard of ``kind`` on a new compass, walked (every earlier page filled) to ``page``."""
    for wizard in walk(qtbot, window, kind):
        if wizard.currentPage().page_name == page:
            return wizard
    raise AssertionError(f"the {kind} wizard has no page {page!r}")


def fields_of(widget: QWidget) -> dict[str, str]:
    """Every input widget under ``widget``, by its path of object names and place, with what it shows."""
    values: dict[str, str] = {}
    kinds = (QLineEdit, QAbstractSpinBox, QComboBox, QCheckBox, QRadioButton)
    counts: dict[str, int] = {}
    for child in (w for w in widget.findChildren(QWidget) if isinstance(w, kinds)):
        if isinstance(child.parentWidget(), QAbstractSpinBox | QComboBox):
            continue  # the line edit inside a spin box or combo box
        path = []
        node: QWidget | None = child
        while node is not None and node is not widget:
            path.append(node.objectName() or type(node).__name__)
            node = node.parentWidget()
        name = "/".join(reversed(path))
        counts[name] = counts.get(name, 0) + 1
        key = f"{name}#{counts[name]}"
        if isinstance(child, (QLineEdit, QAbstractSpinBox)):
            values[key] = child.text()
        elif isinstance(child, QComboBox):
            values[key] = child.currentText()
        else:
            assert isinstance(child, QAbstractButton)
            values[key] = str(child.isChecked())
    return values


def visible_texts(widget: QWidget) -> list[tuple[QWidget, str]]:
    """The texts a user sees on a page: labels, buttons, group boxes, check boxes, table headings."""
    from PySide6.QtWidgets import QTableWidget

    texts: list[tuple[QWidget, str]] = []
    for child in widget.findChildren(QWidget):
        if not child.isVisibleTo(widget):
            continue
        if isinstance(child, (QLabel, QAbstractButton)):
            texts.append((child, child.text()))
        elif isinstance(child, QGroupBox):
            texts.append((child, child.title()))
        elif isinstance(child, QTableWidget):
            for column in range(child.columnCount()):
                item = child.horizontalHeaderItem(column)
                if item is not None:
                    texts.append((child, item.text()))
    return texts
