"""What the compass log holds: vessels, compasses, cards, surveys, observations.

Frozen value objects; the store turns them into rows and back,
:mod:`compass_gui.core.record_json` into JSON files and back, and the views,
the printer and the report take them as they are: an :class:`IssuedCard` (a
card with its vessel, compass, swing and number) and a :class:`SurveyRecord`.
``id`` is None until the log has stored the record.
"""

from __future__ import annotations

import datetime as dt
import math
import re
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any, Literal

from compass_gui.core.coefficients import ExactCoefficients
from compass_gui.core.errors import InputError
from compass_gui.core.i18n import QT_TRANSLATE_NOOP, format_text, translate
from compass_gui.core.model import DeviationModel
from compass_gui.core.position import Position
from compass_gui.core.settings import RESIDUAL_TOLERANCE_DEG
from compass_gui.core.swing import Observation

__all__ = [
    "red_end_text",
    "CARD_KINDS",
    "COMPASS_POSITIONS",
    "CompassPosition",
    "SurveyKind",
    "Card",
    "CardConditions",
    "CHECK_SOURCES",
    "CompassCheck",
    "Compass",
    "Correctors",
    "IssuedCard",
    "LogObservation",
    "MAIN_PHASE",
    "MagnetSet",
    "RESIDUAL_TOLERANCE_LIMITS",
    "Survey",
    "SurveyRecord",
    "UpdateRecord",
    "Vessel",
    "check_imo",
    "main_observations",
    "phase_observations",
    "shore_values",
]

CompassPosition = Literal["standard", "steering", "spare"]
COMPASS_POSITIONS: tuple[CompassPosition, ...] = ("standard", "steering", "spare")
CardKind = Literal["full", "update", "lambda", "imported"]
CARD_KINDS: tuple[CardKind, ...] = ("full", "update", "lambda", "imported")
SurveyKind = Literal["full", "lambda", "update"]
SurveyStatus = Literal["open", "finished", "abandoned"]

# The message of a value that is not one of its codes (the codes are given as they are stored).
MUST_BE_ONE_OF = QT_TRANSLATE_NOOP("InputError", "must be one of {choices}")


def check_imo(imo: str) -> str:
    """Validate an IMO ship number (7 digits, the last a check digit); '' is allowed.

    The check digit is Σ dᵢ·(8 − i) for the first six digits, mod 10.

    >>> check_imo("IMO 9074729")
    '9074729'
    """
    text = re.sub(r"^\s*IMO\s*", "", imo.strip(), flags=re.IGNORECASE)
    if not text:
        return ""
    if not re.fullmatch(r"\d{7}", text):
        raise InputError(
            QT_TRANSLATE_NOOP("InputField", "IMO number"),
            QT_TRANSLATE_NOOP("InputError", "{text!r} is not seven digits, like 9074729"),
            text=imo,
        )
    total = sum(
        int(digit) * weight for digit, weight in zip(text[:6], range(7, 1, -1), strict=True)
    )
    if total % 10 != int(text[6]):
        raise InputError(
            QT_TRANSLATE_NOOP("InputField", "IMO number"),
            QT_TRANSLATE_NOOP("InputError", "{number} fails its check digit; check the number"),
            number=text,
        )
    return text


class _Stored:
    """A record the log may have stored: ``id`` is None until it has."""

    id: int | None

    @property
    def key(self) -> int:
        """The id of a stored record (ValueError for one not stored yet)."""
        if self.id is None:
            raise ValueError(f"this {type(self).__name__.lower()} has not been stored yet")
        return self.id


@dataclass(frozen=True)
class Vessel(_Stored):
    """A ship: its name, IMO number and call sign."""

    name: str
    imo: str = ""
    call_sign: str = ""
    demo: bool = False
    id: int | None = None

    def __post_init__(self) -> None:
        if not self.name.strip():
            raise InputError(
                QT_TRANSLATE_NOOP("InputField", "vessel name"),
                QT_TRANSLATE_NOOP("InputError", "a vessel needs a name"),
            )


# Names as a navigator says them (context "Records": what the records say of themselves).
_COMPASS_NAMES = {
    "standard": QT_TRANSLATE_NOOP("Records", "Standard compass"),
    "steering": QT_TRANSLATE_NOOP("Records", "Steering compass"),
    "spare": QT_TRANSLATE_NOOP("Records", "Spare compass"),
}
_RED_ENDS = {
    "forward": QT_TRANSLATE_NOOP("Records", "red end forward"),
    "aft": QT_TRANSLATE_NOOP("Records", "red end aft"),
    "starboard": QT_TRANSLATE_NOOP("Records", "red end starboard"),
    "port": QT_TRANSLATE_NOOP("Records", "red end port"),
    "up": QT_TRANSLATE_NOOP("Records", "red end up"),
    "down": QT_TRANSLATE_NOOP("Records", "red end down"),
}


def red_end_text(direction: str) -> str:
    """``red end forward``: which way a corrector's red ends point, in the installed language."""
    known = _RED_ENDS.get(direction)
    if known:
        return translate("Records", known)
    return format_text(translate("Records", "red end {direction}"), direction=direction)


@dataclass(frozen=True)
class Compass(_Stored):
    """A magnetic compass aboard: where it stands and what it is."""

    vessel_id: int | None
    position: CompassPosition = "standard"
    maker: str = ""
    model: str = ""
    serial: str = ""
    id: int | None = None

    def __post_init__(self) -> None:
        if self.position not in COMPASS_POSITIONS:
            raise InputError(
                QT_TRANSLATE_NOOP("InputField", "compass position"),
                MUST_BE_ONE_OF,
                choices=", ".join(COMPASS_POSITIONS),
            )

    @property
    def name(self) -> str:
        """``Standard compass`` — its position as a navigator names it, in the installed language."""
        known = _COMPASS_NAMES.get(self.position)
        return translate("Records", known) if known else f"{self.position.capitalize()} compass"

    @property
    def label(self) -> str:
        """``Standard compass, S/N 1234`` — as a navigator names it, in the installed language."""
        if not self.serial:
            return self.name
        return format_text(
            translate("Records", "{name}, S/N {serial}"), name=self.name, serial=self.serial
        )


@dataclass(frozen=True)
class MagnetSet:
    """Corrector magnets of one kind: how many, their size, where, which way the red ends point."""

    count: int = 0
    size: str = ""
    position: str = ""
    red_end: str = ""

    def as_dict(self) -> dict[str, Any]:
        return {
            "count": self.count,
            "size": self.size,
            "position": self.position,
            "red_end": self.red_end,
        }

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> MagnetSet:
        return cls(
            int(data.get("count", 0) or 0),
            str(data.get("size", "")),
            str(data.get("position", "")),
            str(data.get("red_end", "")),
        )

    def describe(self) -> str:
        """``2 × 10 cm, tray 3, red end forward``, in the installed language."""
        if self.count == 0:
            return translate("Records", "none")
        parts = [f"{self.count} × {self.size}".strip(" ×") if self.size else f"{self.count}"]
        if self.position:
            parts.append(self.position)
        if self.red_end:
            parts.append(red_end_text(self.red_end))
        return ", ".join(parts)


def _optional_number(data: dict[str, Any], key: str) -> float | None:
    value = data.get(key)
    return None if value is None else float(value)


@dataclass(frozen=True)
class CardConditions:
    """Where and how the card was made, and under what conditions it holds (printed on it).

    Conventional cards (AMSA MO 27/1, NAVSEA 3120/4, Pub. 226 art. 418) carry
    these beside the table: the position of the swing and the earth's field
    there, the variation and the way δ was found, and the changeable errors
    the table does not include.
    """

    position: str = ""  # where the swing was made, as the navigator wrote it
    field_h_ut: float | None = None  # horizontal intensity H there, µT
    field_z_ut: float | None = None  # vertical intensity Z there, µT (positive down)
    dip_deg: float | None = None  # magnetic dip (inclination) there, ° (positive down)
    variation_deg: float | None = None  # the variation used, ° E +
    delta_source: str = ""  # how δ was found: "leading line", "gyro", "sun", … (several: "; ")
    # degaussing / electrical circuits during the swing, e.g. "on and off, both observed"
    circuits: str = ""
    remarks: str = ""  # changeable errors: movable gear, cargo, heel …

    def __post_init__(self) -> None:
        limits = {
            "field_h_ut": (0.0, 100.0),
            "field_z_ut": (-100.0, 100.0),
            "dip_deg": (-90.0, 90.0),
            "variation_deg": (-180.0, 180.0),
        }
        for name, (low, high) in limits.items():
            value = getattr(self, name)
            if value is not None and not (math.isfinite(value) and low <= value <= high):
                raise InputError(
                    name,
                    QT_TRANSLATE_NOOP("InputError", "{value} is not between {low:g} and {high:g}"),
                    value=value,
                    low=low,
                    high=high,
                )

    @property
    def empty(self) -> bool:
        return self == CardConditions()

    def as_dict(self) -> dict[str, Any]:
        return {
            "position": self.position,
            "field_h_ut": self.field_h_ut,
            "field_z_ut": self.field_z_ut,
            "dip_deg": self.dip_deg,
            "variation_deg": self.variation_deg,
            "delta_source": self.delta_source,
            "circuits": self.circuits,
            "remarks": self.remarks,
        }

    @classmethod
    def from_dict(cls, data: dict[str, Any] | None) -> CardConditions:
        data = data or {}
        return cls(
            position=str(data.get("position", "")),
            field_h_ut=_optional_number(data, "field_h_ut"),
            field_z_ut=_optional_number(data, "field_z_ut"),
            dip_deg=_optional_number(data, "dip_deg"),
            variation_deg=_optional_number(data, "variation_deg"),
            delta_source=str(data.get("delta_source", "")),
            circuits=str(data.get("circuits", "")),
            remarks=str(data.get("remarks", "")),
        )


@dataclass(frozen=True)
class Correctors:
    """Every corrector's position, as the card must record it."""

    b_magnets: MagnetSet = field(default_factory=MagnetSet)  # fore-and-aft
    c_magnets: MagnetSet = field(default_factory=MagnetSet)  # athwartship
    spheres: str = ""  # size and distance, e.g. "2 × 7 in, 30 cm from the card"
    flinders_bar: str = ""  # length, e.g. "15 cm, forward"
    heeling_magnet: str = ""  # e.g. "1, red end up, 24 cm below the card"
    note: str = ""

    def as_dict(self) -> dict[str, Any]:
        return {
            "b_magnets": self.b_magnets.as_dict(),
            "c_magnets": self.c_magnets.as_dict(),
            "spheres": self.spheres,
            "flinders_bar": self.flinders_bar,
            "heeling_magnet": self.heeling_magnet,
            "note": self.note,
        }

    @classmethod
    def from_dict(cls, data: dict[str, Any] | None) -> Correctors:
        data = data or {}
        return cls(
            MagnetSet.from_dict(data.get("b_magnets") or {}),
            MagnetSet.from_dict(data.get("c_magnets") or {}),
            str(data.get("spheres", "")),
            str(data.get("flinders_bar", "")),
            str(data.get("heeling_magnet", "")),
            str(data.get("note", "")),
        )


UpdateVerdict = Literal["within", "restored", "unchecked", "not_adjusted", "check_failed"]
_DEFAULT_UPDATE_TOLERANCE_DEG = 1.0  # the setting's default, for records written before it was kept


@dataclass(frozen=True)
class UpdateRecord:
    """What a single-heading update found and did (angles in degrees).

    ``table_change_deg`` is how far the card in force was off, at worst over
    all headings, with B and C as found; ``tolerance_deg`` what it was judged
    against; ``check_confirmed`` whether a check observation agreed with the
    new card (None: no check was made).
    """

    compass_deg: float
    deviation_deg: float
    force: float
    shore_force: float
    found_B_deg: float
    found_C_deg: float
    delta_B_deg: float
    delta_C_deg: float
    adjusted: bool  # the correctors were moved by ΔB, ΔC
    source: str = "direct"
    check_compass_deg: float | None = None
    check_deviation_deg: float | None = None
    table_change_deg: float | None = None
    tolerance_deg: float | None = None
    check_confirmed: bool | None = None

    @property
    def off_by_deg(self) -> float:
        """How far the card in force was off (for old records: √(ΔB² + ΔC²), its first-order value)."""
        if self.table_change_deg is not None:
            return self.table_change_deg
        return math.hypot(self.delta_B_deg, self.delta_C_deg)

    @property
    def tolerance(self) -> float:
        return (
            self.tolerance_deg if self.tolerance_deg is not None else _DEFAULT_UPDATE_TOLERANCE_DEG
        )

    @property
    def within_tolerance(self) -> bool:
        return self.off_by_deg <= self.tolerance

    @property
    def verdict(self) -> UpdateVerdict:
        """What the update established.

        * ``within``: found within tolerance, nothing moved;
        * ``restored``: B and C restored and a check observation confirms it;
        * ``unchecked``: restored, but no check observation confirms it yet;
        * ``not_adjusted``: beyond tolerance and the correctors were not moved;
        * ``check_failed``: a check observation contradicts the card.
        """
        if self.check_confirmed is False:
            return "check_failed"
        if self.adjusted:
            return "restored" if self.check_confirmed else "unchecked"
        return "within" if self.within_tolerance else "not_adjusted"

    @property
    def extends_validity(self) -> bool:
        """Only a compass known to be within tolerance gets a longer validity."""
        return self.verdict in ("within", "restored")

    def describe(self) -> str:
        """The verdict in plain words, as the card and the report print it (installed language)."""
        templates = {
            "within": QT_TRANSLATE_NOOP(
                "Records",
                "Within tolerance: the card was off by at most {off:.1f}° (tolerance {tolerance:g}°); "
                "no adjustment.",
            ),
            "restored": QT_TRANSLATE_NOOP(
                "Records",
                "B and C restored with the correctors (ΔB {dB:+.1f}°, ΔC {dC:+.1f}°); "
                "the check observation confirms the card.",
            ),
            "unchecked": QT_TRANSLATE_NOOP(
                "Records",
                "B and C restored with the correctors (ΔB {dB:+.1f}°, ΔC {dC:+.1f}°), "
                "NOT yet confirmed by a check observation: validity not extended.",
            ),
            "not_adjusted": QT_TRANSLATE_NOOP(
                "Records",
                "THE COMPASS NEEDS ADJUSTING: the card in force was off by up to {off:.1f}° "
                "(tolerance {tolerance:g}°); the correctors were not moved, this table has B and C "
                "as found. Validity not extended.",
            ),
            "check_failed": QT_TRANSLATE_NOOP(
                "Records",
                "The check observation does NOT confirm the card: swing the ship. "
                "Validity not extended.",
            ),
        }
        return format_text(
            translate("Records", templates[self.verdict]),
            off=self.off_by_deg,
            tolerance=self.tolerance,
            dB=self.delta_B_deg,
            dC=self.delta_C_deg,
        )

    def as_dict(self) -> dict[str, Any]:
        return {
            "compass": self.compass_deg,
            "deviation": self.deviation_deg,
            "force": self.force,
            "shore_force": self.shore_force,
            "found": {"B": self.found_B_deg, "C": self.found_C_deg},
            "delta": {"B": self.delta_B_deg, "C": self.delta_C_deg},
            "adjusted": self.adjusted,
            "source": self.source,
            "check": None
            if self.check_compass_deg is None
            else {
                "compass": self.check_compass_deg,
                "deviation": self.check_deviation_deg,
                "confirmed": self.check_confirmed,
            },
            "table_change": self.table_change_deg,
            "tolerance": self.tolerance_deg,
        }

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> UpdateRecord:
        """Read a record (KeyError, TypeError or ValueError if it is not one)."""
        if not isinstance(data, dict):
            raise TypeError("an update record is an object")
        check = data.get("check") or {}
        if not isinstance(check, dict):
            raise TypeError("check is an object")
        confirmed = check.get("confirmed")
        if confirmed is not None and not isinstance(confirmed, bool):
            raise TypeError("check.confirmed is true, false or null")
        if not isinstance(data["adjusted"], bool):
            raise TypeError("adjusted is true or false")
        record = cls(
            _finite(data["compass"]),
            _finite(data["deviation"]),
            _finite(data["force"]),
            _finite(data["shore_force"]),
            _finite(data["found"]["B"]),
            _finite(data["found"]["C"]),
            _finite(data["delta"]["B"]),
            _finite(data["delta"]["C"]),
            data["adjusted"],
            str(data.get("source", "direct")),
            _optional_finite(check.get("compass")),
            _optional_finite(check.get("deviation")),
            _optional_finite(data.get("table_change")),
            _optional_finite(data.get("tolerance")),
            confirmed,
        )
        if record.force <= 0 or record.shore_force <= 0:
            raise ValueError("deflector readings are positive")
        return record


def _finite(value: Any) -> float:
    """A finite float from a stored number (TypeError/ValueError otherwise)."""
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise TypeError(f"expected a number, got {value!r}")
    number = float(value)
    if not math.isfinite(number):
        raise ValueError(f"expected a finite number, got {value!r}")
    return number


def _optional_finite(value: Any) -> float | None:
    return None if value is None else _finite(value)


# the residual tolerance a card may record, degrees: what the setting allows
RESIDUAL_TOLERANCE_LIMITS: tuple[float, float] = (
    float(RESIDUAL_TOLERANCE_DEG.minimum or 0.0),
    float(RESIDUAL_TOLERANCE_DEG.maximum or 90.0),
)


@dataclass(frozen=True)
class Card(_Stored):
    """A deviation card: one per compensation or update, never overwritten."""

    compass_id: int | None
    issued: dt.date
    kind: CardKind
    coefficients: ExactCoefficients
    lam: float | None = None
    correctors: Correctors = field(default_factory=Correctors)
    observer: str = ""
    place: str = ""
    valid_until: dt.date | None = None
    notes: str = ""
    previous_id: int | None = None
    survey_id: int | None = None
    update: UpdateRecord | None = None
    conditions: CardConditions = field(default_factory=CardConditions)
    id: int | None = None
    # the largest residual deviation allowed when the card was issued (the log's setting then),
    # printed and judged against for good; None for a card issued before the log kept it, or
    # imported from a file that does not say (the printer then says it takes today's setting)
    residual_tolerance_deg: float | None = None
    # the tables the card was issued with (core.card_check): kept by the log, checked before use
    seal: tuple[float, ...] = field(default=(), repr=False, compare=False)
    # why the log could not read this card whole ('' if it could): such a card is never used
    damage: str = field(default="", compare=False)

    def __post_init__(self) -> None:
        if self.kind not in CARD_KINDS:
            raise InputError(
                QT_TRANSLATE_NOOP("InputField", "card kind"),
                MUST_BE_ONE_OF,
                choices=", ".join(CARD_KINDS),
            )
        if self.lam is not None and not (math.isfinite(self.lam) and 0.0 < self.lam < 2.0):
            raise InputError(
                QT_TRANSLATE_NOOP("InputField", "lambda"),
                QT_TRANSLATE_NOOP("InputError", "λ = {value:g} is not a shielding coefficient"),
                value=self.lam,
            )
        tolerance = self.residual_tolerance_deg
        low, high = RESIDUAL_TOLERANCE_LIMITS
        if tolerance is not None and not (
            isinstance(tolerance, int | float)
            and not isinstance(tolerance, bool)
            and math.isfinite(tolerance)
            and low <= tolerance <= high
        ):
            raise InputError(
                QT_TRANSLATE_NOOP("InputField", "residual tolerance"),
                QT_TRANSLATE_NOOP(
                    "InputError",
                    "{value} is not a residual tolerance (between {low:g}° and {high:g}°)",
                ),
                value=tolerance,
                low=low,
                high=high,
            )

    def age_days(self, today: dt.date) -> int:
        return (today - self.issued).days


@dataclass(frozen=True)
class Survey(_Stored):
    """A survey of one compass: the procedure, when, by whom, and the wizard's state."""

    compass_id: int | None
    kind: SurveyKind
    started: dt.datetime
    status: SurveyStatus = "open"
    place: str = ""
    observer: str = ""
    state: dict[str, Any] = field(default_factory=dict)
    finished: dt.datetime | None = None
    id: int | None = None


@dataclass(frozen=True)
class LogObservation(_Stored):
    """One observation as entered during a survey.

    ``phase`` says where in the procedure it was taken (``"airy"``,
    ``"residual"``, ``"shore"``, ``"ship"``, ``"update"``, ``"check"``);
    ``inputs`` keeps what was typed and the reduction's inputs; ``forces``
    the deflector's readings (several are averaged).
    """

    survey_id: int | None
    phase: str
    entered: dt.datetime
    compass_deg: float | None = None
    deviation_deg: float | None = None
    source: str = "direct"
    inputs: dict[str, Any] = field(default_factory=dict)
    forces: tuple[float, ...] = ()
    note: str = ""
    withdrawn: bool = False  # taken out of the computation; kept in the log
    # where and when it was observed (a celestial δ needs both), if given: aware UTC
    position: Position | None = None
    observed: dt.datetime | None = None
    id: int | None = None

    def __post_init__(self) -> None:
        if self.observed is not None and self.observed.tzinfo is None:
            raise InputError(
                QT_TRANSLATE_NOOP("InputField", "observed"),
                QT_TRANSLATE_NOOP(
                    "InputError", "the time of an observation must carry its zone (UTC)"
                ),
            )

    @property
    def force(self) -> float | None:
        """The mean of the deflector readings, or None."""
        return sum(self.forces) / len(self.forces) if self.forces else None


def phase_observations(
    log: Sequence[LogObservation],
    phase: str,
    *,
    need_deviation: bool = False,
    need_force: bool = False,
) -> list[Observation]:
    """A phase's observations for the core: not withdrawn, with a heading (and a deviation or force if needed)."""
    return [
        Observation(o.compass_deg, o.deviation_deg, o.force)
        for o in log
        if o.phase == phase
        and not o.withdrawn
        and o.compass_deg is not None
        and not (need_deviation and o.deviation_deg is None)
        and not (need_force and o.force is None)
    ]


# The phase whose observations a survey of each kind is made from: the card's swing, λ's readings aboard.
MAIN_PHASE: dict[SurveyKind, str] = {"full": "residual", "lambda": "ship", "update": "update"}


CHECK_SOURCES = ("celestial", "transit", "object", "gyro", "gnss", "direct")


@dataclass(frozen=True)
class CompassCheck(_Stored):
    """One check of the compass error, as the compass error book holds it.

    Ships check the compass error at least once a watch and after large
    course changes. A check is the ship's heading by this compass, the
    deviation observed on it (from the sun or a star, a transit, the gyro,
    GNSS, or typed), where and when, and optionally a deflector reading:
    with the card's A, D, E (and λ for a deflector reading) checks on two or
    more headings fix B and C without swinging the ship (compass_gui.core.book).
    """

    compass_id: int | None
    observed: dt.datetime  # when, aware UTC
    compass_deg: float  # the ship's heading by this compass
    deviation_deg: float  # the deviation observed, E +
    source: str = "direct"  # how δ was found: one of CHECK_SOURCES
    inputs: dict[str, Any] = field(default_factory=dict)  # the reduction's inputs as entered
    position: Position | None = None
    forces: tuple[float, ...] = ()  # deflector readings aboard on this heading (averaged)
    shore_force: float | None = None  # the deflector's shore reading they are compared with
    observer: str = ""
    automatic: bool = False  # recorded from the heading feed (magnetic and true), not by hand
    excluded: bool = False  # left out of the estimate; kept in the book
    note: str = ""
    id: int | None = None

    def __post_init__(self) -> None:
        if self.observed.tzinfo is None:
            raise InputError(
                QT_TRANSLATE_NOOP("InputField", "observed"),
                QT_TRANSLATE_NOOP("InputError", "the time of a check must carry its zone (UTC)"),
            )
        if self.source not in CHECK_SOURCES:
            raise InputError(
                QT_TRANSLATE_NOOP("InputField", "source"),
                MUST_BE_ONE_OF,
                choices=", ".join(CHECK_SOURCES),
            )
        for name in ("compass_deg", "deviation_deg"):
            value = getattr(self, name)
            if not math.isfinite(value):
                raise InputError(
                    name, QT_TRANSLATE_NOOP("InputError", "{value} is not a number"), value=value
                )
        if not 0.0 <= self.compass_deg < 360.0:
            raise InputError(
                QT_TRANSLATE_NOOP("InputField", "compass heading"),
                QT_TRANSLATE_NOOP("InputError", "{value:g}° is outside 0–360°"),
                value=self.compass_deg,
            )
        if abs(self.deviation_deg) > 90.0:
            raise InputError(
                QT_TRANSLATE_NOOP("InputField", "deviation"),
                QT_TRANSLATE_NOOP("InputError", "{value:g}° is beyond ±90°"),
                value=self.deviation_deg,
            )

    @property
    def force(self) -> float | None:
        """The mean of the deflector readings, or None."""
        return sum(self.forces) / len(self.forces) if self.forces else None


def main_observations(
    log: Sequence[LogObservation],
    kind: SurveyKind,
    *,
    need_deviation: bool = False,
    need_force: bool = False,
) -> list[Observation]:
    """The observations of a survey's main phase (:data:`MAIN_PHASE`), as :func:`phase_observations`."""
    return phase_observations(
        log, MAIN_PHASE[kind], need_deviation=need_deviation, need_force=need_force
    )


def shore_values(log: Sequence[LogObservation]) -> list[float]:
    """Every shore reading of the deflector in the log (not withdrawn)."""
    return [value for o in log if o.phase == "shore" and not o.withdrawn for value in o.forces]


@dataclass(frozen=True)
class IssuedCard:
    """A card with what it belongs to: one value from the log (or a file) to the views, the printer, the file.

    ``observations`` are the swing (or the old card's table) it was made from;
    ``number`` is its place among its compass's cards (1 for the first),
    ``previous`` the (number, ISO date) of the card before it; both None when
    a file does not say. ``table`` is an old card's table read from a file,
    before the log keeps it as the card's observations.
    """

    vessel: Vessel
    compass: Compass
    card: Card
    observations: tuple[Observation, ...] = ()
    number: int | None = None
    previous: tuple[int, str] | None = None
    table: tuple[Observation, ...] = ()
    is_current: bool = False  # the card in force for its compass in the log (never for a file)
    # the limit to judge the card by when it recorded none (card.residual_tolerance_deg is
    # None): the log's setting today, given by the workspace; None for a card from a file, judged
    # by the setting's default. A card's own limit always comes first (report.card.card_standing).
    residual_tolerance_deg: float | None = None

    @property
    def model(self) -> DeviationModel:
        return DeviationModel(self.card.coefficients)


@dataclass(frozen=True)
class SurveyRecord:
    """A survey with its vessel, compass and every observation as entered: what the report and the file take."""

    vessel: Vessel
    compass: Compass
    survey: Survey
    log: tuple[LogObservation, ...] = ()
