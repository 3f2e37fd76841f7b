"""On the bridge at night: the three wizards for an officer alone, tired, on a small screen.

Each test walks every page of a wizard (tests/ui/test_wizard_walk.py) and
looks at it as the officer would: what fits at 1280 × 720, what the keys do,
what the words say, and that a wizard closed anywhere comes back as it was.
"""

from __future__ import annotations

import os
import re
from pathlib import Path

import pytest
from PySide6.QtCore import Qt
from PySide6.QtGui import QTextDocument
from PySide6.QtWidgets import (
    QAbstractButton,
    QApplication,
    QCheckBox,
    QComboBox,
    QLabel,
    QLineEdit,
    QMessageBox,
    QRadioButton,
    QSpinBox,
    QWidget,
    QWizard,
)
from pytestqt.qtbot import QtBot

from compass_gui.ui.main_window import MainWindow
from compass_gui.ui.wizards.common import LIST_ROWS, SMALL_SCREEN, FlowWizard, ObservationList
from tests.ui.helpers import when_modal
from tests.ui.test_wizard_walk import KINDS, fields_of, visible_texts, walk, walk_to
from tests.ui.test_wizards import _start, _tick, _type

WIDTH, HEIGHT = SMALL_SCREEN


def _settle() -> None:
    for _ in range(3):
        QApplication.processEvents()


def _shown_text(widget: QWidget, text: str) -> str:
    """What the widget really shows of ``text``: rich text rendered, a mnemonic "&" taken away."""
    if isinstance(widget, QLabel):
        rich = widget.textFormat() == Qt.TextFormat.RichText or (
            widget.textFormat() == Qt.TextFormat.AutoText and "<" in text
        )
        if rich:
            document = QTextDocument()
            document.setHtml(text)
            return document.toPlainText()
        if widget.buddy() is None:
            return text  # a label without a buddy shows its "&" as it is
    if (
        isinstance(widget, QLabel | QAbstractButton)
        or widget.metaObject().className() == "QGroupBox"
    ):
        return text.replace("&&", "\0").replace("&", "").replace("\0", "&")
    return text  # table headings show every character


def _page_texts(wizard: FlowWizard) -> list[tuple[QWidget, str]]:
    page = wizard.currentPage()
    texts = [(page, page.title()), (page, page.subTitle())]
    texts += [(w, _shown_text(w, t)) for w, t in visible_texts(page)]
    for which in (
        QWizard.WizardButton.NextButton,
        QWizard.WizardButton.FinishButton,
        QWizard.WizardButton.CancelButton,
    ):
        button = wizard.button(which)
        if button.isVisible():
            texts.append((button, _shown_text(button, button.text())))
    back = wizard.back_button
    if back.isVisible():
        texts.append((back, _shown_text(back, back.text())))
    return texts


# --- 7. small screens ----------------------------------------------------------------------------


def assert_fits_small_screen(wizard: FlowWizard, where: str) -> int:
    """The wizard made 1280 × 720 shows its page whole; returns how many observation lists it has."""
    wizard.resize(WIDTH, HEIGHT)
    _settle()
    page = wizard.currentPage()
    minimum = wizard.minimumSize().expandedTo(wizard.minimumSizeHint())
    assert minimum.width() <= WIDTH and minimum.height() <= HEIGHT, (where, minimum)
    assert wizard.size().toTuple() == (WIDTH, HEIGHT), where  # it could be made that small
    page_minimum = page.minimumSizeHint()
    assert page_minimum.width() <= page.width() and page_minimum.height() <= page.height(), where
    # nothing clipped: every widget inside the page, every wrapped label as tall as its text
    for child in page.findChildren(QWidget):
        if not child.isVisibleTo(page) or child.isWindow():
            continue
        if (
            not isinstance(child.parentWidget(), type(page)) and child.parentWidget() is not page
        ) and not isinstance(child, QLabel):
            continue  # the parts inside a field, a plot, a table
        box = child.rect().translated(child.mapTo(page, child.rect().topLeft()))
        assert page.rect().contains(box), (where, type(child).__name__, box, page.rect())
        if isinstance(child, QLabel) and child.wordWrap() and child.text():
            assert child.height() >= child.heightForWidth(child.width()), (where, child.text())
    lists = 0
    for table in page.findChildren(ObservationList):
        if table.isVisibleTo(page):
            lists += 1
            assert table.visible_rows() >= LIST_ROWS, (where, table.visible_rows())
    return lists


@pytest.mark.parametrize("kind", KINDS)
def test_every_page_fits_1280_by_720_and_lists_show_eight_rows(
    window: MainWindow, qtbot: QtBot, kind: str, tmp_path: Path
) -> None:
    shots = Path(os.environ.get("COMPASS_WIZARD_SHOTS", tmp_path))
    shots.mkdir(parents=True, exist_ok=True)
    walked = walk(qtbot, window, kind)
    opened = walked.wizard.size()
    assert opened.width() <= WIDTH and opened.height() <= HEIGHT, opened  # before: 900 × 720 …
    lists_seen = 0
    for number, wizard in enumerate(walked):
        page = wizard.currentPage()
        lists_seen += assert_fits_small_screen(wizard, f"{kind}/{page.page_name}")
        wizard.grab().save(str(shots / f"{kind}-{number:02d}-{page.page_name}.png"))
    assert (
        lists_seen or kind == "update"
    )  # the observation lists were looked at (the update has none)
    walked.wizard.reject()


# --- 3. the mnemonic "&" and the first field; 6. plain words ------------------------------------

_FORBIDDEN = [
    (re.compile(r"seed", re.IGNORECASE), "the paper's name"),
    (re.compile(r"\beq\.", re.IGNORECASE), "an equation's number"),
    (re.compile(r"\(\s*\d{1,2}\s*\)"), "an equation's number"),
    (re.compile(r"m_|m<sub>|M<sub>δ|M_δ|m_δ"), "a symbol of the accuracy formulas"),
    (re.compile(r"H_k|H<sub>k|λH"), "a symbol of the deflector formulas"),
    (re.compile(r"(?<![\w'’.])d(?![\w'’])"), "the variation's symbol"),
]


@pytest.mark.parametrize("kind", KINDS)
def test_no_page_shows_a_literal_ampersand_or_the_paper_s_notation(
    window: MainWindow, qtbot: QtBot, kind: str
) -> None:
    literal: list[str] = []
    notation: list[str] = []
    for wizard in walk(qtbot, window, kind):
        _settle()
        page = wizard.currentPage()
        texts = _page_texts(wizard)
        plot = getattr(page, "plot", None)
        if plot is not None and hasattr(plot, "getPlotItem"):
            for side in ("left", "bottom"):
                texts.append((plot, str(plot.getPlotItem().getAxis(side).labelText)))
        for widget, text in texts:
            if "&" in text:
                literal.append(f"{kind}/{page.page_name}: {text!r} ({type(widget).__name__})")
            for pattern, what in _FORBIDDEN:
                if pattern.search(text):
                    notation.append(f"{kind}/{page.page_name}: {what} in {text!r}")
    assert not literal, literal
    assert not notation, notation
    wizard.reject()


def _expected_first_field(page: QWidget) -> QWidget | None:
    """The top-left field of the page open to typing (a filled text field is passed over)."""
    kinds = (QLineEdit, QSpinBox, QComboBox, QCheckBox, QRadioButton)
    fields = [
        w
        for w in page.findChildren(QWidget)
        if isinstance(w, kinds)
        and w.isVisibleTo(page)
        and w.isEnabled()
        and not isinstance(w.parentWidget(), QSpinBox | QComboBox)
    ]
    fields.sort(
        key=lambda w: (w.mapTo(page, w.rect().topLeft()).y(), w.mapTo(page, w.rect().topLeft()).x())
    )
    open_fields = [w for w in fields if not (isinstance(w, QLineEdit) and w.text())]
    candidates = open_fields or fields
    return candidates[0] if candidates else None


@pytest.mark.parametrize("kind", KINDS)
def test_every_page_opens_with_the_cursor_in_its_first_field(
    window: MainWindow, qtbot: QtBot, kind: str
) -> None:
    for wizard in walk(qtbot, window, kind):
        page = wizard.currentPage()
        expected = _expected_first_field(page)
        if expected is None:  # a page of results: Enter goes on
            expected = wizard.button(
                QWizard.WizardButton.FinishButton
                if wizard.button(QWizard.WizardButton.FinishButton).isVisible()
                else QWizard.WizardButton.NextButton
            )
        qtbot.waitUntil(lambda e=expected: QApplication.focusWidget() is e, timeout=2000)
    wizard.reject()


# --- 8. F1 --------------------------------------------------------------------------------------


@pytest.mark.parametrize("kind", KINDS)
def test_f1_on_every_page_opens_the_manual_at_its_section(
    window: MainWindow, qtbot: QtBot, kind: str
) -> None:
    from compass_gui.ui import manual

    for wizard in walk(qtbot, window, kind):
        _settle()
        page = wizard.currentPage()
        section = f"{kind}-{page.page_name}"
        assert section in manual.SECTIONS
        qtbot.keyClick(QApplication.focusWidget() or wizard, Qt.Key.Key_F1)
        shown = manual._window
        assert shown is not None and shown.isVisible(), section
        anchors = shown.anchors()
        assert shown.browser.textCursor().position() == anchors[section], section
        shown.close()
        wizard.activateWindow()
    wizard.reject()


# --- 3. Escape ----------------------------------------------------------------------------------


def _escape(qtbot: QtBot, wizard: FlowWizard) -> None:
    """Escape where the wizard's keyboard is (its field with the cursor)."""
    qtbot.keyClick(wizard.focusWidget() or wizard, Qt.Key.Key_Escape)


def test_escape_with_nothing_typed_closes_at_once(window: MainWindow, qtbot: QtBot) -> None:
    walked = walk(qtbot, window, "update")
    wizard = walked.wizard
    qtbot.waitUntil(lambda: isinstance(QApplication.focusWidget(), QLineEdit))
    _escape(qtbot, wizard)
    assert not wizard.isVisible()  # no question, nothing to lose


def test_escape_after_typing_asks_and_says_the_survey_is_kept(
    window: MainWindow, qtbot: QtBot
) -> None:
    walked = walk(qtbot, window, "update")
    wizard = walked.wizard
    _type(qtbot, wizard.currentPage().observer, "Second officer")
    seen: list[str] = []

    def keep(box: QWidget) -> None:
        assert isinstance(box, QMessageBox)
        seen.append(f"{box.text()} {box.informativeText()}")
        next(b for b in box.buttons() if "Keep" in b.text()).click()

    when_modal(keep)
    _escape(qtbot, wizard)
    qtbot.waitUntil(lambda: bool(seen))
    assert "Close the wizard?" in seen[0] and "kept" in seen[0] and "resumed" in seen[0]
    assert wizard.isVisible()  # kept working

    when_modal(lambda box: next(b for b in box.buttons() if "Close" in b.text()).click())
    _escape(qtbot, wizard)
    qtbot.waitUntil(lambda: not wizard.isVisible())
    survey = window.workspace.log.survey(wizard.flow.survey.id)
    assert survey.status == "open" and survey.state["fields"]["observer"] == "Second officer"


def test_escape_asks_on_a_page_left_untouched_once_an_observation_is_recorded(
    window: MainWindow, qtbot: QtBot
) -> None:
    walked = walk(qtbot, window, "lambda")
    steps = iter(walked)
    for _ in range(
        3
    ):  # start, shore (a reading recorded), the ship page shown: nothing typed there
        wizard = next(steps)
    assert wizard.currentPage().page_name == "ship"
    asked: list[QWidget] = []
    when_modal(
        lambda box: (
            asked.append(box),
            next(b for b in box.buttons() if "Keep" in b.text()).click(),
        )
    )
    _escape(qtbot, wizard)
    qtbot.waitUntil(lambda: bool(asked))
    assert wizard.isVisible()
    wizard.reject()


# --- 4. resume: every field as it was typed; Back after it ---------------------------------------

_TYPED = {
    "observer": "Mate on watch",
    "position": "54 22N 018 40E",
    "field_h": "18.5",
    "field_z": "47.2",
    "dip": "68.5",
    "circuits": "degaussing off",
    "remarks": "cranes stowed",
    "notes": "calm",
    "m_deviation": "0.4",
    "m_force": "1.5",
    "m_shore": "1",
    "m_lambda": "0.5",
    "time": "2026-06-01 10:00Z",  # an observation's time (UTC)
}


def _type_everything(qtbot: QtBot, page: QWidget) -> None:
    """Type into every field of the page shown (what the walk needs afterwards stays valid)."""
    for widget in page.input_fields():  # type: ignore[attr-defined]
        name = widget.objectName()
        if isinstance(widget, QSpinBox):
            widget.setFocus()
            for _ in range(3):
                qtbot.keyClick(widget, Qt.Key.Key_Up)
        elif isinstance(widget, QComboBox):
            if name == "red_end":
                widget.setFocus()
                qtbot.keyClick(widget, Qt.Key.Key_Down)
        elif isinstance(widget, QCheckBox | QRadioButton):
            if not widget.isChecked():
                _tick(qtbot, widget)
        elif isinstance(widget, QLineEdit):
            text = _TYPED.get(name)
            if text is None and name in ("compass", "deviation", "readings", "place", ""):
                text = {"compass": "045", "deviation": "1.5E", "readings": "41.2"}.get(name)
                text = text or (widget.text() or "Gdansk roads") + " 1"
                if name == "" and page.page_name in ("shore",):  # type: ignore[attr-defined]
                    text = widget.text() or "44.4"
            _type(qtbot, widget, text or f"{name} as typed")


def _resume(window: MainWindow, kind: str) -> FlowWizard:
    when_modal(lambda box: next(b for b in box.buttons() if "Resume" in b.text()).click())
    return _start(window, kind)


@pytest.mark.parametrize("kind", KINDS)
def test_a_wizard_closed_on_any_page_resumes_with_every_field_as_typed_and_back_works(
    window: MainWindow, qtbot: QtBot, kind: str
) -> None:
    walked = walk(qtbot, window, kind)
    pages = 0
    for wizard in walked:
        page = wizard.currentPage()
        name = page.page_name
        before: dict[str, str] | None = None
        if wizard.back_button.isVisible():
            qtbot.mouseClick(wizard.back_button, Qt.MouseButton.LeftButton)
            before = fields_of(wizard.currentPage())
            previous = wizard.currentPage().page_name
            walked.next()
            assert wizard.currentPage().page_name == name
        _type_everything(qtbot, wizard.currentPage())
        typed = fields_of(wizard.currentPage())
        wizard.close()

        wizard = _resume(window, kind)
        walked.wizard = wizard
        assert wizard.currentPage().page_name == name
        assert fields_of(wizard.currentPage()) == typed, name
        if before is not None:
            qtbot.mouseClick(wizard.back_button, Qt.MouseButton.LeftButton)
            assert wizard.currentPage().page_name == previous
            assert fields_of(wizard.currentPage()) == before, previous
            walked.next()
            assert wizard.currentPage().page_name == name
            assert fields_of(wizard.currentPage()) == typed, name
        pages += 1
    assert pages == len(wizard.flow.PAGES) + (1 if kind == "full" else 0)
    wizard.reject()


# --- 1, 2. the gyro error as written, typed once ------------------------------------------------


def test_the_gyro_error_shows_its_convention_reads_low_and_high_and_is_kept_to_the_check(
    window: MainWindow, qtbot: QtBot
) -> None:
    from tests.ui.test_wizards import _fill

    walked = walk(qtbot, window, "update")
    steps = iter(walked)
    for _ in range(3):
        wizard = next(steps)  # start, shore typed: on the observation page
    editor = wizard.currentPage().editor
    _fill(
        qtbot,
        editor,
        source="gyro",
        compass="063",
        gyro_heading="070.0",
        variation="2.5E",
        readings="41.2",
    )
    convention = editor.gyro_convention
    assert convention.isVisible() and convention.text() == "gyro reads low → add"
    assert convention.parentWidget() is editor.edits["gyro_error"].parentWidget()  # beside it
    _fill(qtbot, editor, gyro_error="0.4 low")
    assert "+0.4°" in editor.formula.text() and "gyro error" in editor.formula.text()
    _fill(qtbot, editor, gyro_error="0.4H")
    assert "-0.4°" in editor.formula.text()
    _fill(qtbot, editor, gyro_error="0.4 hi")
    problem = wizard.currentPage().problem.text()
    assert "Gyro error" in problem and "0.4 low" in problem
    _fill(qtbot, editor, gyro_error="0.4L")
    walked.next()
    for _ in ("result", "adjust", "check"):
        page = wizard.currentPage()
        if page.page_name == "check":
            break
        if page.page_name == "adjust":
            page.moved.setChecked(True)
        walked.next()
    check = wizard.currentPage().editor
    assert check.current_source() == "gyro"  # before: "typed directly", everything again
    assert check.edits["gyro_error"].text() == "0.4L" and check.edits["variation"].text() == "2.5E"
    assert wizard.button(QWizard.WizardButton.NextButton).isEnabled()  # carried is not typed
    wizard.reject()


def test_a_swing_by_gyro_types_the_error_and_variation_once(
    window: MainWindow, qtbot: QtBot
) -> None:
    from tests.ui.test_wizards import _fill

    wizard = walk_to(qtbot, window, "full", "swing")
    page = wizard.currentPage()
    _fill(
        qtbot,
        page.editor,
        source="gyro",
        compass="000",
        gyro_heading="001.0",
        gyro_error="0.4L",
        variation="1.0W",
    )
    qtbot.keyClick(page.editor.edits["gyro_heading"], Qt.Key.Key_Return)  # Enter adds it
    assert page.list.rowCount() == 1
    for heading in (45, 90):
        assert page.editor.current_source() == "gyro"
        assert page.editor.edits["gyro_error"].text() == "0.4L"
        assert page.editor.edits["variation"].text() == "1.0W"
        _fill(qtbot, page.editor, compass=f"{heading:03d}", gyro_heading=f"{heading + 1:03d}")
        qtbot.keyClick(page.editor.edits["gyro_heading"], Qt.Key.Key_Return)
    assert page.list.rowCount() == 3
    assert page.list.item(0, 1).text() == "+2.4°"  # 001.0 + 0.4 − (−1.0) − 000
    wizard.reject()


# --- 3. Enter in the corrector's position; 5. the aim of the update's correctors; 9. conditions ---


def test_enter_in_the_corrector_position_sets_the_step(window: MainWindow, qtbot: QtBot) -> None:
    walked = walk(qtbot, window, "full")
    steps = iter(walked)
    for _ in range(4):
        wizard = next(steps)  # the first Airy step observed: its corrector's position asked
    page = wizard.currentPage()
    assert page.position_box.isVisible()
    qtbot.waitUntil(
        lambda: QApplication.focusWidget() is page.c_editor.count
    )  # the cursor is there
    _type(qtbot, page.c_editor.position, "tray 2")
    qtbot.keyClick(page.c_editor.position, Qt.Key.Key_Return)
    assert not page.position_box.isVisible() and "Step 2" in page.step_label.text()
    assert page.flow.airy_done[0].positions["c_magnets"]["position"] == "tray 2"
    wizard.reject()


def test_the_update_says_what_the_compass_must_read_and_the_card_has_its_conditions(
    window: MainWindow, qtbot: QtBot
) -> None:
    walked = walk(qtbot, window, "update")
    for wizard in walked:
        page = wizard.currentPage()
        if page.page_name == "adjust":
            target_b, target_c = page.flow.adjust_targets()
            assert "until the compass reads" in page.b.text()
            assert f"{target_b.compass_deg:05.1f}°" in page.b.text()
            assert f"{target_c.compass_deg:05.1f}°" in page.c.text()
        if page.page_name == "finish":
            break
    boxes = page.conditions.edits
    for name, text in {
        "position": "54 22N",
        "field_h": "18.5",
        "field_z": "47,2",
        "circuits": "off",
        "remarks": "upright",
    }.items():
        _type(qtbot, boxes[name], text)
    _type(qtbot, boxes["dip"], "95")
    assert "Dip" in page.problem.text()
    assert not wizard.button(QWizard.WizardButton.FinishButton).isEnabled()
    _type(qtbot, boxes["dip"], "")
    with qtbot.waitSignal(wizard.card_made) as made:
        qtbot.mouseClick(
            wizard.button(QWizard.WizardButton.FinishButton), Qt.MouseButton.LeftButton
        )
    conditions = made.args[0].conditions
    assert (conditions.position, conditions.field_h_ut, conditions.field_z_ut) == (
        "54 22N",
        18.5,
        47.2,
    )
    assert (conditions.circuits, conditions.remarks, conditions.dip_deg) == ("off", "upright", None)
    assert conditions.delta_source == "deviation typed directly"
