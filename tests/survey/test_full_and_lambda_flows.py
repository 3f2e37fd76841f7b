"""Full compensation and λ as plain flows, on a simulated ship, without a window."""

from __future__ import annotations

import datetime as dt
import math

import numpy as np
import pytest

from compass_gui.core import CompassError, InputError, Ship
from compass_gui.core.coefficients import ExactCoefficients
from compass_gui.core.records import Card, Compass, MagnetSet, Vessel
from compass_gui.store import CompassLog
from compass_gui.survey.entries import ObservationEntry
from compass_gui.survey.full import AIRY_SEQUENCE, CHECKLIST, FullCompensationFlow
from compass_gui.survey.shielding_flow import LambdaFlow

NOW = dt.datetime(2026, 12, 13, 9, 0)
DEG = 180.0 / math.pi


def _compass(log: CompassLog) -> int:
    vessel = log.add_vessel(Vessel("New building"))
    return log.add_compass(Compass(vessel.id, serial="N-1")).id  # type: ignore[return-value]


def _uncompensated() -> Ship:
    return Ship.example("new building")


def run_airy(flow: FullCompensationFlow, ship: Ship) -> Ship:
    """Observe on each heading of the sequence and move the corrector as the flow says."""
    for step in AIRY_SEQUENCE:
        assert flow.airy_step() == step
        reading = ship.readings_by_magnetic(np.array([step.magnetic_deg]))
        flow.set_entry(
            "airy",
            ObservationEntry(
                "direct",
                {
                    "compass": f"{reading.compass_deg[0]:.6f}",
                    "deviation": f"{reading.deviation_deg[0]:.6f}",
                },
            ),
        )
        instruction = flow.observe_airy()
        assert instruction.remove_deg == pytest.approx(step.fraction * reading.deviation_deg[0])
        # the adjuster turns the corrector until the compass reads what the flow asked
        wanted = step.magnetic_deg - instruction.target_compass_deg
        ship = ship.turn_corrector_until(
            step.coefficient, step.magnetic_deg, (wanted + 180) % 360 - 180
        )
        key = {"B": "b_magnets", "C": "c_magnets", "D": "spheres"}[step.coefficient]
        flow.confirm_airy(
            {
                key: MagnetSet(2, "10 cm", "tray 3", instruction.advice.strengthen).as_dict()
                if key != "spheres"
                else "2 × 12 cm, 30 cm"
            }
        )
    assert flow.airy_step() is None
    return ship


def test_full_compensation_on_a_simulated_ship(log: CompassLog) -> None:
    ship = _uncompensated()
    flow = FullCompensationFlow.start(log, _compass(log), now=NOW)
    flow.set_field("observer", "A. Adjuster")
    flow.leave("start")
    assert "Before swinging" in flow.problem("checklist")
    for key, _ in CHECKLIST:
        flow.tick(key)
    flow.leave("checklist")
    before = np.max(np.abs(ship.readings_by_compass(np.arange(0, 360, 15.0)).deviation_deg))
    ship = run_airy(flow, ship)
    after = np.max(np.abs(ship.readings_by_compass(np.arange(0, 360, 15.0)).deviation_deg))
    assert before > 10.0 and after < 1.5  # Airy's sequence did its work
    flow.leave("airy")
    flow.set_field("shore_entry", f"{ship.shore_force():.6f}")
    flow.leave("shore")
    headings = [3.0, 47.0, 88.0, 136.0, 181.0, 222.0, 268.0, 317.0, 20.0, 200.0]
    for k, heading in enumerate(headings):
        r = ship.readings_by_compass(np.array([heading]))
        flow.set_entry(
            "swing",
            ObservationEntry(
                "direct",
                {
                    "compass": f"{heading}",
                    "deviation": f"{r.deviation_deg[0]:.8f}",
                    "readings": f"{r.force[0]:.8f}",
                },
            ),
        )
        if k < 7:
            assert "more heading" in flow.problem("swing")
        flow.add_swing()
    flow.leave("swing")
    fit = flow.fit()
    assert np.max(np.abs(fit.coefficients.as_array() - ship.coefficients().as_array())) * DEG < 0.01
    assert fit.lam == pytest.approx(ship.lam, abs=1e-6)
    flow.leave("fit")
    assert flow.correctors().spheres == "2 × 12 cm, 30 cm"
    assert flow.correctors().b_magnets.count == 2
    flow.leave("correctors")
    card = flow.finish()
    assert card.kind == "full" and card.lam == pytest.approx(ship.lam, abs=1e-6)
    assert "Airy's sequence in 6 steps" in card.notes
    assert len(log.observations(card.survey_id)) == 6 + 1 + 10


def test_airy_predicts_the_next_heading_from_the_previous_card(log: CompassLog) -> None:
    ship = _uncompensated()
    compass_id = _compass(log)
    log.add_card(Card(compass_id, dt.date(2025, 1, 1), "full", ship.coefficients(), ship.lam))
    flow = FullCompensationFlow.start(log, compass_id, now=NOW)
    expected_north = float(ship.readings_by_magnetic(np.array([0.0])).deviation_deg[0])
    assert flow.predicted(0.0) == pytest.approx(expected_north, abs=1.5)


def test_airy_refuses_out_of_order_and_can_be_skipped(log: CompassLog) -> None:
    flow = FullCompensationFlow.start(log, _compass(log), now=NOW)
    with pytest.raises(InputError):
        flow.confirm_airy({})
    flow.set_entry("airy", ObservationEntry("direct", {"compass": "358", "deviation": "2"}))
    flow.observe_airy()
    with pytest.raises(InputError, match="corrector"):
        flow.observe_airy()
    assert "Set the corrector" in flow.problem("airy")
    flow.confirm_airy({"c_magnets": MagnetSet(1).as_dict()}, adjusted=False)
    flow.skip_airy()
    assert flow.problem("airy") == ""


def test_a_heading_far_off_the_step_is_flagged(log: CompassLog) -> None:
    flow = FullCompensationFlow.start(log, _compass(log), now=NOW)
    flow.set_entry("airy", ObservationEntry("direct", {"compass": "005", "deviation": "2"}))
    check = flow.check_airy_entry()
    assert check.ok and "on magnetic 007.0°, not 000°" in check.warning


def test_lambda_flow_on_a_simulated_ship(log: CompassLog) -> None:
    ship = Ship.example("compensated")
    compass_id = _compass(log)
    old = log.add_card(
        Card(compass_id, dt.date(2025, 1, 1), "full", ship.coefficients(), 0.95)
    )  # λ wrong on the old card
    flow = LambdaFlow.start(log, compass_id, now=NOW)
    flow.set_field("observer", "Chief officer")
    flow.leave("start")
    assert "Shore readings" in flow.problem("shore")
    for factor in (1.001, 0.999, 1.0):
        flow.set_field("shore_entry", f"{ship.shore_force() * factor:.6f}")
        flow.add_shore()
    flow.leave("shore")
    assert flow.spread() is not None
    r = ship.readings_by_compass(np.arange(0.0, 360.0, 45.0))
    for k in range(8):
        with_deviation = {"deviation": f"{r.deviation_deg[k]:.8f}"} if k % 2 else {}
        flow.set_entry(
            "ship",
            ObservationEntry(
                "direct",
                {
                    "compass": f"{r.compass_deg[k]}",
                    "readings": f"{r.force[k]:.8f}",
                    **with_deviation,
                },
            ),
        )
        if k < 7:
            flow.add_ship()
    assert flow.problem("ship") == ""  # the eighth is typed, and Next records it
    flow.leave("ship")
    fit = flow.result()
    assert fit.lam == pytest.approx(ship.lam, abs=1e-6)
    assert fit.adequate
    flow.leave("result")
    card = flow.finish()
    assert card.kind == "lambda" and card.lam == pytest.approx(ship.lam, abs=1e-6)
    assert card.coefficients == old.coefficients and card.previous_id == old.id


def test_lambda_flow_needs_eight_headings(log: CompassLog) -> None:
    compass_id = _compass(log)
    log.add_card(Card(compass_id, dt.date(2025, 1, 1), "full", Ship().coefficients(), 0.9))
    flow = LambdaFlow.start(log, compass_id, now=NOW)
    flow.set_field("shore_entry", "40")
    flow.add_shore()
    flow.set_entry("ship", ObservationEntry("direct", {"compass": "000", "readings": "36"}))
    flow.add_ship()
    assert "7 more heading" in flow.problem("ship")
    flow.set_entry("ship", ObservationEntry("direct", {"compass": "045", "readings": "0"}))
    assert "positive" in flow.problem("ship")


def test_an_airy_step_far_off_its_heading_is_refused(log: CompassLog) -> None:
    flow = FullCompensationFlow.start(log, _compass(log), now=NOW)
    flow.set_entry("airy", ObservationEntry("direct", {"compass": "080", "deviation": "2"}))
    check = flow.check_airy_entry()
    assert not check.ok and "steady the ship on magnetic 000° (N)" in check.problem
    with pytest.raises(InputError):
        flow.observe_airy()


def _lambda_flow_with_readings(
    log: CompassLog, ship: Ship, card: ExactCoefficients, shore: float, *, deviations: bool
) -> LambdaFlow:
    compass_id = _compass(log)
    log.add_card(Card(compass_id, dt.date(2025, 1, 1), "full", card, 0.95))
    flow = LambdaFlow.start(log, compass_id, now=NOW)
    flow.set_field("observer", "Chief officer")
    flow.leave("start")
    flow.set_field("shore_entry", f"{shore:.6f}")
    flow.add_shore()
    flow.leave("shore")
    r = ship.readings_by_compass(np.arange(0.0, 360.0, 45.0))
    for k in range(8):
        texts = {"compass": f"{r.compass_deg[k]}", "readings": f"{r.force[k]:.8f}"}
        if deviations:
            texts["deviation"] = f"{r.deviation_deg[k]:.8f}"
        flow.set_entry("ship", ObservationEntry("direct", texts))
        flow.add_ship()
    flow.leave("ship")
    return flow


def test_lambda_comes_from_the_deviations_observed_not_from_a_stale_card(log: CompassLog) -> None:
    ship = Ship.example("compensated")
    truth = ship.coefficients().degrees()
    stale = ExactCoefficients.from_degrees(**(truth | {"B": truth["B"] + 3.0, "D": truth["D"] - 2}))
    flow = _lambda_flow_with_readings(log, ship, stale, ship.shore_force(), deviations=True)
    fit = flow.result()
    assert fit.method == "joint"
    assert fit.lam == pytest.approx(ship.lam, rel=1e-9)
    assert fit.relative_std is not None and fit.relative_std < 1e-6  # the readings fix it
    assert fit.adequate
    assert any("depart from the card by up to" in w for w in fit.warnings)
    # the same readings judged against the stale card would look far worse
    from compass_gui.core.shielding import fit_lambda

    against_card = fit_lambda(flow.ship_observations(), [ship.shore_force()], stale)
    assert against_card.relative_std > 100 * fit.relative_std


def test_a_lambda_no_compass_has_is_refused(log: CompassLog) -> None:
    ship = Ship.example("compensated")
    # the shore reading taken a third of the true one: λ would come out near 2.6
    flow = _lambda_flow_with_readings(
        log, ship, ship.coefficients(), ship.shore_force() / 3.0, deviations=False
    )
    problem = flow.problem("result")
    assert "no compass has" in problem and "shore reading" in problem
    with pytest.raises(CompassError):
        flow.finish()


def test_a_lambda_outside_the_usual_range_is_warned(log: CompassLog) -> None:
    ship = Ship.example("compensated")
    flow = _lambda_flow_with_readings(
        log, ship, ship.coefficients(), ship.shore_force() * 1.6, deviations=False
    )
    fit = flow.result()
    assert fit.lam < 0.6
    assert any("outside the usual 0.6–1.1" in w for w in fit.warnings)


def test_good_enough_compares_the_size_of_the_error() -> None:
    from compass_gui.core.shielding import LambdaFit, shore_reading

    base = dict(
        lambda_mean=0.9, method="card", coefficients=ExactCoefficients(), count=8,
        shore=shore_reading(40.0),
    )  # fmt: skip
    assert LambdaFit(0.9, 0.001, **base).adequate
    assert not LambdaFit(0.9, -0.5, **base).adequate  # a negative error is no licence
    assert not LambdaFit(0.9, float("nan"), **base).adequate
    assert not LambdaFit(0.9, None, **base).adequate
