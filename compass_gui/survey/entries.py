"""What a person types during a survey, read and checked: deviations from any source, deflector readings.

An observation is entered as texts (what was typed, kept as typed in the log)
and read here into numbers, or refused with the field named. Readings that
are possible but surprising come back with a warning ("check this reading")
rather than a refusal.

Every observation may say where and when it was made (``position``, ``time``:
optional, the time UTC unless it carries its zone, now when left empty); a
celestial bearing needs both, since the body's true azimuth follows from them.
"""

from __future__ import annotations

import datetime as dt
import math
import re
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from compass_gui.core.angles import (
    DEVIATION_EXAMPLE,
    GYRO_ERROR_EXAMPLE,
    format_deviation,
    format_heading,
    parse_gyro_error,
    parse_heading,
    parse_signed_angle,
)
from compass_gui.core.errors import InputError, error_text, message_of
from compass_gui.core.i18n import QT_TRANSLATE_NOOP, format_text, translate
from compass_gui.core.position import POSITION_EXAMPLE, Position, parse_position, parse_utc
from compass_gui.core.reductions import (
    Reduction,
    direct,
    from_distant_object,
    from_gnss,
    from_gyro,
    from_transit,
)

if TYPE_CHECKING:  # the almanac is loaded when a celestial bearing is first reduced
    from compass_gui.core.celestial import BodyAzimuth

__all__ = [
    "CARRIED_FIELDS",
    "ENTRY_FIELDS",
    "FIELD_LABELS",
    "PLAUSIBLE_MISS_DEG",
    "SOURCE_FIELDS",
    "SOURCE_LABELS",
    "EntryCheck",
    "ObservationEntry",
    "Readings",
    "azimuth_notes",
    "body_key",
    "body_label",
    "parse_entry_time",
    "parse_readings",
    "read_entry",
]

# A deviation this far from the prediction is accepted but flagged.
PLAUSIBLE_MISS_DEG = 5.0
_MAX_READING = 1e7  # as the documents' readers allow

# What each source and field is called (English; shown with translate("Entries", text)).
SOURCE_LABELS = {
    "direct": QT_TRANSLATE_NOOP("Entries", "deviation typed directly"),
    "transit": QT_TRANSLATE_NOOP("Entries", "leading line (transit)"),
    "object": QT_TRANSLATE_NOOP("Entries", "distant object"),
    "gyro": QT_TRANSLATE_NOOP("Entries", "gyrocompass"),
    "gnss": QT_TRANSLATE_NOOP("Entries", "GNSS true heading"),
    "celestial": QT_TRANSLATE_NOOP("Entries", "celestial bearing (sun, star)"),
}
SOURCE_FIELDS: dict[str, tuple[str, ...]] = {
    "direct": ("deviation",),
    "transit": ("true_bearing", "variation", "compass_bearing"),
    "object": ("true_bearing", "variation", "compass_bearing"),
    "gyro": ("gyro_heading", "gyro_error", "variation"),
    "gnss": ("true_heading", "variation"),
    "celestial": ("body", "time", "position", "compass_bearing", "variation"),
}
# Where and when: optional for every source (typed, they must be right), needed by "celestial".
ENTRY_FIELDS: tuple[str, ...] = ("position", "time")
FIELD_LABELS = {
    "compass": QT_TRANSLATE_NOOP("Entries", "compass heading"),
    "deviation": QT_TRANSLATE_NOOP("Entries", "deviation"),
    "true_bearing": QT_TRANSLATE_NOOP("Entries", "true bearing (chart)"),
    "variation": QT_TRANSLATE_NOOP("Entries", "variation"),
    "compass_bearing": QT_TRANSLATE_NOOP("Entries", "compass bearing"),
    "gyro_heading": QT_TRANSLATE_NOOP("Entries", "gyro heading"),
    "gyro_error": QT_TRANSLATE_NOOP("Entries", "gyro error"),
    "true_heading": QT_TRANSLATE_NOOP("Entries", "true heading"),
    "readings": QT_TRANSLATE_NOOP("Entries", "deflector readings"),
    "body": QT_TRANSLATE_NOOP("Entries", "body"),
    "time": QT_TRANSLATE_NOOP("Entries", "time (UTC)"),
    "position": QT_TRANSLATE_NOOP("Entries", "position"),
}
# The same, as the field an error names (translated where the error is shown).
_FIELD_NAMES = {
    "compass": QT_TRANSLATE_NOOP("InputField", "Compass heading"),
    "deviation": QT_TRANSLATE_NOOP("InputField", "Deviation"),
    "true_bearing": QT_TRANSLATE_NOOP("InputField", "True bearing (chart)"),
    "variation": QT_TRANSLATE_NOOP("InputField", "Variation"),
    "compass_bearing": QT_TRANSLATE_NOOP("InputField", "Compass bearing"),
    "gyro_heading": QT_TRANSLATE_NOOP("InputField", "Gyro heading"),
    "gyro_error": QT_TRANSLATE_NOOP("InputField", "Gyro error"),
    "true_heading": QT_TRANSLATE_NOOP("InputField", "True heading"),
    "readings": QT_TRANSLATE_NOOP("InputField", "Deflector readings"),
    "body": QT_TRANSLATE_NOOP("InputField", "Body"),
    "time": QT_TRANSLATE_NOOP("InputField", "Time (UTC)"),
    "position": QT_TRANSLATE_NOOP("InputField", "Position"),
}
_SIGNED = {"deviation", "variation"}
# What stays the same from one observation to the next (through a swing, and from one
# page's observation to the next): typed once, kept until the officer changes it. The
# source of δ is kept too (it is the entry's ``source``); ``variation_source`` says
# whether the variation was typed or taken from the geomagnetic model ("wmm").
# The time is not carried: each heading is observed at its own time, and a time kept
# from the last heading would put the sun where it was then (0.25° a minute).
CARRIED_FIELDS: tuple[str, ...] = (
    "variation",
    "variation_source",
    "gyro_error",
    "position",
    "body",
)
TIME_ONLY_EXAMPLE = "14:05, 14:05:30, 14:05Z, 15:05+01:00 or 2026-12-14 14:05Z"
_TIME_ONLY = re.compile(
    r"^(?P<time>\d{1,2}:\d{2}(?::\d{2}(?:\.\d+)?)?)\s*(?P<zone>Z|UTC|GMT|[+-]\d{2}:?\d{2})?$",
    re.IGNORECASE,
)


@dataclass(frozen=True)
class Readings:
    """Deflector readings on one heading (or ashore): their mean and spread."""

    values: tuple[float, ...]

    @property
    def mean(self) -> float:
        return sum(self.values) / len(self.values)

    @property
    def spread(self) -> float | None:
        """Sample standard deviation; None for a single reading."""
        if len(self.values) < 2:
            return None
        m = self.mean
        return math.sqrt(sum((v - m) ** 2 for v in self.values) / (len(self.values) - 1))


def parse_readings(
    text: str, name: str = QT_TRANSLATE_NOOP("InputField", "deflector readings")
) -> Readings:
    """Readings separated by spaces or semicolons: ``41.2 41.5 41.3`` (a decimal comma is fine)."""
    parts = [p for p in re.split(r"[;\s]+", text.strip()) if p]
    if not parts:
        raise InputError(
            name,
            QT_TRANSLATE_NOOP(
                "InputError", "give at least one reading, like 41.2 (several: 41.2 41.5 41.3)"
            ),
        )
    values = []
    for part in parts:
        try:
            value = float(part.replace(",", "."))
        except ValueError:
            raise InputError(
                name,
                QT_TRANSLATE_NOOP(
                    "InputError", "cannot read {text!r}; write readings like 41.2 41.5 41.3"
                ),
                text=part,
            ) from None
        if not math.isfinite(value) or value <= 0.0:
            raise InputError(
                name,
                QT_TRANSLATE_NOOP(
                    "InputError", "a deflector reading must be a positive number, got {text!r}"
                ),
                text=part,
            )
        if value > _MAX_READING:
            raise InputError(
                name,
                QT_TRANSLATE_NOOP(
                    "InputError", "{text} is no deflector reading (they lie far below 10⁷)"
                ),
                text=part,
            )
        values.append(value)
    return Readings(tuple(values))


@dataclass(frozen=True)
class ObservationEntry:
    """An observation as typed: the compass heading, the deviation's source and its fields, readings."""

    source: str = "direct"
    texts: dict[str, str] = field(default_factory=dict)

    def text(self, name: str) -> str:
        return self.texts.get(name, "").strip()

    def as_dict(self) -> dict[str, object]:
        return {"source": self.source, "texts": dict(self.texts)}

    @property
    def key(self) -> tuple[str, tuple[tuple[str, str], ...]]:
        """The entry as a hashable value: what a result derived from it is remembered by."""
        return self.source, tuple(sorted(self.texts.items()))

    @classmethod
    def from_dict(cls, data: dict[str, object] | None) -> ObservationEntry:
        data = data or {}
        texts = data.get("texts") or {}
        if not isinstance(texts, dict):
            texts = {}
        return cls(str(data.get("source") or "direct"), {str(k): str(v) for k, v in texts.items()})


@dataclass(frozen=True)
class EntryCheck:
    """The entry read: the numbers, or the problem that blocks it, and any warning.

    ``position`` and ``observed`` are where and when (aware UTC) the entry says it
    was observed (None where it says nothing: the time is then the moment it is
    recorded); ``azimuth`` is the body's, for a celestial bearing.
    """

    problem: str = ""
    field: str = ""
    compass_deg: float | None = None
    reduction: Reduction | None = None
    readings: Readings | None = None
    warning: str = ""
    position: Position | None = None
    observed: dt.datetime | None = None
    azimuth: BodyAzimuth | None = None

    @property
    def ok(self) -> bool:
        return not self.problem

    @property
    def deviation_deg(self) -> float | None:
        return self.reduction.deviation_deg if self.reduction else None


def body_key(text: str) -> str:
    """The almanac's name of a body as typed ("Sun", "sirius", "Alnair"); InputError naming "Body"."""
    from compass_gui.core.celestial import resolve_body

    if not text.strip():
        raise InputError(
            _FIELD_NAMES["body"],
            QT_TRANSLATE_NOOP("InputError", "is missing; choose the sun, Polaris or a star"),
        )
    try:
        return resolve_body(text)
    except InputError as error:
        raise error.with_field(_FIELD_NAMES["body"]) from None


def body_label(body: str) -> str:
    """A body as the list shows it: "Sun", "Polaris", "Sirius"."""
    return body[:1].upper() + body[1:]


def parse_entry_time(
    text: str, now_utc: dt.datetime, label: str = _FIELD_NAMES["time"]
) -> dt.datetime:
    """A time as typed: a clock time alone (today's UTC date) or with its date; UTC unless zoned.

    A clock time alone that would lie more than an hour ahead of ``now_utc`` is
    yesterday's (a bearing taken at 23:58 and typed after midnight).
    """
    cleaned = text.strip()
    match = _TIME_ONLY.match(cleaned)
    if match is None:
        try:
            return parse_utc(cleaned, label, assume_utc=True)
        except InputError as error:
            raise InputError(
                label,
                QT_TRANSLATE_NOOP("InputError", "{message}; or the time alone, like 14:05"),
                message=message_of(error),
            ) from None
    zone = match.group("zone") or "Z"
    day = now_utc.astimezone(dt.UTC).date()
    try:
        when = parse_utc(f"{day.isoformat()} {match.group('time')}{zone}", label, assume_utc=True)
    except InputError:  # said of what was typed, not of the date put before it
        raise InputError(
            label,
            QT_TRANSLATE_NOOP(
                "InputError", "{text!r} is not a time of day; write it like {example}"
            ),
            text=cleaned,
            example=TIME_ONLY_EXAMPLE,
        ) from None
    if when - now_utc > dt.timedelta(hours=1):
        when -= dt.timedelta(days=1)
    return when


def _value(entry: ObservationEntry, name: str) -> float:
    label = _FIELD_NAMES[name]
    text = entry.text(name)
    if not text:
        example = (
            GYRO_ERROR_EXAMPLE
            if name == "gyro_error"
            else DEVIATION_EXAMPLE
            if name in _SIGNED
            else "045"
        )
        raise InputError(
            label,
            QT_TRANSLATE_NOOP("InputError", "is missing; write it like {example}"),
            example=example,
        )
    if name == "gyro_error":
        return parse_gyro_error(text, label)
    if name in _SIGNED:
        return parse_signed_angle(text, label, limit_deg=90.0 if name == "deviation" else 180.0)
    return parse_heading(text, label)


def _where_and_when(
    entry: ObservationEntry, now_utc: dt.datetime
) -> tuple[Position | None, dt.datetime | None]:
    """The position and time typed (None for a field left empty); InputError naming the field."""
    position = None
    if entry.text("position"):
        try:
            position = parse_position(entry.text("position"), _FIELD_NAMES["position"])
        except InputError as error:
            field_name = error.field if error.field.startswith("Position") else "Position"
            raise error.with_field(field_name) from None
    observed = None
    if entry.text("time"):
        observed = parse_entry_time(entry.text("time"), now_utc)
    return position, observed


def read_entry(
    entry: ObservationEntry,
    *,
    need_compass: bool = True,
    need_deviation: bool = True,
    need_readings: bool = False,
    predicted_deg: float | None = None,
    now_utc: dt.datetime | None = None,
) -> EntryCheck:
    """Read an observation. Missing optional parts are None; a typed part must be right.

    ``now_utc`` is the time of an entry whose time is left empty (a celestial
    bearing is reduced for it) and gives the date of a clock time typed alone.
    """
    now = (now_utc or dt.datetime.now(dt.UTC)).astimezone(dt.UTC)
    azimuth: BodyAzimuth | None = None
    try:
        compass = _value(entry, "compass") if need_compass or entry.text("compass") else None
        fields = SOURCE_FIELDS.get(entry.source)
        if fields is None:
            raise InputError(
                "source",
                QT_TRANSLATE_NOOP("InputError", "unknown source {source!r}"),
                source=entry.source,
            )
        position, observed = _where_and_when(entry, now)
        reduction = None
        # the carried fields alone (kept from the last observation) do not make a deviation typed
        typed = any(entry.text(name) for name in fields if name not in CARRIED_FIELDS)
        if need_deviation or typed:
            if entry.source == "celestial":
                reduction, azimuth = _celestial(entry, position, observed or now)
                observed = observed or now  # the time the azimuth was computed for
            else:
                values = {name: _value(entry, name) for name in fields}
                reduction = _reduce(entry.source, values, compass)
        readings = None
        if need_readings or entry.text("readings"):
            readings = parse_readings(entry.text("readings"), _FIELD_NAMES["readings"])
    except InputError as error:
        return EntryCheck(problem=error_text(error), field=error.field)
    warning = ""
    if reduction is not None and predicted_deg is not None:
        miss = reduction.deviation_deg - predicted_deg
        if abs(miss) > PLAUSIBLE_MISS_DEG:
            warning = format_text(
                translate(
                    "Entries",
                    "check this reading: {deviation:+.1f}° is {miss:.1f}° away from the "
                    "{predicted:+.1f}° expected here",
                ),
                deviation=reduction.deviation_deg,
                miss=abs(miss),
                predicted=predicted_deg,
            )
    if (
        readings is not None
        and readings.spread is not None
        and readings.spread > 0.02 * readings.mean
    ):
        spread_warning = format_text(
            translate(
                "Entries", "the readings scatter by {spread:.2f} ({percent:.1f} %); read again"
            ),
            spread=readings.spread,
            percent=100 * readings.spread / readings.mean,
        )
        warning = f"{warning}; {spread_warning}" if warning else spread_warning
    if azimuth is not None and azimuth.warnings:
        body_warnings = "; ".join(azimuth.warnings)
        warning = f"{warning}; {body_warnings}" if warning else body_warnings
    return EntryCheck(
        compass_deg=compass,
        reduction=reduction,
        readings=readings,
        warning=warning,
        position=position,
        observed=observed,
        azimuth=azimuth,
    )


def _reduce(source: str, values: dict[str, float], compass: float | None) -> Reduction:
    if source == "direct":
        return direct(values["deviation"])
    if source in ("transit", "object"):
        reduce = from_transit if source == "transit" else from_distant_object
        return reduce(values["true_bearing"], values["variation"], values["compass_bearing"])
    if compass is None:
        raise InputError(
            _FIELD_NAMES["compass"],
            QT_TRANSLATE_NOOP("InputError", "is needed to reduce this observation"),
        )
    if source == "gyro":
        return from_gyro(values["gyro_heading"], values["gyro_error"], values["variation"], compass)
    return from_gnss(values["true_heading"], values["variation"], compass)


def _celestial(
    entry: ObservationEntry, position: Position | None, when: dt.datetime
) -> tuple[Reduction, BodyAzimuth]:
    """δ from a body's compass bearing: its true azimuth (time, position) − variation − compass bearing."""
    from compass_gui.core.celestial import body_azimuth, compass_error

    body = body_key(entry.text("body"))
    if position is None:
        raise InputError(
            _FIELD_NAMES["position"],
            QT_TRANSLATE_NOOP(
                "InputError",
                "is needed for a celestial bearing (the azimuth depends on it); write it like {example}",
            ),
            example=POSITION_EXAMPLE,
        )
    try:
        # first the body alone: one below the horizon is said before anything else is asked
        azimuth = body_azimuth(body, when, position)
        bearing = _value(entry, "compass_bearing")
        variation = _value(entry, "variation")
        error_deg, deviation = compass_error(azimuth, bearing, variation)
    except InputError as error:  # below the horizon, beyond the almanac's years, no compass's δ
        raise error.with_field((error.field or "body").capitalize()) from None
    formula = (
        f"true azimuth {format_heading(azimuth.azimuth_deg)} ({body_label(body)}, altitude "
        f"{azimuth.altitude_deg:.1f}°), compass bearing {format_heading(bearing)}, compass error "
        f"{format_deviation(error_deg)}, variation {format_deviation(variation)} → deviation "
        f"{format_deviation(deviation)}"
    )
    inputs = {
        "azimuth": azimuth.azimuth_deg,
        "altitude": azimuth.altitude_deg,
        "compass_bearing": bearing,
        "compass_error": error_deg,
        "variation": variation,
    }
    return Reduction("celestial", deviation + 0.0, inputs, formula), azimuth


def azimuth_notes(azimuth: BodyAzimuth) -> str:
    """The amplitude beside the time azimuth at rising or setting, and how exact the time must be."""
    parts = []
    if azimuth.amplitude_deg is not None:
        parts.append(
            translate("Entries", "amplitude {amplitude}").format(
                amplitude=format_heading(azimuth.amplitude_deg)
            )
        )
    parts.append(azimuth.timing_note)
    return "; ".join(parts)
