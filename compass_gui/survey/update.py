"""The single-heading update of B and C (the seed's method), as a flow.

On whatever heading the ship is on — typically the leading line leaving
port — the officer enters the compass heading, the deviation from its
source, the deflector reading aboard and the shore reading. The flow finds
B, C, ΔB, ΔC with their errors and decides: within tolerance the card stays
and its validity is extended; beyond it, the correctors are moved by ΔB, ΔC
(or, if they cannot be, a new table is issued with B and C as found and the
card says the compass needs adjusting). Validity is extended only when the
compass is known to be within tolerance: found so, or restored and confirmed
by a check observation. The result is a new card marked "updated on one
heading".
"""

from __future__ import annotations

import datetime as dt
import math
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, replace

from compass_gui.core.accuracy import InstrumentErrors
from compass_gui.core.angles import wrap360
from compass_gui.core.coefficients import ExactCoefficients
from compass_gui.core.correctors import Advice, advice
from compass_gui.core.deflector import expected_deviation_and_ratio
from compass_gui.core.errors import CompassError, InputError, error_text
from compass_gui.core.i18n import QT_TRANSLATE_NOOP, translate
from compass_gui.core.model import DeviationModel
from compass_gui.core.position import format_position, format_utc
from compass_gui.core.records import Card, CompassCheck, LogObservation, UpdateRecord
from compass_gui.core.settings import (
    PROVISIONAL_VALIDITY_DAYS,
    RESIDUAL_TOLERANCE_DEG,
    UPDATE_TOLERANCE_DEG,
)
from compass_gui.core.single import UpdateResult, single_heading_update
from compass_gui.store.log import CompassLog
from compass_gui.survey.entries import (
    CARRIED_FIELDS,
    SOURCE_FIELDS,
    EntryCheck,
    ObservationEntry,
    Readings,
    parse_readings,
    read_entry,
)
from compass_gui.survey.flow import Page, SurveyFlow, usable_card

__all__ = [
    "ERROR_FIELDS",
    "AdjustTarget",
    "UpdateFlow",
    "UpdateObservation",
    "best_check_for_update",
    "check_entry",
]

# instrument errors as typed: m_δ in degrees, the others in per cent
ERROR_FIELDS = {"m_deviation": "0.5", "m_force": "1", "m_shore": "1", "m_lambda": "1"}
_ERROR_FIELD_NAMES = {
    "m_deviation": QT_TRANSLATE_NOOP("InputField", "error of the deviation"),
    "m_force": QT_TRANSLATE_NOOP("InputField", "error of the force"),
    "m_shore": QT_TRANSLATE_NOOP("InputField", "error of the shore"),
    "m_lambda": QT_TRANSLATE_NOOP("InputField", "error of the lambda"),
}


@dataclass(frozen=True)
class UpdateObservation:
    """The update's observation as recorded: the inputs of the single-heading update."""

    compass_deg: float
    deviation_deg: float
    force: float  # the deflector aboard (mean of its readings)
    shore: float  # the deflector ashore (mean)


@dataclass(frozen=True)
class AdjustTarget:
    """One corrector's move on the update's heading: what the compass and the deflector read when it is done."""

    coefficient: str  # "B" or "C"
    compass_deg: (
        float  # the compass reading to aim for, the ship steady on the same magnetic heading
    )
    deflector: float  # the deflector reading aboard then (the shore reading's units)
    watch: str  # "compass" or "deflector": the one this corrector moves more on this heading


# a check's inputs typed again must give its deviation and heading to this (else δ is typed directly)
_REPLAY_TOLERANCE_DEG = 1e-5


def best_check_for_update(checks: Sequence[CompassCheck]) -> CompassCheck | None:
    """The book's check to start a single-heading update from (None if there is none).

    The newest check with a deflector reading and the shore reading it is
    compared with (the update needs both); if none has them, the newest check
    (the officer then reads the deflector). Checks left out of the estimate
    are passed over: the officer judged them wrong.
    """
    kept = sorted((c for c in checks if not c.excluded), key=lambda c: c.observed, reverse=True)
    both = [c for c in kept if c.forces and c.shore_force is not None]
    return both[0] if both else kept[0] if kept else None


def _text(value: float) -> str:
    """A number as an officer would type it: no trailing zeros, six decimals at most."""
    text = f"{value:.6f}".rstrip("0").rstrip(".")
    return "0" if text in ("", "-0") else text


def _replays(check: CompassCheck) -> Iterator[ObservationEntry]:
    """The entries that may give the check again from its inputs: as typed in the book, or from the feed."""
    typed = check.inputs.get("typed")
    if isinstance(typed, dict) and check.source in SOURCE_FIELDS:
        yield ObservationEntry(
            check.source,
            {str(k): str(v) for k, v in typed.items() if k not in ("time", "readings")},
        )
    true_deg, variation = check.inputs.get("true_heading"), check.inputs.get("variation")
    if isinstance(true_deg, int | float) and isinstance(variation, int | float):
        carried = {"variation": _text(variation)}
        if check.inputs.get("variation_source") == "wmm":
            carried["variation_source"] = "wmm"
        if check.source == "gnss":
            yield ObservationEntry("gnss", {"true_heading": _text(true_deg), **carried})
        elif check.source == "gyro":  # the feed's gyro heading is taken as true: no gyro error
            yield ObservationEntry(
                "gyro", {"gyro_heading": _text(true_deg), "gyro_error": "0", **carried}
            )


def _gives_check(entry: ObservationEntry, check: CompassCheck) -> bool:
    """The entry, read, gives the check's compass heading and deviation."""
    try:
        read = read_entry(entry, need_readings=bool(check.forces), now_utc=check.observed)
    except (CompassError, ValueError):  # a body the almanac cannot place any more
        return False
    if not read.ok or read.compass_deg is None or read.deviation_deg is None:
        return False
    return (
        abs(wrap360(read.compass_deg - check.compass_deg + 180.0) - 180.0) <= _REPLAY_TOLERANCE_DEG
        and abs(read.deviation_deg - check.deviation_deg) <= _REPLAY_TOLERANCE_DEG
    )


def check_entry(check: CompassCheck) -> ObservationEntry:
    """A check of the book as the update's observation would be typed from it.

    The δ source and its inputs as the book's entry kept them (or the feed's
    heading for an automatic check) when typed again they give the check's
    deviation; otherwise the deviation typed directly with the check's value.
    With the compass heading, the deflector readings, the position and the
    time (UTC, in full: a clock time alone would be read as today's).
    """
    where_when = {"time": format_utc(check.observed)}
    if check.position is not None:
        where_when["position"] = format_position(check.position)
    readings = {"readings": " ".join(_text(v) for v in check.forces)} if check.forces else {}
    heading = {"compass": _text(check.compass_deg)}
    for replay in _replays(check):
        texts = {**heading, **where_when, **replay.texts, **readings}
        texts["time"] = where_when["time"]
        entry = ObservationEntry(replay.source, texts)
        if _gives_check(entry, check):
            return entry
    return ObservationEntry(
        "direct", {**heading, "deviation": _text(check.deviation_deg), **readings, **where_when}
    )


class UpdateFlow(SurveyFlow):
    KIND = "update"
    WAY = (
        Page("start"),
        Page("shore"),
        Page("observation"),
        Page("result"),
        Page("adjust", when=lambda flow: flow.needs_adjusting()),
        Page("check"),
        Page("finish"),
    )

    @classmethod
    def requirements(cls, log: CompassLog, compass_id: int) -> str:
        card, damaged = usable_card(log, compass_id)
        if damaged:
            return damaged
        if card is None:
            return translate(
                "Flow",
                "this compass has no card yet: a single-heading update restores a card's B and C, "
                "so start with a full compensation",
            )
        if card.lam is None:
            return translate(
                "Flow",
                "the card has no λ: determine it with the deflector first (λ from the deflector)",
            )
        return ""

    @property
    def lam(self) -> float:
        assert self.card is not None and self.card.lam is not None
        return self.card.lam

    # --- started from the compass error book ------------------------------------------------

    @classmethod
    def start_from_check(
        cls,
        log: CompassLog,
        compass_id: int,
        check: CompassCheck,
        *,
        now: dt.datetime | None = None,
    ) -> UpdateFlow:
        """A new update prefilled from a check of the book (see :meth:`prefill`)."""
        flow = cls.start(log, compass_id, now=now)
        assert isinstance(flow, UpdateFlow)
        flow.prefill(check)
        return flow

    def prefill(self, check: CompassCheck) -> None:
        """Put into the pages what the officer would have typed from a check of the book.

        The shore reading (shore page), and on the observation page the
        compass heading, δ's source and its inputs (:func:`check_entry`), the
        deflector readings, the position and the time; the fields
        ``prefilled_from`` (the check's UTC) and ``prefill_note`` say where
        they came from. Nothing is recorded: the update's observation is made
        on the heading the ship is on now, and Next on each page records what
        it holds then, as if typed.
        """
        when = format_utc(check.observed)
        fields = self.state["fields"]
        if check.shore_force is not None:
            fields["shore_readings"] = _text(check.shore_force)
        fields["prefilled_from"] = when
        fields["prefill_note"] = f"prefilled from the compass error book, check of {when}"
        if check.id is not None:
            fields["prefill_check_id"] = str(check.id)
        self.set_entry("update", check_entry(check))
        self.save()

    @property
    def prefilled_from(self) -> str:
        """The UTC of the book's check the flow was prefilled from ('' if it was not)."""
        return self.field("prefilled_from")

    # --- checks of each page ----------------------------------------------------------------

    def problem(self, page: str | None = None) -> str:
        """What blocks leaving the page ('' if nothing)."""
        page = page or self.page
        if page == "start":
            return self.observer_problem()
        if page == "shore":
            try:
                parse_readings(
                    self.field("shore_readings"), QT_TRANSLATE_NOOP("InputField", "Shore readings")
                )
            except InputError as error:
                return error_text(error)
            return ""
        if page == "observation":
            check = self.check_observation()
            if not check.ok:
                return check.problem
            try:
                self.instrument_errors()
            except InputError as error:
                return error_text(error)
            return ""
        if page in ("result", "adjust", "check", "finish"):
            try:
                result = self.result()
            except CompassError as error:
                return error_text(error)
        if page == "adjust" and not result.within_tolerance:
            return (
                ""
                if self.field("adjusted") in ("yes", "no")
                else translate("Flow", "Say whether the correctors were moved")
            )
        if page == "check":
            return self.check_check().problem if self.check_typed() else ""
        if page == "finish":
            return self.conditions_problem()
        return ""

    def check_typed(self) -> bool:
        """Whether a check observation has been started (the kept variation and gyro error do not count)."""
        entry = self.entry("check")
        return bool(entry.text("compass")) or any(
            entry.text(n) for n in SOURCE_FIELDS.get(entry.source, ()) if n not in CARRIED_FIELDS
        )

    def check_observation(self) -> EntryCheck:
        """The update's observation being typed, read (kept until the entry or the card changes)."""
        entry = self.entry("update")
        card = self.card.coefficients if self.card is not None else None
        return self.derived(
            "check_observation",
            (self.entry_key(entry), card),
            lambda: self._check_observation(entry),
        )

    def _check_observation(self, entry: ObservationEntry) -> EntryCheck:
        predicted = None
        if self.card is not None and entry.text("compass"):
            heading = read_entry(entry, need_deviation=False)
            if heading.compass_deg is not None:
                predicted = self.card_deviation(heading.compass_deg)
        return read_entry(entry, need_readings=True, predicted_deg=predicted, now_utc=self.utc_now)

    def card_deviation(self, compass_deg: float) -> float:
        """The deviation the card in force gives on a compass heading."""
        assert self.card is not None
        return float(DeviationModel(self.card.coefficients).deviation_by_compass(compass_deg)[0])

    def check_check(self) -> EntryCheck:
        """The check observation being typed, read against the resulting card."""
        entry = self.entry("check")
        predicted = None
        heading = read_entry(entry, need_deviation=False) if entry.text("compass") else None
        if heading is not None and heading.compass_deg is not None:
            predicted = self.expected_deviation(heading.compass_deg)
        return self.derived(
            "check_check",
            (self.entry_key(entry), predicted),
            lambda: read_entry(entry, predicted_deg=predicted, now_utc=self.utc_now),
        )

    def instrument_errors(self) -> InstrumentErrors:
        values = {}
        for name, default in ERROR_FIELDS.items():
            text = self.field(name, default).strip().replace(",", ".").rstrip("%°").strip()
            try:
                value = float(text)
            except ValueError:
                raise InputError(
                    _ERROR_FIELD_NAMES[name],
                    QT_TRANSLATE_NOOP(
                        "InputError", "cannot read {text!r}; write a number like {example}"
                    ),
                    text=text,
                    example=default,
                ) from None
            if not 0.0 <= value <= (5.0 if name == "m_deviation" else 20.0):
                raise InputError(
                    _ERROR_FIELD_NAMES[name],
                    QT_TRANSLATE_NOOP("InputError", "{value:g} is not a plausible error"),
                    value=value,
                )
            values[name] = value
        return InstrumentErrors(
            values["m_deviation"],
            values["m_force"] / 100,
            values["m_shore"] / 100,
            values["m_lambda"] / 100,
        )

    # --- leaving pages -----------------------------------------------------------------------

    def commit(self, page: str) -> None:
        if page == "shore":
            self._record_once(
                "shore", "shore_recorded", parse_readings(self.field("shore_readings"))
            )
        elif page == "observation":
            self._record_entry_once("update", self.check_observation())
        elif page == "check" and self.check_typed():
            self._record_entry_once("check", self.check_check())

    def needs_adjusting(self) -> bool:
        """Whether the adjust page is on the way (True while the result is not known)."""
        try:
            return not self.result().within_tolerance
        except CompassError:
            return True

    def _record_once(self, phase: str, key: str, readings: Readings) -> None:
        recorded = self.state.get(key)
        if recorded and recorded["values"] == list(readings.values):
            return
        if recorded:
            self.withdraw(recorded["id"])
        observation = self.record_readings(phase, readings)
        self.state[key] = {"id": observation.id, "values": list(readings.values)}
        self.save()

    def _record_entry_once(self, phase: str, check: EntryCheck) -> None:
        key = f"{phase}_recorded"
        entry = self.entry(phase)
        recorded = self.state.get(key)
        if recorded and recorded["entry"] == entry.as_dict():
            return
        if recorded:
            self.withdraw(recorded["id"])
        observation = self.record(phase, check, entry)
        self.state[key] = {"id": observation.id, "entry": entry.as_dict()}
        self.save()

    # --- the result ---------------------------------------------------------------------------

    @property
    def tolerance_deg(self) -> float:
        return self.log.setting(UPDATE_TOLERANCE_DEG)

    def update_observation(self) -> UpdateObservation:
        """The recorded observation the update is computed from (InputError while there is none)."""
        recorded = self.observations("update")
        if not recorded:
            raise InputError(
                "update", QT_TRANSLATE_NOOP("InputError", "no observation has been entered yet")
            )
        observation = recorded[-1]
        shore = self.shore_readings()
        if (
            shore is None
            or observation.force is None
            or observation.compass_deg is None
            or observation.deviation_deg is None
        ):
            raise InputError(
                "update", QT_TRANSLATE_NOOP("InputError", "the observation is incomplete")
            )
        return UpdateObservation(
            observation.compass_deg, observation.deviation_deg, observation.force, shore.mean
        )

    def result(self) -> UpdateResult:
        """B and C found, computed once for each set of inputs.

        The key is every input: the card, λ, the observation recorded, the
        instrument errors as typed, the tolerance in the settings.
        """
        assert self.card is not None
        observation = self.update_observation()
        errors = tuple(self.field(name, default) for name, default in ERROR_FIELDS.items())
        tolerance = self.tolerance_deg
        key = (self.card.coefficients, self.lam, observation, errors, tolerance)
        return self.derived("result", key, lambda: self._compute(observation, tolerance))

    def _compute(self, observation: UpdateObservation, tolerance: float) -> UpdateResult:
        assert self.card is not None
        return single_heading_update(
            self.card.coefficients,
            self.lam,
            observation.compass_deg,
            observation.deviation_deg,
            observation.force,
            observation.shore,
            errors=self.instrument_errors(),
            tolerance_deg=tolerance,
        )

    def advice(self) -> tuple[Advice, Advice]:
        result = self.result()
        return advice("B", result.delta_B_deg), advice("C", result.delta_C_deg)

    def adjusted(self) -> bool:
        return not self.result().within_tolerance and self.field("adjusted") == "yes"

    def resulting_card_coefficients(self) -> ExactCoefficients:
        """The card's coefficients if it stays (within tolerance, or restored); B, C as found if not adjusted."""
        assert self.card is not None
        result = self.result()
        if result.within_tolerance or self.field("adjusted") != "no":
            return self.card.coefficients
        return result.measured

    def expected_deviation(self, compass_deg: float) -> float:
        """The deviation the resulting card predicts on a compass heading."""
        return float(
            DeviationModel(self.resulting_card_coefficients()).deviation_by_compass(compass_deg)[0]
        )

    def expected_after_adjustment(self) -> tuple[float, float]:
        """On the update's heading once B and C are restored: the deviation and the deflector reading."""
        observation = self.update_observation()
        assert self.card is not None
        deviation, ratio = expected_deviation_and_ratio(
            self.card.coefficients, self.lam, observation.compass_deg
        )
        return deviation, ratio * observation.shore

    def adjust_targets(self) -> tuple[AdjustTarget, AdjustTarget]:
        """The readings to aim for while B, then C, are brought back to the card's values.

        The ship holds its magnetic heading ζ = KK + δ (the leading line, the
        gyro): the compass reading is what moves. By the exact model,
        closed-form by magnetic heading::

            h·e^{iδ} = (1 + i𝔄) + (𝔅 + iℭ)·e^{iζ} + (𝔇 + i𝔈)·e^{2iζ}

        with B set back to the card's and C still as found, the compass reads
        ζ − δ and the deflector λ·h·H; with C set back too, the card's δ and h
        there. (With B and C as found, the model gives back the δ observed:
        the update solves the same equation on that heading.)
        """
        assert self.card is not None
        observation = self.update_observation()
        measured = self.result().measured
        magnetic = observation.compass_deg + observation.deviation_deg
        card = self.card.coefficients
        steps = (
            ("B", replace(measured, B=card.B), math.sin),
            ("C", replace(measured, B=card.B, C=card.C), math.cos),
        )
        targets = []
        for coefficient, coefficients, along in steps:
            deviation, h = DeviationModel(coefficients).deviation_by_magnetic(magnetic)
            # B acts on the deviation as sin ζ and on the force as cos ζ; C as cos ζ and −sin ζ
            sensitivity = abs(along(math.radians(magnetic)))
            targets.append(
                AdjustTarget(
                    coefficient,
                    wrap360(magnetic - float(deviation)),
                    float(self.lam * h * observation.shore),
                    "compass" if sensitivity >= math.sqrt(0.5) else "deflector",
                )
            )
        return targets[0], targets[1]

    def check_confirms(self) -> bool | None:
        """True if the check observation agrees with the resulting card (None if there is none)."""
        checks = self.observations("check")
        if not checks or checks[-1].deviation_deg is None or checks[-1].compass_deg is None:
            return None
        miss = checks[-1].deviation_deg - self.expected_deviation(checks[-1].compass_deg)
        return abs(miss) <= max(self.tolerance_deg, 2.0 * self.result().M_deg)

    # --- the new card ----------------------------------------------------------------------------

    def update_record(self) -> UpdateRecord:
        """What the update found and did, as the new card records it."""
        result = self.result()
        observed = self.update_observation()
        checks = self.observations("check")
        check = checks[-1] if checks else None
        return UpdateRecord(
            observed.compass_deg,
            observed.deviation_deg,
            observed.force,
            observed.shore,
            result.B_deg,
            result.C_deg,
            result.delta_B_deg,
            result.delta_C_deg,
            self.adjusted(),
            self.observations("update")[-1].source,
            check.compass_deg if check else None,
            check.deviation_deg if check else None,
            result.table_change_deg,
            result.tolerance_deg,
            self.check_confirms(),
        )

    def valid_until(self, record: UpdateRecord) -> dt.date | None:
        """Extended only for a compass known to be within tolerance; otherwise never beyond the card's expiry."""
        assert self.card is not None
        if record.extends_validity:
            return self.today + dt.timedelta(days=self.validity_days)
        provisional = self.log.setting(PROVISIONAL_VALIDITY_DAYS)
        previous = self.card.valid_until
        if provisional <= 0:
            return previous
        short = self.today + dt.timedelta(days=provisional)
        return min(short, previous) if previous is not None else short

    def new_card(self) -> Card:
        assert self.card is not None
        record = self.update_record()
        valid_until = self.valid_until(record)
        number = len(self.log.cards(self.compass.id))
        # the card's note, in the language of the day it is written (free text, kept as written)
        note = translate(
            "Flow", "{record} Updated on one heading from card {number} of {issued}"
        ).format(record=record.describe(), number=number, issued=self.card.issued.isoformat())
        if record.extends_validity:
            note += translate("Flow", "; validity extended.")
        elif valid_until is not None:
            note += translate("Flow", "; valid until {date} as the card it updates.").format(
                date=valid_until.isoformat()
            )
        else:
            note += "."
        extra = self.field("notes").strip()
        return replace(
            self.card,
            id=None,
            issued=self.today,
            kind="update",
            coefficients=self.resulting_card_coefficients(),
            observer=self.field("observer").strip(),
            place=self.field("place").strip(),
            valid_until=valid_until,
            notes=f"{note} {extra}".strip(),
            previous_id=self.card.id,
            survey_id=self.survey.id,
            update=record,
            conditions=self.conditions(),  # this update's, not the card's it was made from
            # the limit in force now, not the old card's: printed on this card for good
            residual_tolerance_deg=self.log.setting(RESIDUAL_TOLERANCE_DEG),
            seal=(),  # a new card: the log seals it with its own tables
        )

    def used_observations(self) -> list[LogObservation]:
        """The update's observation and the check observation, as the card records them."""
        return [*self.observations("update")[-1:], *self.observations("check")[-1:]]

    def summary_numbers(self) -> dict[str, float]:
        """The result's numbers in degrees, for the result page and the tests."""
        r = self.result()
        return {
            "B": r.B_deg,
            "C": r.C_deg,
            "delta_B": r.delta_B_deg,
            "delta_C": r.delta_C_deg,
            "simplified_B": r.simplified_B_deg,
            "simplified_C": r.simplified_C_deg,
            "m_B": r.m_B_deg,
            "m_C": r.m_C_deg,
            "M": r.M_deg,
            "table_change": r.table_change_deg,
            "card_B": r.card_B_deg,
            "card_C": r.card_C_deg,
            "ratio": r.force_ratio,
        }
