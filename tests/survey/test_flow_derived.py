"""A flow knows what it has computed: one computation per change of input, one statement per keystroke.

The single-heading update is driven as the wizard (and the SIGKILL driver)
drives it — typed keystroke by keystroke, every page left with Next, finished
— with the core's update counted where the flow calls it and the statements
written to the log counted on its connection.
"""

from __future__ import annotations

import datetime as dt
import math
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import compass_gui.survey.update as update_module
from compass_gui.core import Ship
from compass_gui.core.records import Card, Compass, Vessel
from compass_gui.store import CompassLog
from compass_gui.survey.entries import ObservationEntry
from compass_gui.survey.full import AiryRecord, FullCompensationFlow
from compass_gui.survey.state_check import checked_state
from compass_gui.survey.update import UpdateFlow
from compass_gui.survey.workspace import open_workspace
from tests.faults.scripted_survey import ScriptedUser, demo_compass
from tests.survey.test_update_flow import drive_to_readings_that_fit_no_compass

NOW = dt.datetime(2026, 12, 13, 6, 30)
SHIP = Ship.example("compensated")


class Counter:
    """Calls of the core's single-heading update, made where the flow makes them."""

    def __init__(self, monkeypatch: pytest.MonkeyPatch) -> None:
        self.calls = 0
        original = update_module.single_heading_update

        def counting(*args: Any, **kwargs: Any) -> Any:
            self.calls += 1
            return original(*args, **kwargs)

        monkeypatch.setattr(update_module, "single_heading_update", counting)


class Writes:
    """The UPDATE and INSERT statements run on the log's connection."""

    def __init__(self, log: CompassLog) -> None:
        self.statements: list[str] = []
        log._db.set_trace_callback(self._seen)

    def _seen(self, statement: str) -> None:
        if statement.lstrip().upper().startswith(("UPDATE", "INSERT")):
            self.statements.append(statement)

    def during(self, call: Callable[[], object]) -> int:
        before = len(self.statements)
        call()
        return len(self.statements) - before


@pytest.fixture
def computations(monkeypatch: pytest.MonkeyPatch) -> Counter:
    return Counter(monkeypatch)


@pytest.fixture
def log(tmp_path: Path) -> Iterator[CompassLog]:
    opened = open_workspace(tmp_path).log  # with the demonstration vessel, as the driver expects
    yield opened
    opened._db.set_trace_callback(None)
    opened.close()


def _keystrokes_counted(flow: UpdateFlow, writes: Writes) -> list[int]:
    """Make every set_field/set_entry of the flow a counted keystroke; returns the counts."""
    counts: list[int] = []
    for name in ("set_field", "set_entry"):
        method = getattr(flow, name)

        def keystroke(*args: Any, _method: Callable[..., None] = method) -> None:
            counts.append(writes.during(lambda: _method(*args)))

        setattr(flow, name, keystroke)
    return counts


@pytest.mark.parametrize("seed", [0, 1, 2, 3])
def test_a_scripted_update_computes_once_and_writes_once_per_keystroke(
    log: CompassLog, computations: Counter, seed: int
) -> None:
    compass_id = demo_compass(log)
    user = ScriptedUser(log, compass_id, seed)
    pages = user._update_pages()
    flow = UpdateFlow.start(log, compass_id)
    writes = Writes(log)
    keystrokes = _keystrokes_counted(flow, writes)
    visited = []
    while flow.page != "finish":
        visited.append(flow.page)
        pages[flow.page](flow)
    flow.finish()
    # the inputs of the update change once (the observation recorded): one computation
    # (before: 11-12 in this run, 37 in the wizard)
    assert computations.calls == 1, visited
    assert len(keystrokes) > 40
    assert set(keystrokes) == {1}  # before: 2 (state, then place and observer)


def _compass_with_card(log: CompassLog) -> int:
    vessel = log.add_vessel(Vessel("Test ship"))
    compass = log.add_compass(Compass(vessel.id, serial="T-1"))
    log.add_card(Card(compass.id, dt.date(2025, 12, 1), "full", SHIP.coefficients(), SHIP.lam))
    return compass.id  # type: ignore[return-value]


def _entry(ship: Ship, heading: float) -> ObservationEntry:
    reading = ship.readings_by_compass(np.array([heading]))
    return ObservationEntry(
        "direct",
        {
            "compass": f"{heading}",
            "deviation": f"{reading.deviation_deg[0]:.8f}",
            "readings": f"{reading.force[0]:.8f}",
        },
    )


def _to_result(flow: UpdateFlow, ship: Ship, heading: float) -> None:
    flow.set_field("observer", "Me")
    flow.leave("start")
    flow.set_field("shore_readings", f"{ship.shore_force():.6f}")
    flow.leave("shore")
    flow.set_entry("update", _entry(ship, heading))
    flow.leave("observation")


def test_a_change_of_any_input_recomputes_and_nothing_else_does(
    log: CompassLog, computations: Counter
) -> None:
    storm = SHIP.with_correctors(dP=math.radians(2.0) * SHIP.lam * SHIP.H)
    flow = UpdateFlow.start(log, _compass_with_card(log), now=NOW)
    _to_result(flow, storm, 63.0)
    first = flow.result()
    for _ in range(5):
        flow.problem("result"), flow.summary_numbers(), flow.advice(), flow.next_page("result")
    flow.set_field("notes", "calm")  # feeds nothing of the result
    assert flow.result() is first and computations.calls == 1
    # an instrument error typed anew: a new result with the new error
    flow.set_field("m_deviation", "1.0")
    assert flow.result().m_B_deg > first.m_B_deg and computations.calls == 2
    flow.set_field("m_deviation", "0.5")  # back as it was: the same numbers again
    assert flow.result().m_B_deg == pytest.approx(first.m_B_deg) and computations.calls == 3
    # Back to the observation, another heading: the new observation gives the new result
    flow.go_to("observation")
    flow.set_entry("update", _entry(storm, 200.0))
    flow.leave("observation")
    assert flow.update_observation().compass_deg == 200.0
    assert flow.result().delta_B_deg == pytest.approx(first.delta_B_deg, abs=1e-6)
    assert computations.calls == 4
    # the tolerance in the settings feeds it too
    from compass_gui.core.settings import UPDATE_TOLERANCE_DEG

    log.set_setting(UPDATE_TOLERANCE_DEG, 5.0)
    assert flow.result().within_tolerance and computations.calls == 5
    assert flow.next_page("result") == "check"


def test_a_result_that_cannot_be_computed_is_remembered_as_such(
    log: CompassLog, computations: Counter
) -> None:
    flow = UpdateFlow.start(log, _compass_with_card(log), now=NOW)
    drive_to_readings_that_fit_no_compass(flow)
    for _ in range(3):
        assert "more than any settled compass" in flow.problem("result")
    assert computations.calls == 1


def test_the_way_of_an_update_gives_next_and_back(log: CompassLog) -> None:
    within = SHIP.with_correctors(dP=math.radians(0.2) * SHIP.lam * SHIP.H)
    flow = UpdateFlow.start(log, _compass_with_card(log), now=NOW)
    assert flow.previous_page("start") is None
    _to_result(flow, within, 300.0)
    assert [flow.next_page(p) for p in ("result", "check")] == ["check", "finish"]
    assert flow.previous_page("check") == "result" and flow.next_page("finish") == "finish"
    beyond = UpdateFlow.start(log, _compass_with_card(log), now=NOW)
    _to_result(beyond, SHIP.with_correctors(dP=math.radians(3.0) * SHIP.lam * SHIP.H), 63.0)
    assert beyond.next_page("result") == "adjust" and beyond.previous_page("check") == "adjust"


def test_airy_records_travel_as_values_and_keep_their_json_form(tmp_path: Path) -> None:
    log = CompassLog.open(tmp_path)
    vessel = log.add_vessel(Vessel("Airy"))
    compass = log.add_compass(Compass(vessel.id))
    flow = FullCompensationFlow.start(log, compass.id, now=NOW)  # type: ignore[arg-type]
    ship = Ship.example("new building")
    step = flow.airy_step()
    assert step is not None
    r = ship.readings_by_magnetic(np.array([step.magnetic_deg]))
    flow.set_entry(
        "airy",
        ObservationEntry(
            "direct",
            {"compass": f"{r.compass_deg[0]:.6f}", "deviation": f"{r.deviation_deg[0]:.6f}"},
        ),
    )
    instruction = flow.observe_airy()
    assert isinstance(instruction.record, AiryRecord) and not instruction.record.confirmed
    flow.confirm_airy({"c_magnets": {"count": 2}})
    (done,) = flow.airy_history()
    assert done.record.confirmed and done.record.adjusted and done.record.positions
    stored = log.survey(flow.survey.id).state  # type: ignore[arg-type]
    assert set(stored["airy"][0]) == {
        "step",
        "observation",
        "compass",
        "deviation",
        "confirmed",
        "adjusted",
        "positions",
    }
    kept, problem = checked_state("full", stored)
    assert problem == "" and AiryRecord.from_state(kept["airy"][0]).compass == done.record.compass
    log.close()
