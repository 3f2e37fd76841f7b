"""At sea, without a window: δ from a celestial bearing, where and when, the model's variation and H."""

from __future__ import annotations

import datetime as dt

import numpy as np
import pytest

from compass_gui.core import Ship
from compass_gui.core.celestial import body_azimuth
from compass_gui.core.geomag import earth_field
from compass_gui.core.position import Position, parse_position
from compass_gui.core.records import Card, Compass, Vessel
from compass_gui.store import CompassLog
from compass_gui.survey.entries import (
    CARRIED_FIELDS,
    ObservationEntry,
    parse_entry_time,
    read_entry,
)
from compass_gui.survey.flow import FieldHere, VariationAdvice, position_in
from compass_gui.survey.full import FullCompensationFlow
from compass_gui.survey.state_check import checked_state
from compass_gui.survey.update import UpdateFlow

SHIP = Ship.example("compensated")
GDANSK = "54°22.0'N 018°40.0'E"
WHERE = parse_position(GDANSK)
MORNING = dt.datetime(2026, 6, 1, 8, 0, tzinfo=dt.UTC)
NOW = dt.datetime(2026, 6, 1, 8, 0, 30, tzinfo=dt.UTC)


def _sun(**texts: str) -> ObservationEntry:
    base = {
        "compass": "063",
        "body": "sun",
        "position": GDANSK,
        "time": "2026-06-01 08:00Z",
        "compass_bearing": "109.0",
        "variation": "6.8E",
    }
    base.update(texts)
    return ObservationEntry("celestial", {k: v for k, v in base.items() if v})


def test_a_sun_bearing_is_reduced_by_its_true_azimuth_minus_variation_minus_compass_bearing() -> (
    None
):
    check = read_entry(_sun(), now_utc=NOW)
    assert check.ok, check.problem
    sun = body_azimuth("sun", MORNING, WHERE)
    assert check.deviation_deg == pytest.approx(sun.azimuth_deg - 6.8 - 109.0)
    assert check.reduction is not None and check.reduction.source == "celestial"
    assert check.reduction.inputs["azimuth"] == pytest.approx(sun.azimuth_deg)
    assert check.reduction.inputs["compass_error"] == pytest.approx(sun.azimuth_deg - 109.0)
    formula = check.reduction.formula
    assert formula.startswith(f"true azimuth {sun.azimuth_deg:05.1f}° (Sun, altitude 45.6°)")
    assert (
        "compass bearing 109.0°, compass error +11.1°, variation +6.8° → deviation +4.3°" in formula
    )
    assert (check.position, check.observed, check.azimuth) == (WHERE, MORNING, check.azimuth)
    assert check.azimuth is not None and check.azimuth.body == "sun"


def test_a_body_below_the_horizon_an_unknown_body_and_a_missing_position_are_refused() -> None:
    night = read_entry(_sun(time="2026-06-01 22:00Z"), now_utc=NOW)
    assert night.problem.startswith("Body: the sun is below the horizon") and night.field == "Body"
    # the body below the horizon is said before the bearing and the variation are asked for
    early = read_entry(
        _sun(time="2026-06-01 22:00Z", compass_bearing="", variation=""), now_utc=NOW
    )
    assert "below the horizon" in early.problem
    unknown = read_entry(_sun(body="Nostar"), now_utc=NOW)
    assert unknown.field == "Body" and "Nostar" in unknown.problem
    assert read_entry(_sun(body="alnair", time="2026-06-01 22:00Z"), now_utc=NOW).field == "Body"
    nowhere = read_entry(_sun(position=""), now_utc=NOW)
    assert nowhere.field == "Position" and "is needed for a celestial bearing" in nowhere.problem


def test_a_celestial_bearing_without_its_time_is_reduced_for_now() -> None:
    check = read_entry(_sun(time=""), now_utc=NOW)
    assert check.ok and check.observed == NOW
    assert check.azimuth is not None and check.azimuth.when == NOW


def test_position_and_time_typed_are_read_for_every_source_or_refused_naming_the_field() -> None:
    direct = {"compass": "063", "deviation": "1.5E"}
    bad_position = read_entry(ObservationEntry("direct", {**direct, "position": "54 N"}))
    assert bad_position.field.startswith("Position") and not bad_position.ok
    bad_time = read_entry(ObservationEntry("direct", {**direct, "time": "08:61"}), now_utc=NOW)
    assert bad_time.field == "Time (UTC)" and "'08:61' is not a time of day" in bad_time.problem
    no_date = read_entry(ObservationEntry("direct", {**direct, "time": "tomorrow"}), now_utc=NOW)
    assert no_date.field == "Time (UTC)"
    fine = read_entry(
        ObservationEntry("direct", {**direct, "position": "53.43 14.55", "time": "09:05+01:00"}),
        now_utc=NOW,
    )
    assert fine.ok and fine.position == Position(53.43, 14.55)
    assert fine.observed == dt.datetime(2026, 6, 1, 8, 5, tzinfo=dt.UTC)
    untouched = read_entry(ObservationEntry("direct", direct))
    assert untouched.ok and untouched.position is None and untouched.observed is None


def test_a_clock_time_alone_is_today_s_utc_unless_that_is_ahead_of_now() -> None:
    assert parse_entry_time("07:58:10", NOW) == dt.datetime(2026, 6, 1, 7, 58, 10, tzinfo=dt.UTC)
    assert parse_entry_time("7:58Z", NOW) == dt.datetime(2026, 6, 1, 7, 58, tzinfo=dt.UTC)
    after_midnight = dt.datetime(2026, 6, 2, 0, 3, tzinfo=dt.UTC)
    assert parse_entry_time("23:58", after_midnight) == dt.datetime(
        2026, 6, 1, 23, 58, tzinfo=dt.UTC
    )
    assert parse_entry_time("2026-05-31 10:00Z", NOW).date() == dt.date(2026, 5, 31)


def _update_flow(log: CompassLog, now: dt.datetime = NOW) -> UpdateFlow:
    vessel = log.add_vessel(Vessel("Test ship"))
    compass = log.add_compass(Compass(vessel.id, serial="T-1"))
    log.add_card(Card(compass.id, dt.date(2026, 1, 1), "full", SHIP.coefficients(), SHIP.lam))
    flow = UpdateFlow.start(log, compass.id, now=now)
    assert isinstance(flow, UpdateFlow)
    return flow


def test_the_observation_is_recorded_with_where_when_and_where_the_variation_came_from(
    log: CompassLog,
) -> None:
    flow = _update_flow(log)
    reading = SHIP.readings_by_compass(np.array([63.0]))
    flow.set_field("observer", "Second officer")
    flow.leave("start")
    flow.set_field("shore_readings", f"{reading.shore_force:.6f}")
    flow.leave("shore")
    sun = body_azimuth("sun", MORNING, WHERE)
    bearing = sun.azimuth_deg - 6.8 - reading.deviation_deg[0]
    entry = _sun(compass_bearing=f"{bearing:.6f}", readings=f"{reading.force[0]:.6f}")
    flow.set_entry(
        "update", ObservationEntry("celestial", {**entry.texts, "variation_source": "wmm"})
    )
    assert flow.problem("observation") == ""
    flow.leave("observation")
    observation = log.observations(flow.survey.key)[-1]
    assert observation.source == "celestial"
    assert observation.deviation_deg == pytest.approx(reading.deviation_deg[0])
    assert observation.position == WHERE and observation.observed == MORNING
    assert observation.inputs["variation_source"] == "wmm"
    assert observation.inputs["body"]["altitude"] == pytest.approx(sun.altitude_deg)
    assert flow.result().within_tolerance  # the card's ship: nothing moved
    # the card names the source and the variation
    assert flow.conditions().delta_source == "celestial bearing (sun, star)"
    assert flow.conditions().variation_deg == 6.8


def test_an_observation_without_a_time_is_recorded_at_the_time_it_is_entered(
    log: CompassLog,
) -> None:
    flow = _update_flow(log)
    entry = ObservationEntry("transit", {"compass": "063", "true_bearing": "070", "variation": "2E",
                                          "compass_bearing": "067", "readings": "40"})  # fmt: skip
    flow.set_entry("update", entry)
    recorded = flow.record("update", flow.check_observation(), entry)
    assert recorded.observed == NOW and recorded.position is None
    assert recorded.inputs["variation_source"] == "typed"


def test_position_body_and_variation_are_carried_the_time_is_not(log: CompassLog) -> None:
    assert {"variation", "variation_source", "gyro_error", "position", "body"} <= set(
        CARRIED_FIELDS
    )
    assert "time" not in CARRIED_FIELDS
    vessel = log.add_vessel(Vessel("Swing ship"))
    compass = log.add_compass(Compass(vessel.id, serial="S-1"))
    flow = FullCompensationFlow.start(log, compass.id, now=NOW)
    assert isinstance(flow, FullCompensationFlow)
    flow.set_entry("swing", _sun(compass="000"))
    flow.add_swing()
    kept = flow.entry("swing")
    assert kept.source == "celestial" and kept.text("position") == GDANSK
    assert kept.text("body") == "sun" and kept.text("variation") == "6.8E"
    assert kept.text("time") == "" and kept.text("compass_bearing") == ""
    assert flow.entry("airy").text("position") == GDANSK  # a new entry starts with what is carried


def test_the_model_s_variation_is_offered_where_the_position_is_known(log: CompassLog) -> None:
    flow = _update_flow(log)
    assert flow.variation_advice(ObservationEntry("transit", {})) is None  # nowhere known
    feed = Position(10.0, -60.0)
    advice = flow.variation_advice(ObservationEntry("transit", {}), feed)
    assert advice is not None and advice.where == "feed"
    assert advice.variation_deg == pytest.approx(earth_field(feed, NOW.date()).declination_deg)
    flow.set_field("position", "54°22'N 018°40'E, Gdańsk Bay")
    surveyed = flow.variation_advice(ObservationEntry("transit", {}), feed)
    assert surveyed is not None and surveyed.where == "survey"  # before the feed
    typed = flow.variation_advice(ObservationEntry("transit", {"position": "53.43 14.55"}), feed)
    wmm = earth_field(Position(53.43, 14.55), NOW.date())
    assert typed is not None and typed.where == "typed" and typed.model == "WMM-2025"
    assert typed.variation_deg == pytest.approx(wmm.declination_deg)
    assert typed.sigma_deg == pytest.approx(wmm.declination_sigma_deg)
    # the date of the observation, not today, when its time is typed
    later = flow.variation_advice(
        ObservationEntry("transit", {"position": "53.43 14.55", "time": "2029-12-01 10:00Z"})
    )
    assert later is not None
    assert later.variation_deg == pytest.approx(
        earth_field(Position(53.43, 14.55), dt.date(2029, 12, 1)).declination_deg
    )


def test_the_advice_and_h_say_it_as_a_navigator_writes_it() -> None:
    advice = VariationAdvice(6.2349, 0.4, "WMM-2025", "typed")
    assert advice.text == "6.2E"
    assert advice.describe() == "6.2° E from WMM-2025 ± 0.4°; the chart's value overrides it"
    west = VariationAdvice(-12.06, 0.31, "WMM-2025", "feed")
    assert west.text == "12.1W" and west.describe().startswith("12.1° W from WMM-2025 ± 0.3°")
    assert VariationAdvice(0.04, 0.3, "WMM-2025", "feed").text == "0.0"
    assert FieldHere(17565.4, "WMM-2025", "feed").describe() == "H here 17\u2009565 nT (WMM-2025)"


def test_h_here_comes_from_the_survey_s_position_then_the_last_observation(log: CompassLog) -> None:
    flow = _update_flow(log)
    assert flow.field_here() is None
    flow.set_entry("update", _sun(compass="063", readings="40"))
    flow.record("update", flow.check_observation(), flow.entry("update"))
    here = flow.field_here()
    assert here is not None and here.where == "observation"
    assert here.h_nt == pytest.approx(earth_field(WHERE, NOW.date()).h_nt)
    flow.set_field("position", "53.43, 14.55")  # a comma between the two: still a position
    here = flow.field_here()
    assert here is not None and here.where == "survey"
    assert here.h_nt == pytest.approx(earth_field(Position(53.43, 14.55), NOW.date()).h_nt)


def test_a_position_is_found_at_the_start_of_a_free_text() -> None:
    assert position_in("54°22'N 018°40'E, Gdańsk Bay") == Position(54 + 22 / 60, 18 + 40 / 60)
    assert position_in("53.43, 14.55") == Position(53.43, 14.55)
    assert position_in("Gdańsk Bay") is None and position_in("") is None


def test_an_imported_survey_with_a_celestial_entry_can_be_resumed() -> None:
    state = {
        "page": "observation",
        "entries": {"update": _sun().as_dict()},
        "carried": _sun().as_dict(),
    }
    kept, problem = checked_state("update", state)
    assert problem == "" and kept["entries"]["update"]["source"] == "celestial"
