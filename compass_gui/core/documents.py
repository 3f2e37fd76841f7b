"""The JSON documents the program reads: cards, swings, updates.

Every field is read through a :class:`Field`, which knows its path in the
document (``observations[3].compass``), so a bad value is reported where it
is: ``observations[3].compass: 400° is outside 0–360``. Angles may be JSON
numbers or strings in any format :mod:`compass_gui.core.angles` accepts.

Coefficient objects are ``{"A": …, "B": …, "C": …, "D": …, "E": …}`` in
degrees: exact coefficients ×180/π under ``"coefficients"``, approximate ones
(harmonics of an old card) under ``"harmonics"``.
"""

from __future__ import annotations

import json
import math
from collections.abc import Iterator
from typing import Any

from compass_gui.core.accuracy import InstrumentErrors
from compass_gui.core.angles import parse_deviation, parse_heading
from compass_gui.core.coefficients import (
    COEFFICIENT_NAMES,
    ApproximateCoefficients,
    ExactCoefficients,
)
from compass_gui.core.errors import CompassError, InputError
from compass_gui.core.model import DeviationModel
from compass_gui.core.shielding import ShoreReading, shore_reading
from compass_gui.core.swing import Observation, fit_swing

__all__ = [
    "Field",
    "loads",
    "read_instrument_errors",
    "read_model",
    "read_observations",
    "read_shore",
]


def loads(text: str | bytes) -> Any:
    """Parse JSON, refusing NaN and Infinity, with the place of a syntax error."""

    def refuse(constant: str) -> None:
        raise InputError("", f"{constant} is not a number; write a finite number")

    if isinstance(text, bytes):
        try:
            text = text.decode("utf-8-sig")
        except UnicodeDecodeError:
            raise InputError("", "the file is not text (UTF-8 JSON expected)") from None
    try:
        return json.loads(text, parse_constant=refuse)
    except json.JSONDecodeError as error:
        raise InputError(
            "", f"not valid JSON: {error.msg} at line {error.lineno}, column {error.colno}"
        ) from None
    except RecursionError:
        raise InputError("", "the JSON is nested too deeply") from None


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
            raise self.error(f"expected an object {{…}}, got {_kind(self.value)}")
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
            raise self.error(f"expected a list […], got {_kind(self.value)}")
        for index, item in enumerate(self.value):
            yield Field(item, self._child_path(index))

    def number(self, example: str = "1.5") -> float:
        value = self.value
        if isinstance(value, str):
            try:
                value = float(value.strip().replace(",", "."))
            except ValueError:
                raise self.error(f"expected a number like {example}, got {self.value!r}") from None
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise self.error(f"expected a number like {example}, got {_kind(self.value)}")
        number = float(value)
        if not math.isfinite(number):
            raise self.error(f"expected a finite number like {example}, got {self.value!r}")
        return number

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
            raise self.error(f"expected an angle in degrees, got {_kind(self.value)}")


def _kind(value: Any) -> str:
    if value is None:
        return "nothing (null)"
    if isinstance(value, bool):
        return f"{str(value).lower()} (a truth value)"
    if isinstance(value, dict):
        return "an object {…}"
    if isinstance(value, list):
        return "a list […]"
    if isinstance(value, str):
        return f"the text {value!r}"
    return repr(value)


def _coefficient_values(field: Field) -> dict[str, float]:
    return {name: field[name].number("2.5") for name in COEFFICIENT_NAMES}


def read_exact(field: Field) -> ExactCoefficients:
    """``{"A": …, …, "E": …}``, exact coefficients in degrees."""
    return ExactCoefficients.from_degrees(**_coefficient_values(field))


def read_approximate(field: Field) -> ApproximateCoefficients:
    """``{"A": …, …, "E": …}``, approximate coefficients (harmonics) in degrees."""
    return ApproximateCoefficients.from_mapping(_coefficient_values(field))


def read_lambda(field: Field) -> float:
    value = field.number("0.87")
    if value <= 0.0:
        raise field.error(f"λ must be positive, got {value:g}")
    if value > 2.0:
        raise field.error(f"λ = {value:g} is not a shielding coefficient (they lie near 0.7–1.0)")
    return value


def read_model(doc: Field) -> DeviationModel:
    """The compass model of a card: exact coefficients, or an old card's harmonics or table.

    ``"coefficients"`` (exact, degrees), else ``"harmonics"`` (approximate,
    degrees), else ``"table"`` (an old card's deviations:
    ``[{"compass": …, "deviation": …}, …]``), which is fitted.
    """
    try:
        if doc.has("coefficients"):
            return DeviationModel(read_exact(doc["coefficients"]))
        if doc.has("harmonics"):
            return DeviationModel.from_harmonics(read_approximate(doc["harmonics"]))
        if doc.has("table"):
            observations = read_observations(doc["table"], deviation=True, force=False)
            return fit_swing(observations).model
    except InputError:
        raise
    except CompassError as error:
        raise doc.error(str(error)) from None
    raise doc.error('needs "coefficients" (or an old card\'s "harmonics" or "table")')


def read_observations(field: Field, *, deviation: bool, force: bool) -> list[Observation]:
    """A list of ``{"compass", "deviation", "force"}``; ``deviation``/``force`` say which are required."""
    observations = []
    for item in field.items():
        compass = item["compass"].heading()
        dev = item["deviation"].deviation() if deviation or item.has("deviation") else None
        reading = item["force"].positive("41.5") if force or item.has("force") else None
        observations.append(Observation(compass, dev, reading))
    if not observations:
        raise field.error("has no observations")
    return observations


def read_shore(field: Field) -> ShoreReading:
    """The shore reading: one number, or a list of readings to be averaged."""
    if isinstance(field.value, list):
        values = [item.positive("42.0") for item in field.items()]
        return shore_reading(values, field.path)
    return shore_reading(field.positive("42.0"), field.path)


def read_instrument_errors(field: Field | None) -> InstrumentErrors:
    """``{"deviation" (deg), "force", "shore_force", "lambda" (relative)}``, each optional."""
    if field is None:
        return InstrumentErrors()
    defaults = InstrumentErrors()
    values = {
        "deviation_deg": ("deviation", defaults.deviation_deg),
        "force_rel": ("force", defaults.force_rel),
        "shore_rel": ("shore_force", defaults.shore_rel),
        "lambda_rel": ("lambda", defaults.lambda_rel),
    }
    read: dict[str, float] = {}
    for attribute, (key, default) in values.items():
        sub = field.get(key)
        if sub is None:
            read[attribute] = default
            continue
        number = sub.number("0.01")
        if number < 0.0:
            raise sub.error(f"an error must be ≥ 0, got {number:g}")
        if attribute != "deviation_deg" and number >= 0.5:
            raise sub.error(f"{number:g} is not a relative error (write 1 % as 0.01)")
        read[attribute] = number
    return InstrumentErrors(**read)
