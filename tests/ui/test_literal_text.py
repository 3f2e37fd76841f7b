"""Names, call signs, serials and file names are shown as typed: markup in them is never rendered.

A QLabel or QMessageBox in its default AutoText format would render the ``<b>``
and ``<img>`` of a vessel named ``<b>MV Bold</b> <img src=x>`` as bold text and
a broken image. Every label that can show user text is plain text, or, where it
mixes our markup with the user's text, escapes the user's part: what the user
reads (the label's document as plain text) is the literal name.
"""

from __future__ import annotations

import json
from pathlib import Path

from PySide6.QtCore import Qt
from PySide6.QtGui import QTextDocument
from PySide6.QtWidgets import QLabel, QLineEdit, QMessageBox, QWidget
from pytestqt.qtbot import QtBot

from compass_gui.core.record_json import card_to_document
from compass_gui.ui.main_window import MainWindow
from compass_gui.ui.navigator import NavigatorItem
from tests.ui.helpers import when_modal

NAME = "<b>MV Bold</b> <img src=x>"
CALL_SIGN = "<i>CS</i> & co"
SERIAL = "<u>S-1</u>"


def _shown(text: str, text_format: Qt.TextFormat) -> str:
    """What the user reads in a label of this text and format."""
    if text_format == Qt.TextFormat.PlainText:
        return text
    document = QTextDocument()
    document.setHtml(text)
    return document.toPlainText()


def _labels_showing(widget: QWidget, literal: str) -> list[QLabel]:
    return [
        label
        for label in widget.findChildren(QLabel)
        if literal in _shown(label.text(), label.textFormat())
    ]


def _rendered_as_markup(widget: QWidget) -> list[QLabel]:
    """Labels where a tag of ours-not (the user's) would be rendered: raw user markup in rich text."""
    return [
        label
        for label in widget.findChildren(QLabel)
        if label.textFormat() != Qt.TextFormat.PlainText
        and ("<img" in label.text() or "<b>MV" in label.text() or "<u>" in label.text())
    ]


def _add_bold_vessel(window: MainWindow) -> tuple[int, int]:
    vessel = window.workspace.add_vessel(NAME, "", CALL_SIGN)
    compass = window.workspace.add_compass(vessel.id, "standard", "<i>Maker</i>", "", SERIAL)
    window.refresh(NavigatorItem("compass", vessel.id, compass.id))  # type: ignore[arg-type]
    return vessel.id, compass.id  # type: ignore[return-value]


def test_navigator_and_vessel_dialogs_show_the_name_as_typed(
    window: MainWindow, qtbot: QtBot
) -> None:
    vessel_id, _ = _add_bold_vessel(window)
    window.navigator.setCurrentItem(window.navigator.item_for(NavigatorItem("vessel", vessel_id)))
    item = window.navigator.currentItem()
    assert item.text(0) == NAME
    tooltip = item.toolTip(0)  # Qt renders a tooltip that looks like HTML: ours is escaped
    assert _shown(tooltip, Qt.TextFormat.RichText) == CALL_SIGN
    compass_items = [i for i, data in window.navigator.items() if data.kind == "compass"]
    assert any(SERIAL in i.text(0) for i in compass_items)

    # the vessel dialog's problem quotes what was typed, as typed
    seen: list[tuple[Qt.TextFormat, str]] = []

    def bad_imo(dialog: QWidget) -> None:
        imo = dialog.findChildren(QLineEdit)[1]
        imo.setText("<b>1</b>")
        dialog.buttons.accepted.emit()  # OK: refused, with the reason
        seen.append((dialog.message.textFormat(), dialog.message.text()))
        dialog.reject()

    when_modal(bad_imo)
    window.edit_action.trigger()
    ((text_format, text),) = seen
    assert text_format == Qt.TextFormat.PlainText and "'<b>1</b>'" in text

    # deleting asks with the name as typed
    asked: list[tuple[Qt.TextFormat, str]] = []

    def cancel(box: QWidget) -> None:
        assert isinstance(box, QMessageBox)
        asked.append((box.textFormat(), box.text()))
        box.button(QMessageBox.StandardButton.Cancel).click()

    when_modal(cancel)
    window.delete_action.trigger()
    ((text_format, text),) = asked
    assert text_format == Qt.TextFormat.PlainText and NAME in text
    assert any(v.name == NAME for v in window.workspace.log.vessels())  # cancelled: kept


def test_a_bad_file_with_markup_in_its_name_is_refused_literally(
    window: MainWindow, tmp_path: Path
) -> None:
    # "<b>x</b>.json" cannot be a file name ("/" separates folders): the same markup without a slash
    path = tmp_path / "<b>x<img src=y>.json"
    path.write_text('{"vessel": ', encoding="utf-8")
    boxes: list[tuple[Qt.TextFormat, str]] = []

    def read_and_close(box: QWidget) -> None:
        assert isinstance(box, QMessageBox)
        boxes.append((box.textFormat(), box.text()))
        box.accept()

    when_modal(read_and_close)
    assert not window.import_file(str(path))
    ((text_format, text),) = boxes
    assert text_format == Qt.TextFormat.PlainText
    assert "<b>x<img src=y>.json" in text and "Nothing was changed" in text


def _import_bold_card(window: MainWindow, tmp_path: Path) -> int:
    """The demo's card, as a file of a vessel with markup in its name and serial, imported."""
    demo_card = next(data for _, data in window.navigator.items() if data.kind == "card")
    document = card_to_document(window.workspace.card_context(demo_card.card_id))  # type: ignore[arg-type]
    document["vessel"] = {"name": NAME, "imo": "", "call_sign": CALL_SIGN}
    document["compass"]["serial"] = SERIAL
    path = tmp_path / "bold.json"
    path.write_text(json.dumps(document), encoding="utf-8")
    assert window.import_file(str(path))
    compass = window.navigator.current()
    assert compass is not None and compass.compass_id is not None
    assert window.workspace.log.vessel(compass.vessel_id).name == NAME
    return compass.compass_id


def test_the_wizards_show_the_vessel_and_compass_as_typed(
    window: MainWindow, qtbot: QtBot, tmp_path: Path
) -> None:
    compass_id = _import_bold_card(window, tmp_path)
    label = window.workspace.log.compass(compass_id).label
    for kind in ("full", "lambda", "update"):
        wizard = window.start_wizard(kind)
        assert wizard is not None, kind
        qtbot.waitExposed(wizard)
        start = wizard.currentPage()
        header = _labels_showing(start, NAME)
        assert header, kind  # the header names the vessel literally...
        assert label in _shown(header[0].text(), header[0].textFormat())  # ...and the compass
        assert header[0].textFormat() == Qt.TextFormat.RichText  # our bold, their text escaped
        assert not _rendered_as_markup(wizard), kind
        if kind == "update":
            _problems_quote_input_literally(wizard, qtbot)
        wizard.reject()
        qtbot.waitUntil(lambda w=wizard: not w.isVisible())


def _problems_quote_input_literally(wizard: QWidget, qtbot: QtBot) -> None:
    """The update wizard up to its observation page: a heading typed as markup is quoted as typed."""
    start = wizard.currentPage()
    qtbot.keyClicks(start.observer, "<b>obs</b>")
    wizard.next()
    shore = wizard.currentPage()
    qtbot.keyClicks(shore.readings, "44.4 44.5")
    wizard.next()
    observation = wizard.currentPage()
    assert observation.page_name == "observation"
    qtbot.keyClicks(observation.editor.edits["compass"], "<b>x</b>")
    problem = observation.editor.message
    assert problem.textFormat() == Qt.TextFormat.PlainText
    assert "'<b>x</b>'" in problem.text()


def test_the_converter_quotes_a_bad_heading_as_typed(window: MainWindow, qtbot: QtBot) -> None:
    converter = window.converter
    converter.compass.clear()
    qtbot.keyClicks(converter.compass, "<b>x</b>")
    assert converter.message.textFormat() == Qt.TextFormat.PlainText
    assert "'<b>x</b>'" in converter.message.text()
    assert window.accuracy_view.result.textFormat() == Qt.TextFormat.PlainText
