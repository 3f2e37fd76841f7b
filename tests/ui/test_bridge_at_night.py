"""Issue 11, "On the bridge at night": the window on a small screen, by keyboard, in plain words.

Each test drives the real window: it is shown at 1280 × 720, typed into, its
buttons pressed and its keys struck.
"""

from __future__ import annotations

import re
from collections.abc import Iterator

import pytest
from PySide6.QtCore import QPoint, QRect, QSize, Qt
from PySide6.QtWidgets import (
    QAbstractButton,
    QAbstractItemView,
    QApplication,
    QComboBox,
    QDialog,
    QDockWidget,
    QGroupBox,
    QLabel,
    QMenu,
    QMessageBox,
    QTableWidget,
    QTabWidget,
    QWidget,
)
from pytestqt.qtbot import QtBot

from compass_gui.core.angles import format_heading
from compass_gui.core.converter import convert
from compass_gui.ui.lazy_plot import LazyPlot
from compass_gui.ui.main_window import MainWindow
from compass_gui.ui.navigator import NavigatorItem
from compass_gui.ui.palettes import PALETTES
from tests.ui.helpers import when_modal

SCREEN = QSize(1280, 720)


def _cards(window: MainWindow) -> list[NavigatorItem]:
    return [data for _, data in window.navigator.items() if data.kind == "card"]


def _at_1280(window: MainWindow, qtbot: QtBot) -> None:
    """The window at exactly 1280 × 720, its plots built (they come after the first paint)."""
    window.resize(SCREEN)
    qtbot.waitUntil(lambda: window.size() == SCREEN)
    qtbot.waitUntil(lambda: all(slot.built for slot in window.findChildren(LazyPlot)))
    QApplication.processEvents()


def _on_screen(widget: QWidget, top: QWidget) -> tuple[QRect, QRect]:
    """The widget's rectangle in ``top``'s coordinates, whole and as its ancestors clip it."""
    whole = QRect(widget.mapTo(top, QPoint(0, 0)), widget.size())
    clipped = QRect(whole)
    parent = widget.parentWidget()
    while parent is not None and parent is not top:
        clipped = clipped.intersected(QRect(parent.mapTo(top, QPoint(0, 0)), parent.size()))
        parent = parent.parentWidget()
    return whole, clipped.intersected(top.rect())


# the parts of a view a person reads or presses (the insides of a table or a plot are theirs)
PARTS = (QLabel, QAbstractButton, QComboBox, QAbstractItemView)


def _parts(view: QWidget) -> list[QWidget]:
    plots = [slot.widget() for slot in view.findChildren(LazyPlot)]
    inside = (QAbstractItemView, QComboBox, *(type(p) for p in plots))
    found = []
    for widget in [*view.findChildren(QWidget), *plots]:
        if not widget.isVisibleTo(view) or not (isinstance(widget, PARTS) or widget in plots):
            continue
        parent = widget.parentWidget()
        nested = False
        while parent is not None and parent is not view:
            if isinstance(parent, inside):
                nested = True
            parent = parent.parentWidget()
        if not nested and widget not in found:
            found.append(widget)
    return found


def _clipped_label(label: QLabel) -> str:
    """Why the label's text does not fit it ('' if it does)."""
    if not label.text():
        return ""
    size = label.contentsRect().size()
    if label.wordWrap():
        needed = label.heightForWidth(label.width())
        return f"needs {needed} px high, has {label.height()}" if needed > label.height() else ""
    hint = label.sizeHint()
    if hint.width() > label.width() or hint.height() > label.height() + 1:
        return f"needs {hint.width()}×{hint.height()}, has {size.width()}×{size.height()}"
    return ""


def _check_view(view: QWidget) -> list[str]:
    """What is clipped or overlapping among the view's parts."""
    problems = []
    parts = _parts(view)
    rects = {}
    for part in parts:
        whole, clipped = _on_screen(part, view)
        name = f"{type(part).__name__} {getattr(part, 'text', lambda: '')()!r:.40}"
        if whole != clipped:
            problems.append(f"{name} is cut off: {whole} shows only {clipped}")
        if isinstance(part, QLabel) and (why := _clipped_label(part)):
            problems.append(f"{name} is clipped: {why}")
        rects[part] = (name, whole)
    for i, a in enumerate(parts):
        for b in parts[i + 1 :]:
            if a.isAncestorOf(b) or b.isAncestorOf(a):
                continue
            (name_a, rect_a), (name_b, rect_b) = rects[a], rects[b]
            if rect_a.intersects(rect_b):
                problems.append(f"{name_a} {rect_a} overlaps {name_b} {rect_b}")
    return problems


def test_qt_draws_an_ampersand_without_a_buddy(qtbot: QtBot) -> None:
    """What the mnemonic test below relies on: a label without a buddy shows '&' as it is."""
    plain, literal, mnemonic = QLabel("Name"), QLabel("&Name"), QLabel("&Name")
    for label in (plain, literal, mnemonic):
        qtbot.addWidget(label)
    mnemonic.setBuddy(plain)
    assert literal.sizeHint().width() > plain.sizeHint().width()  # the '&' is drawn
    assert mnemonic.sizeHint().width() == plain.sizeHint().width()  # it underlines the N


# --- 1. small screens -------------------------------------------------------------------


def test_the_window_and_its_tabs_fit_1280_by_720(window: MainWindow, qtbot: QtBot) -> None:
    hint = window.minimumSizeHint()
    assert hint.width() <= SCREEN.width() and hint.height() <= SCREEN.height(), hint
    _at_1280(window, qtbot)
    for index in range(window.tabs.count()):
        window.tabs.setCurrentIndex(index)
        QApplication.processEvents()
        tab = window.tabs.widget(index)
        need = tab.minimumSizeHint()
        assert need.width() <= tab.width() and need.height() <= tab.height(), (index, need)
        assert _check_view(tab) == [], window.tabs.tabText(index)
    # the side panels: shown, whole, beside the card
    for dock in (window.navigator_dock, window.converter_dock):
        assert dock.isVisible()
        whole, clipped = _on_screen(dock, window)
        assert whole == clipped, dock.windowTitle()
        assert not whole.intersects(
            QRect(window.tabs.mapTo(window, QPoint(0, 0)), window.tabs.size())
        )
    converter = window.converter
    assert converter.minimumSizeHint().height() <= converter.height()
    assert _check_view(converter) == []


@pytest.mark.parametrize("which", ["update card", "full card", "unfinished survey"])
def test_the_card_view_at_1280_by_720_overlaps_and_clips_nothing(
    window: MainWindow, qtbot: QtBot, which: str
) -> None:
    cards = _cards(window)
    if which == "full card":
        window.navigator.setCurrentItem(window.navigator.item_for(cards[-1]))
    if which == "unfinished survey":  # the header's extra line, with its button
        window.workspace.start_flow("update", cards[0].compass_id or 0)
        window.refresh()
        assert window.card_view.unfinished.isVisible()
    _at_1280(window, qtbot)
    view = window.card_view
    assert _check_view(view) == []
    # the text beside the tables is all in sight: its column does not need to scroll
    assert view.side.verticalScrollBar().maximum() == 0
    # the tables take the height: at least ten rows of each are in sight
    table = view.by_compass
    assert (
        table.rowAt(table.viewport().height() - 1) >= 9
        or table.rowAt(table.viewport().height() - 1) == -1
    )


def _dialogs(window: MainWindow) -> Iterator[tuple[str, object]]:
    yield "vessel", window.add_vessel_action.trigger
    yield "compass", window.add_compass_action.trigger
    yield "settings", window.edit_settings  # Tools → Settings… (its action's text is translated)
    yield "backup", window.restore_action.trigger


def _first_fields(dialog: QWidget) -> QWidget:
    from compass_gui.ui.backup_dialog import BackupDialog

    if isinstance(dialog, BackupDialog):
        return dialog.table
    return dialog.first_field()  # type: ignore[attr-defined, no-any-return]


def test_every_dialog_fits_opens_in_its_first_field_and_shows_no_ampersand(
    window: MainWindow, qtbot: QtBot
) -> None:
    check_dialogs(window, qtbot)


def check_dialogs(window: MainWindow, qtbot: QtBot) -> None:
    """Each dialog of the window fits 1280 × 720, clips no label, opens in its first field."""
    window.workspace.backup()  # so that File → Restore has a list to show
    window.navigator.setCurrentItem(window.navigator.topLevelItem(0))
    for name, open_it in _dialogs(window):
        seen: dict[str, object] = {}

        def look(dialog: QWidget, seen: dict[str, object] = seen) -> None:
            qtbot.waitUntil(lambda: QApplication.focusWidget() is not None)
            QApplication.processEvents()
            seen["focus"] = QApplication.focusWidget()
            seen["first"] = _first_fields(dialog)
            seen["size"] = dialog.minimumSizeHint()
            seen["shown"] = dialog.size()
            seen["problems"] = [
                f"{label.text()!r}: {why}"
                for label in dialog.findChildren(QLabel)
                if label.isVisible() and (why := _clipped_label(label))
            ]
            seen["ampersands"] = _ampersands(dialog)
            assert isinstance(dialog, QDialog)
            dialog.reject()

        when_modal(look)
        open_it()  # type: ignore[operator]
        assert seen, name
        assert seen["focus"] is seen["first"], (name, seen["focus"])
        for size in (seen["size"], seen["shown"]):
            assert size.width() <= SCREEN.width() and size.height() <= SCREEN.height(), name  # type: ignore[attr-defined]
        assert seen["problems"] == [], name
        assert seen["ampersands"] == [], name


# --- 3. no literal "&" ----------------------------------------------------------------


def _ampersands(top: QWidget) -> list[str]:
    """Every text under ``top`` where Qt would draw an '&' that was meant as a mnemonic."""
    found = []
    if isinstance(top, QDialog | QDockWidget) and "&" in top.windowTitle():
        found.append(f"title {top.windowTitle()!r}")
    for label in top.findChildren(QLabel):
        text = re.sub(r"&(amp|lt|gt|quot|#\d+);", "", label.text())
        if "&" in text and label.buddy() is None:
            found.append(f"label {label.text()!r}")
    for dock in top.findChildren(QDockWidget):
        if "&" in dock.windowTitle():
            found.append(f"dock {dock.windowTitle()!r}")
    for tabs in top.findChildren(QTabWidget):
        found += [f"tab {t!r}" for i in range(tabs.count()) if "&&" in (t := tabs.tabText(i))]
    for box in top.findChildren(QGroupBox):
        if "&&" in box.title():
            found.append(f"group {box.title()!r}")
    for button in top.findChildren(QAbstractButton):
        if "&&" in button.text():
            found.append(f"button {button.text()!r}")
    for table in top.findChildren(QTableWidget):
        for column in range(table.columnCount()):
            item = table.horizontalHeaderItem(column)
            if item is not None and "&" in item.text():
                found.append(f"heading {item.text()!r}")
    return found


def test_no_mnemonic_shows_as_a_literal_ampersand(window: MainWindow, qtbot: QtBot) -> None:
    window.workspace.start_flow("update", _cards(window)[0].compass_id or 0)
    window.refresh()  # the unfinished line and its Resume button too
    assert _ampersands(window) == []

    def walk(menu: QMenu) -> list[str]:
        bad = []
        for action in menu.actions():
            if "&&" in action.text() or action.text().endswith("&"):
                bad.append(action.text())
            if action.menu() is not None:
                bad += walk(action.menu())  # type: ignore[arg-type]
        return bad

    menus = [a.menu() for a in window.menuBar().actions() if a.menu() is not None]
    assert menus and sum((walk(m) for m in menus), []) == []  # type: ignore[arg-type]


# --- 2. the converter -----------------------------------------------------------------------


def test_the_converter_clears_its_results_on_a_bad_entry_and_says_why(
    window: MainWindow, qtbot: QtBot
) -> None:
    converter = window.converter
    model = window.context.model  # type: ignore[union-attr]
    converter.variation.clear()
    qtbot.keyClicks(converter.variation, "2E")
    qtbot.keyClicks(converter.compass, "090")
    expected = convert(model, 2.0, compass=90.0)
    assert converter.magnetic.text() == format_heading(expected.magnetic_deg)
    assert converter.deviation.text() != "—" and converter.message.text() == ""

    qtbot.keyClicks(converter.compass, "x")  # "090x"
    assert converter.magnetic.text() == converter.true.text() == ""
    assert converter.deviation.text() == "—"
    assert converter.message.text().startswith("Compass heading: cannot read '090x'")
    colours = window.palettes.colours
    assert colours.warning in converter.message.styleSheet()
    # under the fields
    assert converter.message.geometry().top() >= converter.true.geometry().bottom()

    qtbot.keyClick(converter.compass, Qt.Key.Key_Backspace)  # good again
    assert converter.magnetic.text() == format_heading(expected.magnetic_deg)
    assert converter.message.text() == ""
    qtbot.keyClicks(converter.variation, "Q")  # "2EQ"
    assert converter.magnetic.text() == converter.true.text() == ""
    assert converter.message.text().startswith("Variation:")

    window.set_palette("night")
    assert PALETTES["night"].warning in converter.message.styleSheet()


def test_the_converter_follows_the_card_selected_and_converts_nothing_without_one(
    window: MainWindow, qtbot: QtBot
) -> None:
    converter = window.converter
    converter.variation.clear()
    qtbot.keyClicks(converter.variation, "0")
    qtbot.keyClicks(converter.compass, "090")
    first = _cards(window)[-1]
    window.navigator.setCurrentItem(window.navigator.item_for(first))
    card = window.workspace.card_context(first.card_id or 0)
    assert f"card {card.number} of {card.card.issued.isoformat()}" in converter.card_label.text()
    assert converter.magnetic.text() == format_heading(
        convert(card.model, 0.0, compass=90.0).magnetic_deg
    )

    vessel = window.workspace.add_vessel("Nordic Star")
    window.refresh(NavigatorItem("vessel", vessel.key))  # no compass, no card
    assert window.context is None
    assert converter.magnetic.text() == converter.true.text() == ""
    assert converter.deviation.text() == "—"
    assert "No card" in converter.card_label.text()
    assert "Nothing is converted" in converter.message.text()
    assert not converter.compass.isEnabled()


# --- 4. unfinished surveys ----------------------------------------------------------------


def _no_question(qtbot: QtBot) -> list[str]:
    """Close (and record) a message box if one is shown; the wizard itself is left alone."""
    asked: list[str] = []

    def look(widget: QWidget) -> None:
        if isinstance(widget, QMessageBox):
            asked.append(widget.text())
            widget.reject()

    when_modal(look, timeout_ms=2000)
    return asked


def test_an_unfinished_survey_shows_and_resumes_without_a_question(
    window: MainWindow, qtbot: QtBot
) -> None:
    compass_id = _cards(window)[0].compass_id or 0
    flow = window.workspace.start_flow("update", compass_id)
    survey = flow.survey
    window.refresh()
    rows = [(item, key) for item, key in window.navigator.items() if key.kind == "survey"]
    assert len(rows) == 1
    item, key = rows[0]
    started = survey.started.strftime("%Y-%m-%d %H:%M")
    assert item.text(0) == f"Unfinished: single-heading update of {started}"
    assert item.parent() is window.navigator.item_for(
        NavigatorItem("compass", key.vessel_id, compass_id)
    )
    view = window.card_view
    ((label, button),) = view.unfinished_rows
    assert label.isVisible() and started in label.text() and "single-heading update" in label.text()

    asked = _no_question(qtbot)
    qtbot.mouseClick(button, Qt.MouseButton.LeftButton)
    qtbot.waitUntil(lambda: window.wizard is not None and window.wizard.isVisible())
    assert asked == []
    assert window.wizard.flow.survey.id == survey.id  # type: ignore[union-attr]
    window.wizard.close()  # type: ignore[union-attr]
    qtbot.waitUntil(lambda: window.wizard is None or not window.wizard.isVisible())

    # from the navigator by keyboard: the row, Enter
    window.wizard = None
    window.navigator.setFocus()
    window.navigator.setCurrentItem(window.navigator.item_for(key))
    assert window.selected == key and view.unfinished.isVisible()  # the compass's card shown
    asked = _no_question(qtbot)
    qtbot.keyClick(window.navigator, Qt.Key.Key_Return)
    qtbot.waitUntil(lambda: window.wizard is not None and window.wizard.isVisible())
    assert asked == []
    assert window.wizard.flow.survey.id == survey.id  # type: ignore[union-attr]
    window.wizard.close()  # type: ignore[union-attr]

    window.workspace.abandon_survey("update", window.workspace.log.survey(survey.id))
    window.refresh()
    assert not [k for _, k in window.navigator.items() if k.kind == "survey"]
    assert not view.unfinished.isVisible()


# --- 5. plain words ---------------------------------------------------------------------------

# equation numbers, the paper's symbols, "the seed", and d for the variation belong in the manual
JARGON = re.compile(r"(?i:seed|eq\.|the mean\b)|\(\d{1,2}\)|m_|M_δ|H_k|Hk|λH|\bd\b")


def _texts(view: QWidget) -> list[str]:
    texts = [label.text() for label in view.findChildren(QLabel)]
    texts += [w.toolTip() for w in view.findChildren(QWidget) if w.toolTip()]
    texts += [b.text() for b in view.findChildren(QAbstractButton)]
    texts += [g.title() for g in view.findChildren(QGroupBox)]
    for table in view.findChildren(QTableWidget):
        for column in range(table.columnCount()):
            item = table.horizontalHeaderItem(column)
            texts.append(item.text() if item is not None else "")
    return texts


def test_the_views_say_it_in_plain_words_with_units_on_the_columns(
    window: MainWindow, qtbot: QtBot
) -> None:
    window.accuracy_view.m_delta.setValue(0.7)  # its result line written
    for view in (window.card_view, window.history_view, window.accuracy_view, window.converter):
        jargon = [t for t in _texts(view) if JARGON.search(re.sub(r"<[^>]+>", "", t))]
        assert jargon == [], type(view).__name__
    result = window.accuracy_view.result.text()
    assert "Expected error of B" in result and "of C" in result
    for table in (window.card_view.by_compass, window.card_view.by_magnetic):
        headings = [table.horizontalHeaderItem(c).text() for c in range(3)]  # type: ignore[union-attr]
        assert all("(°" in h for h in headings), headings
    history = window.history_view.table
    headings = [history.horizontalHeaderItem(c).text() for c in range(2, 7)]  # type: ignore[union-attr]
    assert headings == ["A (°)", "B (°)", "C (°)", "D (°)", "E (°)"]


# --- 6. help ----------------------------------------------------------------------------------


def test_f1_opens_the_manual_at_what_is_on_screen(
    window: MainWindow, qtbot: QtBot, monkeypatch: pytest.MonkeyPatch
) -> None:
    import compass_gui.ui.manual as manual

    opened: list[tuple[QWidget | None, str | None]] = []
    monkeypatch.setattr(
        manual, "show_manual", lambda parent, section=None: opened.append((parent, section))
    )
    window.activateWindow()
    for index, section in enumerate(("card", "card", "update")):
        window.tabs.setCurrentIndex(index)
        window.tabs.currentWidget().setFocus()
        qtbot.keyClick(window.tabs.currentWidget(), Qt.Key.Key_F1)
        assert opened[-1] == (window, section), index
    window.tabs.setCurrentIndex(0)
    window.converter.compass.setFocus()
    qtbot.keyClick(window.converter.compass, Qt.Key.Key_F1)
    assert opened[-1] == (window, "converter")
    help_menu = next(a.menu() for a in window.menuBar().actions() if a.text() == "&Help")
    assert window.manual_action in help_menu.actions()  # type: ignore[union-attr]
    assert len(opened) == 4


def test_the_dock_panels_close_and_come_back_from_the_view_menu(
    window: MainWindow, qtbot: QtBot
) -> None:
    for dock in (window.navigator_dock, window.converter_dock):
        features = dock.features()
        assert features & QDockWidget.DockWidgetFeature.DockWidgetClosable
        assert features & QDockWidget.DockWidgetFeature.DockWidgetFloatable
        dock.close()
        assert not dock.isVisible()
        toggle = dock.toggleViewAction()
        assert toggle in window.view_menu.actions()
        toggle.trigger()
        assert dock.isVisible()
    window.tabifyDockWidget(window.navigator_dock, window.converter_dock)
    assert window.converter_dock in window.tabifiedDockWidgets(window.navigator_dock)


def test_the_folder_in_the_status_bar_never_widens_the_window(
    window: MainWindow, qtbot: QtBot
) -> None:
    label = next(
        w for w in window.statusBar().findChildren(QLabel) if w.text().startswith("Compass log:")
    )
    assert label.minimumSizeHint().width() <= 100
    assert str(window.workspace.folder) in label.toolTip()
