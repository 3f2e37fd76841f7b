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

import datetime as dt
import json
import math
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, fields
from typing import Any

import numpy as np

from compass_gui.core.accuracy import InstrumentErrors
from compass_gui.core.angles import format_heading, parse_deviation, parse_heading
from compass_gui.core.coefficients import (
    COEFFICIENT_NAMES,
    ApproximateCoefficients,
    ExactCoefficients,
    ShieldingConstants,
)
from compass_gui.core.errors import CompassError, InputError
from compass_gui.core.model import DeviationModel
from compass_gui.core.records import (
    CARD_KINDS,
    COMPASS_POSITIONS,
    Card,
    Compass,
    Correctors,
    LogObservation,
    Survey,
    UpdateRecord,
    Vessel,
    check_imo,
)
from compass_gui.core.shielding import ShoreReading, shore_reading
from compass_gui.core.swing import Observation, fit_swing

__all__ = [
    "CardDocument",
    "Field",
    "SurveyDocument",
    "card_from_document",
    "card_to_document",
    "survey_from_document",
    "survey_to_document",
    "OldTableDeparture",
    "loads",
    "old_table_departure",
    "read_table",
    "read_instrument_errors",
    "read_model",
    "read_observations",
    "read_shore",
]


# Integers with more digits than this are no measurement (and float() overflows near 309).
_MAX_INT_DIGITS = 300


class _Duplicate(dict):  # type: ignore[type-arg]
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
                raise self.error(
                    f"expected a number like {example}, got {_short(self.value)}"
                ) from None
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise self.error(f"expected a number like {example}, got {_kind(self.value)}")
        try:
            number = float(value)
        except OverflowError:
            number = math.inf
        if not math.isfinite(number):
            raise self.error(f"expected a finite number like {example}, got {_short(self.value)}")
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
            raise self.error(f"expected an angle in degrees, got {_kind(self.value)}")


def _short(value: Any, limit: int = 40) -> str:
    """``repr`` of a value, cut to ``limit`` characters for a one-line message."""
    text = repr(value)
    return text if len(text) <= limit else f"{text[: limit - 1]}…"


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
        return f"the text {_short(value)}"
    return _short(value)


# No compass settles with a coefficient anywhere near this (B = 70° already spins it).
MAX_COEFFICIENT_DEG = 180.0


def _coefficient_values(field: Field) -> dict[str, float]:
    values = {}
    for name in COEFFICIENT_NAMES:
        sub = field[name]
        value = sub.number("2.5")
        if abs(value) > MAX_COEFFICIENT_DEG:
            raise sub.error(
                f"{value:g}° is not a deviation coefficient (they lie within ±{MAX_COEFFICIENT_DEG:g}°); "
                "write degrees, like 2.5"
            )
        values[name] = value
    return values


def read_exact(field: Field) -> ExactCoefficients:
    """``{"A": …, …, "E": …}``, exact coefficients in degrees."""
    return ExactCoefficients.from_degrees(**_coefficient_values(field))


def read_approximate(field: Field) -> ApproximateCoefficients:
    """``{"A": …, …, "E": …}``, approximate coefficients (harmonics) in degrees."""
    return ApproximateCoefficients.from_mapping(_coefficient_values(field))


def read_lambda(field: Field) -> float:
    """λ, the shielding coefficient: a number in (0, 2), near 0.7–1.0 aboard real ships."""
    value = field.number("0.87")
    if value <= 0.0:
        raise field.error(f"λ must be positive, got {value:g}")
    if value >= 2.0:
        raise field.error(f"λ = {value:g} is not a shielding coefficient (they lie near 0.7–1.0)")
    return value


# A deflector reads in its own units (divisions, μT, nT): anything up to this is a reading.
MAX_FORCE = 1e7
# A deviation's a-priori error beyond this is no measurement error.
MAX_DEVIATION_SIGMA_DEG = 10.0


def read_force(field: Field, example: str = "41.5") -> float:
    """A deflector reading: positive, at most 10⁷ (in whatever units the deflector reads)."""
    value = field.positive(example)
    if value > MAX_FORCE:
        raise field.error(
            f"{value:g} is not a deflector reading (at most {MAX_FORCE:g}); write it like {example}"
        )
    return value


HARMONICS_AGREEMENT_DEG = 0.01  # the export writes full precision
TABLE_AGREEMENT_DEG = 0.05
OLD_TABLE_WARNING_DEG = 0.5


def read_model(doc: Field) -> DeviationModel:
    """The compass model of a card: exact coefficients, or an old card's harmonics or table.

    ``"coefficients"`` (exact, degrees), else ``"harmonics"`` (approximate,
    degrees), else ``"table"`` (an old card's deviations:
    ``[{"compass": …, "deviation": …}, …]``), which is fitted. Harmonics or a
    table given beside the coefficients must agree with them.
    """
    try:
        if doc.has("coefficients"):
            model = DeviationModel(read_exact(doc["coefficients"]))
            if doc.has("harmonics"):
                _check_harmonics(doc["harmonics"], model)
            if doc.has("table"):
                _check_table(doc["table"], model)
            return model
        if doc.has("harmonics"):
            return DeviationModel.from_harmonics(read_approximate(doc["harmonics"]))
        if doc.has("table"):
            table = doc["table"]
            try:
                return fit_swing(read_table(table)).model
            except InputError:
                raise
            except CompassError as error:
                raise table.error(str(error)) from None
    except InputError:
        raise
    except CompassError as error:
        raise doc.error(str(error)) from None
    raise doc.error('needs "coefficients" (or an old card\'s "harmonics" or "table")')


def read_table(field: Field) -> list[Observation]:
    """An old card's table: ``[{"compass": …, "deviation": …}, …]``."""
    return read_observations(field, deviation=True, force=False)


def _check_harmonics(field: Field, model: DeviationModel) -> None:
    given = read_approximate(field).as_dict()
    computed = model.harmonics().as_dict()
    for name in COEFFICIENT_NAMES:
        if abs(given[name] - computed[name]) > HARMONICS_AGREEMENT_DEG:
            raise field[name].error(
                f"{given[name]:+.3f}° contradicts the coefficients, whose harmonic {name} is "
                f"{computed[name]:+.3f}°; give one of them, or export the card again"
            )


def _check_table(field: Field, model: DeviationModel) -> None:
    rows = read_table(field)
    computed, _ = model.deviation_by_compass(np.array([o.compass_deg for o in rows]))
    for index, (row, value) in enumerate(zip(rows, computed.tolist(), strict=True)):
        assert row.deviation_deg is not None
        if abs(row.deviation_deg - value) > TABLE_AGREEMENT_DEG:
            raise InputError(
                f"{field.path}[{index}].deviation",
                f"{row.deviation_deg:+.2f}° on {format_heading(row.compass_deg)} contradicts the "
                f"coefficients, which give {value:+.2f}° there; give one of them",
            )


@dataclass(frozen=True)
class OldTableDeparture:
    """How far an old card's table departs from the deviation curve fitted to it."""

    largest_deg: float  # signed: table − curve, the largest in size
    compass_deg: float  # the compass heading where it is
    warning: str | None  # set when the departure is beyond OLD_TABLE_WARNING_DEG


def old_table_departure(table: Sequence[Observation], model: DeviationModel) -> OldTableDeparture:
    """The largest difference between an old table and the exact curve fitted to it."""
    rows = [o for o in table if o.deviation_deg is not None]
    if not rows:
        return OldTableDeparture(0.0, 0.0, None)
    computed, _ = model.deviation_by_compass(np.array([o.compass_deg for o in rows]))
    differences = [
        float(o.deviation_deg) - value  # type: ignore[arg-type]
        for o, value in zip(rows, computed.tolist(), strict=True)
    ]
    index = max(range(len(rows)), key=lambda i: abs(differences[i]))
    largest, where = differences[index] + 0.0, rows[index].compass_deg
    warning = None
    if abs(largest) > OLD_TABLE_WARNING_DEG:
        warning = (
            f"the old table departs from a deviation curve by up to {abs(largest):.1f}° at "
            f"{format_heading(where)}: check it"
        )
    return OldTableDeparture(largest, where, warning)


def read_observations(field: Field, *, deviation: bool, force: bool) -> list[Observation]:
    """A list of ``{"compass", "deviation", "force"}``; ``deviation``/``force`` say which are required."""
    observations = []
    for item in field.items():
        compass = item["compass"].heading()
        dev = item["deviation"].deviation() if deviation or item.has("deviation") else None
        reading = read_force(item["force"]) if force or item.has("force") else None
        observations.append(Observation(compass, dev, reading))
    if not observations:
        raise field.error("has no observations")
    return observations


def read_shore(field: Field) -> ShoreReading:
    """The shore reading: one number, or a list of readings to be averaged."""
    return shore_reading(read_shore_values(field), field.path)


def read_shore_values(field: Field) -> list[float]:
    """The shore readings as numbers: one, or a list (``["44,8", 45]`` reads 44.8 and 45)."""
    if isinstance(field.value, list):
        values = [read_force(item, "42.0") for item in field.items()]
        if not values:
            raise field.error(
                "needs at least one reading of the deflector ashore, like [44.5, 44.3]"
            )
        return values
    return [read_force(field, "42.0")]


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
        if attribute == "deviation_deg" and number > MAX_DEVIATION_SIGMA_DEG:
            raise sub.error(
                f"{number:g}° is not the error of a deviation reading (at most "
                f"{MAX_DEVIATION_SIGMA_DEG:g}°); write it like 0.5"
            )
        if attribute != "deviation_deg" and number >= 0.5:
            raise sub.error(f"{number:g} is not a relative error (write 1 % as 0.01)")
        read[attribute] = number
    return InstrumentErrors(**read)


# --- cards and surveys as JSON documents ----------------------------------------

CARD_FORMAT = "compass_gui card"
SURVEY_FORMAT = "compass_gui survey"
DOCUMENT_VERSION = 1


KNOWN_VERSIONS = (1,)
FIRST_YEAR, LAST_YEAR = 1900, 2100


def _check_version(doc: Field, what: str) -> None:
    """Refuse a document of a version this program does not know (absent: the current one)."""
    sub = doc.get("version")
    if sub is None:
        return
    value = sub.value
    if isinstance(value, bool) or not isinstance(value, int):
        raise sub.error(
            f"expected the {what} format's version number, like {DOCUMENT_VERSION}, got {_kind(value)}"
        )
    if value > max(KNOWN_VERSIONS):
        raise sub.error(
            f"version {value} was written by a newer compass_gui; update the program "
            f"(this one reads version {DOCUMENT_VERSION})"
        )
    if value not in KNOWN_VERSIONS:
        raise sub.error(
            f"{value} is not a version of the {what} format (this program reads {DOCUMENT_VERSION})"
        )


def _check_year(field: Field, year: int) -> None:
    if not FIRST_YEAR <= year <= LAST_YEAR:
        raise field.error(f"the year {year} is outside {FIRST_YEAR}–{LAST_YEAR}; check the date")


def _date(field: Field) -> dt.date:
    value = field.value
    if not isinstance(value, str):
        raise field.error(f"expected a date like 2026-03-14, got {_kind(value)}")
    try:
        date = dt.date.fromisoformat(value.strip()[:10])
    except ValueError:
        raise field.error(f"{_short(value)} is not a date like 2026-03-14") from None
    _check_year(field, date.year)
    return date


def _datetime(field: Field) -> dt.datetime:
    value = field.value
    if not isinstance(value, str):
        raise field.error(f"expected a date and time like 2026-03-14T09:30:00, got {_kind(value)}")
    try:
        moment = dt.datetime.fromisoformat(value.strip())
    except ValueError:
        raise field.error(
            f"{_short(value)} is not a date and time like 2026-03-14T09:30:00"
        ) from None
    _check_year(field, moment.year)
    return moment


def _text(doc: Field, key: str, limit: int = 400) -> str:
    sub = doc.get(key)
    if sub is None:
        return ""
    if not isinstance(sub.value, str | int | float) or isinstance(sub.value, bool):
        raise sub.error(f"expected text, got {_kind(sub.value)}")
    text = str(sub.value).strip()
    if len(text) > limit:
        raise sub.error(f"is longer than {limit} characters")
    return text


def _vessel_and_compass(doc: Field) -> tuple[Vessel, Compass]:
    vessel_doc = doc["vessel"]
    name = _text(vessel_doc, "name")
    if not name:
        raise InputError(vessel_doc._child_path("name"), "a vessel needs a name")
    try:
        imo = check_imo(_text(vessel_doc, "imo"))
    except InputError as error:
        raise InputError(vessel_doc._child_path("imo"), error.message) from None
    vessel = Vessel(name, imo, _text(vessel_doc, "call_sign"))
    compass_doc = doc["compass"]
    position = _text(compass_doc, "position").lower() or "standard"
    if position not in COMPASS_POSITIONS:
        raise InputError(
            compass_doc._child_path("position"), f"must be one of {', '.join(COMPASS_POSITIONS)}"
        )
    compass = Compass(
        None,
        position,
        _text(compass_doc, "maker"),
        _text(compass_doc, "model"),
        _text(compass_doc, "serial"),  # type: ignore[arg-type]
    )
    return vessel, compass


def _vessel_compass_json(vessel: Vessel, compass: Compass) -> dict[str, Any]:
    return {
        "vessel": {"name": vessel.name, "imo": vessel.imo, "call_sign": vessel.call_sign},
        "compass": {
            "position": compass.position,
            "maker": compass.maker,
            "model": compass.model,
            "serial": compass.serial,
        },
    }


def card_to_document(
    card: Card,
    vessel: Vessel,
    compass: Compass,
    observations: Sequence[Observation] = (),
    *,
    number: int | None = None,
    previous: tuple[int, str] | None = None,
) -> dict[str, Any]:
    """A card as JSON: what ``compass-cli table`` and ``card`` read, and what import takes back.

    ``coefficients`` are the exact ones in degrees (×180/π, full precision);
    ``harmonics`` and ``constants`` are for the reader only.
    """
    model = DeviationModel(card.coefficients)
    document: dict[str, Any] = {
        "format": CARD_FORMAT,
        "version": DOCUMENT_VERSION,
        **_vessel_compass_json(vessel, compass),
        "date": card.issued.isoformat(),
        "kind": card.kind,
        "observer": card.observer,
        "place": card.place,
        "valid_until": card.valid_until.isoformat() if card.valid_until else None,
        "notes": card.notes,
        "coefficients": card.coefficients.degrees(),
        "lambda": card.lam,
        "harmonics": model.harmonics().as_dict(),
        "constants": ShieldingConstants.from_coefficients(card.coefficients).as_dict(),
        "correctors": card.correctors.as_dict(),
    }
    if card.update is not None:
        document["update"] = card.update.as_dict()
    if number is not None:
        document["number"] = number
    if previous is not None:
        document["previous"] = {"number": previous[0], "date": previous[1]}
    if observations:
        document["observations"] = [_observation_json(o) for o in observations]
    return document


def _observation_json(o: Observation) -> dict[str, Any]:
    item: dict[str, Any] = {"compass": o.compass_deg}
    if o.deviation_deg is not None:
        item["deviation"] = o.deviation_deg
    if o.force is not None:
        item["force"] = o.force
    return item


@dataclass(frozen=True)
class CardDocument:
    """A card read from JSON, with the vessel and compass it belongs to."""

    vessel: Vessel
    compass: Compass
    card: Card
    observations: tuple[Observation, ...]
    number: int | None = None  # the card's number among its compass's cards
    previous: tuple[int, str] | None = None  # (number, date) of the card before it
    table: tuple[Observation, ...] = ()  # an old card's table, when the card was made from it


_READ_ERRORS = (KeyError, TypeError, ValueError, OverflowError, AttributeError, IndexError)


def _reason(error: Exception) -> str:
    if isinstance(error, KeyError):
        return f"{_short(error.args[0] if error.args else '?')} is missing"
    return _short(str(error), 120) if str(error) else type(error).__name__


def _read_update(field: Field) -> UpdateRecord:
    """A single-heading update record; every hostile value becomes an InputError at its path."""
    field._object()
    if field.has("compass"):
        field["compass"].heading()
    for key in ("deviation",):
        if field.has(key):
            field[key].deviation()
    for key in ("force", "shore_force"):
        if field.has(key):
            read_force(field[key])
    for key in ("found", "delta"):
        if field.has(key):
            _coefficient_pair(field[key])
    for key in ("table_change", "tolerance"):
        if field.has(key):
            field[key].bounded(0.0, 180.0, "1.0", "an angle in degrees")
    if field.has("adjusted") and not isinstance(field["adjusted"].value, bool):
        raise field["adjusted"].error(
            f"expected true or false, got {_kind(field['adjusted'].value)}"
        )
    check = field.get("check")
    if check is not None:
        check._object()
        if check.has("compass"):
            check["compass"].heading()
        if check.has("deviation"):
            check["deviation"].deviation()
        if check.has("confirmed") and not isinstance(check["confirmed"].value, bool):
            raise check["confirmed"].error(
                f"expected true, false or null, got {_kind(check['confirmed'].value)}"
            )
    if field.has("source"):
        _text(field, "source")
    try:
        record = UpdateRecord.from_dict(field.value)
    except _READ_ERRORS as error:
        raise field.error(f"is not a single-heading update record: {_reason(error)}") from None
    for item in fields(record):
        value = getattr(record, item.name)
        if isinstance(value, float) and not math.isfinite(value):
            raise field.error(f"{item.name} must be a finite number, got {value!r}")
    return record


def _coefficient_pair(field: Field) -> None:
    for name in ("B", "C"):
        sub = field[name]
        value = sub.number("2.5")
        if abs(value) > MAX_COEFFICIENT_DEG:
            raise sub.error(f"{value:g}° is not a deviation coefficient; write degrees, like 2.5")


MAX_MAGNETS = 100


def _read_correctors(field: Field | None) -> Correctors:
    """The correctors' positions; every hostile value becomes an InputError at its path."""
    if field is None:
        return Correctors()
    field._object()
    for key in ("b_magnets", "c_magnets"):
        magnets = field.get(key)
        if magnets is None:
            continue
        magnets._object()
        if magnets.has("count"):
            magnets["count"].integer(0, MAX_MAGNETS, "2")
        for text in ("size", "position", "red_end"):
            _text(magnets, text)
    for key in ("spheres", "flinders_bar", "heeling_magnet"):
        _text(field, key)
    _text(field, "note", 4000)
    try:
        return Correctors.from_dict(field.value)
    except _READ_ERRORS as error:
        raise field.error(f"is not a record of corrector positions: {_reason(error)}") from None


MAX_CARD_NUMBER = 1_000_000


def card_from_document(doc: Field) -> CardDocument:
    """Read a card document (as exported, or as little as vessel, compass, date, coefficients, λ)."""
    doc._object()
    if doc.has("format") and doc["format"].value != CARD_FORMAT:
        raise doc["format"].error(
            f"this is a {_short(doc['format'].value)} file, not a deviation card"
        )
    _check_version(doc, "card")
    vessel, compass = _vessel_and_compass(doc)
    model = read_model(doc)
    table: tuple[Observation, ...] = tuple(read_table(doc["table"])) if doc.has("table") else ()
    lam = read_lambda(doc["lambda"]) if doc.has("lambda") else None
    kind = _text(doc, "kind") or "imported"
    if kind not in CARD_KINDS:
        raise doc["kind"].error(f"must be one of {', '.join(CARD_KINDS)}")
    update = _read_update(doc["update"]) if doc.has("update") else None
    correctors = _read_correctors(doc.get("correctors"))
    issued = _date(doc["date"])
    # may be before the date: an update that left the compass out of tolerance keeps the old expiry
    valid_until = _date(doc["valid_until"]) if doc.has("valid_until") else None
    try:
        card = Card(
            compass_id=None,
            issued=issued,
            kind=kind,  # type: ignore[arg-type]
            coefficients=model.coefficients,
            lam=lam,
            correctors=correctors,
            observer=_text(doc, "observer"),
            place=_text(doc, "place"),
            valid_until=valid_until,
            notes=_text(doc, "notes", 4000),
            update=update,
        )
    except InputError:
        raise
    except _READ_ERRORS as error:
        raise doc.error(f"is not a deviation card: {_reason(error)}") from None
    observations: tuple[Observation, ...] = ()
    if doc.has("observations"):
        observations = tuple(read_observations(doc["observations"], deviation=False, force=False))
    number = doc["number"].integer(1, MAX_CARD_NUMBER, "3") if doc.has("number") else None
    previous = None
    if doc.has("previous"):
        before = doc["previous"]
        previous = (
            before["number"].integer(1, MAX_CARD_NUMBER, "2"),
            _date(before["date"]).isoformat(),
        )
    return CardDocument(vessel, compass, card, observations, number, previous, table)


def survey_to_document(
    survey: Survey, vessel: Vessel, compass: Compass, log: Sequence[LogObservation]
) -> dict[str, Any]:
    """A survey as JSON: every observation as entered under ``log``.

    ``observations`` (the residual swing, or the ship's deflector readings)
    and ``shore_force`` make it a document ``compass-cli fit``/``lambda`` read.
    """
    main_phase = {"full": "residual", "lambda": "ship", "update": "update"}[survey.kind]
    main = [
        o for o in log if o.phase == main_phase and o.compass_deg is not None and not o.withdrawn
    ]
    shore = [f for o in log if o.phase == "shore" and not o.withdrawn for f in o.forces]
    document: dict[str, Any] = {
        "format": SURVEY_FORMAT,
        "version": DOCUMENT_VERSION,
        **_vessel_compass_json(vessel, compass),
        "kind": survey.kind,
        "status": survey.status,
        "started": survey.started.isoformat(timespec="seconds"),
        "finished": survey.finished.isoformat(timespec="seconds") if survey.finished else None,
        "place": survey.place,
        "observer": survey.observer,
        "observations": [
            _observation_json(Observation(o.compass_deg, o.deviation_deg, o.force))  # type: ignore[arg-type]
            for o in main
        ],
        "log": [
            {
                "phase": o.phase,
                "entered": o.entered.isoformat(timespec="seconds"),
                "compass": o.compass_deg,
                "deviation": o.deviation_deg,
                "source": o.source,
                "inputs": o.inputs,
                "forces": list(o.forces),
                "note": o.note,
                **({"withdrawn": True} if o.withdrawn else {}),
            }
            for o in log
        ],
        "state": survey.state,
    }
    if shore:
        document["shore_force"] = shore
    return document


@dataclass(frozen=True)
class SurveyDocument:
    vessel: Vessel
    compass: Compass
    survey: Survey
    log: tuple[LogObservation, ...]


def survey_from_document(doc: Field) -> SurveyDocument:
    """Read a survey document; without a ``log``, its ``observations`` become the log."""
    if not doc.has("format") or doc["format"].value != SURVEY_FORMAT:
        found = doc["format"].value if doc.has("format") else "no format"
        raise doc.error(f"this is not a compass_gui survey file ({_short(found)})")
    _check_version(doc, "survey")
    vessel, compass = _vessel_and_compass(doc)
    kind = _text(doc, "kind")
    if kind not in ("full", "lambda", "update"):
        raise InputError("kind", "must be full, lambda or update")
    status = _text(doc, "status") or "finished"
    if status not in ("open", "finished", "abandoned"):
        raise InputError("status", "must be open, finished or abandoned")
    state = doc.get("state")
    if state is not None and not isinstance(state.value, dict):
        raise state.error("expected an object {…}")
    survey = Survey(
        compass_id=None,
        kind=kind,  # type: ignore[arg-type]
        started=_datetime(doc["started"]),
        status=status,  # type: ignore[arg-type]
        place=_text(doc, "place"),
        observer=_text(doc, "observer"),
        state=state.value if state is not None else {},
        finished=_datetime(doc["finished"]) if doc.has("finished") else None,
    )
    if survey.finished is not None:
        try:
            early = survey.finished < survey.started
        except TypeError:  # one with a time zone, one without
            raise doc["finished"].error(
                "give both times with a time zone, or both without"
            ) from None
        if early:
            raise doc["finished"].error(
                f"{survey.finished.isoformat()} is before the survey started "
                f"({survey.started.isoformat()}); check the times"
            )
    log: list[LogObservation] = []
    if doc.has("log"):
        for item in doc["log"].items():
            inputs = item.get("inputs")
            if inputs is not None and not isinstance(inputs.value, dict):
                raise inputs.error("expected an object {…}")
            forces = [read_force(f) for f in item["forces"].items()] if item.has("forces") else []
            log.append(
                LogObservation(
                    survey_id=None,
                    phase=_text(item, "phase") or "residual",
                    entered=_datetime(item["entered"]),
                    compass_deg=item["compass"].heading() if item.has("compass") else None,
                    deviation_deg=item["deviation"].deviation() if item.has("deviation") else None,
                    source=_text(item, "source") or "direct",
                    inputs=inputs.value if inputs is not None else {},
                    forces=tuple(forces),
                    note=_text(item, "note", 4000),
                    withdrawn=item.has("withdrawn") and item["withdrawn"].value is True,
                )
            )
    else:
        phase = {"full": "residual", "lambda": "ship", "update": "update"}[kind]
        for o in read_observations(doc["observations"], deviation=False, force=False):
            log.append(
                LogObservation(
                    None,
                    phase,
                    survey.started,
                    o.compass_deg,
                    o.deviation_deg,
                    forces=(o.force,) if o.force else (),
                )
            )
        if doc.has("shore_force"):
            readings = read_shore_values(doc["shore_force"])
            log.append(LogObservation(None, "shore", survey.started, forces=tuple(readings)))
    return SurveyDocument(vessel, compass, survey, tuple(log))
