"""The log keeps the conditions a card was made under: stored, read back, migrated, refused when hostile."""

from __future__ import annotations

import datetime as dt
import json
import sqlite3
from pathlib import Path

import pytest

from compass_gui.core import ExactCoefficients
from compass_gui.core.card_check import check_card
from compass_gui.core.errors import InputError
from compass_gui.core.json_fields import Field
from compass_gui.core.record_json import card_from_document, card_to_document
from compass_gui.core.records import Card, CardConditions, Compass, Vessel
from compass_gui.store import CompassLog
from compass_gui.store.log import DATABASE_NAME
from compass_gui.store.schema import SCHEMA_VERSION
from tests.store.old_logs import add_sealed_card, old_log

COEFFICIENTS = ExactCoefficients.from_degrees(A=0.2, B=1.5, C=-2.0, D=1.0, E=0.1)
CONDITIONS = CardConditions(
    position="54°32'N 018°35'E, Gdynia roads — «swinging ground»",
    field_h_ut=17.2,
    field_z_ut=46.8,
    dip_deg=69.8,
    variation_deg=-6.3,
    delta_source="leading line; sun",
    circuits="degaussing on and off, both observed",
    remarks="cranes stowed; heel 0.5° to port",
)


def _compass(log: CompassLog) -> Compass:
    vessel = log.add_vessel(Vessel("MV Kept", "9074729"))
    return log.add_compass(Compass(vessel.id, "standard", serial="7"))


def test_the_conditions_come_back_as_they_were_stored(log: CompassLog) -> None:
    compass = _compass(log)
    card = log.add_card(
        Card(compass.id, dt.date(2026, 12, 13), "full", COEFFICIENTS, 0.9, conditions=CONDITIONS)
    )
    assert card.conditions == CONDITIONS and not card.damage
    assert log.card(card.id).conditions == CONDITIONS
    assert log.current_card(compass.id).conditions == CONDITIONS  # type: ignore[union-attr]
    empty = log.add_card(Card(compass.id, dt.date(2026, 12, 14), "full", COEFFICIENTS))
    assert empty.conditions == CardConditions() and not empty.damage


def test_an_exported_card_is_imported_with_its_conditions(log: CompassLog, tmp_path: Path) -> None:
    compass = _compass(log)
    card = log.add_card(
        Card(compass.id, dt.date(2026, 12, 13), "full", COEFFICIENTS, 0.9, conditions=CONDITIONS)
    )
    document = json.loads(json.dumps(card_to_document(log.issued_card(card.id))))
    assert document["conditions"]["variation_deg"] == -6.3
    with CompassLog.open(tmp_path / "other") as other:
        imported = other.import_card(card_from_document(Field(document)))
        assert other.card(imported.id).conditions == CONDITIONS


def test_a_card_whose_conditions_cannot_be_stored_readably_is_refused(log: CompassLog) -> None:
    compass = _compass(log)
    with pytest.raises(InputError, match="conditions.position: is longer than"):
        log.add_card(
            Card(
                compass.id,
                dt.date(2026, 12, 13),
                "full",
                COEFFICIENTS,
                conditions=CardConditions(position="x" * 500),
            )
        )
    assert log.cards(compass.id) == []


def _schema_2_log(folder: Path) -> int:
    """A compass log as the program before migration 3 wrote it: one vessel, compass and sealed card."""
    raw = old_log(folder, 2, now := "2026-12-13T12:00:00")
    card_id = add_sealed_card(raw, COEFFICIENTS, "2025-06-01", now)
    raw.commit()
    raw.close()
    return card_id


def test_a_log_of_schema_2_migrates_and_its_cards_have_no_conditions(tmp_path: Path) -> None:
    card_id = _schema_2_log(tmp_path / "old")
    assert SCHEMA_VERSION >= 3  # and every migration after 3 runs on it too
    with CompassLog.open(tmp_path / "old") as log:
        card = log.card(card_id)
        assert card.conditions == CardConditions() and not card.damage
        check_card(card)
        assert card.notes == "old card" and card.observer == "A. Adjuster"
        # and a new card on the migrated log keeps its conditions
        new = log.add_card(
            Card(
                card.compass_id, dt.date(2026, 12, 13), "full", COEFFICIENTS, conditions=CONDITIONS
            )
        )
        assert log.card(new.id).conditions == CONDITIONS
    raw = sqlite3.connect(tmp_path / "old" / DATABASE_NAME)
    assert raw.execute("PRAGMA user_version").fetchone()[0] == SCHEMA_VERSION
    assert raw.execute("SELECT conditions FROM card WHERE id = ?", (card_id,)).fetchone()[0] == "{}"
    raw.close()


@pytest.mark.parametrize(
    ("stored", "field"),
    [
        ('{"field_h_ut": "strong"}', "conditions.field_h_ut"),
        ('{"dip_deg": 95}', "conditions.dip_deg"),
        ('{"variation_deg": "7 Q"}', "conditions.variation_deg"),
        ('{"remarks": ["a", "b"]}', "conditions.remarks"),
        ('{"colour": "red"}', "conditions.colour"),
        ('{"field_z_ut": NaN}', "conditions"),
        ("[1, 2]", "conditions"),
        ("not json", "conditions"),
        (42, "conditions"),
        (b"\xff\xfe", "conditions"),
    ],
)
def test_a_hostile_stored_value_marks_only_that_card_damaged(
    log: CompassLog, stored: object, field: str
) -> None:
    compass = _compass(log)
    first = log.add_card(
        Card(compass.id, dt.date(2026, 12, 13), "full", COEFFICIENTS, conditions=CONDITIONS)
    )
    second = log.add_card(Card(compass.id, dt.date(2026, 12, 14), "full", COEFFICIENTS))
    log._db.execute("UPDATE card SET conditions = ? WHERE id = ?", (stored, second.id))
    damaged = log.card(second.id)
    assert damaged.damage.startswith("a stored value cannot be read (")
    assert f"({field}:" in damaged.damage
    assert damaged.conditions == CardConditions()  # nothing of it is used
    kept = log.card(first.id)
    assert not kept.damage and kept.conditions == CONDITIONS
    assert len(log.outline().cards) == 2  # the navigator lists both, reading no conditions
