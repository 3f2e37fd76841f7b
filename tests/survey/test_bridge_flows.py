"""The flows behind the bridge wizards: what is typed once, the aim of the update's correctors, the card's conditions."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from compass_gui.core import InputError
from compass_gui.core.angles import angle_difference
from compass_gui.store import CompassLog
from compass_gui.survey.entries import ObservationEntry, read_entry
from compass_gui.survey.full import FullCompensationFlow
from compass_gui.survey.state_check import checked_state
from compass_gui.survey.update import UpdateFlow
from tests.survey.test_update_flow import NOW, SHIP, _compass_with_card, _decide


def _swing_ready(log: CompassLog) -> FullCompensationFlow:
    from tests.survey.test_full_and_lambda_flows import _compass

    flow = FullCompensationFlow.start(log, _compass(log), now=NOW)
    flow.state["airy_skipped"] = True
    flow.go_to("swing")
    return flow


GYRO = {"gyro_heading": "091.0", "gyro_error": "0.4 low", "variation": "3.0E"}


def test_the_gyro_error_variation_and_source_are_typed_once_for_a_whole_swing(
    log: CompassLog,
) -> None:
    flow = _swing_ready(log)
    flow.set_entry("swing", ObservationEntry("gyro", {"compass": "090", **GYRO}))
    check = flow.add_swing()
    assert check.deviation_deg == pytest.approx(91.0 + 0.4 - 3.0 - 90.0)
    kept = flow.entry("swing")
    assert kept.source == "gyro"
    assert kept.texts == {
        "gyro_error": "0.4 low",
        "variation": "3.0E",
    }  # before: the gyro error lost
    # and a new page's entry starts with them: the check of an update, the ship page of λ
    assert flow.entry("another").texts == kept.texts and flow.entry("another").source == "gyro"


def test_carried_fields_alone_do_not_make_an_optional_deviation_typed() -> None:
    entry = ObservationEntry(
        "gyro", {"compass": "045", "readings": "41", "gyro_error": "0.4L", "variation": "2E"}
    )
    check = read_entry(entry, need_deviation=False, need_readings=True)
    assert check.ok and check.reduction is None, check.problem


def test_the_carried_entry_survives_an_export_of_the_state(log: CompassLog) -> None:
    flow = _swing_ready(log)
    flow.set_entry("swing", ObservationEntry("gyro", {"compass": "090", **GYRO}))
    kept, problem = checked_state("full", json.loads(json.dumps(flow.state)))
    assert not problem and kept["carried"]["source"] == "gyro"


def test_the_update_s_check_starts_with_the_update_s_source_and_variation(log: CompassLog) -> None:
    compass_id = _compass_with_card(log)
    flow = UpdateFlow.start(log, compass_id, now=NOW)
    reading = SHIP.readings_by_compass(np.array([63.0]))
    flow.set_entry(
        "update",
        ObservationEntry(
            "gyro",
            {
                "compass": "063",
                "gyro_heading": f"{63.0 + reading.deviation_deg[0] + 2.5 - 0.4:.6f}",
                "gyro_error": "0.4L",
                "variation": "2.5E",
                "readings": "41",
            },
        ),
    )
    assert flow.check_observation().deviation_deg == pytest.approx(reading.deviation_deg[0])
    check = flow.entry("check")
    assert check.source == "gyro" and check.text("gyro_error") == "0.4L"
    assert not flow.check_typed()  # what it carries is no check observation yet


@pytest.mark.parametrize("heading", [63.0, 0.0, 90.0, 200.0, 315.0])
def test_the_update_aims_the_correctors_at_the_compass_reading_the_physics_gives(
    log: CompassLog, heading: float
) -> None:
    """B first, then C: what the simulated compass reads on the same magnetic heading after each move."""
    compass_id = _compass_with_card(log)
    dP, dQ = math.radians(2.2) * SHIP.lam * SHIP.H, math.radians(-1.4) * SHIP.lam * SHIP.H
    storm = SHIP.with_correctors(dP=dP, dQ=dQ)
    flow = _decide(log, compass_id, storm, heading, "yes")
    target_b, target_c = flow.adjust_targets()
    magnetic = storm.readings_by_compass(np.array([heading])).magnetic_deg
    after_b = SHIP.with_correctors(dQ=dQ).readings_by_magnetic(magnetic)
    after_c = SHIP.readings_by_magnetic(magnetic)
    assert abs(angle_difference(target_b.compass_deg, float(after_b.compass_deg[0]))) < 1e-6
    assert abs(angle_difference(target_c.compass_deg, float(after_c.compass_deg[0]))) < 1e-6
    assert target_b.deflector == pytest.approx(float(after_b.force[0]), rel=1e-6)
    assert target_c.deflector == pytest.approx(float(after_c.force[0]), rel=1e-6)
    # B acts on the compass as sin ζ, C as cos ζ: the instrument to watch follows
    sin_z, cos_z = (
        abs(math.sin(math.radians(magnetic[0]))),
        abs(math.cos(math.radians(magnetic[0]))),
    )
    assert target_b.watch == ("compass" if sin_z >= cos_z else "deflector")
    assert target_c.watch == ("compass" if cos_z >= sin_z else "deflector")


def test_each_flow_puts_the_conditions_on_its_card(log: CompassLog) -> None:
    compass_id = _compass_with_card(log)
    flow = _decide(
        log, compass_id, SHIP.with_correctors(dP=math.radians(3.0) * SHIP.lam * SHIP.H), 63.0, "yes"
    )
    flow.set_entry(
        "check",
        ObservationEntry(
            "transit",
            {
                "compass": "063",
                "true_bearing": "070",
                "variation": "2.5E",
                "compass_bearing": "064.5",
            },
        ),
    )
    flow.leave("check")
    for name, text in {
        "position": "54 22N 018 40E",
        "field_h": "18,5",
        "dip": "68.5",
        "circuits": "degaussing off",
        "remarks": "no deck cargo",
    }.items():
        flow.set_field(name, text)
    card = flow.new_card()
    c = card.conditions
    assert (c.position, c.field_h_ut, c.field_z_ut, c.dip_deg) == (
        "54 22N 018 40E",
        18.5,
        None,
        68.5,
    )
    assert (c.circuits, c.remarks) == ("degaussing off", "no deck cargo")
    assert c.delta_source == "deviation typed directly; leading line (transit)"
    assert c.variation_deg == 2.5  # the one observation that used a variation


def test_a_variation_that_changed_is_not_put_on_the_card_and_a_bad_h_blocks_finishing(
    log: CompassLog,
) -> None:
    flow = _swing_ready(log)
    for k, heading in enumerate(range(0, 360, 45)):
        variation = "3.0E" if k else "2.0E"
        flow.set_entry(
            "swing",
            ObservationEntry(
                "gnss",
                {
                    "compass": f"{heading}",
                    "true_heading": f"{heading + 3.0:.1f}",
                    "variation": variation,
                },
            ),
        )
        flow.add_swing()
    conditions = flow.conditions()
    assert conditions.variation_deg is None and conditions.delta_source == "GNSS true heading"
    flow.set_field("field_h", "abc")
    assert "H (µT)" in flow.problem("finish") and "18.5" in flow.problem("finish")
    with pytest.raises(InputError):
        flow.new_card()
    flow.set_field("field_h", "120")
    assert "between" in flow.problem("finish")
    flow.set_field("field_h", "")
    assert flow.problem("finish") == ""


def test_the_lambda_card_has_this_survey_s_conditions_not_the_old_card_s(log: CompassLog) -> None:
    from tests.survey.test_full_and_lambda_flows import _lambda_flow_with_readings

    flow = _lambda_flow_with_readings(
        log, SHIP, SHIP.coefficients(), SHIP.shore_force(), deviations=True
    )
    flow.set_field("position", "roads")
    card = flow.new_card()
    assert card.conditions.position == "roads" and card.conditions.delta_source


def test_the_airy_corrector_position_is_kept_as_typed(log: CompassLog) -> None:
    from tests.survey.test_full_and_lambda_flows import _compass

    flow = FullCompensationFlow.start(log, _compass(log), now=NOW)
    flow.set_typed_positions(
        "c_magnets", {"count": 2, "size": "10 cm", "position": "tray 3", "red_end": "port"}
    )
    flow.set_typed_positions("spheres", "2 × 12 cm")
    again = FullCompensationFlow.resume(log, flow.survey.id, now=NOW)
    assert again.typed_positions("c_magnets")["position"] == "tray 3"  # type: ignore[index]
    assert again.typed_positions("spheres") == "2 × 12 cm"
    assert again.typed_positions("b_magnets") == again.magnet_set("b_magnets").as_dict()
