"""The compass error book's checks as they come in: typed at the entry, or from the heading feed.

:func:`check_from_entry` turns what the officer typed (read by
:func:`compass_gui.survey.entries.read_entry`) into a :class:`CompassCheck`;
:class:`BookAdvice` offers the geomagnetic model's variation beside the
book's variation field, as a survey's flow does in a wizard.

:class:`AutoChecks` decides, from the fixes of the heading feed fed to it
with their times, when the ship has held a steady heading long enough and a
check is due, and then yields one: deviation = true − variation − compass,
the variation from the World Magnetic Model at the feed's position. It
knows no Qt: the window only feeds it and stores what it yields.
"""

from __future__ import annotations

import contextlib
import datetime as dt
from collections import deque
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

from compass_gui.core.angles import wrap180
from compass_gui.core.errors import CompassError, InputError, error_text
from compass_gui.core.i18n import QT_TRANSLATE_NOOP, format_text, translate
from compass_gui.core.position import Position, parse_position
from compass_gui.core.records import CompassCheck
from compass_gui.survey.entries import (
    CARRIED_FIELDS,
    EntryCheck,
    ObservationEntry,
)
from compass_gui.survey.flow import VariationAdvice, advice_at

__all__ = [
    "DEFAULT_INTERVAL_S",
    "STEADY_TURN_DEG",
    "STEADY_WINDOW_S",
    "AutoChecks",
    "BookAdvice",
    "carried_entry",
    "check_from_entry",
    "wmm_variation",
]

DEFAULT_INTERVAL_S = 180.0  # a check every 3 minutes while the heading holds
STEADY_WINDOW_S = 60.0  # the heading must have held this long …
STEADY_TURN_DEG = 0.5  # … within this (a ship turning at 0.5°/min is steady enough)
_GAP_S = 5.0  # fixes further apart than this break the steady run (the feed went quiet)


def wmm_variation(position: Position, when: dt.datetime) -> float:
    """The World Magnetic Model's variation (declination, E +) there and then."""
    from compass_gui.core.geomag import earth_field  # pygeomag: only when first wanted

    return earth_field(position, when).declination_deg


def check_from_entry(
    entry: ObservationEntry,
    read: EntryCheck,
    *,
    compass_id: int,
    observer: str = "",
    now_utc: dt.datetime,
    shore_force: float | None = None,
) -> CompassCheck:
    """The check an entry read without a problem makes (its time now if none was typed).

    ``shore_force`` is the deflector's shore reading the aboard readings are
    compared with (eq. (6) needs both). InputError if the entry's problem is
    not solved or the check is impossible.
    """
    if not read.ok or read.compass_deg is None or read.deviation_deg is None:
        raise InputError(
            read.field or "entry",
            read.problem or QT_TRANSLATE_NOOP("InputError", "the deviation is missing"),
        )
    reduction = read.reduction
    inputs: dict[str, Any] = {"typed": dict(entry.texts)}
    if reduction is not None:
        inputs["reduction"] = dict(reduction.inputs)
        inputs["formula"] = reduction.formula
    forces = read.readings.values if read.readings is not None else ()
    return CompassCheck(
        compass_id,
        (read.observed or now_utc).astimezone(dt.UTC),
        read.compass_deg % 360.0,
        read.deviation_deg,
        source=entry.source,
        inputs=inputs,
        position=read.position,
        forces=tuple(forces),
        shore_force=shore_force if forces else None,
        observer=observer.strip(),
    )


def carried_entry(entry: ObservationEntry) -> ObservationEntry:
    """What stays in the entry after a check is recorded: the source, variation, gyro error, position."""
    return ObservationEntry(
        entry.source, {k: v for k, v in entry.texts.items() if k in CARRIED_FIELDS}
    )


class BookAdvice:
    """The model's variation beside the book's entry: at the position typed, the last check's, or the feed's.

    It answers what :class:`compass_gui.survey.flow.SurveyFlow.variation_advice`
    answers for a wizard, for the book, which has no survey.
    """

    def __init__(
        self,
        checks: Callable[[], Sequence[CompassCheck]],
        now_utc: Callable[[], dt.datetime] = lambda: dt.datetime.now(dt.UTC),
    ) -> None:
        self._checks = checks
        self._now = now_utc

    def known_position(
        self, entry: ObservationEntry | None, feed: Position | None
    ) -> tuple[Position, str] | None:
        if entry is not None and entry.text("position"):
            with contextlib.suppress(InputError):  # the entry's own check says what is wrong
                return parse_position(entry.text("position")), "typed"
        for check in self._checks():  # newest first
            if check.position is not None:
                return check.position, "observation"
        if feed is not None:
            return feed, "feed"
        return None

    def variation_advice(
        self, entry: ObservationEntry, feed: Position | None = None
    ) -> VariationAdvice | None:
        """The model's variation to offer (None: no position known, or outside the model)."""
        from compass_gui.core.geomag import earth_field  # pygeomag: only when first wanted

        now = self._now().astimezone(dt.UTC)
        return advice_at(self.known_position(entry, feed), entry, now, earth_field)


@dataclass(frozen=True)
class _Fix:
    at_s: float
    true_deg: float


class AutoChecks:
    """Decides when the feed's headings make a check, and makes it.

    :meth:`offer` is given, about once a second, the feed's fresh true
    heading (HDT/THS), magnetic compass heading (HDG/HDM) and position (None
    for any that is stale or missing) with the time (seconds, monotonic) and
    the UTC. It returns a check when the true heading has changed less than
    ``turn_deg`` over the last ``window_s`` of fixes, both headings are fresh,
    the position is known and ``interval_s`` has passed since the last check
    it made; otherwise None, and :attr:`status` says why in words.
    """

    def __init__(
        self,
        compass_id: int,
        *,
        interval_s: float = DEFAULT_INTERVAL_S,
        window_s: float = STEADY_WINDOW_S,
        turn_deg: float = STEADY_TURN_DEG,
        variation: Callable[[Position, dt.datetime], float] = wmm_variation,
    ) -> None:
        self.compass_id = compass_id
        self.interval_s = interval_s
        self.window_s = window_s
        self.turn_deg = turn_deg
        self._variation = variation
        self._fixes: deque[_Fix] = deque()
        self._last_check_s: float | None = None
        self.status = translate("AutoChecks", "waiting for the feed's headings")

    def reset(self) -> None:
        """Forget the run of fixes (the feed went stale, or the box was ticked anew)."""
        self._fixes.clear()

    def steady(self) -> bool:
        """Whether the fixes kept cover the window and the true heading held within the limit."""
        if not self._fixes or self._fixes[-1].at_s - self._fixes[0].at_s < self.window_s:
            return False
        latest = self._fixes[-1].true_deg
        offsets = [wrap180(f.true_deg - latest) for f in self._fixes]
        return max(offsets) - min(offsets) < self.turn_deg

    def seconds_to_next(self, now_s: float) -> float:
        """Seconds until the next check is due (0: due now)."""
        if self._last_check_s is None:
            return 0.0
        return max(0.0, self._last_check_s + self.interval_s - now_s)

    def offer(
        self,
        now_s: float,
        utc: dt.datetime,
        *,
        true_deg: float | None,
        compass_deg: float | None,
        position: Position | None,
        true_sentence: str = "HDT",
    ) -> CompassCheck | None:
        """Take one sample of the feed; a check if one is due and the heading steady, else None."""
        if true_deg is None or compass_deg is None:
            self.reset()
            self.status = (
                translate("AutoChecks", "no fresh true (HDT/THS) heading from the feed")
                if true_deg is None
                else translate("AutoChecks", "no fresh magnetic (HDG/HDM) heading from the feed")
            )
            return None
        if self._fixes and now_s - self._fixes[-1].at_s > _GAP_S:
            self.reset()  # a silence: the ship may have turned meanwhile
        self._fixes.append(_Fix(now_s, true_deg % 360.0))
        # the oldest fix kept is the last one at or before the window's start: the fixes cover it
        while len(self._fixes) > 1 and self._fixes[1].at_s <= now_s - self.window_s:
            self._fixes.popleft()
        if not self.steady():
            covered = self._fixes[-1].at_s - self._fixes[0].at_s if self._fixes else 0.0
            if covered < self.window_s and self._steady_so_far():
                self.status = format_text(
                    translate(
                        "AutoChecks",
                        "heading steady for {covered:.0f} s; a check after {window:.0f} s",
                    ),
                    covered=covered,
                    window=self.window_s,
                )
            else:
                self.status = format_text(
                    translate(
                        "AutoChecks",
                        "waiting for a steady heading (turning more than {turn:g}° a minute)",
                    ),
                    turn=self.turn_deg,
                )
                self._drop_until_steady()
            return None
        wait = self.seconds_to_next(now_s)
        if wait > 0.0:
            self.status = format_text(
                translate("AutoChecks", "heading steady; next check in {minutes:.0f} min"),
                minutes=wait / 60.0,
            )
            return None
        if position is None:
            self.status = translate(
                "AutoChecks", "no fresh position from the feed: the variation is not known"
            )
            return None
        try:
            variation = self._variation(position, utc)
            deviation = wrap180(true_deg - variation - compass_deg)
            check = CompassCheck(
                self.compass_id,
                utc.astimezone(dt.UTC),
                compass_deg % 360.0,
                deviation + 0.0,
                source="gnss" if true_sentence.upper().startswith("THS") else "gyro",
                inputs={
                    "true_heading": true_deg,
                    "true_sentence": true_sentence,
                    "variation": variation,
                    "variation_source": "wmm",
                },
                position=position,
                automatic=True,
            )
        except (CompassError, ValueError) as error:
            self.status = translate("AutoChecks", "no check: {error}").format(
                error=error_text(error)
            )
            self._last_check_s = now_s  # not tried again every second
            return None
        self._last_check_s = now_s
        self.status = format_text(
            translate("AutoChecks", "check recorded; next in {minutes:.0f} min"),
            minutes=self.interval_s / 60.0,
        )
        return check

    def _steady_so_far(self) -> bool:
        """The fixes kept (not yet the whole window) held within the limit."""
        latest = self._fixes[-1].true_deg
        offsets = [wrap180(f.true_deg - latest) for f in self._fixes]
        return max(offsets) - min(offsets) < self.turn_deg

    def _drop_until_steady(self) -> None:
        """Drop the oldest fixes until those left held within the limit (a new steady run begins)."""
        while len(self._fixes) > 1 and not self._steady_so_far():
            self._fixes.popleft()
