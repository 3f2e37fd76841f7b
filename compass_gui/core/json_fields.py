"""A path-aware JSON reader: every value is read through a :class:`Field` that knows where it is.

So a bad value is reported where it is: ``observations[3].compass: 400° is
outside 0–360``. :func:`loads` refuses what :mod:`json` would let through
(NaN, overflowing numbers, a key given twice). Angles may be JSON numbers or
strings in any format :mod:`compass_gui.core.angles` accepts.
"""

from __future__ import annotations

import json
import math
from collections.abc import Iterator
from typing import Any

from compass_gui.core.angles import parse_deviation, parse_heading
from compass_gui.core.errors import InputError
from compass_gui.core.i18n import QT_TRANSLATE_NOOP, format_text, translate

__all__ = ["Field", "describe_kind", "loads", "short_repr"]

# Integers with more digits than this are no measurement (and float() overflows near 309).
_MAX_INT_DIGITS = 300


class _Duplicate(dict):
    """An object in which a key was given twice (reported with its path by :func:`_check_values`)."""

    key: str = ""


class _LongInteger(str):
    """An integer literal too long to be read as a number (kept as its text)."""

    __slots__ = ()


def _object_pairs(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    result: dict[str, Any] = {}
    for key, value in pairs:
        if key in result:
            duplicate = _Duplicate(pairs)
            duplicate.key = key
            return duplicate
        result[key] = value
    return result


def _parse_int(text: str) -> int | _LongInteger:
    if len(text.lstrip("-")) > _MAX_INT_DIGITS:
        return _LongInteger(text)
    return int(text)


_TOO_MANY_DIGITS = QT_TRANSLATE_NOOP(
    "InputError", "a number of {digits} digits is far too large; check the value"
)


def _check_values(value: Any) -> None:
    """Refuse a duplicate key, an overflowing number or a too long integer anywhere, at its path."""
    stack: list[tuple[Any, str]] = [(value, "")]
    while stack:
        item, path = stack.pop()
        if isinstance(item, _Duplicate):
            if not path:
                raise InputError(
                    "",
                    QT_TRANSLATE_NOOP(
                        "InputError", "duplicate key {key!r} in the document; give each key once"
                    ),
                    key=item.key,
                )
            raise InputError(
                "",
                QT_TRANSLATE_NOOP(
                    "InputError", "duplicate key {key!r} in {path}; give each key once"
                ),
                key=item.key,
                path=path,
            )
        if isinstance(item, dict):
            for key, child in item.items():
                stack.append((child, f"{path}.{key}" if path else str(key)))
        elif isinstance(item, list):
            for index, child in enumerate(item):
                stack.append((child, f"{path}[{index}]"))
        elif isinstance(item, _LongInteger):
            raise InputError(path, _TOO_MANY_DIGITS, digits=len(item.lstrip("-")))
        elif isinstance(item, float) and not math.isfinite(item):
            raise InputError(
                path,
                QT_TRANSLATE_NOOP(
                    "InputError", "the number is too large to be represented; check the value"
                ),
            )
        elif isinstance(item, int) and not isinstance(item, bool) and abs(item) > 1e300:
            raise InputError(path, _TOO_MANY_DIGITS, digits=len(str(abs(item))))


def loads(text: str | bytes) -> Any:
    """Parse JSON, refusing NaN and Infinity, numbers that overflow and duplicate keys.

    A syntax error is reported with its place, any other refusal with the
    path of the value (``coefficients.B``).
    """

    def refuse(constant: str) -> None:
        raise InputError(
            "",
            QT_TRANSLATE_NOOP("InputError", "{constant} is not a number; write a finite number"),
            constant=constant,
        )

    if isinstance(text, bytes):
        try:
            text = text.decode("utf-8-sig")
        except UnicodeDecodeError:
            raise InputError(
                "", QT_TRANSLATE_NOOP("InputError", "the file is not text (UTF-8 JSON expected)")
            ) from None
    try:
        value = json.loads(
            text, parse_constant=refuse, parse_int=_parse_int, object_pairs_hook=_object_pairs
        )
    except json.JSONDecodeError as error:
        raise InputError(
            "",
            QT_TRANSLATE_NOOP(
                "InputError", "not valid JSON: {reason} at line {line}, column {column}"
            ),
            reason=error.msg,
            line=error.lineno,
            column=error.colno,
        ) from None
    except RecursionError:
        raise InputError(
            "", QT_TRANSLATE_NOOP("InputError", "the JSON is nested too deeply")
        ) from None
    except (ValueError, OverflowError) as error:  # e.g. a number json cannot convert
        raise InputError(
            "", QT_TRANSLATE_NOOP("InputError", "not valid JSON: {reason}"), reason=str(error)
        ) from None
    _check_values(value)
    return value


class Field:
    """A value in a JSON document with its path, for reading and for messages."""

    __slots__ = ("path", "value")

    def __init__(self, value: Any, path: str = "") -> None:
        self.value = value
        self.path = path

    def _child_path(self, key: str | int) -> str:
        if isinstance(key, int):
            return f"{self.path}[{key}]"
        return f"{self.path}.{key}" if self.path else key

    def error(self, message: str, /, **values: object) -> InputError:
        """An InputError at this value's path: ``message`` a template marked for translation."""
        return InputError(
            self.path or QT_TRANSLATE_NOOP("InputField", "document"), message, **values
        )

    def _object(self) -> dict[str, Any]:
        if not isinstance(self.value, dict):
            raise self.error(
                QT_TRANSLATE_NOOP("InputError", "expected an object {{…}}, got {kind}"),
                kind=describe_kind(self.value),
            )
        return self.value

    def has(self, key: str) -> bool:
        return key in self._object() and self._object()[key] is not None

    def __getitem__(self, key: str) -> Field:
        data = self._object()
        if key not in data or data[key] is None:
            raise InputError(self._child_path(key), QT_TRANSLATE_NOOP("InputError", "is missing"))
        return Field(data[key], self._child_path(key))

    def get(self, key: str) -> Field | None:
        return self[key] if self.has(key) else None

    def items(self) -> Iterator[Field]:
        if not isinstance(self.value, list):
            raise self.error(
                QT_TRANSLATE_NOOP("InputError", "expected a list […], got {kind}"),
                kind=describe_kind(self.value),
            )
        for index, item in enumerate(self.value):
            yield Field(item, self._child_path(index))

    def number(self, example: str = "1.5") -> float:
        value = self.value
        if isinstance(value, str):
            try:
                value = float(value.strip().replace(",", "."))
            except ValueError:
                raise self.error(
                    QT_TRANSLATE_NOOP("InputError", "expected a number like {example}, got {kind}"),
                    example=example,
                    kind=short_repr(self.value),
                ) from None
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise self.error(
                QT_TRANSLATE_NOOP("InputError", "expected a number like {example}, got {kind}"),
                example=example,
                kind=describe_kind(self.value),
            )
        try:
            number = float(value)
        except OverflowError:
            number = math.inf
        if not math.isfinite(number):
            raise self.error(
                QT_TRANSLATE_NOOP(
                    "InputError", "expected a finite number like {example}, got {kind}"
                ),
                example=example,
                kind=short_repr(self.value),
            )
        return number

    def bounded(
        self, low: float, high: float, example: str, what: str = "", *, message: str = ""
    ) -> float:
        """A number in [low, high]; ``what`` says what the number is, for the message.

        ``message`` replaces the message (a template marked for translation, with
        ``{value}``, ``{low}``, ``{high}`` and ``{example}``): a translator can
        then translate what the number is, which ``what`` leaves in English.
        """
        number = self.number(example)
        if not low <= number <= high:
            if not message:
                message = (
                    QT_TRANSLATE_NOOP(
                        "InputError",
                        "{value:g} is outside {low:g}–{high:g} for {what}; write it like {example}",
                    )
                    if what
                    else QT_TRANSLATE_NOOP(
                        "InputError",
                        "{value:g} is outside {low:g}–{high:g}; write it like {example}",
                    )
                )
            raise self.error(message, value=number, low=low, high=high, what=what, example=example)
        return number

    def integer(self, low: int, high: int, example: str) -> int:
        """A whole number in [low, high]."""
        number = self.number(example)
        if not number.is_integer() or not low <= number <= high:
            raise self.error(
                QT_TRANSLATE_NOOP(
                    "InputError",
                    "expected a whole number from {low} to {high} like {example}, got {value:g}",
                ),
                low=low,
                high=high,
                example=example,
                value=number,
            )
        return int(number)

    def positive(self, example: str = "1.5") -> float:
        number = self.number(example)
        if number <= 0.0:
            raise self.error(
                QT_TRANSLATE_NOOP("InputError", "must be positive, got {value:g}"), value=number
            )
        return number

    def heading(self) -> float:
        self._angle_type()
        return parse_heading(self.value, self.path)

    def deviation(self) -> float:
        self._angle_type()
        return parse_deviation(self.value, self.path)

    def _angle_type(self) -> None:
        if isinstance(self.value, bool) or not isinstance(self.value, int | float | str):
            raise self.error(
                QT_TRANSLATE_NOOP("InputError", "expected an angle in degrees, got {kind}"),
                kind=describe_kind(self.value),
            )


def short_repr(value: Any, limit: int = 40) -> str:
    """``repr`` of a value, cut to ``limit`` characters for a one-line message."""
    text = repr(value)
    return text if len(text) <= limit else f"{text[: limit - 1]}…"


def describe_kind(value: Any) -> str:
    """What ``value`` is, in words for a message (in the language installed)."""
    if value is None:
        return translate("InputError", "nothing (null)")
    if isinstance(value, bool):
        return format_text(
            translate("InputError", "{value} (a truth value)"), value=str(value).lower()
        )
    if isinstance(value, dict):
        return translate("InputError", "an object {…}")
    if isinstance(value, list):
        return translate("InputError", "a list […]")
    if isinstance(value, str):
        return format_text(translate("InputError", "the text {text}"), text=short_repr(value))
    return short_repr(value)
