"""A card keeps the residual tolerance it was issued under: stored, read back, migrated, filed.

The printed card states its largest residual deviation against a limit; that
limit is the one in force when the card was issued, so it goes with the card
(migration 6) and no later setting moves it. Cards of older logs, and cards
from files that do not say, have none (None).
"""

from __future__ import annotations

import datetime as dt
import json
import math
import sqlite3
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from compass_gui.core import ExactCoefficients, InputError, Ship
from compass_gui.core.card_check import check_card
from compass_gui.core.json_fields import Field
from compass_gui.core.record_json import card_from_document, card_to_document
from compass_gui.core.records import Card, Compass, IssuedCard, Vessel
from compass_gui.core.settings import RESIDUAL_TOLERANCE_DEG
from compass_gui.store import CompassLog
from compass_gui.store.log import DATABASE_NAME
from compass_gui.store.schema import SCHEMA_VERSION
from compass_gui.survey.demo import seed_demo
from compass_gui.survey.entries import ObservationEntry
from compass_gui.survey.full import CHECKLIST, FullCompensationFlow
from compass_gui.survey.shielding_flow import LambdaFlow
from compass_gui.survey.update import UpdateFlow
from compass_gui.survey.workspace import Workspace, read_import
from tests.store.old_logs import add_sealed_card, old_log

COEFFICIENTS = ExactCoefficients.from_degrees(A=0.2, B=1.5, C=-2.0, D=1.0, E=0.1)
SHIP = Ship.example("compensated")
NOW = dt.datetime(2026, 12, 13, 9, 0)
TODAY = NOW.date()


def _compass(log: CompassLog) -> Compass:
    vessel = log.add_vessel(Vessel("MV Limit", "9074729"))
    return log.add_compass(Compass(vessel.id, "standard", serial="L-1"))


def _card(compass: Compass, tolerance: float | None, **extra: object) -> Card:
    return Card(
        compass.id,
        dt.date(2026, 12, 13),
        "full",
        COEFFICIENTS,
        0.9,
        residual_tolerance_deg=tolerance,
        **extra,  # type: ignore[arg-type]
    )


# --- the record ------------------------------------------------------------------------------


@pytest.mark.parametrize("value", [0.5, 2.0, 3.0, 10.0])
def test_a_card_takes_a_tolerance_the_setting_allows(value: float) -> None:
    card = Card(1, TODAY, "full", COEFFICIENTS, residual_tolerance_deg=value)
    assert card.residual_tolerance_deg == value
    assert Card(1, TODAY, "full", COEFFICIENTS).residual_tolerance_deg is None


@pytest.mark.parametrize("value", [0.0, 0.49, 10.5, -3.0, math.nan, math.inf])
def test_a_card_refuses_a_tolerance_no_setting_could_have_had(value: float) -> None:
    with pytest.raises(InputError, match="residual tolerance") as caught:
        Card(1, TODAY, "full", COEFFICIENTS, residual_tolerance_deg=value)
    assert caught.value.field == "residual tolerance"


# --- the log ---------------------------------------------------------------------------------


def test_the_tolerance_comes_back_as_it_was_stored(log: CompassLog) -> None:
    compass = _compass(log)
    card = log.add_card(_card(compass, 2.5))
    assert card.residual_tolerance_deg == 2.5 and not card.damage
    assert log.card(card.id).residual_tolerance_deg == 2.5
    assert log.issued_card(card.id).card.residual_tolerance_deg == 2.5
    none = log.add_card(_card(compass, None))
    assert log.card(none.id).residual_tolerance_deg is None and not none.damage


@pytest.mark.parametrize(
    "stored",
    ["three degrees", "", b"\x00\x01", 0.0, -1.0, 11.0, 1e308, "NaN", "3.0 degrees"],
)
def test_a_tolerance_that_cannot_be_read_is_taken_as_not_recorded(
    log: CompassLog, stored: object
) -> None:
    compass = _compass(log)
    card = log.add_card(_card(compass, 2.0))
    log._db.execute("UPDATE card SET residual_tolerance_deg = ? WHERE id = ?", (stored, card.id))
    log._db.commit()
    read = log.card(card.id)
    # the card is whole and usable: only its limit is unknown (the printer says so)
    assert read.residual_tolerance_deg is None
    assert not read.damage and read.coefficients == COEFFICIENTS
    check_card(read)
    assert log.cards(compass.id)[-1].id == card.id
    workspace = Workspace(log, TODAY)
    context = workspace.card_context(card.key)
    assert context.card.coefficients == COEFFICIENTS


def _schema_5_log(folder: Path) -> int:
    """A compass log as the program before migration 6 wrote it: a vessel, compass and sealed card."""
    raw = old_log(folder, 5, now := "2026-06-01T12:00:00")
    card_id = add_sealed_card(
        raw, COEFFICIENTS, "2026-06-01", now, conditions='{"position": "Gdynia roads"}'
    )
    raw.commit()
    raw.close()
    return card_id


def test_a_log_of_schema_5_migrates_and_its_cards_have_no_tolerance(tmp_path: Path) -> None:
    card_id = _schema_5_log(tmp_path / "old")
    assert SCHEMA_VERSION == 6
    with CompassLog.open(tmp_path / "old") as log:
        card = log.card(card_id)
        assert card.residual_tolerance_deg is None and not card.damage
        check_card(card)
        assert card.notes == "old card" and card.conditions.position == "Gdynia roads"
        assert card.coefficients == COEFFICIENTS
        # and a new card on the migrated log keeps its own
        new = log.add_card(_card(log.compass(card.compass_id), 1.5))
        assert log.card(new.id).residual_tolerance_deg == 1.5
    raw = sqlite3.connect(tmp_path / "old" / DATABASE_NAME)
    try:
        assert raw.execute("PRAGMA user_version").fetchone()[0] == SCHEMA_VERSION
        columns = {row[1]: row[2] for row in raw.execute("PRAGMA table_info(card)")}
        assert columns["residual_tolerance_deg"] == "REAL"
        stored = raw.execute(
            "SELECT residual_tolerance_deg FROM card WHERE id = ?", (card_id,)
        ).fetchone()
        assert stored == (None,)
    finally:
        raw.close()
    # opened again: nothing more to migrate, the old card as it was
    with CompassLog.open(tmp_path / "old") as log:
        assert log.card(card_id).residual_tolerance_deg is None


# --- the file --------------------------------------------------------------------------------


def _issued(card: Card) -> IssuedCard:
    return IssuedCard(Vessel("MV Limit", "9074729"), Compass(None, serial="L-1"), card)


def test_the_tolerance_goes_to_the_file_and_comes_back(tmp_path: Path) -> None:
    document = card_to_document(_issued(_card(Compass(None), 2.5)))
    assert document["residual_tolerance_deg"] == 2.5
    back = card_from_document(Field(json.loads(json.dumps(document))))
    assert back.card.residual_tolerance_deg == 2.5
    none = card_to_document(_issued(_card(Compass(None), None)))
    assert none["residual_tolerance_deg"] is None
    assert card_from_document(Field(none)).card.residual_tolerance_deg is None


def test_an_older_file_without_the_tolerance_reads_as_none() -> None:
    document = card_to_document(_issued(_card(Compass(None), 2.5)))
    del document["residual_tolerance_deg"]
    assert card_from_document(Field(document)).card.residual_tolerance_deg is None


@pytest.mark.parametrize("value", ["three", True, 0.1, 45.0, [3], {"deg": 3}])
def test_a_hostile_tolerance_in_a_file_is_refused_at_its_path(value: object) -> None:
    document = card_to_document(_issued(_card(Compass(None), 2.5)))
    document["residual_tolerance_deg"] = value
    with pytest.raises(InputError) as caught:
        card_from_document(Field(document))
    assert caught.value.field == "residual_tolerance_deg"


def test_an_imported_card_keeps_the_files_tolerance(log: CompassLog, tmp_path: Path) -> None:
    workspace = Workspace(log, TODAY)
    log.set_setting(RESIDUAL_TOLERANCE_DEG, 5.0)
    for days, (name, value) in enumerate((("with.json", 1.5), ("without.json", None))):
        # two distinct cards (the log refuses the same card twice)
        card = _card(Compass(None), value)
        card = replace(card, issued=card.issued + dt.timedelta(days=days))
        document = card_to_document(_issued(card))
        (tmp_path / name).write_text(json.dumps(document), encoding="utf-8")
        result = workspace.store_import(read_import(tmp_path / name))
        assert result.card is not None
        assert log.card(result.card.id).residual_tolerance_deg == value  # not the setting's 5°


# --- every place that issues a card ---------------------------------------------------------


def _swing(flow: FullCompensationFlow, ship: Ship) -> None:
    flow.set_field("observer", "A. Adjuster")
    flow.leave("start")
    for key, _ in CHECKLIST:
        flow.tick(key)
    flow.leave("checklist")
    flow.skip_airy()
    flow.leave("airy")
    flow.set_field("shore_entry", f"{ship.shore_force():.6f}")
    flow.leave("shore")
    for heading in (3.0, 47.0, 88.0, 136.0, 181.0, 222.0, 268.0, 317.0):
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
        flow.add_swing()
    flow.leave("swing")
    flow.leave("fit")
    flow.leave("correctors")


def test_a_full_compensation_issues_its_card_under_the_setting_then(log: CompassLog) -> None:
    compass = _compass(log)
    log.set_setting(RESIDUAL_TOLERANCE_DEG, 2.0)
    flow = FullCompensationFlow.start(log, compass.key, now=NOW)
    assert isinstance(flow, FullCompensationFlow)
    _swing(flow, SHIP)
    card = flow.finish()
    assert card.residual_tolerance_deg == 2.0
    log.set_setting(RESIDUAL_TOLERANCE_DEG, 4.0)
    assert log.card(card.id).residual_tolerance_deg == 2.0


def test_an_update_and_a_lambda_take_todays_setting_not_the_old_cards(log: CompassLog) -> None:
    compass = _compass(log)
    old = log.add_card(
        Card(
            compass.id,
            dt.date(2025, 12, 1),
            "full",
            SHIP.coefficients(),
            SHIP.lam,
            valid_until=dt.date(2026, 12, 1),
            residual_tolerance_deg=3.0,
        )
    )
    log.set_setting(RESIDUAL_TOLERANCE_DEG, 1.5)
    update = UpdateFlow.start(log, compass.key, now=NOW)
    reading = SHIP.readings_by_compass(np.array([300.0]))
    update.set_field("observer", "Second officer")
    update.leave("start")
    update.set_field("shore_readings", f"{reading.shore_force:.6f}")
    update.leave("shore")
    update.set_entry(
        "update",
        ObservationEntry(
            "direct",
            {
                "compass": "300",
                "deviation": f"{reading.deviation_deg[0]:.8f}",
                "readings": f"{reading.force[0]:.8f}",
            },
        ),
    )
    update.leave("observation")
    update.leave("result")
    update.leave("check")
    card = update.finish()
    assert card.previous_id == old.id and card.residual_tolerance_deg == 1.5

    log.set_setting(RESIDUAL_TOLERANCE_DEG, 2.5)
    flow = LambdaFlow.start(log, compass.key, now=NOW)
    assert isinstance(flow, LambdaFlow)
    flow.set_field("observer", "Chief officer")
    flow.leave("start")
    for factor in (1.001, 0.999, 1.0):
        flow.set_field("shore_entry", f"{SHIP.shore_force() * factor:.6f}")
        flow.add_shore()
    flow.leave("shore")
    r = SHIP.readings_by_compass(np.arange(0.0, 360.0, 45.0))
    for k in range(8):
        flow.set_entry(
            "ship",
            ObservationEntry(
                "direct", {"compass": f"{r.compass_deg[k]}", "readings": f"{r.force[k]:.8f}"}
            ),
        )
        if k < 7:
            flow.add_ship()
    flow.leave("ship")
    flow.leave("result")
    lam_card = flow.finish()
    assert lam_card.kind == "lambda" and lam_card.residual_tolerance_deg == 2.5
    assert log.card(card.id).residual_tolerance_deg == 1.5  # the update's stays its own


def test_issue_card_gives_a_card_without_a_limit_todays_setting(log: CompassLog) -> None:
    workspace = Workspace(log, TODAY)
    compass = _compass(log)
    log.add_card(_card(compass, 3.0))
    log.set_setting(RESIDUAL_TOLERANCE_DEG, 2.0)
    # issue_card gives a card that brings none the setting now, and keeps one that brings its own
    stored = workspace.issue_card(
        Card(compass.id, TODAY, "update", COEFFICIENTS, 0.9, previous_id=None)
    )
    assert stored.residual_tolerance_deg == 2.0
    own = workspace.issue_card(_card(compass, 4.0, notes="its own"))
    assert own.residual_tolerance_deg == 4.0


def test_the_book_card_is_made_under_todays_setting(log: CompassLog) -> None:
    from tests.survey.test_book_workspace import DRIFTED, _checks
    from tests.survey.test_book_workspace import _card as book_card_of

    workspace = Workspace(log, dt.date(2026, 12, 14))
    compass = _compass(log)
    book_card_of(workspace, compass)  # recorded no tolerance
    _checks(workspace, compass, DRIFTED, start=dt.datetime(2026, 12, 2, tzinfo=dt.UTC))
    log.set_setting(RESIDUAL_TOLERANCE_DEG, 2.5)
    card = workspace.book_card(compass.key)
    assert card.residual_tolerance_deg == 2.5
    assert workspace.issue_card(card).residual_tolerance_deg == 2.5


def test_the_demonstration_cards_record_the_setting(log: CompassLog) -> None:
    log.set_setting(RESIDUAL_TOLERANCE_DEG, 2.0)
    seed_demo(log, TODAY)
    cards = [
        card
        for vessel in log.vessels()
        for compass in log.compasses(vessel.id)
        for card in log.cards(compass.id)
    ]
    assert cards and all(card.residual_tolerance_deg == 2.0 for card in cards)
