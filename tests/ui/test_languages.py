"""The program in Russian and Polish: chosen by --lang, the setting or the system; switched
while it runs without losing what is typed; every text on screen translated, and fitting.
"""

from __future__ import annotations

import functools
import re
import shutil
from collections.abc import Iterator
from pathlib import Path

import pytest
from PySide6.QtCore import QCoreApplication, QLocale
from PySide6.QtWidgets import QAbstractButton, QApplication, QGroupBox, QLabel, QLineEdit, QWidget
from pytestqt.qtbot import QtBot

from compass_gui.app import build_window
from compass_gui.core import i18n
from compass_gui.core.settings import LANGUAGE
from compass_gui.store.log import DATABASE_NAME
from compass_gui.ui import language as lang
from compass_gui.ui.lazy_plot import LazyPlot
from compass_gui.ui.main_window import MainWindow
from tests.ui.test_bridge_at_night import SCREEN, _check_view, check_dialogs
from tests.ui.test_wizard_bridge import _page_texts, assert_fits_small_screen
from tests.ui.test_wizard_walk import KINDS, walk

TRANSLATED = ("ru", "pl")
TITLE = "Compass deviation — compass log"


def _window_in(qtbot: QtBot, data_dir: Path, seeded_log: Path, code: str | None) -> MainWindow:
    data_dir.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(seeded_log, data_dir / DATABASE_NAME)
    main = build_window(data_dir, language=code)
    qtbot.addWidget(main)
    main.show()
    qtbot.waitExposed(main)
    return main


@pytest.fixture(params=TRANSLATED)
def translated(
    request: pytest.FixtureRequest, qtbot: QtBot, data_dir: Path, seeded_log: Path
) -> Iterator[MainWindow]:
    """The main window started with ``--lang ru`` / ``--lang pl``."""
    main = _window_in(qtbot, data_dir, seeded_log, request.param)
    yield main
    main.tasks.wait()
    main.close()
    main.workspace.log.close()


def _tr(context: str, text: str) -> str:
    return QCoreApplication.translate(context, text)


# --- choosing the language ---------------------------------------------------------------


def test_lang_starts_the_program_in_that_language(translated: MainWindow) -> None:
    code = lang.current_language()
    assert code in TRANSLATED
    title = translated.windowTitle()
    assert title != TITLE and title == _tr("MainWindow", TITLE)
    assert QLocale().decimalPoint() == ","
    assert i18n.number(1.5, ".1f") == "1,5"  # the Qt-free layers follow
    assert lang.resolve_language("", None) == "en"  # the tests' system is English


def test_the_setting_chooses_the_language_and_lang_overrides_it(
    qtbot: QtBot, data_dir: Path, seeded_log: Path
) -> None:
    main = _window_in(qtbot, data_dir, seeded_log, None)
    assert lang.current_language() == "en" and main.windowTitle() == TITLE
    main.workspace.set_setting(LANGUAGE, "pl")
    main.close()
    main.workspace.log.close()
    again = build_window(data_dir)
    qtbot.addWidget(again)
    assert lang.current_language() == "pl"
    assert again.windowTitle() != TITLE
    again.workspace.log.close()
    override = build_window(data_dir, language="ru")
    qtbot.addWidget(override)
    assert lang.current_language() == "ru"
    override.workspace.log.close()


def test_without_a_setting_the_system_language_is_taken(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(QLocale, "system", lambda: QLocale("pl_PL"))
    assert lang.system_language() == "pl"
    assert lang.resolve_language("", None) == "pl"
    assert lang.resolve_language("ru", None) == "ru"
    assert lang.resolve_language("", "en") == "en"
    monkeypatch.setattr(QLocale, "system", lambda: QLocale("de_DE"))
    assert lang.resolve_language("", None) == "en"  # a language we do not speak: English


# --- switching while it runs --------------------------------------------------------------


def test_switching_relabels_the_window_and_keeps_the_selection_tab_and_typed_text(
    window: MainWindow, qtbot: QtBot
) -> None:
    cards = [d for _, d in window.navigator.items() if d.kind == "card"]
    window.navigator.setCurrentItem(window.navigator.item_for(cards[-1]))
    window.tabs.setCurrentIndex(1)
    field = window.converter.findChildren(QLineEdit)[0]
    qtbot.keyClicks(field, "123")
    typed = field.text()
    new = lang.switch_language(window, "ru")
    assert new is not window and new.isVisible() and not window.isVisible()
    assert new.windowTitle() == _tr("MainWindow", TITLE) != TITLE
    assert new.selected == cards[-1]
    assert new.tabs.currentIndex() == 1
    assert new.converter.findChildren(QLineEdit)[0].text() == typed
    back = lang.switch_language(new, "en")
    assert back.windowTitle() == TITLE and back.selected == cards[-1]


@pytest.mark.parametrize("kind", KINDS)
def test_switching_with_a_wizard_open_keeps_its_page_and_every_field(
    window: MainWindow, qtbot: QtBot, kind: str
) -> None:
    walked = walk(qtbot, window, kind)
    wizard = next(iter(walked))  # the first page, its fields typed in by the walk
    edits = [e for e in wizard.currentPage().findChildren(QLineEdit) if e.isVisible()]
    for number, edit in enumerate(edits):
        edit.setFocus()
        qtbot.keyClicks(edit, str(number + 1))
    page, typed = wizard.currentId(), [e.text() for e in edits]
    english_title = wizard.currentPage().title()
    new = lang.switch_language(window, "pl")
    again = new.wizard
    assert again is not None and again is not wizard and again.isVisible()
    qtbot.waitUntil(lambda: again.currentId() == page)
    assert [e.text() for e in again.currentPage().findChildren(QLineEdit) if e.isVisible()] == typed
    assert again.currentPage().title() not in ("", english_title)
    assert again.flow is wizard.flow
    again.reject()


# --- every text translated, and fitting ------------------------------------------------------

# Words that are the same in every language here: units, standards, names.
KEPT = {
    "NMEA",
    "UDP",
    "HDT",
    "HDG",
    "HDM",
    "GPS",
    "UTC",
    "WMM",
    "PDF",
    "JSON",
    "IMO",
    "SQLite",
    "Lushnikov",
    "Airy",
    "Flinders",
    "Polaris",
    "compass",
    "gui",
    "Enter",
    "Escape",
    "Ctrl",
    "Shift",
    "English",
    "Polski",
    "Demo",  # the demonstration compass's maker, "Demo Marine"
    "Marine",
}
WORD = re.compile(r"\b[A-Za-z][a-z]{3,}\b")


def _words(text: str) -> set[str]:
    return set(WORD.findall(re.sub(r"<[^>]*>|\{[^}]*\}|&", "", text)))


@functools.cache
def _vocabularies(language: str) -> tuple[set[str], set[str]]:
    """The words of the English texts, and those of their translations into ``language``."""
    from tests.i18n.test_translation_files import tools

    _, messages = tools.read_ts(tools.ts_path(language))
    english: set[str] = set()
    translated: set[str] = set()
    for message in messages:
        english |= _words(message.source)
        for form in message.forms():
            translated |= _words(form)
    return english, translated


def _english_words(text: str) -> list[str]:
    """The words of ``text`` that are English words of the program and no word of the translation."""
    english, translated = _vocabularies(lang.current_language())
    return sorted(w for w in _words(text) if w in english and w not in translated and w not in KEPT)


def _shown_texts(top: QWidget) -> list[tuple[QWidget, str]]:
    found: list[tuple[QWidget, str]] = [(top, top.windowTitle())]
    for widget in top.findChildren(QWidget):
        if not widget.isVisibleTo(top):
            continue
        if isinstance(widget, QLabel | QAbstractButton):
            found.append((widget, widget.text()))
        elif isinstance(widget, QGroupBox):
            found.append((widget, widget.title()))
        elif isinstance(widget, QLineEdit):
            found.append((widget, widget.placeholderText()))
        found.append((widget, widget.toolTip()))
    return found


def _untranslated(texts: list[tuple[QWidget, str]], data: set[str]) -> list[str]:
    """The texts with English words of the program in them, what the log holds left aside."""
    left = []
    for widget, text in texts:
        for typed in sorted(data, key=len, reverse=True):
            text = text.replace(typed, " ")
        words = _english_words(text)
        if words:
            left.append(f"{type(widget).__name__} {text[:70]!r}: {words[:4]}")
    return left


def _user_data(window: MainWindow) -> set[str]:
    """What the log holds, shown as typed in any language: names, corrector positions, notes."""
    log = window.workspace.log
    shown: set[str] = set()
    for vessel in log.vessels():
        shown.add(vessel.name)
        for compass in log.compasses(vessel.id):
            shown |= {compass.maker, compass.model, compass.serial}
            for card in log.cards(compass.id):
                c = card.correctors
                shown |= {c.spheres, c.flinders_bar, c.heeling_magnet, c.note, card.notes}
                shown |= {m.position for m in (c.b_magnets, c.c_magnets)}
                shown |= {m.size for m in (c.b_magnets, c.c_magnets)}
                shown |= {card.conditions.position, card.conditions.circuits}
                shown |= {card.conditions.remarks, card.observer, card.place}
    return {text for text in shown if text}


def test_the_main_window_shows_no_english(translated: MainWindow, qtbot: QtBot) -> None:
    data = _user_data(translated)
    left = []
    for index in range(translated.tabs.count()):
        translated.tabs.setCurrentIndex(index)
        QApplication.processEvents()
        left += [f"tab {index}: {t}" for t in _untranslated(_shown_texts(translated), data)]
        assert not _english_words(translated.tabs.tabText(index)), translated.tabs.tabText(index)
    for action in translated.findChildren(type(translated.menuBar().actions()[0])):
        if action.text() and _english_words(action.text().replace("&", "")):
            left.append(f"action {action.text()!r}")
    assert not left, "\n".join(sorted(set(left)))


@pytest.mark.parametrize("kind", KINDS)
def test_every_wizard_page_is_translated_and_fits_1280_by_720(
    translated: MainWindow, qtbot: QtBot, kind: str
) -> None:
    data = _user_data(translated)
    left = []
    walked = walk(qtbot, translated, kind)
    for wizard in walked:
        page = wizard.currentPage()
        assert_fits_small_screen(wizard, f"{lang.current_language()} {kind}/{page.page_name}")
        left += [f"{page.page_name}: {t}" for t in _untranslated(_page_texts(wizard), data)]
    walked.wizard.reject()
    assert not left, "\n".join(sorted(set(left)))


def test_the_main_window_fits_1280_by_720_in_the_language(
    translated: MainWindow, qtbot: QtBot
) -> None:
    hint = translated.minimumSizeHint()
    assert hint.width() <= SCREEN.width() and hint.height() <= SCREEN.height(), hint
    translated.resize(SCREEN)
    qtbot.waitUntil(lambda: translated.size() == SCREEN)
    qtbot.waitUntil(lambda: all(slot.built for slot in translated.findChildren(LazyPlot)))
    for index in range(translated.tabs.count()):
        translated.tabs.setCurrentIndex(index)
        QApplication.processEvents()
        tab = translated.tabs.widget(index)
        need = tab.minimumSizeHint()
        assert need.width() <= tab.width() and need.height() <= tab.height(), (index, need)
        assert _check_view(tab) == [], translated.tabs.tabText(index)
    assert _check_view(translated.converter) == []


def test_number_fields_take_a_point_and_a_comma_in_the_language(
    translated: MainWindow, qtbot: QtBot
) -> None:
    box = translated.accuracy_view.m_delta
    for typed, value in (("0.75", 0.75), ("1,25", 1.25)):
        box.lineEdit().selectAll()
        qtbot.keyClicks(box.lineEdit(), typed)
        box.interpretText()
        assert box.value() == pytest.approx(value), typed
        assert "," in box.text() and "." not in box.text()


def test_the_settings_dialog_switches_the_language_and_the_setting_stays(
    window: MainWindow, qtbot: QtBot
) -> None:
    from PySide6.QtWidgets import QComboBox, QDialog

    from tests.ui.helpers import when_modal

    def choose_polish(dialog: QWidget) -> None:
        box = dialog.editors["language"]  # type: ignore[attr-defined]
        assert isinstance(box, QComboBox)
        names = [box.itemText(i) for i in range(box.count())]
        assert names == ["System language", "English", "Русский", "Polski"]
        box.setCurrentIndex(box.findData("pl"))
        assert isinstance(dialog, QDialog)
        dialog.accept()

    when_modal(choose_polish)
    window.edit_settings()
    qtbot.waitUntil(lambda: lang.latest_window(window) is not window)
    new = lang.latest_window(window)
    assert lang.current_language() == "pl"
    assert new.windowTitle() == _tr("MainWindow", TITLE) != TITLE
    assert new.workspace.setting(LANGUAGE) == "pl"


def test_every_dialog_fits_and_opens_in_its_first_field_in_the_language(
    translated: MainWindow, qtbot: QtBot
) -> None:
    check_dialogs(translated, qtbot)


# --- what it prints and the manual -----------------------------------------------------------

PRINTED = {
    "ru": ("ТАБЛИЦА ДЕВИАЦИИ МАГНИТНОГО КОМПАСА", "Девиатор", "Капитан"),
    "pl": ("TABELA DEWIACJI KOMPASU MAGNETYCZNEGO", "Kompensator (dewiator)", "Kapitan"),
}


@pytest.mark.parametrize("code", TRANSLATED)
def test_the_printed_card_and_report_are_in_the_language_with_a_decimal_comma(
    code: str, qtbot: QtBot, tmp_path: Path
) -> None:
    """On a new log, started in the language: its demonstration is written in it too."""
    from compass_gui.report.card import card_print, render_card
    from compass_gui.report.page import write_pdf
    from compass_gui.report.survey import render_report
    from tests.report.pdf_tools import pdf_text

    translated = build_window(tmp_path / "log", language=code)
    workspace = translated.workspace
    log = workspace.log
    compass = [c for v in log.vessels() if v.demo for c in log.compasses(v.id)][0]
    first = log.cards(compass.id)[-1]  # the full compensation, with its survey
    context = workspace.card_context(first.id)
    pdf = tmp_path / "card.pdf"
    write_pdf([render_card(card_print(context))], pdf)
    text = pdf_text(pdf)
    for words in PRINTED[code]:
        assert words in text, (code, words)
    assert re.search(r"\b\d+,\d°", text)  # 0,2° W: the decimal comma
    assert not re.search(r"\b\d+\.\d°", text), "a decimal point on a Russian or Polish card"
    report = tmp_path / "report.pdf"
    assert first.survey_id is not None
    write_pdf(render_report(workspace.survey_record(first.survey_id), context), report)
    report_text = pdf_text(report)
    heading = _tr("SurveyReport", "Observations as entered")
    assert heading != "Observations as entered" and heading in report_text
    assert re.search(r"\b\d+,\d+°", report_text)  # the report's numbers with the comma too
    english, translated_words = _vocabularies(code)
    left = sorted(
        w
        for w in _words(report_text + text)
        if w in english and w not in translated_words and w not in KEPT
    )
    assert not left, left
    workspace.log.close()


def test_the_manual_opens_in_the_language(translated: MainWindow, qtbot: QtBot) -> None:
    from compass_gui.ui.manual import show_manual

    manual = show_manual(translated, "update")
    qtbot.addWidget(manual)
    text = manual.browser.toPlainText()
    words = {"ru": "девиаци", "pl": "dewiacj"}[lang.current_language()]
    assert words in text.lower()
    assert manual.windowTitle() == _tr("ManualWindow", "Manual — Compass deviation")
    assert manual.section == "update"
    manual.close()


def test_switching_with_the_manual_open_shows_it_in_the_new_language(
    window: MainWindow, qtbot: QtBot
) -> None:
    from compass_gui.ui.manual import open_section, show_manual

    manual = show_manual(window, "book")
    assert "deviation" in manual.browser.toPlainText()
    lang.switch_language(window, "ru")
    assert open_section() == "book"
    from compass_gui.ui import manual as manual_module

    again = manual_module._window
    assert again is manual and again.isVisible()  # the same window, in the new language
    assert "девиаци" in again.browser.toPlainText().lower()
    assert again.windowTitle() == _tr("ManualWindow", "Manual — Compass deviation")
    again.close()


def test_compass_gui_lang_starts_in_polish_with_its_and_qts_translations(tmp_path: Path) -> None:
    """The command line itself: ``compass-gui --lang pl`` (then the setting, unchanged, again)."""
    import os
    import subprocess
    import sys

    env = {**os.environ, "QT_QPA_PLATFORM": "offscreen", "LANGUAGE": "en"}
    code = "import sys; from compass_gui.app import main; sys.exit(main(sys.argv[1:]))"

    def start(*argv: str) -> str:
        done = subprocess.run(
            [sys.executable, "-c", code, "--check", "--data-dir", str(tmp_path), *argv],
            capture_output=True,
            text=True,
            timeout=120,
            check=False,
            env=env,
        )
        assert done.returncode == 0, done.stderr
        return done.stdout

    assert "language pl (translations: compass_gui_pl, qtbase_pl)" in start("--lang", "pl")
    assert "language en (translations: compass_gui_en)" in start()  # one start only
