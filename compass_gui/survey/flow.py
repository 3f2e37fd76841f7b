"""What every procedure shares: a survey in the log, its pages, and never losing a reading.

A flow is a plain object that a wizard shows and tests drive without Qt.
Everything typed is kept in the survey's state as it is typed, every
observation is written to the log the moment it is entered, and the page the
user is on is remembered: a flow can be resumed after anything.
"""

from __future__ import annotations

import contextlib
import datetime as dt
import math
from collections.abc import Callable, Hashable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, ClassVar, TypeVar

from compass_gui.core.card_check import check_card
from compass_gui.core.errors import CompassError, InputError, error_text
from compass_gui.core.i18n import QT_TRANSLATE_NOOP, format_text, translate
from compass_gui.core.position import Position, parse_position
from compass_gui.core.records import (
    Card,
    CardConditions,
    Compass,
    LogObservation,
    Survey,
    SurveyKind,
    Vessel,
    phase_observations,
    shore_values,
)
from compass_gui.core.settings import OBSERVER, VALIDITY_DAYS
from compass_gui.core.swing import Observation
from compass_gui.store import StoreError
from compass_gui.store.log import CompassLog
from compass_gui.store.messages import Translatable
from compass_gui.survey.entries import (
    CARRIED_FIELDS,
    SOURCE_LABELS,
    EntryCheck,
    ObservationEntry,
    Readings,
    parse_entry_time,
    parse_readings,
)

if TYPE_CHECKING:  # the geomagnetic model is loaded when first asked
    from compass_gui.core.geomag import EarthField

__all__ = [
    "CONDITION_FIELDS",
    "FieldHere",
    "FlowError",
    "Page",
    "SurveyFlow",
    "VariationAdvice",
    "conditions_of",
]

T = TypeVar("T")


# The card's conditions as typed (state["fields"]): name → (label, example, lowest, highest).
# The text fields have no range; H, Z and dip are numbers.
CONDITION_FIELDS: dict[str, tuple[str, str, float | None, float | None]] = {
    # (The labels are field names, marked for translation in the context "InputField".)
    "position": (
        QT_TRANSLATE_NOOP("InputField", "Position"),
        "54°22'N 018°40'E, Gdańsk Bay",
        None,
        None,
    ),
    "field_h": (QT_TRANSLATE_NOOP("InputField", "H (µT)"), "18.5", 0.0, 100.0),
    "field_z": (QT_TRANSLATE_NOOP("InputField", "Z (µT)"), "47.2", -100.0, 100.0),
    "dip": (QT_TRANSLATE_NOOP("InputField", "Dip (°)"), "68.5", -90.0, 90.0),
    "circuits": (
        QT_TRANSLATE_NOOP("InputField", "Circuits"),
        "degaussing off, all electrical circuits on",
        None,
        None,
    ),
    "remarks": (
        QT_TRANSLATE_NOOP("InputField", "Remarks"),
        "cranes stowed, no deck cargo, upright",
        None,
        None,
    ),
}


def _condition_number(text: str, name: str) -> float | None:
    """H, Z or dip as typed ('' → None); InputError naming the field, with an example."""
    label, example, low, high = CONDITION_FIELDS[name]
    cleaned = text.strip().replace("\u2212", "-").replace(",", ".").rstrip("°").strip()
    if not cleaned:
        return None
    try:
        value = float(cleaned)
    except ValueError:
        raise InputError(
            label,
            QT_TRANSLATE_NOOP("InputError", "cannot read {text!r}; write a number like {example}"),
            text=text.strip(),
            example=example,
        ) from None
    assert low is not None and high is not None
    if not (math.isfinite(value) and low <= value <= high) or (name == "field_h" and value == 0.0):
        raise InputError(
            label,
            QT_TRANSLATE_NOOP(
                "InputError",
                "{value:g} is not between {low:g} and {high:g}; write a number like {example}",
            ),
            value=value,
            low=low,
            high=high,
            example=example,
        )
    return value


def conditions_of(fields: dict[str, Any], observations: Sequence[LogObservation]) -> CardConditions:
    """The card's conditions: what was typed, and the variation and δ's source of the observations used.

    The variation goes on the card only if every observation that used one
    used the same (then it is the card's variation); the sources are named
    in the order they were first used, joined with "; ".
    """
    texts = {name: str(fields.get(name, "")) for name in CONDITION_FIELDS}
    used = [o for o in observations if o.deviation_deg is not None]
    variations = {
        float(o.inputs["reduction"]["variation"])
        for o in used
        if isinstance(o.inputs.get("reduction"), dict) and "variation" in o.inputs["reduction"]
    }
    sources = list(dict.fromkeys(SOURCE_LABELS.get(o.source, o.source) for o in used))
    return CardConditions(
        position=texts["position"].strip(),
        field_h_ut=_condition_number(texts["field_h"], "field_h"),
        field_z_ut=_condition_number(texts["field_z"], "field_z"),
        dip_deg=_condition_number(texts["dip"], "dip"),
        variation_deg=variations.pop() if len(variations) == 1 else None,
        delta_source="; ".join(sources),
        circuits=texts["circuits"].strip(),
        remarks=texts["remarks"].strip(),
    )


@dataclass(frozen=True)
class VariationAdvice:
    """The geomagnetic model's variation where and when an observation is made, offered to the officer."""

    variation_deg: float  # E +
    sigma_deg: float
    model: str
    where: str  # where the position came from: "typed", "survey", "observation", "feed"
    warnings: tuple[str, ...] = ()

    @property
    def text(self) -> str:
        """What the field takes: ``6.2E`` (as navigators write it; 0.1° as a chart gives it)."""
        value = round(self.variation_deg, 1) + 0.0
        return f"{abs(value):.1f}{'E' if value > 0 else 'W' if value < 0 else ''}"

    def describe(self) -> str:
        """``6.2° E from WMM-2025 ± 0.4°; the chart's value overrides it``, in the language installed."""
        value = round(self.variation_deg, 1) + 0.0
        side = " E" if value > 0 else " W" if value < 0 else ""
        return format_text(
            translate(
                "Flow",
                "{variation:.1f}°{side} from {model} ± {sigma:.1f}°; the chart's value overrides it",
            ),
            variation=abs(value),
            side=side,
            model=self.model,
            sigma=self.sigma_deg,
        )


def advice_at(
    known: tuple[Position, str] | None,
    entry: ObservationEntry | None,
    now_utc: dt.datetime,
    field: Callable[[Position, dt.date], EarthField],
) -> VariationAdvice | None:
    """The model's variation at a known position, for the entry's date (its time typed, else today).

    ``known`` is (position, where it came from); ``field`` computes the model
    there (a flow caches it). None without a position, or outside the model.
    """
    if known is None:
        return None
    position, where = known
    when = now_utc.date()
    if entry is not None and entry.text("time"):
        with contextlib.suppress(InputError):  # a bad time: the entry's own check says so
            when = parse_entry_time(entry.text("time"), now_utc).date()
    try:
        earth = field(position, when)
    except ValueError:  # outside the model (CompassError is one too)
        return None
    return VariationAdvice(
        earth.declination_deg,
        earth.declination_sigma_deg,
        earth.model,
        where,
        tuple(earth.warnings),
    )


@dataclass(frozen=True)
class FieldHere:
    """The earth's horizontal field at the survey's place by the geomagnetic model (a sanity check)."""

    h_nt: float
    model: str
    where: str
    warnings: tuple[str, ...] = ()

    def describe(self) -> str:
        """``H here 17 565 nT (WMM-2025)``."""
        grouped = f"{round(self.h_nt):,}".replace(",", "\u2009")
        return translate("Flow", "H here {h} nT ({model})").format(h=grouped, model=self.model)


def position_in(text: str) -> Position | None:
    """A position at the start of a free text ("54°22'N 018°40'E, Gdańsk Bay"), or None."""
    parts = text.split(",")
    for end in range(len(parts), 0, -1):  # the whole text first: "53.43, 14.55" is a position
        candidate = ",".join(parts[:end]).strip()
        if not candidate:
            continue
        try:
            return parse_position(candidate)
        except InputError:
            continue
    return None


class FlowError(Translatable, RuntimeError):
    """The procedure cannot start or go on (a message for the user).

    ``FlowError(template, **values)``, the template marked
    ``QT_TRANSLATE_NOOP("InputError", ...)`` (or a text already in the user's language).
    """

    def __init__(self, template: str, /, **values: object) -> None:
        super().__init__(self._words(template, values))


def usable_card(log: CompassLog, compass_id: int) -> tuple[Card | None, str]:
    """The card in force if it passes its check, and why not ('' if it does or there is none)."""
    card = log.current_card(compass_id)
    if card is None:
        return None, ""
    try:
        check_card(card, f"the card in force (of {card.issued.isoformat()})")
    except CompassError as error:
        return None, error_text(error)
    return card, ""


@dataclass(frozen=True)
class Page:
    """A page on a flow's way; ``when`` says whether the way passes it now (always if None).

    The flow's tuple of pages is the one description of its navigation: Next
    and Back both follow from it, so they cannot disagree.
    """

    name: str
    when: Callable[[Any], bool] | None = None

    def on_way(self, flow: SurveyFlow) -> bool:
        return self.when is None or bool(self.when(flow))


@dataclass(frozen=True)
class _Raised:
    """A derived result that could not be computed: the error, kept like a value."""

    error: CompassError


class SurveyFlow:
    """Base of the three procedures. Subclasses set :attr:`KIND` and :attr:`WAY` (PAGES follows)."""

    KIND: ClassVar[SurveyKind]  # set by each procedure
    WAY: ClassVar[tuple[Page, ...]] = ()
    PAGES: ClassVar[tuple[str, ...]] = ()  # the names of WAY, in order

    def __init_subclass__(cls, **kwargs: Any) -> None:
        super().__init_subclass__(**kwargs)
        if "WAY" in cls.__dict__:
            assert cls.WAY and cls.WAY[0].when is None, "the first page is always on the way"
            cls.PAGES = tuple(page.name for page in cls.WAY)

    def __init__(self, log: CompassLog, survey: Survey, *, now: dt.datetime | None = None) -> None:
        self.log = log
        self.survey = survey
        self.state: dict[str, Any] = dict(survey.state)
        self.state.setdefault("page", self.PAGES[0])
        self.state.setdefault("fields", {})
        self.compass: Compass = log.compass(survey.compass_id)
        self.vessel: Vessel = log.vessel(self.compass.vessel_id)
        self.card: Card | None = usable_card(log, self.compass.key)[0]
        self._now = now
        self.unsaved = ""  # why the typed state is not in the log yet ('' when it is)
        # what was derived, with the inputs it was derived from (see :meth:`derived`)
        self._derived: dict[str, tuple[Hashable, object]] = {}
        self._observations: list[LogObservation] | None = None  # this survey's, as in the log

    def derived(self, name: str, key: Hashable, compute: Callable[[], T]) -> T:
        """``compute()``, or what it gave last time for the same ``key`` (a CompassError too).

        ``key`` must be made of every input the result depends on (values, not
        versions), so that no change can leave a stale result behind: a result
        is recomputed exactly when an input has changed.
        """
        cached = self._derived.get(name)
        if cached is not None and cached[0] == key:
            outcome = cached[1]
        else:
            try:
                outcome = compute()
            except CompassError as error:
                outcome = _Raised(error)
            self._derived[name] = (key, outcome)
        if isinstance(outcome, _Raised):
            raise outcome.error.with_traceback(None)
        return outcome  # type: ignore[return-value]

    # --- starting and resuming -------------------------------------------------------

    @classmethod
    def requirements(cls, log: CompassLog, compass_id: int) -> str:
        """Why the procedure cannot start on this compass ('' if it can)."""
        return ""

    @classmethod
    def start(
        cls, log: CompassLog, compass_id: int, *, now: dt.datetime | None = None
    ) -> SurveyFlow:
        problem = cls.requirements(log, compass_id)
        if problem:
            raise FlowError(problem)
        started = (now or dt.datetime.now()).replace(microsecond=0)
        observer = log.setting(OBSERVER)
        survey = log.add_survey(
            Survey(
                compass_id,
                cls.KIND,
                started,
                observer=observer,
                state={"page": cls.PAGES[0], "fields": {"observer": observer}},
            )
        )
        return cls(log, survey, now=now)

    @classmethod
    def resumable(cls, log: CompassLog, compass_id: int) -> Survey | None:
        """The newest unfinished survey of this kind on the compass, if any."""
        surveys = log.open_surveys(compass_id, cls.KIND)
        return surveys[0] if surveys else None

    @classmethod
    def resume(
        cls, log: CompassLog, survey_id: int, *, now: dt.datetime | None = None
    ) -> SurveyFlow:
        survey = log.survey(survey_id)
        if survey.kind != cls.KIND or survey.status != "open":
            raise FlowError(QT_TRANSLATE_NOOP("InputError", "this survey cannot be resumed here"))
        return cls(log, survey, now=now)

    def abandon(self) -> None:
        """End the survey unfinished; what was observed stays in the log."""
        self.log.finish_survey(self.survey.id, "abandoned")

    # --- time, pages and typed fields -----------------------------------------------------

    @property
    def now(self) -> dt.datetime:
        return (self._now or dt.datetime.now()).replace(microsecond=0)

    @property
    def today(self) -> dt.date:
        return self.now.date()

    @property
    def utc_now(self) -> dt.datetime:
        """Now, aware in UTC, to the second (a naive ``now`` given to the flow is local time)."""
        now = self._now or dt.datetime.now(dt.UTC)
        return now.astimezone(dt.UTC).replace(microsecond=0)

    def entry_key(self, entry: ObservationEntry) -> Hashable:
        """What reading an entry depends on: its texts, and the clock where the entry's time is now.

        A celestial bearing without its time is reduced for now (the key then
        changes every second); any other entry depends on the date only (a
        clock time typed alone is today's).
        """
        now = self.utc_now
        clock: Hashable = (
            now if entry.source == "celestial" and not entry.text("time") else now.date()
        )
        return entry.key, clock

    # --- where and when: the geomagnetic model ---------------------------------------------

    def known_position(
        self, entry: ObservationEntry | None = None, feed: Position | None = None
    ) -> tuple[Position, str] | None:
        """Where the survey is, and how that is known: typed in the entry, the survey's
        position field, the last observation with a position, or the feed (None if nowhere)."""
        if entry is not None and entry.text("position"):
            try:
                return parse_position(entry.text("position")), "typed"
            except InputError:
                pass  # the entry's own check says what is wrong with it
        surveyed = position_in(self.field("position"))
        if surveyed is not None:
            return surveyed, "survey"
        if self._observations is None:
            self._observations = self.log.observations(self.survey.key)
        for observation in reversed(self._observations):
            if observation.position is not None:
                return observation.position, "observation"
        if feed is not None:
            return feed, "feed"
        return None

    def earth_field(self, position: Position, when: dt.date | dt.datetime) -> EarthField:
        """The geomagnetic model's field there and then (InputError outside the model)."""
        from compass_gui.core.geomag import earth_field

        return self.derived("earth_field", (position, when), lambda: earth_field(position, when))

    def variation_advice(
        self, entry: ObservationEntry, feed: Position | None = None
    ) -> VariationAdvice | None:
        """The model's variation to offer beside the entry's variation field (None: no position known)."""
        return advice_at(self.known_position(entry, feed), entry, self.utc_now, self.earth_field)

    def field_here(self, feed: Position | None = None) -> FieldHere | None:
        """H by the model where the survey is (for the shore pages), None if no position is known."""
        known = self.known_position(None, feed)
        if known is None:
            return None
        try:
            earth = self.earth_field(known[0], self.utc_now.date())
        except ValueError:  # outside the model (CompassError is one too)
            return None
        return FieldHere(earth.h_nt, earth.model, known[1], tuple(earth.warnings))

    @property
    def page(self) -> str:
        page = self.state.get("page", self.PAGES[0])
        return page if page in self.PAGES else self.PAGES[0]

    def go_to(self, page: str) -> None:
        if page not in self.PAGES:
            raise ValueError(f"no page {page!r}")
        if self.state.get("page") == page and not self.unsaved:
            return  # already there and in the log: nothing to write
        self.state["page"] = page
        self.save()

    # --- the subclasses' pages ---------------------------------------------------------------

    def problem(self, page: str | None = None) -> str:
        """What blocks leaving the page ('' if nothing)."""
        raise NotImplementedError

    def leave(self, page: str | None = None) -> str:
        """Record what the page holds and go to the next page; InputError if it cannot be left."""
        page = page or self.page
        problem = self.problem(page)
        if problem:
            raise InputError(page, problem)
        self.commit(page)
        following = self.next_page(page)
        self.go_to(following)
        return following

    def commit(self, page: str) -> None:
        """Record what was typed on the page and not yet recorded (Next records it)."""

    def next_page(self, page: str) -> str:
        """The page after ``page`` on the way (``page`` itself if it is the last)."""
        index = self.PAGES.index(page)
        following = [p.name for p in self.WAY[index + 1 :] if p.on_way(self)]
        return following[0] if following else page

    def previous_page(self, page: str) -> str | None:
        """The page before ``page`` on the way (None on the first page)."""
        index = self.PAGES.index(page)
        before = [p.name for p in self.WAY[:index] if p.on_way(self)]
        return before[-1] if before else None

    def back(self) -> str:
        """Go to the previous page on the way (the wizard's Back); returns it."""
        previous = self.previous_page(self.page) or self.PAGES[0]
        self.go_to(previous)
        return previous

    def save(self) -> None:
        """Write the state; if the log cannot be written, keep it here and try again at the next save.

        A keystroke never fails: what was typed stays in :attr:`state` (and on
        screen), :attr:`unsaved` says why it is not on disk yet, and the next
        save writes all of it.
        """
        fields = self.state.get("fields", {})
        try:
            self.log.save_survey_state(
                self.survey.id,
                self.state,
                place=fields.get("place"),
                observer=fields.get("observer"),
            )
        except StoreError as error:
            self.unsaved = error_text(error)
        else:
            self.unsaved = ""

    def field(self, name: str, default: str = "") -> str:
        return str(self.state["fields"].get(name, default))

    def set_field(self, name: str, text: str) -> None:
        """Keep a typed text at once (it survives a crash)."""
        if self.state["fields"].get(name) != text:
            self.state["fields"][name] = text
            self.save()

    def entry(self, prefix: str) -> ObservationEntry:
        """The observation being typed under ``prefix`` (its source and texts).

        An entry not begun yet starts with what the last observation typed
        anywhere in the survey carries (its source of δ, the variation, the
        gyro error): the officer types them once for the whole survey.
        """
        entries = self.state.get("entries", {})
        if prefix in entries:
            return ObservationEntry.from_dict(entries[prefix])
        return ObservationEntry.from_dict(self.state.get("carried"))

    def set_entry(self, prefix: str, entry: ObservationEntry) -> None:
        entries = self.state.setdefault("entries", {})
        carried = ObservationEntry(
            entry.source, {k: v for k, v in entry.texts.items() if k in CARRIED_FIELDS}
        ).as_dict()
        if entries.get(prefix) != entry.as_dict() or self.state.get("carried") != carried:
            entries[prefix] = entry.as_dict()
            self.state["carried"] = carried  # written with the entry: no statement of its own
            self.save()

    def clear_entry(self, prefix: str, keep: Sequence[str] = CARRIED_FIELDS) -> None:
        """After recording, empty the entry but keep what stays the same (the variation, the gyro error, the source)."""
        entry = self.entry(prefix)
        self.set_entry(
            prefix,
            ObservationEntry(entry.source, {k: v for k, v in entry.texts.items() if k in keep}),
        )

    # --- observations ------------------------------------------------------------------------

    def observations(self, phase: str) -> list[LogObservation]:
        """The phase's observations in force (read from the log once after each write of the flow)."""
        if self._observations is None:
            self._observations = self.log.observations(self.survey.key)
        return [o for o in self._observations if o.phase == phase]

    def _written(self) -> None:
        """An observation was (or may have been) written or withdrawn: read them again."""
        self._observations = None

    def record(
        self, phase: str, check: EntryCheck, entry: ObservationEntry | None = None, **inputs: Any
    ) -> LogObservation:
        """Write an observation to the log now."""
        stored_inputs = dict(inputs)
        if entry is not None:
            stored_inputs["typed"] = entry.as_dict()
        if check.reduction is not None:
            stored_inputs["reduction"] = {
                **check.reduction.inputs,
                "formula": check.reduction.formula,
            }
            if "variation" in check.reduction.inputs:
                # where the variation came from: the geomagnetic model, or the officer (the chart)
                taken = entry is not None and entry.text("variation_source") == "wmm"
                stored_inputs["variation_source"] = "wmm" if taken else "typed"
        if check.azimuth is not None:
            stored_inputs["body"] = {
                "azimuth": check.azimuth.azimuth_deg,
                "altitude": check.azimuth.altitude_deg,
                "rate_deg_per_s": check.azimuth.rate_deg_per_s,
                "amplitude": check.azimuth.amplitude_deg,
            }
        observation = LogObservation(
            survey_id=self.survey.id,
            phase=phase,
            entered=self.now,
            compass_deg=check.compass_deg,
            deviation_deg=check.deviation_deg,
            source=check.reduction.source if check.reduction else "direct",
            inputs=stored_inputs,
            forces=check.readings.values if check.readings else (),
            note=check.warning,
            position=check.position,
            observed=check.observed or self.utc_now,  # a time left empty is the time of recording
        )
        try:
            return self.log.add_observation(observation)
        finally:
            self._written()

    def record_readings(self, phase: str, readings: Readings, note: str = "") -> LogObservation:
        try:
            return self.log.add_observation(
                LogObservation(self.survey.id, phase, self.now, forces=readings.values, note=note)
            )
        finally:
            self._written()

    def withdraw(self, observation_id: int) -> None:
        try:
            self.log.withdraw_observation(observation_id)
        finally:
            self._written()

    def observer_problem(self, who: str = QT_TRANSLATE_NOOP("InputField", "Observer")) -> str:
        """'' if the observer's name is given (it goes on the card); ``who`` is marked in "InputField"."""
        if self.field("observer").strip():
            return ""
        return translate("Flow", "{field}: give the name (it goes on the card)").format(
            field=translate("InputField", who)
        )

    def check_shore_entry(self) -> EntryCheck:
        """The shore reading(s) being typed (field ``shore_entry``)."""
        try:
            return EntryCheck(
                readings=parse_readings(
                    self.field("shore_entry"), QT_TRANSLATE_NOOP("InputField", "Shore readings")
                )
            )
        except InputError as error:
            return EntryCheck(problem=error_text(error), field=error.field)

    def add_shore(self) -> None:
        """Record the typed shore reading(s) now."""
        check = self.check_shore_entry()
        if not check.ok or check.readings is None:
            raise InputError("shore", check.problem)
        self.record_readings("shore", check.readings)
        self.set_field("shore_entry", "")

    def phase_observations(
        self, phase: str, *, need_deviation: bool = False, need_force: bool = False
    ) -> list[Observation]:
        """A phase's observations for the core (see :func:`phase_observations`)."""
        return phase_observations(
            self.observations(phase), phase, need_deviation=need_deviation, need_force=need_force
        )

    def shore_readings(self) -> Readings | None:
        values = tuple(shore_values(self.observations("shore")))
        return Readings(values) if values else None

    # --- finishing ------------------------------------------------------------------------------

    @property
    def validity_days(self) -> int:
        return self.log.setting(VALIDITY_DAYS)

    def finish(self) -> Card:
        """Make the new card and end the survey in one transaction; returns the card stored.

        A crash can leave either an open survey without its card or a finished
        survey with it, never a card on an open survey (which, resumed, would
        make a second card).
        """
        card = self.new_card()
        with self.log.transaction():
            stored = self.log.add_card(card)
            self.log.finish_survey(self.survey.id)
        self.survey = self.log.survey(self.survey.id)
        try:
            self.log.backup()  # a finished survey is worth a rolling backup
        except StoreError as error:
            self.unsaved = translate(
                "Flow", "the card is stored, but no backup could be made: {error}"
            ).format(error=error_text(error))
        return stored

    def new_card(self) -> Card:
        raise NotImplementedError

    def used_observations(self) -> list[LogObservation]:
        """The observations the new card's numbers come from (for its conditions)."""
        raise NotImplementedError

    def conditions(self) -> CardConditions:
        """The conditions the new card is printed with (InputError for a bad H, Z or dip)."""
        return conditions_of(self.state.get("fields", {}), self.used_observations())

    def conditions_problem(self) -> str:
        """'' if the conditions typed can go on the card, else why not."""
        fields = self.state.get("fields", {})
        for name in ("field_h", "field_z", "dip"):
            try:
                _condition_number(str(fields.get(name, "")), name)
            except InputError as error:
                return error_text(error)
        return ""
