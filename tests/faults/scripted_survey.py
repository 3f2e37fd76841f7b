"""A user entering surveys for ever, so that a test can SIGKILL it at any moment (issue 8).

Run as ``python -m tests.faults.scripted_survey DATA_DIR SEED`` from the
project root. It opens the log as the application does
(:func:`open_workspace`, which seeds the demonstration vessel on a new log),
takes the demonstration compass and then, for ever: resumes the open survey
if there is one (as a user would after a crash, from the page it was on),
else starts the next of a single-heading update, a λ survey and a full
compensation, and drives it through the flow exactly as the wizards do —
texts typed keystroke by keystroke with ``set_field``/``set_entry``, Next as
``leave(page)``, observations through the flow methods the pages call, and
``finish()`` — with the readings of a simulated ship.

Everything typed for a survey is drawn from a generator keyed by (SEED,
survey id, what is typed), so a resumed survey types the same readings as
the process that was killed. Protocol on stdout, one flushed line each:

``READY``                       imports done, the log not yet opened
``OPEN <compass id>``           the workspace is open (the demonstration seeded if new)
``SURVEY <id> <kind> started|resumed <page>``
``ACK <phase> <compass|-> <deviation|-> <forces|->``
                                an observation of that survey is recorded (the flow
                                method has returned); values as typed, forces comma-separated
``FINISH <survey id>``          about to call ``finish()``
``CARD <card id> <survey id>``  ``finish()`` has returned
"""

from __future__ import annotations

import math
import sys
import zlib
from collections.abc import Callable
from typing import Any

import numpy as np

from compass_gui.core.procedures import CHECKLIST
from compass_gui.core.records import MagnetSet
from compass_gui.core.simulator import Ship
from compass_gui.store.log import CompassLog
from compass_gui.survey.demo import demo_ship
from compass_gui.survey.entries import ObservationEntry
from compass_gui.survey.flow import SurveyFlow
from compass_gui.survey.full import AiryInstruction, FullCompensationFlow
from compass_gui.survey.shielding_flow import LambdaFlow
from compass_gui.survey.update import UpdateFlow
from compass_gui.survey.workspace import open_workspace

__all__ = ["CYCLE", "FLOWS", "ScriptedUser", "main"]

FLOWS: dict[str, type[SurveyFlow]] = {
    "update": UpdateFlow,
    "lambda": LambdaFlow,
    "full": FullCompensationFlow,
}
CYCLE = ("update", "lambda", "full")
_CORRECTOR_KEY = {"B": "b_magnets", "C": "c_magnets", "D": "spheres"}

Typed = tuple[str, str, str]  # compass, deviation, readings as typed ("" if not)


def say(*words: object) -> None:
    """One protocol line, flushed at once: the test reads it while this process may die.

    Written with one call, so that a kill cannot cut a line in two (with
    PYTHONUNBUFFERED, ``print`` writes each word and space separately).
    """
    sys.stdout.write(" ".join(str(word) for word in words) + "\n")
    sys.stdout.flush()


def _heading_text(value: float) -> str:
    return f"{round(value, 1) % 360.0:05.1f}"


class ScriptedUser:
    """Drives the flows on one compass as a person at the keyboard would."""

    def __init__(self, log: CompassLog, compass_id: int, seed: int) -> None:
        self.log = log
        self.compass_id = compass_id
        self.seed = seed
        self.base = demo_ship()  # the demonstration card fits it

    # --- what is typed: the same for a survey whichever process types it ------------

    def rng(self, flow: SurveyFlow, key: str) -> np.random.Generator:
        return np.random.default_rng(
            [self.seed, int(flow.survey.id or 0), zlib.crc32(key.encode())]
        )

    def survey_ship(self, flow: SurveyFlow) -> Ship:
        """The ship as found for this survey: B and C moved since the card (more before a full one)."""
        limit = 6.0 if flow.KIND == "full" else 1.6
        r = self.rng(flow, "ship")
        scale = self.base.lam * self.base.H
        return self.base.with_correctors(
            dP=math.radians(r.uniform(-limit, limit)) * scale,
            dQ=math.radians(r.uniform(-limit, limit)) * scale,
        )

    def readings_text(self, values: np.ndarray | list[float]) -> str:
        return " ".join(f"{v:.2f}" for v in values)

    def shore_texts(self, flow: SurveyFlow, count: int) -> list[str]:
        r = self.rng(flow, "shore")
        shore = self.base.shore_force()
        return [
            self.readings_text(shore * (1 + 0.002 * r.standard_normal(int(r.integers(1, 3)))))
            for _ in range(count)
        ]

    def observe(
        self,
        flow: SurveyFlow,
        ship: Ship,
        key: str,
        *,
        compass_deg: float | None = None,
        magnetic_deg: float | None = None,
        readings: bool = True,
        deviation: bool = True,
    ) -> dict[str, str]:
        """The texts of one observation on a heading, with a little noise."""
        r = self.rng(flow, key)
        if compass_deg is not None:
            seen = ship.readings_by_compass(np.array([compass_deg]))
        else:
            seen = ship.readings_by_magnetic(np.array([magnetic_deg]))
        texts = {"compass": _heading_text(float(seen.compass_deg[0]))}
        if deviation:
            texts["deviation"] = f"{seen.deviation_deg[0] + r.normal(0.0, 0.1):+.2f}"
        if readings:
            forces = seen.force[0] * (1 + 0.002 * r.standard_normal(int(r.integers(1, 4))))
            texts["readings"] = self.readings_text(forces)
        return texts

    # --- the keyboard -----------------------------------------------------------------

    @staticmethod
    def _keystrokes(current: str, target: str) -> list[str]:
        """The texts a line edit holds while ``target`` is typed over ``current``."""
        start = len(current) if target.startswith(current) else 0  # else: select all, type over
        return [target[:i] for i in range(start + 1, len(target) + 1)]

    def type_field(self, flow: SurveyFlow, name: str, text: str) -> None:
        for shown in self._keystrokes(flow.field(name), text):
            flow.set_field(name, shown)

    def type_entry(self, flow: SurveyFlow, prefix: str, fields: dict[str, str]) -> None:
        entry = flow.entry(prefix)
        texts = {k: v for k, v in entry.texts.items() if k in fields}
        if texts != entry.texts or entry.source != "direct":
            flow.set_entry(prefix, ObservationEntry("direct", dict(texts)))
        for name, target in fields.items():
            for shown in self._keystrokes(texts.get(name, ""), target):
                texts[name] = shown
                flow.set_entry(prefix, ObservationEntry("direct", dict(texts)))

    @staticmethod
    def typed_entry(flow: SurveyFlow, prefix: str) -> Typed:
        entry = flow.entry(prefix)
        return entry.text("compass"), entry.text("deviation"), entry.text("readings")

    def recording(self, flow: SurveyFlow, phase: str, typed: Typed, call: Callable[[], Any]) -> Any:
        """Call a flow method that may record; ACK what it recorded once it has returned."""
        before = {o.id for o in self.log.observations(flow.survey.id, include_withdrawn=True)}  # type: ignore[arg-type]
        result = call()
        after = self.log.observations(flow.survey.id, include_withdrawn=True)  # type: ignore[arg-type]
        compass, deviation, readings = typed
        forces = ",".join(readings.split()) if readings else "-"
        for _ in [o for o in after if o.id not in before]:
            say("ACK", phase, compass or "-", deviation or "-", forces)
        return result

    # --- surveys --------------------------------------------------------------------------

    def next_flow(self) -> SurveyFlow:
        """Resume the open survey if there is one, else start the next kind in the cycle."""
        open_ = [
            survey
            for cls in FLOWS.values()
            if (survey := cls.resumable(self.log, self.compass_id)) is not None
        ]
        if open_:
            survey = max(open_, key=lambda s: s.id or 0)
            flow = FLOWS[survey.kind].resume(self.log, survey.id)  # type: ignore[arg-type]
            say("SURVEY", survey.id, survey.kind, "resumed", flow.page)
            return flow
        surveys = self.log.surveys(self.compass_id)
        last = max(surveys, key=lambda s: s.id or 0).kind if surveys else CYCLE[-1]
        kind = CYCLE[(CYCLE.index(last) + 1) % len(CYCLE)]
        flow = FLOWS[kind].start(self.log, self.compass_id)
        say("SURVEY", flow.survey.id, kind, "started", flow.page)
        return flow

    def run_survey(self) -> None:
        flow = self.next_flow()
        pages: dict[str, Callable[[Any], None]] = getattr(self, f"_{flow.KIND}_pages")()
        while flow.page != "finish":
            page = flow.page
            pages[page](flow)
            if flow.page == page:
                raise RuntimeError(f"the {flow.KIND} survey {flow.survey.id} is stuck on {page}")
        say("FINISH", flow.survey.id)
        card = flow.finish()
        say("CARD", card.id, flow.survey.id)

    def leave(
        self, flow: SurveyFlow, page: str, phase: str = "", typed: Typed = ("", "", "")
    ) -> None:
        if phase:
            self.recording(flow, phase, typed, lambda: flow.leave(page))
        else:
            flow.leave(page)

    def start_page(self, flow: SurveyFlow, observer: str, place: str) -> None:
        self.type_field(flow, "observer", observer)
        self.type_field(flow, "place", place)
        flow.leave("start")

    def shore_page(self, flow: SurveyFlow) -> None:
        """Shore readings added one by one; Next records one still typed."""
        texts = self.shore_texts(flow, int(self.rng(flow, "shore count").integers(1, 4)))
        for text in texts[len(flow.observations("shore")) :]:
            self.type_field(flow, "shore_entry", text)
            self.recording(flow, "shore", ("", "", text), flow.add_shore)  # type: ignore[attr-defined]
        self.leave(flow, "shore", "shore", ("", "", flow.field("shore_entry").strip()))

    def headings_page(
        self,
        flow: SurveyFlow,
        page: str,
        prefix: str,
        phase: str,
        planned: list[tuple[float, dict[str, str]]],
        add: Callable[[], Any],
    ) -> None:
        """Headings entered one by one; the last one typed and left to Next on some surveys."""
        done = {
            round(o.compass_deg, 1) for o in flow.observations(phase) if o.compass_deg is not None
        }
        todo = [texts for heading, texts in planned if round(heading, 1) not in done]
        next_records_last = bool(self.rng(flow, f"{page} next").integers(2))
        for k, texts in enumerate(todo):
            self.type_entry(flow, prefix, texts)
            if k == len(todo) - 1 and next_records_last:
                break
            self.recording(flow, phase, self.typed_entry(flow, prefix), add)
        self.leave(flow, page, phase, self.typed_entry(flow, prefix))

    # --- the single-heading update -------------------------------------------------------

    def _update_pages(self) -> dict[str, Callable[[Any], None]]:
        def shore(flow: UpdateFlow) -> None:
            text = self.shore_texts(flow, 1)[0]
            self.type_field(flow, "shore_readings", text)
            self.leave(flow, "shore", "shore", ("", "", text))

        def observation(flow: UpdateFlow) -> None:
            heading = float(np.round(self.rng(flow, "heading").uniform(0.0, 360.0), 1))
            texts = self.observe(flow, self.survey_ship(flow), "update", compass_deg=heading)
            self.type_entry(flow, "update", texts)
            self.leave(flow, "observation", "update", self.typed_entry(flow, "update"))

        def adjust(flow: UpdateFlow) -> None:
            flow.set_field("adjusted", "yes" if self.rng(flow, "adjusted").integers(2) else "no")
            flow.leave("adjust")

        def check(flow: UpdateFlow) -> None:
            r = self.rng(flow, "check")
            if r.integers(3):
                ship = self.base if flow.adjusted() else self.survey_ship(flow)
                heading = float(np.round(r.uniform(0.0, 360.0), 1))
                texts = self.observe(flow, ship, "check", compass_deg=heading, readings=False)
                self.type_entry(flow, "check", texts)
            self.leave(flow, "check", "check", self.typed_entry(flow, "check"))

        return {
            "start": lambda f: self.start_page(f, "Second officer", "Leading line, port approach"),
            "shore": shore,
            "observation": observation,
            "result": lambda f: f.leave("result"),
            "adjust": adjust,
            "check": check,
        }

    # --- λ from the deflector -------------------------------------------------------------

    def _lambda_pages(self) -> dict[str, Callable[[Any], None]]:
        def ship(flow: LambdaFlow) -> None:
            r = self.rng(flow, "headings")
            vessel = self.survey_ship(flow)
            planned = []
            for k in range(8):
                heading = float(np.round(45.0 * k + r.uniform(-10.0, 10.0), 1)) % 360.0
                texts = self.observe(
                    flow, vessel, f"ship {k}", compass_deg=heading, deviation=bool(k % 2)
                )
                planned.append((heading, texts))
            self.headings_page(flow, "ship", "ship", "ship", planned, flow.add_ship)

        return {
            "start": lambda f: self.start_page(f, "Chief officer", "Anchorage"),
            "shore": self.shore_page,
            "ship": ship,
            "result": lambda f: f.leave("result"),
        }

    # --- full compensation ------------------------------------------------------------------

    def adjusted_ship(self, flow: FullCompensationFlow) -> Ship:
        """The ship with the correctors as Airy's steps confirmed so far left them (replayed)."""
        ship = self.survey_ship(flow)
        for instruction in flow.airy_history():
            if instruction.record.confirmed and instruction.record.adjusted:
                ship = self.turn(ship, instruction)
        return ship

    @staticmethod
    def turn(ship: Ship, instruction: AiryInstruction) -> Ship:
        """The adjuster's hand: the corrector moved until the compass reads what the flow asked."""
        step = instruction.step
        wanted = (step.magnetic_deg - instruction.target_compass_deg + 180.0) % 360.0 - 180.0
        return ship.turn_corrector_until(step.coefficient, step.magnetic_deg, wanted)

    def _full_pages(self) -> dict[str, Callable[[Any], None]]:
        def checklist(flow: FullCompensationFlow) -> None:
            for key, _ in CHECKLIST:
                if not flow.state.get("checklist", {}).get(key):
                    flow.tick(key)
            flow.leave("checklist")

        def airy(flow: FullCompensationFlow) -> None:
            ship = self.adjusted_ship(flow)
            while (step := flow.airy_step()) is not None:
                if flow.pending_instruction() is None:
                    index = len(flow.airy_done)
                    texts = self.observe(
                        flow, ship, f"airy {index}", magnetic_deg=step.magnetic_deg, readings=False
                    )
                    self.type_entry(flow, "airy", texts)
                    self.recording(flow, "airy", self.typed_entry(flow, "airy"), flow.observe_airy)
                instruction = flow.pending_instruction()
                assert instruction is not None
                ship = self.turn(ship, instruction)
                key = _CORRECTOR_KEY[step.coefficient]
                position: Any = (
                    "2 × 12 cm, 30 cm"
                    if key == "spheres"
                    else MagnetSet(2, "10 cm", "tray 3", instruction.advice.strengthen).as_dict()
                )
                flow.confirm_airy({key: position})
            flow.leave("airy")

        def swing(flow: FullCompensationFlow) -> None:
            r = self.rng(flow, "headings")
            ship = self.adjusted_ship(flow)
            count = int(r.integers(8, 13))
            headings = [45.0 * k + r.uniform(-8.0, 8.0) for k in range(8)]
            headings += list(r.uniform(0.0, 360.0, count - 8))
            planned = []
            for k, value in enumerate(headings):
                heading = float(np.round(value, 1)) % 360.0
                planned.append(
                    (heading, self.observe(flow, ship, f"swing {k}", compass_deg=heading))
                )
            self.headings_page(flow, "swing", "swing", "residual", planned, flow.add_swing)

        return {
            "start": lambda f: self.start_page(f, "A. Adjuster", "Swinging ground"),
            "checklist": checklist,
            "airy": airy,
            "shore": self.shore_page,
            "swing": swing,
            "fit": lambda f: f.leave("fit"),
            "correctors": lambda f: f.leave("correctors"),
        }


def demo_compass(log: CompassLog) -> int:
    """The demonstration vessel's compass (the log has it once, or the check fails)."""
    vessel = next(v for v in log.vessels() if v.demo)
    return log.compasses(vessel.id)[0].id  # type: ignore[arg-type,return-value]


def main(argv: list[str]) -> None:
    folder, seed = argv[0], int(argv[1])
    say("READY")
    log = open_workspace(folder).log
    compass_id = demo_compass(log)
    say("OPEN", compass_id)
    user = ScriptedUser(log, compass_id, seed)
    while True:
        user.run_survey()


if __name__ == "__main__":
    main(sys.argv[1:])
