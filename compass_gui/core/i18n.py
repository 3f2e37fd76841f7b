"""Translation without Qt: the markers lupdate finds, and the language the GUI installs.

The core, the store, the survey and printing never import Qt, yet their words
reach the user: an error's message, a printed card's headings. They either

- call :func:`translate` (``translate("CardReport", "Deviation card")``) where
  the text is used at once, or
- mark a text with :func:`QT_TRANSLATE_NOOP` where it is kept and shown later
  (an error's message template, a setting's description); whoever shows it
  calls :func:`translate` with the same context.

``pyside6-lupdate`` finds both by their names, so the context must be a string
literal. Numbers in a message are given as arguments and formatted by
:func:`format_text`, which writes the language's decimal separator.

Nothing is installed in ``compass-cli``, which therefore stays English with a
decimal point; the GUI calls :func:`install` with ``QCoreApplication.translate``
and the chosen language's decimal separator.
"""

from __future__ import annotations

import re
import string
from collections.abc import Mapping
from numbers import Integral, Real
from typing import Any, Protocol

__all__ = [
    "QT_TRANSLATE_NOOP",
    "Translator",
    "decimal_separator",
    "english",
    "english_plural",
    "format_text",
    "install",
    "number",
    "translate",
]


class Translator(Protocol):
    """(context, source text, disambiguation, n) -> the translation, as QCoreApplication.translate."""

    def __call__(
        self, context: str, text: str, disambiguation: str | None = None, n: int = -1, /
    ) -> str: ...


_PLURAL = re.compile(r"\((e?s)\)")


def english_plural(text: str, n: int) -> str:
    """``check(s)``, ``compass(es)``: the English singular when ``n == 1``, else the plural."""
    return _PLURAL.sub(lambda m: "" if n == 1 else m.group(1), text)


def english(context: str, text: str, disambiguation: str | None = None, n: int = -1) -> str:
    """The text as written, with ``%n`` replaced and ``(s)``/``(es)`` made plural when ``n != 1``."""
    if n < 0:
        return text
    return english_plural(text.replace("%n", str(n)), n)


_translator: Translator = english
_decimal = "."


def QT_TRANSLATE_NOOP(context: str, text: str) -> str:  # noqa: N802 - the name lupdate looks for
    """Mark ``text`` for translation in ``context`` (a literal) without translating it now."""
    return text


def translate(context: str, text: str, disambiguation: str | None = None, n: int = -1) -> str:
    """``text`` in the language installed (English if none); ``%n`` replaced by ``n`` if given."""
    return _translator(context, text, disambiguation, n)


def install(translator: Translator | None, decimal: str = ".") -> None:
    """Use ``translator`` (None: English) and write numbers with ``decimal`` from now on."""
    global _translator, _decimal
    if decimal not in (".", ","):
        raise ValueError(f"decimal separator must be '.' or ',', got {decimal!r}")
    _translator = translator or english
    _decimal = decimal


def decimal_separator() -> str:
    """'.' or ',': what the installed language writes between units and decimals."""
    return _decimal


def number(value: float, spec: str = "g") -> str:
    """``format(value, spec)`` with the language's decimal separator."""
    text = format(value, spec)
    return text.replace(".", _decimal) if _decimal != "." else text


class _NumberFormatter(string.Formatter):
    """str.format, with real numbers written in the language's decimal separator."""

    def format_field(self, value: Any, format_spec: str) -> str:
        if isinstance(value, Real) and not isinstance(value, Integral | bool):
            return number(float(value), format_spec)
        return super().format_field(value, format_spec)


_FORMATTER = _NumberFormatter()


def format_text(template: str, /, *args: object, **kwargs: object) -> str:
    """``template.format(...)`` with every real number in the language's decimal separator."""
    return _FORMATTER.vformat(template, args, kwargs)


def format_mapping(template: str, values: Mapping[str, object]) -> str:
    """:func:`format_text` from a mapping (an error's stored arguments)."""
    return _FORMATTER.vformat(template, (), dict(values))
