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
from dataclasses import dataclass
from typing import Any

from compass_gui.core.accuracy import InstrumentErrors
from compass_gui.core.angles import parse_deviation, parse_heading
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


# --- cards and surveys as JSON documents ----------------------------------------

CARD_FORMAT = "compass_gui card"
SURVEY_FORMAT = "compass_gui survey"
DOCUMENT_VERSION = 1


def _date(field: Field) -> dt.date:
    value = field.value
    if not isinstance(value, str):
        raise field.error(f"expected a date like 2026-03-14, got {_kind(value)}")
    try:
        return dt.date.fromisoformat(value.strip()[:10])
    except ValueError:
        raise field.error(f"{value!r} is not a date like 2026-03-14") from None


def _datetime(field: Field) -> dt.datetime:
    value = field.value
    if not isinstance(value, str):
        raise field.error(f"expected a date and time like 2026-03-14T09:30:00, got {_kind(value)}")
    try:
        return dt.datetime.fromisoformat(value.strip())
    except ValueError:
        raise field.error(f"{value!r} is not a date and time like 2026-03-14T09:30:00") from None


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


def card_from_document(doc: Field) -> CardDocument:
    """Read a card document (as exported, or as little as vessel, compass, date, coefficients, λ)."""
    if doc.has("format") and doc["format"].value != CARD_FORMAT:
        raise doc["format"].error(f"this is a {doc['format'].value!r} file, not a deviation card")
    vessel, compass = _vessel_and_compass(doc)
    model = read_model(doc)
    lam = read_lambda(doc["lambda"]) if doc.has("lambda") else None
    kind = _text(doc, "kind") or "imported"
    if kind not in CARD_KINDS:
        raise doc["kind"].error(f"must be one of {', '.join(CARD_KINDS)}")
    correctors = doc.get("correctors")
    if correctors is not None and not isinstance(correctors.value, dict):
        raise correctors.error("expected an object {…}")
    update = None
    if doc.has("update"):
        try:
            update = UpdateRecord.from_dict(doc["update"].value)
        except (KeyError, TypeError, ValueError):
            raise doc["update"].error("is not a single-heading update record") from None
    try:
        correctors_value = Correctors.from_dict(correctors.value if correctors else None)
    except (TypeError, ValueError, AttributeError):
        raise doc["correctors"].error("is not a record of corrector positions") from None
    card = Card(
        compass_id=None,
        issued=_date(doc["date"]),
        kind=kind,  # type: ignore[arg-type]
        coefficients=model.coefficients,
        lam=lam,
        correctors=correctors_value,
        observer=_text(doc, "observer"),
        place=_text(doc, "place"),
        valid_until=_date(doc["valid_until"]) if doc.has("valid_until") else None,
        notes=_text(doc, "notes", 4000),
        update=update,
    )
    observations: tuple[Observation, ...] = ()
    if doc.has("observations"):
        observations = tuple(read_observations(doc["observations"], deviation=False, force=False))
    number = int(doc["number"].positive("3")) if doc.has("number") else None
    previous = None
    if doc.has("previous"):
        before = doc["previous"]
        previous = (int(before["number"].positive("2")), _date(before["date"]).isoformat())
    return CardDocument(vessel, compass, card, observations, number, previous)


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
        raise doc.error(f"this is not a compass_gui survey file ({found!r})")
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
    log: list[LogObservation] = []
    if doc.has("log"):
        for item in doc["log"].items():
            inputs = item.get("inputs")
            if inputs is not None and not isinstance(inputs.value, dict):
                raise inputs.error("expected an object {…}")
            forces = (
                [f.positive("41.5") for f in item["forces"].items()] if item.has("forces") else []
            )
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
            shore = read_shore(doc["shore_force"])
            readings = (
                doc["shore_force"].value
                if isinstance(doc["shore_force"].value, list)
                else [shore.mean]
            )
            log.append(
                LogObservation(
                    None, "shore", survey.started, forces=tuple(float(r) for r in readings)
                )
            )
    return SurveyDocument(vessel, compass, survey, tuple(log))
