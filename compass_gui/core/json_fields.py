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


def _check_values(value: Any) -> None:
    """Refuse a duplicate key, an overflowing number or a too long integer anywhere, at its path."""
    stack: list[tuple[Any, str]] = [(value, "")]
    while stack:
        item, path = stack.pop()
        if isinstance(item, _Duplicate):
            raise InputError(
                "", f"duplicate key {item.key!r} in {path or 'the document'}; give each key once"
            )
        if isinstance(item, dict):
            for key, child in item.items():
                stack.append((child, f"{path}.{key}" if path else str(key)))
        elif isinstance(item, list):
            for index, child in enumerate(item):
                stack.append((child, f"{path}[{index}]"))
        elif isinstance(item, _LongInteger):
            raise InputError(
                path,
                f"a number of {len(item.lstrip('-'))} digits is far too large; check the value",
            )
        elif isinstance(item, float) and not math.isfinite(item):
            raise InputError(path, "the number is too large to be represented; check the value")
        elif isinstance(item, int) and not isinstance(item, bool) and abs(item) > 1e300:
            raise InputError(
                path, f"a number of {len(str(abs(item)))} digits is far too large; check the value"
            )


def loads(text: str | bytes) -> Any:
    """Parse JSON, refusing NaN and Infinity, numbers that overflow and duplicate keys.

    A syntax error is reported with its place, any other refusal with the
    path of the value (``coefficients.B``).
    """

    def refuse(constant: str) -> None:
        raise InputError("", f"{constant} is not a number; write a finite number")

    if isinstance(text, bytes):
        try:
            text = text.decode("utf-8-sig")
        except UnicodeDecodeError:
            raise InputError("", "the file is not text (UTF-8 JSON expected)") from None
    try:
        value = json.loads(
            text, parse_constant=refuse, parse_int=_parse_int, object_pairs_hook=_object_pairs
        )
    except json.JSONDecodeError as error:
        raise InputError(
            "", f"not valid JSON: {error.msg} at line {error.lineno}, column {error.colno}"
        ) from None
    except RecursionError:
        raise InputError("", "the JSON is nested too deeply") from None
    except (ValueError, OverflowError) as error:  # e.g. a number json cannot convert
        raise InputError("", f"not valid JSON: {error}") from None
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

    def error(self, message: str) -> InputError:
        return InputError(self.path or "document", message)

    def _object(self) -> dict[str, Any]:
        if not isinstance(self.value, dict):
            raise self.error(f"expected an object {{…}}, got {describe_kind(self.value)}")
        return self.value

    def has(self, key: str) -> bool:
        return key in self._object() and self._object()[key] is not None

    def __getitem__(self, key: str) -> Field:
        data = self._object()
        if key not in data or data[key] is None:
            raise InputError(self._child_path(key), "is missing")
        return Field(data[key], self._child_path(key))

    def get(self, key: str) -> Field | None:
        return self[key] if self.has(key) else None

    def items(self) -> Iterator[Field]:
        if not isinstance(self.value, list):
            raise self.error(f"expected a list […], got {describe_kind(self.value)}")
        for index, item in enumerate(self.value):
            yield Field(item, self._child_path(index))

    def number(self, example: str = "1.5") -> float:
        value = self.value
        if isinstance(value, str):
            try:
                value = float(value.strip().replace(",", "."))
            except ValueError:
                raise self.error(
                    f"expected a number like {example}, got {short_repr(self.value)}"
                ) from None
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise self.error(f"expected a number like {example}, got {describe_kind(self.value)}")
        try:
            number = float(value)
        except OverflowError:
            number = math.inf
        if not math.isfinite(number):
            raise self.error(
                f"expected a finite number like {example}, got {short_repr(self.value)}"
            )
        return number

    def bounded(self, low: float, high: float, example: str, what: str = "") -> float:
        """A number in [low, high]; ``what`` says what the number is, for the message."""
        number = self.number(example)
        if not low <= number <= high:
            raise self.error(
                f"{number:g} is outside {low:g}–{high:g}{f' for {what}' if what else ''}; "
                f"write it like {example}"
            )
        return number

    def integer(self, low: int, high: int, example: str) -> int:
        """A whole number in [low, high]."""
        number = self.number(example)
        if not number.is_integer() or not low <= number <= high:
            raise self.error(
                f"expected a whole number from {low} to {high} like {example}, got {number:g}"
            )
        return int(number)

    def positive(self, example: str = "1.5") -> float:
        number = self.number(example)
        if number <= 0.0:
            raise self.error(f"must be positive, got {number:g}")
        return number

    def heading(self) -> float:
        self._angle_type()
        return parse_heading(self.value, self.path)

    def deviation(self) -> float:
        self._angle_type()
        return parse_deviation(self.value, self.path)

    def _angle_type(self) -> None:
        if isinstance(self.value, bool) or not isinstance(self.value, int | float | str):
            raise self.error(f"expected an angle in degrees, got {describe_kind(self.value)}")


def short_repr(value: Any, limit: int = 40) -> str:
    """``repr`` of a value, cut to ``limit`` characters for a one-line message."""
    text = repr(value)
    return text if len(text) <= limit else f"{text[: limit - 1]}…"


def describe_kind(value: Any) -> str:
    if value is None:
        return "nothing (null)"
    if isinstance(value, bool):
        return f"{str(value).lower()} (a truth value)"
    if isinstance(value, dict):
        return "an object {…}"
    if isinstance(value, list):
        return "a list […]"
    if isinstance(value, str):
        return f"the text {short_repr(value)}"
    return short_repr(value)
