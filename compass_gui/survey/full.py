"""Full compensation on eight headings, as a flow: preparation, Airy's sequence, the residual swing, the card.

Airy's sequence: on magnetic N the athwartship magnets remove the deviation
(C), on S half of what remains; on E the fore-and-aft magnets remove it (B),
on W half; on NE the spheres remove it (D), on SE half. After each step the
corrector positions are recorded and the deviation to expect on the next
heading is predicted from the running estimate of the coefficients. Then the
residual swing on at least eight headings (any headings), optionally with
deflector readings, is fitted exactly; λ and M, N, U, V follow when the
deflector was read.
"""

from __future__ import annotations

import datetime as dt
import json
from dataclasses import dataclass, field, replace
from typing import Any

from compass_gui.core.angles import angle_difference, wrap360
from compass_gui.core.coefficients import COEFFICIENT_NAMES, harmonic_deviation
from compass_gui.core.correctors import (
    Advice,
    advice,
    airy_correction,
    estimate_after_observation,
)
from compass_gui.core.errors import CompassError, InputError, error_text
from compass_gui.core.i18n import QT_TRANSLATE_NOOP, format_text, translate
from compass_gui.core.model import DeviationModel
from compass_gui.core.procedures import AIRY_SEQUENCE, CHECKLIST, AiryStep, checklist_text
from compass_gui.core.records import Card, Correctors, LogObservation, MagnetSet
from compass_gui.core.settings import RESIDUAL_TOLERANCE_DEG
from compass_gui.core.swing import Observation, Residual, SwingFit, fit_swing
from compass_gui.store.log import CompassLog
from compass_gui.survey.entries import EntryCheck, ObservationEntry, read_entry
from compass_gui.survey.flow import Page, SurveyFlow

__all__ = [
    "AIRY_SEQUENCE",
    "CHECKLIST",
    "RESIDUAL_HEADINGS_NEEDED",
    "AiryInstruction",
    "AiryRecord",
    "AiryStep",
    "FullCompensationFlow",
]

RESIDUAL_HEADINGS_NEEDED = 8
_OFF_STEP_WARNED_DEG = 3.0  # a step observed this far off its magnetic heading is flagged…
_OFF_STEP_REFUSED_DEG = 15.0  # …and this far off, refused

_CORRECTOR_KEY = {"B": "b_magnets", "C": "c_magnets", "D": "spheres"}


@dataclass(frozen=True)
class AiryRecord:
    """One step of Airy's sequence as kept in the survey's state (``state["airy"]``).

    :meth:`from_state` and :meth:`as_state` are the one place where it meets
    the JSON state (whose keys ``state_check`` validates on import).
    """

    step: int  # index in AIRY_SEQUENCE
    compass: float
    deviation: float
    confirmed: bool = False
    observation: int | None = None  # the observation's id in the log
    adjusted: bool = True  # False: the corrector could not be moved
    positions: dict[str, Any] = field(default_factory=dict)

    @classmethod
    def from_state(cls, data: dict[str, Any]) -> AiryRecord:
        return cls(
            step=int(data["step"]),
            compass=float(data["compass"]),
            deviation=float(data["deviation"]),
            confirmed=bool(data.get("confirmed", False)),
            observation=data.get("observation"),
            adjusted=bool(data.get("adjusted", True)),
            positions=dict(data.get("positions") or {}),
        )

    def as_state(self) -> dict[str, Any]:
        data: dict[str, Any] = {
            "step": self.step,
            "observation": self.observation,
            "compass": self.compass,
            "deviation": self.deviation,
            "confirmed": self.confirmed,
        }
        if self.confirmed:
            data.update(adjusted=self.adjusted, positions=dict(self.positions))
        return data


@dataclass(frozen=True)
class AiryInstruction:
    """What to do after observing on a step of the sequence (and, in the history, what was done)."""

    step: AiryStep
    observed_deg: float
    compass_deg: float
    advice: Advice
    target_compass_deg: float  # what the compass should read when the corrector is set
    record: AiryRecord  # the step as kept in the state

    @property
    def remove_deg(self) -> float:
        return self.step.fraction * self.observed_deg


class FullCompensationFlow(SurveyFlow):
    KIND = "full"
    WAY = tuple(
        Page(name)
        for name in ("start", "checklist", "airy", "shore", "swing", "fit", "correctors", "finish")
    )

    @classmethod
    def requirements(cls, log: CompassLog, compass_id: int) -> str:
        return ""

    # --- the running estimate (approximate coefficients, degrees) -----------------------------

    def estimates(self) -> dict[str, float]:
        """Approximate A…E after the Airy steps so far (from the previous card, else zero)."""
        if "estimates" in self.state:
            return {k: float(v) for k, v in self.state["estimates"].items()}
        if self.card is not None:
            coefficients = self.card.coefficients
            harmonics = self.derived(
                "card_harmonics", coefficients, lambda: DeviationModel(coefficients).harmonics()
            )
            return harmonics.as_dict()
        return dict.fromkeys(COEFFICIENT_NAMES, 0.0)

    def predicted(self, compass_deg: float) -> float:
        """The deviation expected on a compass heading from the running estimate."""
        return harmonic_deviation(self.estimates(), compass_deg)

    # --- Airy's sequence --------------------------------------------------------------------------

    @property
    def airy_done(self) -> list[AiryRecord]:
        """The steps observed so far, the last one perhaps not yet confirmed."""
        return [AiryRecord.from_state(r) for r in self.state.get("airy", [])]

    def _keep_airy(self, records: list[AiryRecord]) -> None:
        self.state["airy"] = [r.as_state() for r in records]

    def airy_step(self) -> AiryStep | None:
        """The step to do now (None when the sequence is complete or skipped)."""
        if self.state.get("airy_skipped"):
            return None
        done = self.airy_done
        if done and not done[-1].confirmed:
            return AIRY_SEQUENCE[len(done) - 1]
        return AIRY_SEQUENCE[len(done)] if len(done) < len(AIRY_SEQUENCE) else None

    def pending_instruction(self) -> AiryInstruction | None:
        """The correction asked for on the current step, once its deviation was observed."""
        done = self.airy_done
        if not done or done[-1].confirmed:
            return None
        return self._instruction(done[-1])

    def _instruction(self, record: AiryRecord) -> AiryInstruction:
        step = AIRY_SEQUENCE[record.step]
        correction = airy_correction(
            step.coefficient, step.fraction, step.magnetic_deg, record.compass, record.deviation
        )
        return AiryInstruction(
            step,
            record.deviation,
            record.compass,
            advice(step.coefficient, correction.change_deg),
            correction.target_compass_deg,
            record,
        )

    def check_airy_entry(self) -> EntryCheck:
        """The deviation being typed on the current step, read (kept until entry, step or estimate change)."""
        step = self.airy_step()
        entry = self.entry("airy")
        key = (self.entry_key(entry), step, tuple(sorted(self.estimates().items())))
        return self.derived("check_airy_entry", key, lambda: self._check_airy_entry(step, entry))

    def _check_airy_entry(self, step: AiryStep | None, entry: ObservationEntry) -> EntryCheck:
        predicted = self.predicted(step.magnetic_deg) if step else None
        check = read_entry(entry, predicted_deg=predicted, now_utc=self.utc_now)
        if (
            check.ok
            and step is not None
            and check.compass_deg is not None
            and check.deviation_deg is not None
        ):
            magnetic = wrap360(check.compass_deg + check.deviation_deg)
            miss = abs(angle_difference(magnetic, step.magnetic_deg))
            where = format_text(
                translate(
                    "Flow",
                    "these readings put the ship on magnetic {magnetic:05.1f}°, not {step:03.0f}°",
                ),
                magnetic=magnetic,
                step=step.magnetic_deg,
            )
            if miss > _OFF_STEP_REFUSED_DEG:
                # far off the step's heading the corrector would be set by the wrong amount
                problem = format_text(
                    translate(
                        "Flow",
                        "{field}: {where}; steady the ship on magnetic {step:03.0f}° ({name})",
                    ),
                    field=translate("InputField", "Compass heading"),
                    where=where,
                    step=step.magnetic_deg,
                    name=step.name,
                )
                return replace(check, problem=problem, field="Compass heading")
            if miss > _OFF_STEP_WARNED_DEG:
                check = replace(
                    check, warning=f"{check.warning}; {where}" if check.warning else where
                )
        return check

    def observe_airy(self) -> AiryInstruction:
        """Record the deviation observed on the current step; returns what to do with the corrector."""
        step = self.airy_step()
        if step is None or self.pending_instruction() is not None:
            raise InputError(
                "airy",
                QT_TRANSLATE_NOOP(
                    "InputError", "record the corrector's position for this step first"
                ),
            )
        check = self.check_airy_entry()
        if not check.ok:
            raise InputError("airy", check.problem)
        index = AIRY_SEQUENCE.index(step)
        observation = self.record(
            "airy",
            check,
            self.entry("airy"),
            step=index,
            coefficient=step.coefficient,
            fraction=step.fraction,
        )
        assert check.compass_deg is not None and check.deviation_deg is not None
        estimates = self.estimates()
        estimates[step.coefficient] = estimate_after_observation(
            estimates, step.coefficient, check.compass_deg, check.deviation_deg
        )
        record = AiryRecord(index, check.compass_deg, check.deviation_deg, False, observation.id)
        instruction = self._instruction(record)
        estimates[step.coefficient] += instruction.advice.change_deg
        self.state["estimates"] = estimates
        self._keep_airy([*self.airy_done, record])
        self.clear_entry("airy")
        return instruction

    def confirm_airy(self, positions: dict[str, Any], *, adjusted: bool = True) -> None:
        """The corrector was set as asked (or could not be); keep its position, go to the next step."""
        done = self.airy_done
        if not done or done[-1].confirmed:
            raise InputError(
                "airy", QT_TRANSLATE_NOOP("InputError", "observe the deviation on this step first")
            )
        record = done[-1]
        coefficient = AIRY_SEQUENCE[record.step].coefficient
        if not adjusted:
            # nothing moved: take the correction back out of the estimate
            estimates = self.estimates()
            estimates[coefficient] -= self._instruction(record).advice.change_deg
            self.state["estimates"] = estimates
        done[-1] = replace(record, confirmed=True, adjusted=adjusted, positions=dict(positions))
        self._keep_airy(done)
        key = _CORRECTOR_KEY[coefficient]
        self.state.setdefault("correctors", {})[key] = positions.get(key, positions)
        self.save()

    def typed_positions(self, key: str) -> dict[str, Any] | str:
        """The corrector's position being typed on the Airy step (``key``: b_magnets, c_magnets, spheres).

        Kept as it is typed (``fields["airy_<key>"]``, a text like every typed
        field) so that a wizard closed before "Corrector set" shows it again;
        until something is typed, the position recorded last.
        """
        typed = self.field(f"airy_{key}")
        if key == "spheres":
            return typed if f"airy_{key}" in self.state["fields"] else self.correctors().spheres
        if typed:
            try:
                return MagnetSet.from_dict(json.loads(typed)).as_dict()
            except (ValueError, TypeError, AttributeError):
                pass  # a hand-edited state: fall back on the recorded position
        return self.magnet_set(key).as_dict()

    def set_typed_positions(self, key: str, value: dict[str, Any] | str) -> None:
        """Keep the corrector's position as typed (one write, like any field)."""
        text = value if isinstance(value, str) else json.dumps(value, sort_keys=True)
        self.set_field(f"airy_{key}", text)

    def skip_airy(self) -> None:
        """The correctors are left as they are; go straight to the residual swing."""
        if self.pending_instruction() is not None:
            raise InputError(
                "airy", QT_TRANSLATE_NOOP("InputError", "finish the step under way first")
            )
        self.state["airy_skipped"] = True
        self.save()

    # --- shore and residual swing ------------------------------------------------------------------

    def check_swing_entry(self) -> EntryCheck:
        """The swing heading being typed, read (kept until the entry or the swing so far change)."""
        entry = self.entry("swing")
        key = (
            self.entry_key(entry),
            tuple(self.swing_observations()),
            tuple(sorted(self.estimates().items())),
        )
        return self.derived("check_swing_entry", key, lambda: self._check_swing_entry(entry))

    def _check_swing_entry(self, entry: ObservationEntry) -> EntryCheck:
        predicted = None
        if entry.text("compass"):
            heading = read_entry(entry, need_deviation=False)
            if heading.ok and heading.compass_deg is not None:
                predicted = self._swing_prediction(heading.compass_deg)
        return read_entry(entry, predicted_deg=predicted, now_utc=self.utc_now)

    def _swing_prediction(self, compass_deg: float) -> float:
        observations = tuple(self.swing_observations())
        if len({round(o.compass_deg, 3) for o in observations}) >= 6:
            try:
                fit = self.derived("swing_so_far", observations, lambda: fit_swing(observations))
                return float(fit.model.deviation_by_compass(compass_deg)[0])
            except CompassError:
                pass
        return self.predicted(compass_deg)

    def add_swing(self) -> EntryCheck:
        check = self.check_swing_entry()
        if not check.ok:
            raise InputError("swing", check.problem)
        self.record("residual", check, self.entry("swing"))
        self.clear_entry("swing")
        return check

    def swing_observations(self) -> list[Observation]:
        return self.phase_observations("residual", need_deviation=True)

    def headings_done(self) -> int:
        return len({round(o.compass_deg, 3) for o in self.swing_observations()})

    # --- pages ----------------------------------------------------------------------------------------

    def problem(self, page: str | None = None) -> str:
        page = page or self.page
        if page == "start":
            return self.observer_problem(QT_TRANSLATE_NOOP("InputField", "Adjuster"))
        if page == "checklist":
            ticked = self.state.get("checklist", {})
            missing = [checklist_text(key) for key, _ in CHECKLIST if not ticked.get(key)]
            if not missing:
                return ""
            return translate("Flow", "Before swinging: {item}").format(item=missing[0])
        if page == "airy":
            if self.pending_instruction() is not None:
                return translate(
                    "Flow",
                    "Set the corrector as asked, record its position, then press “Corrector set — "
                    "next step”",
                )
            step = self.airy_step()
            if step is None:
                return ""
            return format_text(
                translate(
                    "Flow",
                    "Airy's sequence: observe on magnetic {heading:03.0f}° ({name}) next, or skip "
                    "the rest",
                ),
                heading=step.magnetic_deg,
                name=step.name,
            )
        if page == "shore":
            return self.check_shore_entry().problem if self.field("shore_entry").strip() else ""
        if page == "swing":
            entry = self.entry("swing")
            typed = bool(entry.text("compass"))
            if typed:
                check = self.check_swing_entry()
                if not check.ok:
                    return check.problem
            short = RESIDUAL_HEADINGS_NEEDED - self.headings_done() - (1 if typed else 0)
            if short > 0:
                return translate(
                    "Flow",
                    "The residual swing needs deviations on %n more heading(s) (at least eight, any "
                    "headings)",
                    None,
                    short,
                )
            return ""
        if page == "fit":
            try:
                self.fit()
            except CompassError as error:
                return error_text(error)
        if page == "finish":
            return self.conditions_problem()
        return ""

    def commit(self, page: str) -> None:
        if page == "shore" and self.field("shore_entry").strip():
            self.add_shore()
        if page == "swing" and self.entry("swing").text("compass"):
            self.add_swing()
        if page == "fit":
            self._prefill_correctors()

    def tick(self, key: str, done: bool = True) -> None:
        self.state.setdefault("checklist", {})[key] = done
        self.save()

    # --- the fit and the card -----------------------------------------------------------------------

    @property
    def residual_tolerance_deg(self) -> float:
        """The residual deviation allowed on the card (a setting), for the fit and its plot."""
        return self.log.setting(RESIDUAL_TOLERANCE_DEG)

    def fit(self) -> SwingFit:
        """The exact fit of the residual swing, computed once for each swing, shore and tolerance."""
        observations = tuple(self.swing_observations())
        shore = self.shore_readings()
        with_force = shore is not None and any(o.force is not None for o in observations)
        shore_mean = shore.mean if with_force and shore else None
        tolerance = self.residual_tolerance_deg
        return self.derived(
            "fit",
            (observations, shore_mean, tolerance),
            lambda: fit_swing(list(observations), shore_mean, tolerance_deg=tolerance),
        )

    def _prefill_correctors(self) -> None:
        correctors = self.state.setdefault("correctors", {})
        if self.card is not None:
            previous = self.card.correctors.as_dict()
            for key, value in previous.items():
                correctors.setdefault(key, value)
        self.save()

    def correctors(self) -> Correctors:
        return Correctors.from_dict(self.state.get("correctors"))

    def set_correctors(self, correctors: Correctors) -> None:
        self.state["correctors"] = correctors.as_dict()
        self.save()

    def new_card(self) -> Card:
        fit = self.fit()
        steps = [r for r in self.airy_done if r.confirmed]
        # the card's note, in the language of the day it is written (free text, kept as written)
        headings = self.headings_done()
        note = (
            format_text(
                translate("Flow", "Residual swing on {headings} headings, σ {sigma:.2f}°"),
                headings=headings,
                sigma=fit.sigma_deg,
            )
            if fit.sigma_deg is not None
            else translate("Flow", "Residual swing on {headings} headings").format(
                headings=headings
            )
        )
        if steps:
            note += translate("Flow", "; Airy's sequence in %n steps", None, len(steps))
        if fit.suspects:
            note += translate("Flow", "; %n suspect reading(s)", None, len(fit.suspects))
        largest, _ = fit.model.max_deviation()
        if abs(largest) > self.residual_tolerance_deg:
            note += format_text(
                translate(
                    "Flow", "; residual deviation up to {largest:+.1f}°, beyond the tolerance"
                ),
                largest=largest,
            )
        lam = fit.lam
        if lam is None and self.card is not None and self.card.lam is not None:
            lam = self.card.lam
            note += format_text(
                translate(
                    "Flow",
                    "; λ {lam:.4f} carried over from the card of {issued} (no deflector readings)",
                ),
                lam=lam,
                issued=self.card.issued.isoformat(),
            )
        elif lam is None:
            note += translate(
                "Flow",
                "; no λ (the deflector was not read): single-heading updates need it, determine "
                "it with the deflector",
            )
        extra = self.field("notes").strip()
        return Card(
            compass_id=self.compass.id,
            issued=self.today,
            kind="full",
            coefficients=fit.coefficients,
            lam=lam,
            correctors=self.correctors(),
            observer=self.field("observer").strip(),
            place=self.field("place").strip(),
            valid_until=self.today + dt.timedelta(days=self.validity_days),
            notes=f"{note}. {extra}".strip(),
            previous_id=self.card.id if self.card else None,
            survey_id=self.survey.id,
            conditions=self.conditions(),
            # the limit in force now, printed on the card for good (a later setting changes nothing)
            residual_tolerance_deg=self.residual_tolerance_deg,
        )

    def used_observations(self) -> list[LogObservation]:
        """The residual swing: the card's coefficients are fitted to it."""
        return self.observations("residual")

    def residual_table(self) -> list[Residual]:
        """Each observation against the fitted curve, for the results page."""
        return list(self.fit().residuals)

    def magnet_set(self, key: str) -> MagnetSet:
        return self.correctors().b_magnets if key == "b_magnets" else self.correctors().c_magnets

    def airy_history(self) -> list[AiryInstruction]:
        """Each step so far with what it asked (``instruction.record``: what was done)."""
        return [self._instruction(r) for r in self.airy_done]
