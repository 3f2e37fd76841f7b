"""The translations are complete and current: every text of the code is in the .ts files,
translated with its placeholders and shortcut, and the .qm files are built from them.

Also the ways a text escapes the translator, found in the code itself: a ``tr``
on another object (lupdate files it under that object's name, Qt looks it up
in the class), a context that is not a literal (lupdate skips it), a variable
given to ``tr`` (nothing to extract), an error message written as an f-string
(translated, its numbers would be English).
"""

from __future__ import annotations

import ast
import filecmp
import importlib.util
import sys
from collections.abc import Iterator
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
PACKAGE = ROOT / "compass_gui"
_spec = importlib.util.spec_from_file_location(
    "make_translations", ROOT / "resources" / "translations" / "make_translations.py"
)
assert _spec is not None and _spec.loader is not None
tools = importlib.util.module_from_spec(_spec)
sys.modules["make_translations"] = tools
_spec.loader.exec_module(tools)

LANGUAGES = tools.LANGUAGES


@pytest.fixture(scope="module")
def in_code() -> set[tuple[str, str, bool]]:
    """(context, source, numerus) of every text lupdate finds in the package today."""
    return set(tools.extracted(tools.sources()))


def _in_file(language: str) -> set[tuple[str, str, bool]]:
    _, messages = tools.read_ts(tools.ts_path(language))
    return {(m.context, m.source, m.numerus) for m in messages}


@pytest.mark.parametrize("language", LANGUAGES)
def test_every_text_of_the_code_is_in_the_translation_and_nothing_else(
    language: str, in_code: set[tuple[str, str, bool]]
) -> None:
    in_file = _in_file(language)
    new = sorted(in_code - in_file)
    gone = sorted(in_file - in_code)
    assert not new, f"not in {language}.ts yet (run make_translations.py): {new[:20]}"
    assert not gone, f"in {language}.ts but no longer in the code: {gone[:20]}"


def test_the_english_file_holds_every_plural(in_code: set[tuple[str, str, bool]]) -> None:
    plurals = {m for m in in_code if m[2]}
    assert plurals, "the program counts things: it has plural texts"
    _, messages = tools.read_ts(tools.ts_path("en"))
    in_file = {(m.context, m.source, m.numerus): m for m in messages}
    assert plurals <= set(in_file)
    for key in plurals:
        assert in_file[key].forms() == tools.english_forms(key[1]), key


@pytest.mark.parametrize("language", LANGUAGES)
def test_every_text_is_translated_with_its_placeholders_and_shortcut(language: str) -> None:
    _, messages = tools.read_ts(tools.ts_path(language))
    unfinished = [(m.context, m.source) for m in messages if not m.finished]
    assert not unfinished, f"{len(unfinished)} untranslated in {language}: {unfinished[:20]}"
    wrong = [
        (m.context, m.source, problem)
        for m in messages
        for problem in tools.problems(m, m.forms(), language)
    ]
    assert not wrong, wrong[:20]


@pytest.mark.parametrize("language", LANGUAGES)
def test_a_translation_is_not_the_english_left_in(language: str) -> None:
    """A translation equal to its English is allowed only where the English is no word at all."""
    _, messages = tools.read_ts(tools.ts_path(language))
    same = [
        m.source
        for m in messages
        if not m.numerus and m.forms()[0] == m.source and _has_words(m.source)
    ]
    assert len(same) <= len(messages) // 50, same  # names of things (NMEA, UDP, WMM) may stay


def _has_words(text: str) -> bool:
    import re

    return bool(re.search(r"[a-z]{4,}", re.sub(r"\{[^}]*\}|<[^>]*>", "", text)))


@pytest.mark.parametrize("language", [*LANGUAGES, "en"])
def test_the_qm_files_are_built_from_the_ts_files(language: str, tmp_path: Path) -> None:
    built = tmp_path / f"{language}.qm"
    tools.lrelease(tools.ts_path(language), built)
    committed = tools.qm_path(language)
    assert committed.is_file(), f"{committed.name} missing: run make_translations.py"
    assert filecmp.cmp(built, committed, shallow=False), (
        f"{committed.name} is older than {tools.ts_path(language).name}: "
        "run make_translations.py --release"
    )


# --- texts that would escape the translator --------------------------------------------

ERRORS = {
    "InputError",
    "CompassError",
    "GeometryError",
    "UnstableCompassError",
    "DamagedCardError",
    "NmeaError",
    "FlowError",
}
FIELD_FIRST = {"InputError", "NmeaError"}


def _calls(path: Path) -> Iterator[tuple[ast.Call, str]]:
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    for node in ast.walk(tree):
        if isinstance(node, ast.Call):
            func = node.func
            name = func.attr if isinstance(func, ast.Attribute) else getattr(func, "id", "")
            yield node, name


def _where(path: Path, node: ast.AST) -> str:
    return f"{path.relative_to(ROOT)}:{getattr(node, 'lineno', 0)}"


def _program_files() -> list[Path]:
    return [p for p in tools.sources()]


def test_tr_is_called_on_self_with_a_literal() -> None:
    lost = []
    for path in _program_files():
        for node, name in _calls(path):
            if name != "tr" or not isinstance(node.func, ast.Attribute):
                continue
            owner = node.func.value
            if not (isinstance(owner, ast.Name) and owner.id in ("self", "cls")):
                lost.append(f"{_where(path, node)}: {ast.unparse(owner)}.tr(…) is never found")
            elif not node.args or not _literal(node.args[0]):
                lost.append(
                    f"{_where(path, node)}: tr() of {ast.unparse(node.args[0]) if node.args else '()'}"
                )
    assert not lost, "\n".join(lost)


def _literal(node: ast.AST) -> bool:
    return isinstance(node, ast.Constant) and isinstance(node.value, str)


def test_every_context_is_a_literal() -> None:
    """lupdate reads a text only with a literal context; a variable text was marked elsewhere."""
    lost = []
    for path in _program_files():
        for node, name in _calls(path):
            if name not in ("translate", "QT_TRANSLATE_NOOP") or len(node.args) < 2:
                continue
            context, text = node.args[0], node.args[1]
            if name == "QT_TRANSLATE_NOOP" and not _literal(text):
                lost.append(f"{_where(path, node)}: marks no literal: {ast.unparse(node)[:90]}")
            elif _literal(text) and not _literal(context):
                lost.append(f"{_where(path, node)}: {ast.unparse(node)[:90]}")
    assert not lost, "lupdate cannot read these:\n" + "\n".join(lost)


def test_no_error_message_is_an_f_string() -> None:
    """An error's message is a marked template with its values apart (see core/errors.py)."""
    found = []
    for layer in ("core", "survey", "store"):
        for path in sorted((PACKAGE / layer).rglob("*.py")):
            for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
                if not (isinstance(node, ast.Raise) and isinstance(node.exc, ast.Call)):
                    continue
                func = node.exc.func
                name = func.attr if isinstance(func, ast.Attribute) else getattr(func, "id", "")
                # the first argument of these names a field or a sentence: it may be made
                messages = node.exc.args[1:] if name in FIELD_FIRST else node.exc.args
                if name in ERRORS and any(
                    isinstance(a, ast.JoinedStr) or _is_format(a) for a in messages
                ):
                    found.append(f"{_where(path, node)}: {ast.unparse(node.exc)[:100]}")
    assert not found, "\n".join(found)


def _is_format(node: ast.AST) -> bool:
    return (
        isinstance(node, ast.Call)
        and isinstance(node.func, ast.Attribute)
        and node.func.attr == "format"
    )


# Qt's setters and constructors that put a text in front of the user
SHOWN = {
    "setText",
    "setPlaceholderText",
    "setToolTip",
    "setStatusTip",
    "setWindowTitle",
    "setTitle",
    "addItem",
    "addTab",
    "setTabText",
    "showMessage",
    "QLabel",
    "QPushButton",
    "QCheckBox",
    "QGroupBox",
    "QRadioButton",
    "QAction",
    "setHorizontalHeaderLabels",
    "setHeaderLabels",
}


def test_no_english_words_reach_the_screen_without_the_translator() -> None:
    """A literal with words given straight to a widget (not through tr) is never translated."""
    import re

    words = re.compile(r"[A-Za-z]{3,}")
    found = []
    for path in sorted((PACKAGE / "ui").rglob("*.py")):
        for node, name in _calls(path):
            if name not in SHOWN:
                continue
            for arg in node.args:
                texts = [arg] if _literal(arg) else []
                if isinstance(arg, ast.List | ast.Tuple):
                    texts = [e for e in arg.elts if _literal(e)]
                for text in texts:
                    if words.search(re.sub(r"<[^>]*>", "", str(text.value))):
                        found.append(f"{_where(path, node)}: {ast.unparse(node)[:90]}")
    assert not found, "\n".join(found)
