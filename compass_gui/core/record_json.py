"""Cards and surveys as JSON files: written and read only at the file boundary.

:func:`card_to_document` and :func:`survey_to_document` write an
:class:`~compass_gui.core.records.IssuedCard` or a
:class:`~compass_gui.core.records.SurveyRecord` as the program exports it;
:func:`card_from_document` and :func:`survey_from_document` read one back,
refusing every hostile value at its path (the vessel's IMO number checked).
"""

from __future__ import annotations

import datetime as dt
import math
from dataclasses import fields
from typing import Any

from compass_gui.core.angles import parse_signed_angle
from compass_gui.core.coefficients import ShieldingConstants
from compass_gui.core.errors import InputError
from compass_gui.core.i18n import QT_TRANSLATE_NOOP
from compass_gui.core.inputs import (
    MAX_COEFFICIENT_DEG,
    read_force,
    read_lambda,
    read_model,
    read_observations,
    read_shore_values,
    read_table,
)
from compass_gui.core.json_fields import Field, describe_kind, short_repr
from compass_gui.core.position import (
    POSITION_EXAMPLE,
    TIME_EXAMPLE,
    Position,
    parse_latitude,
    parse_longitude,
    parse_position,
    parse_utc,
)
from compass_gui.core.records import (
    CARD_KINDS,
    COMPASS_POSITIONS,
    MAIN_PHASE,
    MUST_BE_ONE_OF,
    RESIDUAL_TOLERANCE_LIMITS,
    Card,
    CardConditions,
    Compass,
    Correctors,
    IssuedCard,
    LogObservation,
    Survey,
    SurveyRecord,
    UpdateRecord,
    Vessel,
    check_imo,
    main_observations,
)
from compass_gui.core.swing import Observation

__all__ = [
    "CARD_FORMAT",
    "DOCUMENT_VERSION",
    "SURVEY_FORMAT",
    "card_from_document",
    "card_to_document",
    "read_conditions",
    "survey_from_document",
    "survey_to_document",
]

CARD_FORMAT = "compass_gui card"
SURVEY_FORMAT = "compass_gui survey"
DOCUMENT_VERSION = 1


KNOWN_VERSIONS = (1,)
FIRST_YEAR, LAST_YEAR = 1900, 2100

# what a version that is not a number, and one this program never wrote, is told: by format
_VERSION_MESSAGES = {
    "card": (
        QT_TRANSLATE_NOOP(
            "InputError", "expected the card format's version number, like {version}, got {kind}"
        ),
        QT_TRANSLATE_NOOP(
            "InputError",
            "{value} is not a version of the card format (this program reads {version})",
        ),
    ),
    "survey": (
        QT_TRANSLATE_NOOP(
            "InputError", "expected the survey format's version number, like {version}, got {kind}"
        ),
        QT_TRANSLATE_NOOP(
            "InputError",
            "{value} is not a version of the survey format (this program reads {version})",
        ),
    ),
}
_TOO_LONG = QT_TRANSLATE_NOOP("InputError", "is longer than {limit} characters")
_NOT_A_RECORD = {
    "update": QT_TRANSLATE_NOOP("InputError", "is not a single-heading update record: {reason}"),
    "correctors": QT_TRANSLATE_NOOP(
        "InputError", "is not a record of corrector positions: {reason}"
    ),
    "card": QT_TRANSLATE_NOOP("InputError", "is not a deviation card: {reason}"),
}


def _check_version(doc: Field, what: str) -> None:
    """Refuse a document of a version this program does not know (absent: the current one)."""
    sub = doc.get("version")
    if sub is None:
        return
    value = sub.value
    not_a_number, unknown = _VERSION_MESSAGES[what]
    if isinstance(value, bool) or not isinstance(value, int):
        raise sub.error(not_a_number, version=DOCUMENT_VERSION, kind=describe_kind(value))
    if value > max(KNOWN_VERSIONS):
        raise sub.error(
            QT_TRANSLATE_NOOP(
                "InputError",
                "version {value} was written by a newer compass_gui; update the program "
                "(this one reads version {version})",
            ),
            value=value,
            version=DOCUMENT_VERSION,
        )
    if value not in KNOWN_VERSIONS:
        raise sub.error(unknown, value=value, version=DOCUMENT_VERSION)


def _check_year(field: Field, year: int) -> None:
    if not FIRST_YEAR <= year <= LAST_YEAR:
        raise field.error(
            QT_TRANSLATE_NOOP(
                "InputError", "the year {year} is outside {first}–{last}; check the date"
            ),
            year=year,
            first=FIRST_YEAR,
            last=LAST_YEAR,
        )


def _date(field: Field) -> dt.date:
    value = field.value
    if not isinstance(value, str):
        raise field.error(
            QT_TRANSLATE_NOOP("InputError", "expected a date like 2026-03-14, got {kind}"),
            kind=describe_kind(value),
        )
    try:
        date = dt.date.fromisoformat(value.strip()[:10])
    except ValueError:
        raise field.error(
            QT_TRANSLATE_NOOP("InputError", "{text} is not a date like 2026-03-14"),
            text=short_repr(value),
        ) from None
    _check_year(field, date.year)
    return date


def _datetime(field: Field) -> dt.datetime:
    value = field.value
    if not isinstance(value, str):
        raise field.error(
            QT_TRANSLATE_NOOP(
                "InputError", "expected a date and time like 2026-03-14T09:30:00, got {kind}"
            ),
            kind=describe_kind(value),
        )
    try:
        moment = dt.datetime.fromisoformat(value.strip())
    except ValueError:
        raise field.error(
            QT_TRANSLATE_NOOP(
                "InputError", "{text} is not a date and time like 2026-03-14T09:30:00"
            ),
            text=short_repr(value),
        ) from None
    _check_year(field, moment.year)
    return moment


def _text(doc: Field, key: str, limit: int = 400) -> str:
    sub = doc.get(key)
    if sub is None:
        return ""
    if not isinstance(sub.value, str | int | float) or isinstance(sub.value, bool):
        raise sub.error(
            QT_TRANSLATE_NOOP("InputError", "expected text, got {kind}"),
            kind=describe_kind(sub.value),
        )
    text = str(sub.value).strip()
    if len(text) > limit:
        raise sub.error(_TOO_LONG, limit=limit)
    return text


def _vessel_and_compass(doc: Field) -> tuple[Vessel, Compass]:
    vessel_doc = doc["vessel"]
    name = _text(vessel_doc, "name")
    if not name:
        raise InputError(
            vessel_doc._child_path("name"), QT_TRANSLATE_NOOP("InputError", "a vessel needs a name")
        )
    try:
        imo = check_imo(_text(vessel_doc, "imo"))
    except InputError as error:
        raise error.with_field(vessel_doc._child_path("imo")) from None
    vessel = Vessel(name, imo, _text(vessel_doc, "call_sign"))
    compass_doc = doc["compass"]
    position = _text(compass_doc, "position").lower() or "standard"
    if position not in COMPASS_POSITIONS:
        raise InputError(
            compass_doc._child_path("position"),
            MUST_BE_ONE_OF,
            choices=", ".join(COMPASS_POSITIONS),
        )
    compass = Compass(
        None,
        position,
        _text(compass_doc, "maker"),
        _text(compass_doc, "model"),
        _text(compass_doc, "serial"),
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


def card_to_document(issued: IssuedCard) -> dict[str, Any]:
    """A card as JSON: what ``compass-cli table`` and ``card`` read, and what import takes back.

    ``coefficients`` are the exact ones in degrees (×180/π, full precision);
    ``harmonics`` and ``constants`` are for the reader only. An old card's
    ``table`` is not written: the log keeps it as the card's observations.
    """
    card, number, previous = issued.card, issued.number, issued.previous
    document: dict[str, Any] = {
        "format": CARD_FORMAT,
        "version": DOCUMENT_VERSION,
        **_vessel_compass_json(issued.vessel, issued.compass),
        "date": card.issued.isoformat(),
        "kind": card.kind,
        "observer": card.observer,
        "place": card.place,
        "valid_until": card.valid_until.isoformat() if card.valid_until else None,
        "notes": card.notes,
        "coefficients": card.coefficients.degrees(),
        "lambda": card.lam,
        "harmonics": issued.model.harmonics().as_dict(),
        "constants": ShieldingConstants.from_coefficients(card.coefficients).as_dict(),
        "correctors": card.correctors.as_dict(),
        "conditions": card.conditions.as_dict(),
        # the limit the card was issued under (null: it recorded none)
        "residual_tolerance_deg": card.residual_tolerance_deg,
    }
    if card.update is not None:
        document["update"] = card.update.as_dict()
    if number is not None:
        document["number"] = number
    if previous is not None:
        document["previous"] = {"number": previous[0], "date": previous[1]}
    if issued.observations:
        document["observations"] = [_observation_json(o) for o in issued.observations]
    return document


def _observation_json(o: Observation) -> dict[str, Any]:
    item: dict[str, Any] = {"compass": o.compass_deg}
    if o.deviation_deg is not None:
        item["deviation"] = o.deviation_deg
    if o.force is not None:
        item["force"] = o.force
    return item


# a template without values: its braces are as written
_NOT_AN_OBJECT = QT_TRANSLATE_NOOP("InputError", "expected an object {…}")

_READ_ERRORS = (KeyError, TypeError, ValueError, OverflowError, AttributeError, IndexError)


def _reason(error: Exception) -> str:
    if isinstance(error, KeyError):
        return f"{short_repr(error.args[0] if error.args else '?')} is missing"
    return short_repr(str(error), 120) if str(error) else type(error).__name__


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
            field[key].bounded(
                0.0,
                180.0,
                "1.0",
                "an angle in degrees",
                message=QT_TRANSLATE_NOOP(
                    "InputError",
                    "{value:g} is outside {low:g}–{high:g} for an angle in degrees; "
                    "write it like {example}",
                ),
            )
    if field.has("adjusted") and not isinstance(field["adjusted"].value, bool):
        raise field["adjusted"].error(
            QT_TRANSLATE_NOOP("InputError", "expected true or false, got {kind}"),
            kind=describe_kind(field["adjusted"].value),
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
                QT_TRANSLATE_NOOP("InputError", "expected true, false or null, got {kind}"),
                kind=describe_kind(check["confirmed"].value),
            )
    if field.has("source"):
        _text(field, "source")
    try:
        record = UpdateRecord.from_dict(field.value)
    except _READ_ERRORS as error:
        raise field.error(_NOT_A_RECORD["update"], reason=_reason(error)) from None
    for item in fields(record):
        value = getattr(record, item.name)
        if isinstance(value, float) and not math.isfinite(value):
            raise field.error(
                QT_TRANSLATE_NOOP("InputError", "{name} must be a finite number, got {value!r}"),
                name=item.name,
                value=value,
            )
    return record


def _coefficient_pair(field: Field) -> None:
    for name in ("B", "C"):
        sub = field[name]
        value = sub.number("2.5")
        if abs(value) > MAX_COEFFICIENT_DEG:
            raise sub.error(
                QT_TRANSLATE_NOOP(
                    "InputError",
                    "{value:g}° is not a deviation coefficient; write degrees, like 2.5",
                ),
                value=value,
            )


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
        raise field.error(_NOT_A_RECORD["correctors"], reason=_reason(error)) from None


# what each text of the conditions may hold (the printed card wraps them; longer is no card's note)
_CONDITION_TEXTS = {"position": 400, "delta_source": 400, "circuits": 1000, "remarks": 4000}
# the numbers, each with its limits (as CardConditions checks them), an example and what it is
# (the message saying so, for the translator)
_CONDITION_NUMBERS = {
    "field_h_ut": (
        0.0,
        100.0,
        "18.5",
        "the horizontal intensity H in µT",
        QT_TRANSLATE_NOOP(
            "InputError",
            "{value:g} is outside {low:g}–{high:g} for the horizontal intensity H in µT; "
            "write it like {example}",
        ),
    ),
    "field_z_ut": (
        -100.0,
        100.0,
        "45.2",
        "the vertical intensity Z in µT",
        QT_TRANSLATE_NOOP(
            "InputError",
            "{value:g} is outside {low:g}–{high:g} for the vertical intensity Z in µT; "
            "write it like {example}",
        ),
    ),
    "dip_deg": (
        -90.0,
        90.0,
        "67.5",
        "the dip in degrees",
        QT_TRANSLATE_NOOP(
            "InputError",
            "{value:g} is outside {low:g}–{high:g} for the dip in degrees; write it like {example}",
        ),
    ),
}
_CONDITION_KEYS = frozenset({*_CONDITION_TEXTS, *_CONDITION_NUMBERS, "variation_deg"})


def read_conditions(field: Field | None) -> CardConditions:
    """The conditions a card was made under; every hostile value becomes an InputError at its path.

    Absent (a document or a log row written before cards kept them): empty
    conditions. A key this program does not know is refused rather than
    dropped: a misspelt ``remarks`` would otherwise vanish from the card
    without a word. The log reads its stored column with this reader too.
    """
    if field is None:
        return CardConditions()
    data = field._object()
    unknown = sorted(str(key) for key in data if key not in _CONDITION_KEYS)
    if unknown:
        raise InputError(
            field._child_path(unknown[0]),
            QT_TRANSLATE_NOOP("InputError", "is not a condition of a card (they are {keys})"),
            keys=", ".join(sorted(_CONDITION_KEYS)),
        )
    texts = {key: _text(field, key, limit) for key, limit in _CONDITION_TEXTS.items()}
    numbers: dict[str, float | None] = {}
    for key, (low, high, example, what, message) in _CONDITION_NUMBERS.items():
        sub = field.get(key)
        numbers[key] = (
            None if sub is None else sub.bounded(low, high, example, what, message=message)
        )
    variation = field.get("variation_deg")
    if variation is not None:
        variation._angle_type()  # a number, or an angle as typed: "3.5E", "1°30'W"
        variation_deg: float | None = parse_signed_angle(
            variation.value, variation.path, limit_deg=180.0, example="3.5E"
        )
    else:
        variation_deg = None
    try:
        return CardConditions(
            position=texts["position"],
            field_h_ut=numbers["field_h_ut"],
            field_z_ut=numbers["field_z_ut"],
            dip_deg=numbers["dip_deg"],
            variation_deg=variation_deg,
            delta_source=texts["delta_source"],
            circuits=texts["circuits"],
            remarks=texts["remarks"],
        )
    except (
        InputError
    ) as error:  # checked above; kept at its path should CardConditions grow stricter
        raise error.with_field(field._child_path(error.field)) from None


MAX_CARD_NUMBER = 1_000_000


def _read_tolerance(field: Field | None) -> float | None:
    """The residual tolerance a card was issued under; None for a file that does not say (older ones)."""
    if field is None:
        return None
    low, high = RESIDUAL_TOLERANCE_LIMITS
    return field.bounded(
        low,
        high,
        "3",
        message=QT_TRANSLATE_NOOP(
            "InputError",
            "{value:g} is outside {low:g}–{high:g} for the residual tolerance in degrees; "
            "write it like {example}",
        ),
    )


def card_from_document(doc: Field) -> IssuedCard:
    """Read a card document (as exported, or as little as vessel, compass, date, coefficients, λ)."""
    doc._object()
    if doc.has("format") and doc["format"].value != CARD_FORMAT:
        raise doc["format"].error(
            QT_TRANSLATE_NOOP("InputError", "this is a {text} file, not a deviation card"),
            text=short_repr(doc["format"].value),
        )
    _check_version(doc, "card")
    vessel, compass = _vessel_and_compass(doc)
    model = read_model(doc)
    table: tuple[Observation, ...] = tuple(read_table(doc["table"])) if doc.has("table") else ()
    lam = read_lambda(doc["lambda"]) if doc.has("lambda") else None
    kind = _text(doc, "kind") or "imported"
    if kind not in CARD_KINDS:
        raise doc["kind"].error(MUST_BE_ONE_OF, choices=", ".join(CARD_KINDS))
    update = _read_update(doc["update"]) if doc.has("update") else None
    correctors = _read_correctors(doc.get("correctors"))
    conditions = read_conditions(doc.get("conditions"))
    tolerance = _read_tolerance(doc.get("residual_tolerance_deg"))
    issued = _date(doc["date"])
    # may be before the date: an update that left the compass out of tolerance keeps the old expiry
    valid_until = _date(doc["valid_until"]) if doc.has("valid_until") else None
    try:
        card = Card(
            compass_id=None,
            issued=issued,
            kind=kind,
            coefficients=model.coefficients,
            lam=lam,
            correctors=correctors,
            observer=_text(doc, "observer"),
            place=_text(doc, "place"),
            valid_until=valid_until,
            notes=_text(doc, "notes", 4000),
            update=update,
            conditions=conditions,
            residual_tolerance_deg=tolerance,
        )
    except InputError:
        raise
    except _READ_ERRORS as error:
        raise doc.error(_NOT_A_RECORD["card"], reason=_reason(error)) from None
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
    return IssuedCard(vessel, compass, card, observations, number, previous, table)


def survey_to_document(record: SurveyRecord) -> dict[str, Any]:
    """A survey as JSON: every observation as entered under ``log``.

    ``observations`` (the residual swing, or the ship's deflector readings)
    and ``shore_force`` make it a document ``compass-cli fit``/``lambda`` read.
    """
    survey, log = record.survey, record.log
    shore = [f for o in log if o.phase == "shore" and not o.withdrawn for f in o.forces]
    document: dict[str, Any] = {
        "format": SURVEY_FORMAT,
        "version": DOCUMENT_VERSION,
        **_vessel_compass_json(record.vessel, record.compass),
        "kind": survey.kind,
        "status": survey.status,
        "started": survey.started.isoformat(timespec="seconds"),
        "finished": survey.finished.isoformat(timespec="seconds") if survey.finished else None,
        "place": survey.place,
        "observer": survey.observer,
        "observations": [_observation_json(o) for o in main_observations(log, survey.kind)],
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
                **_where_and_when_json(o),
            }
            for o in log
        ],
        "state": survey.state,
    }
    if shore:
        document["shore_force"] = shore
    return document


def _where_and_when_json(o: LogObservation) -> dict[str, Any]:
    """``position`` in degrees (north, east +) and ``observed`` in ISO UTC, where the observation has them.

    Numbers, not a navigator's text: read back to the bit, and by any program
    (the reader takes a text too). Absent, not null, where not given: an old
    observation's entry is written as before.
    """
    item: dict[str, Any] = {}
    if o.position is not None:
        item["position"] = {"lat": o.position.lat_deg, "lon": o.position.lon_deg}
    if o.observed is not None:
        item["observed"] = o.observed.astimezone(dt.UTC).isoformat().replace("+00:00", "Z")
    return item


_POSITION_TEXT_LIMIT = 80  # the longest position a navigator writes is half of that
_POSITION_KEYS = ("lat", "lon")


def _coordinate(field: Field, latitude: bool) -> float:
    """One coordinate of a position object: a number of degrees, or a text like ``53°25.8'N``."""
    value = field.value
    if isinstance(value, str):
        if len(value) > _POSITION_TEXT_LIMIT:
            raise field.error(_TOO_LONG, limit=_POSITION_TEXT_LIMIT)
        read = parse_latitude if latitude else parse_longitude
        return read(value, field.path)
    if latitude:
        return (
            field.bounded(
                -90.0,
                90.0,
                "53.43",
                "a latitude in degrees, north +",
                message=QT_TRANSLATE_NOOP(
                    "InputError",
                    "{value:g} is outside {low:g}–{high:g} for a latitude in degrees, north +; "
                    "write it like {example}",
                ),
            )
            + 0.0
        )
    return (
        field.bounded(
            -180.0,
            180.0,
            "14.55",
            "a longitude in degrees, east +",
            message=QT_TRANSLATE_NOOP(
                "InputError",
                "{value:g} is outside {low:g}–{high:g} for a longitude in degrees, east +; "
                "write it like {example}",
            ),
        )
        + 0.0
    )


def _read_position(field: Field) -> Position:
    """An observation's position: ``{"lat": 53.43, "lon": 14.55}``, or a text as navigators write it."""
    value = field.value
    if isinstance(value, str):
        if len(value) > _POSITION_TEXT_LIMIT:
            raise field.error(_TOO_LONG, limit=_POSITION_TEXT_LIMIT)
        return parse_position(value, field.path)
    if not isinstance(value, dict):
        raise field.error(
            QT_TRANSLATE_NOOP(
                "InputError",
                'expected {{"lat": 53.43, "lon": 14.55}} or a text like {example}, got {kind}',
            ),
            example=POSITION_EXAMPLE,
            kind=describe_kind(value),
        )
    # a misspelt key ("lng") is refused rather than dropped with its value
    unknown = sorted(str(key) for key in value if key not in _POSITION_KEYS)
    if unknown:
        raise InputError(
            field._child_path(unknown[0]),
            QT_TRANSLATE_NOOP("InputError", "is not part of a position (lat, lon)"),
        )
    return Position(_coordinate(field["lat"], True), _coordinate(field["lon"], False))


def _read_observed(field: Field) -> dt.datetime:
    """When an observation was made: ISO UTC (``2026-12-14T02:05:30Z``) or with its zone.

    A time without a zone is refused: a local time taken for UTC would be an
    hour or more off, 15° of the sun's hour angle for each.
    """
    if isinstance(field.value, str) and len(field.value) > _POSITION_TEXT_LIMIT:
        raise field.error(_TOO_LONG, limit=_POSITION_TEXT_LIMIT)
    if not isinstance(field.value, str):
        raise field.error(
            QT_TRANSLATE_NOOP("InputError", "expected a time like {example}, got {kind}"),
            example=TIME_EXAMPLE,
            kind=describe_kind(field.value),
        )
    return parse_utc(field.value, field.path, assume_utc=False)


def survey_from_document(doc: Field) -> SurveyRecord:
    """Read a survey document; without a ``log``, its ``observations`` become the log."""
    if not doc.has("format") or doc["format"].value != SURVEY_FORMAT:
        found = doc["format"].value if doc.has("format") else "no format"
        raise doc.error(
            QT_TRANSLATE_NOOP("InputError", "this is not a compass_gui survey file ({text})"),
            text=short_repr(found),
        )
    _check_version(doc, "survey")
    vessel, compass = _vessel_and_compass(doc)
    kind = _text(doc, "kind")
    if kind not in ("full", "lambda", "update"):
        raise InputError(
            QT_TRANSLATE_NOOP("InputField", "kind"),
            QT_TRANSLATE_NOOP("InputError", "must be full, lambda or update"),
        )
    status = _text(doc, "status") or "finished"
    if status not in ("open", "finished", "abandoned"):
        raise InputError(
            QT_TRANSLATE_NOOP("InputField", "status"),
            QT_TRANSLATE_NOOP("InputError", "must be open, finished or abandoned"),
        )
    state = doc.get("state")
    if state is not None and not isinstance(state.value, dict):
        raise state.error(_NOT_AN_OBJECT)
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
                QT_TRANSLATE_NOOP("InputError", "give both times with a time zone, or both without")
            ) from None
        if early:
            raise doc["finished"].error(
                QT_TRANSLATE_NOOP(
                    "InputError",
                    "{finished} is before the survey started ({started}); check the times",
                ),
                finished=survey.finished.isoformat(),
                started=survey.started.isoformat(),
            )
    log: list[LogObservation] = []
    if doc.has("log"):
        for item in doc["log"].items():
            inputs = item.get("inputs")
            if inputs is not None and not isinstance(inputs.value, dict):
                raise inputs.error(_NOT_AN_OBJECT)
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
                    position=_read_position(item["position"]) if item.has("position") else None,
                    observed=_read_observed(item["observed"]) if item.has("observed") else None,
                )
            )
    else:
        phase = MAIN_PHASE[kind]  # type: ignore[index]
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
    return SurveyRecord(vessel, compass, survey, tuple(log))
