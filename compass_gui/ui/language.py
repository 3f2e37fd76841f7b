"""The program's language: chosen in the settings (else the system's), installed everywhere.

Installing a language loads three translations — ours
(``resources/i18n/compass_gui_<code>.qm``), Qt's own ``qtbase_<code>.qm`` for
its standard buttons and dialogs, and for English only the plural forms — and
hands ``QCoreApplication.translate`` and the language's decimal separator to
:mod:`compass_gui.core.i18n`, so that the Qt-free layers (errors, the printed
pages) follow. ``QLocale.setDefault`` makes Qt's own number widgets follow too.

A switch while the program runs (:func:`switch_language`) builds the main
window again in the new language: everything it shows comes from the log, and
what was typed is carried over — the fields of the window by their order, an
open wizard through its flow, which keeps every keystroke.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

from PySide6.QtCore import QCoreApplication, QLibraryInfo, QLocale, QTranslator

from compass_gui.core import i18n

if TYPE_CHECKING:
    from compass_gui.ui.main_window import MainWindow

__all__ = [
    "LANGUAGES",
    "current_language",
    "install_language",
    "loaded_catalogues",
    "latest_window",
    "resolve_language",
    "switch_language",
    "system_language",
]

# Each language by its own name: a user who cannot read the current one still finds theirs.
LANGUAGES = {"en": "English", "ru": "Русский", "pl": "Polski"}
DECIMAL = {"en": ".", "ru": ",", "pl": ","}
LOCALES = {"en": "en_GB", "ru": "ru_RU", "pl": "pl_PL"}
FOLDER = Path(__file__).resolve().parent.parent / "resources" / "i18n"

_installed: list[QTranslator] = []
_loaded: list[str] = []  # the catalogues installed, by name ("compass_gui_ru", "qtbase_ru")
_current = "en"
# the window built by the last switch: held here, since nothing else holds a top-level window
_windows: list[MainWindow] = []


def system_language() -> str:
    """The first of the system's preferred languages that the program speaks, else English."""
    for name in QLocale.system().uiLanguages():
        code = name.replace("_", "-").split("-")[0].lower()
        if code in LANGUAGES:
            return code
    return "en"


def resolve_language(setting: str, override: str | None = None) -> str:
    """The language to use: ``--lang`` if given, else the setting, else the system's."""
    for choice in (override, setting):
        if choice:
            code = choice.replace("_", "-").split("-")[0].lower()
            if code in LANGUAGES:
                return code
    return system_language()


def current_language() -> str:
    """The code of the language installed ("en" before any)."""
    return _current


def loaded_catalogues() -> list[str]:
    """The translation files installed for it ("compass_gui_ru", "qtbase_ru"): what --check says."""
    return list(_loaded)


def _translator(name: str, *folders: str) -> QTranslator | None:
    for folder in folders:
        translator = QTranslator()
        if translator.load(name, folder):
            return translator
    return None


def install_language(code: str) -> str:
    """Install ``code`` ("en", "ru", "pl"; anything else: English); the code installed.

    Widgets built afterwards are in the new language; those already shown get
    Qt's LanguageChange event (see :func:`switch_language`).
    """
    global _current
    if code not in LANGUAGES:
        code = "en"
    app = QCoreApplication.instance()
    if app is None:
        raise RuntimeError("install_language needs a QApplication")
    for old in _installed:
        app.removeTranslator(old)
    _installed.clear()
    qt_folder = QLibraryInfo.path(QLibraryInfo.LibraryPath.TranslationsPath)
    names = [f"compass_gui_{code}"] + ([f"qtbase_{code}"] if code != "en" else [])
    _loaded.clear()
    for name in names:
        translator = _translator(name, str(FOLDER), qt_folder)
        if translator is not None:
            app.installTranslator(translator)
            _installed.append(translator)
            _loaded.append(name)
    QLocale.setDefault(QLocale(LOCALES[code]))
    i18n.install(QCoreApplication.translate, DECIMAL[code])
    _current = code
    return code


def switch_language(window: MainWindow, code: str) -> MainWindow:
    """Show the program in ``code`` from now on: the main window built anew, nothing lost.

    The new window shows the same selection, tab, geometry and panels; the
    texts typed in its fields (the converter, the book's entry) are carried
    over; an open wizard opens again on the same page of the same survey,
    whose flow holds every field as typed. Returns the new window (the old
    one is closed without closing the log).
    """
    if code == _current:
        return window
    from compass_gui.ui.relabel import rebuild_window  # the window's state, carried over

    install_language(code)
    new = rebuild_window(window)
    _windows[:] = [new]
    return new


def latest_window(window: MainWindow) -> MainWindow:
    """``window``, or the window a language switch built in its place."""
    return _windows[0] if _windows else window
