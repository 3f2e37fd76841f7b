"""λ from the deflector, as a flow.

Shore readings of the deflector away from iron (several, averaged), then the
ship's readings on eight headings (with the deviation where it is known; the
card predicts it elsewhere). The result: λ by the seed's mean (the
"simplified formula" on the wizard's pages) and by the exact fit, their difference, the standard error, and whether λ is known well
enough (0.8 %) for single-heading updates. λ goes on a new version of the
compass's current card.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from compass_gui.core.deflector import expected_deviation_and_ratio, expected_ratio_curve
from compass_gui.core.errors import CompassError, InputError, error_text
from compass_gui.core.i18n import QT_TRANSLATE_NOOP, format_text, translate
from compass_gui.core.model import largest_difference
from compass_gui.core.records import Card, LogObservation
from compass_gui.core.settings import RESIDUAL_TOLERANCE_DEG
from compass_gui.core.shielding import LambdaFit, fit_lambda
from compass_gui.core.swing import Observation
from compass_gui.store.log import CompassLog
from compass_gui.survey.entries import EntryCheck, ObservationEntry, Readings, read_entry
from compass_gui.survey.flow import Page, SurveyFlow, usable_card

__all__ = ["JOINT_FIT_HEADINGS", "SHIP_HEADINGS_NEEDED", "LambdaFlow"]

SHIP_HEADINGS_NEEDED = 8
JOINT_FIT_HEADINGS = 5  # deviations on this many headings fix the curve, and λ with it
_FORCE_MISS_REL = 0.05
_CARD_MISS_DEG = 0.5


class LambdaFlow(SurveyFlow):
    KIND = "lambda"
    WAY = tuple(Page(name) for name in ("start", "shore", "ship", "result", "finish"))

    @classmethod
    def requirements(cls, log: CompassLog, compass_id: int) -> str:
        card, damaged = usable_card(log, compass_id)
        if damaged:
            return damaged
        if card is None:
            return translate(
                "Flow",
                "this compass has no card yet: λ is stored on the card, so start with a full compensation",
            )
        return ""

    # --- entering readings ---------------------------------------------------------------

    def predicted(self, compass_deg: float) -> tuple[float, float | None]:
        """The card's deviation there, and the reading it predicts aboard (if the shore is known)."""
        assert self.card is not None
        deviation, ratio = expected_deviation_and_ratio(
            self.card.coefficients, self.card.lam or 0.0, compass_deg
        )
        shore = self.shore_readings()
        reading = None
        if shore is not None and self.card.lam is not None:
            reading = ratio * shore.mean
        return deviation, reading

    def check_ship_entry(self) -> EntryCheck:
        """The ship's reading being typed, read (kept until the entry or the shore readings change)."""
        entry = self.entry("ship")
        shore = self.shore_readings()
        key = (self.entry_key(entry), shore.values if shore else None)
        return self.derived("check_ship_entry", key, lambda: self._check_ship_entry(entry))

    def _check_ship_entry(self, entry: ObservationEntry) -> EntryCheck:
        heading = read_entry(entry, need_deviation=False) if entry.text("compass") else None
        predicted_deviation = predicted_reading = None
        if heading is not None and heading.ok and heading.compass_deg is not None:
            predicted_deviation, predicted_reading = self.predicted(heading.compass_deg)
        check = read_entry(
            entry,
            need_deviation=False,
            need_readings=True,
            predicted_deg=predicted_deviation,
            now_utc=self.utc_now,
        )
        if check.ok and check.readings is not None and predicted_reading is not None:
            miss = check.readings.mean / predicted_reading - 1.0
            if abs(miss) > _FORCE_MISS_REL:
                note = format_text(
                    translate(
                        "Flow",
                        "check this reading: {reading:.1f} is {percent:.0f} % from the "
                        "{expected:.1f} the card expects",
                    ),
                    reading=check.readings.mean,
                    percent=100 * abs(miss),
                    expected=predicted_reading,
                )
                check = replace(
                    check, warning=f"{check.warning}; {note}" if check.warning else note
                )
        return check

    def add_ship(self) -> None:
        check = self.check_ship_entry()
        if not check.ok:
            raise InputError("ship", check.problem)
        self.record("ship", check, self.entry("ship"))
        self.clear_entry("ship")

    def ship_observations(self) -> list[Observation]:
        return self.phase_observations("ship", need_force=True)

    def headings_done(self) -> int:
        return len({round(o.compass_deg, 3) for o in self.ship_observations()})

    # --- pages --------------------------------------------------------------------------------

    def problem(self, page: str | None = None) -> str:
        page = page or self.page
        if page == "start":
            return self.observer_problem()
        if page == "shore":
            if self.field("shore_entry").strip():
                return self.check_shore_entry().problem
            return (
                ""
                if self.shore_readings()
                else translate(
                    "Flow",
                    "Shore readings: read the deflector ashore, away from iron, and enter it",
                )
            )
        if page == "ship":
            entry = self.entry("ship")
            if entry.text("compass") or entry.text("readings"):
                check = self.check_ship_entry()
                if not check.ok:
                    return check.problem
            typed = 1 if entry.text("compass") and entry.text("readings") else 0
            missing = SHIP_HEADINGS_NEEDED - self.headings_done() - typed
            if missing > 0:
                return translate(
                    "Flow",
                    "Readings aboard on %n more heading(s) are needed (eight in all, spread round "
                    "the compass)",
                    None,
                    missing,
                )
            return ""
        if page == "result":
            try:
                self.result()
            except CompassError as error:
                return error_text(error)
        if page == "finish":
            return self.conditions_problem()
        return ""

    def commit(self, page: str) -> None:
        if page == "shore" and self.field("shore_entry").strip():
            self.add_shore()
        if page == "ship" and self.entry("ship").text("compass"):
            self.add_ship()

    def result(self) -> LambdaFit:
        """λ from what was measured.

        With deviations observed on five or more headings, the joint fit of
        those deviations and forces gives λ (and the curve) from the readings
        alone; a stale card cannot spoil it. Otherwise the card predicts the
        deviation where it was not observed.
        """
        assert self.card is not None
        shore = self.shore_readings()
        if shore is None:
            raise InputError("shore", QT_TRANSLATE_NOOP("InputError", "no shore reading"))
        observations = tuple(self.ship_observations())
        key = (observations, shore, self.card.coefficients)
        return self.derived("result", key, lambda: self._fit(list(observations), shore))

    def _fit(self, observations: list[Observation], shore: Readings) -> LambdaFit:
        assert self.card is not None
        observed = [o for o in observations if o.deviation_deg is not None]
        if len({round(o.compass_deg, 3) for o in observed}) < JOINT_FIT_HEADINGS:
            return fit_lambda(observations, list(shore.values), self.card.coefficients)
        fit = fit_lambda(observed, list(shore.values))
        notes = list(fit.warnings)
        left_out = len(observations) - len(observed)
        if left_out:
            notes.append(
                translate(
                    "Flow",
                    "%n reading(s) without a deviation were left out: λ comes from the "
                    "{observed} with their deviations",
                    None,
                    left_out,
                ).format(observed=len(observed))
            )
        miss, where = largest_difference(fit.coefficients, self.card.coefficients)
        if abs(miss) > _CARD_MISS_DEG:
            notes.append(
                format_text(
                    translate(
                        "Flow",
                        "the deviations observed depart from the card by up to {miss:.1f}° near "
                        "{heading:03.0f}°: the card may be out of date (λ does not depend on it; a "
                        "single-heading update or a swing will show it)",
                    ),
                    miss=abs(miss),
                    heading=where,
                )
            )
        return replace(fit, warnings=tuple(notes))

    def new_card(self) -> Card:
        assert self.card is not None
        fit = self.result()
        std = format_text(" ± {std:.4f}", std=fit.lambda_std) if fit.lambda_std is not None else ""
        number = len(self.log.cards(self.compass.id))
        # the card's note, in the language of the day it is written (free text, kept as written)
        note = format_text(
            translate(
                "Flow",
                "λ determined with the deflector on {headings} headings: {lam:.4f}{std} "
                "(by the simplified formula {simplified:.4f}); coefficients of card {number} of "
                "{issued}.",
            ),
            headings=self.headings_done(),
            lam=fit.lam,
            std=std,
            simplified=fit.lambda_mean,
            number=number,
            issued=self.card.issued.isoformat(),
        )
        if not fit.adequate:
            note += translate(
                "Flow", " λ is not known to 0.8 %: not good enough for single-heading updates."
            )
        extra = self.field("notes").strip()
        return replace(
            self.card,
            id=None,
            issued=self.today,
            kind="lambda",
            lam=fit.lam,
            observer=self.field("observer").strip(),
            place=self.field("place").strip(),
            notes=f"{note} {extra}".strip(),
            previous_id=self.card.id,
            survey_id=self.survey.id,
            update=None,
            conditions=self.conditions(),  # this survey's, not the card's it was made from
            # the limit in force now, not the old card's: printed on this card for good
            residual_tolerance_deg=self.log.setting(RESIDUAL_TOLERANCE_DEG),
            seal=(),  # a new card: the log seals it with its own tables
        )

    def used_observations(self) -> list[LogObservation]:
        """The readings aboard (those with a deviation observed name its source)."""
        return self.observations("ship")

    def spread(self) -> float | None:
        """The spread of the shore readings (sample standard deviation)."""
        shore = self.shore_readings()
        return shore.spread if shore else None

    def ratios(self) -> np.ndarray:
        shore = self.shore_readings()
        if shore is None:
            return np.array([])
        return np.array([o.force for o in self.ship_observations()]) / shore.mean

    def ratio_curve(self, fit: LambdaFit, headings_deg: np.ndarray) -> np.ndarray:
        """The deflector ratio the fit expects on the headings, to draw beside :meth:`ratios`."""
        return expected_ratio_curve(fit.coefficients, fit.lam, headings_deg)
