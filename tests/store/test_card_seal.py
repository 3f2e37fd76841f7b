"""Every card is checked before it is stored, shown or printed: a changed coefficient is refused."""

from __future__ import annotations

import datetime as dt
import json
import sqlite3
from pathlib import Path

import pytest

from compass_gui.core import Ship
from compass_gui.core.card_check import SEAL_HEADINGS, DamagedCardError, card_seal, check_card
from compass_gui.core.errors import CompassError, InputError
from compass_gui.core.model import DeviationModel
from compass_gui.core.records import Card
from compass_gui.store.log import DATABASE_NAME, CompassLog
from compass_gui.survey.flow import FlowError
from compass_gui.survey.update import UpdateFlow
from compass_gui.survey.workspace import Workspace, open_workspace

TODAY = dt.date(2026, 12, 13)


@pytest.fixture
def workspace(tmp_path: Path) -> Workspace:
    opened = open_workspace(tmp_path, TODAY)
    yield opened
    opened.log.close()


def _demo_cards(workspace: Workspace) -> list[Card]:
    (vessel,) = workspace.log.vessels()
    (compass,) = workspace.log.compasses(vessel.id)
    return workspace.log.cards(compass.id)


def test_a_stored_card_keeps_the_tables_it_was_issued_with(workspace: Workspace) -> None:
    for card in _demo_cards(workspace):
        assert len(card.seal) == 2 * SEAL_HEADINGS.size
        model = DeviationModel(card.coefficients)
        by_compass = model.table_by_compass(SEAL_HEADINGS).deviation_deg
        assert card.seal[: SEAL_HEADINGS.size] == pytest.approx(by_compass, abs=1e-4)
        check_card(card)  # passes


@pytest.mark.parametrize("change", [1e-4, 0.01, -0.2])  # radians: 0.006°, 0.6°, 11°
def test_a_corrupted_coefficient_is_refused_everywhere(workspace: Workspace, change: float) -> None:
    cards = _demo_cards(workspace)
    current = cards[-1]
    workspace.log._db.execute(
        "UPDATE card SET coef_b = coef_b + ? WHERE id = ?", (change, current.id)
    )
    with pytest.raises(DamagedCardError, match="damaged in the compass log"):
        workspace.card_context(current.id)
    with pytest.raises(DamagedCardError):
        workspace.card_context(current.id)  # what printing and export take
    with pytest.raises(DamagedCardError):
        workspace.export_card(current.id, workspace.log.folder / "out.json")
    assert not (workspace.log.folder / "out.json").exists()
    # no update from a damaged card in force
    with pytest.raises(FlowError, match="damaged"):
        UpdateFlow.start(workspace.log, current.compass_id)
    # the older cards are untouched and still shown
    workspace.card_context(cards[0].id)


def test_a_card_whose_seal_was_damaged_is_refused(workspace: Workspace) -> None:
    card = _demo_cards(workspace)[0]
    seal = list(card.seal)
    seal[7] += 0.3  # the stored table, not the coefficients, was damaged: still not to be trusted
    workspace.log._db.execute("UPDATE card SET seal = ? WHERE id = ?", (json.dumps(seal), card.id))
    with pytest.raises(DamagedCardError, match="on compass heading 035°"):
        workspace.card_context(card.id)
    workspace.log._db.execute("UPDATE card SET seal = '[1, 2]' WHERE id = ?", (card.id,))
    with pytest.raises(DamagedCardError, match="incomplete"):
        workspace.card_context(card.id)


def test_a_card_is_checked_before_it_is_stored(workspace: Workspace) -> None:
    card = _demo_cards(workspace)[0]
    with pytest.raises(CompassError):
        # a seal that its coefficients do not give: refused before it reaches the log
        workspace.log.add_card(
            Card(
                card.compass_id,
                TODAY,
                "full",
                Ship.example("compensated").coefficients(),
                seal=card.seal,
            )
        )
    with pytest.raises(InputError, match="1900–2100"):
        workspace.log.add_card(
            Card(card.compass_id, dt.date(1850, 1, 1), "full", card.coefficients)
        )
    assert len(_demo_cards(workspace)) == 3


def test_cards_of_an_older_log_are_sealed_when_it_is_opened(tmp_path: Path) -> None:
    with CompassLog.open(tmp_path) as log:
        workspace = Workspace(log, TODAY)
        from compass_gui.survey.demo import seed_demo

        seed_demo(log, TODAY)
        ids = [c.id for c in _demo_cards(workspace)]
    # take the log back to schema 1: no seals
    raw = sqlite3.connect(tmp_path / DATABASE_NAME)
    raw.execute("UPDATE card SET seal = NULL")
    raw.execute("PRAGMA user_version = 1")
    raw.commit()
    raw.execute("ALTER TABLE card DROP COLUMN seal")
    raw.execute("ALTER TABLE card DROP COLUMN conditions")  # added by migration 3
    for column in ("lat", "lon", "observed"):  # added by migration 4
        raw.execute(f"ALTER TABLE observation DROP COLUMN {column}")
    raw.execute("DROP TABLE compass_check")  # added by migration 5
    raw.execute("ALTER TABLE card DROP COLUMN residual_tolerance_deg")  # added by migration 6
    raw.commit()
    raw.close()
    with CompassLog.open(tmp_path) as log:
        for card_id in ids:
            card = log.card(card_id)
            assert card.seal == card_seal(card.coefficients)


@pytest.mark.parametrize(
    ("column", "value"),
    [
        ("update_record", '{"compass": NaN}'),
        ("update_record", "not json"),
        ("correctors", '{"b_magnets": {"count": "many"}}'),
        ("issued", "last Tuesday"),
        ("lambda", 7.5),
        ("coef_b", "abc"),
        ("seal", "[NaN"),
    ],
)
def test_a_stored_value_that_cannot_be_read_marks_the_card_damaged(
    workspace: Workspace, column: str, value: object
) -> None:
    card = _demo_cards(workspace)[-1]
    workspace.log._db.execute(f"UPDATE card SET {column} = ? WHERE id = ?", (value, card.id))
    cards = _demo_cards(workspace)  # the log still lists every card…
    assert len(cards) == 3
    with pytest.raises(DamagedCardError, match="damaged"):  # …but this one is never used
        workspace.card_context(card.id)
    assert len(workspace.history(card.compass_id).points) == 2  # not drawn as zeros
    workspace.tree()  # the navigator is built all the same


def test_a_reading_stored_as_nan_refuses_the_card_not_the_program(workspace: Workspace) -> None:
    card = _demo_cards(workspace)[0]
    workspace.log._db.execute(
        "UPDATE observation SET forces = '[NaN]' WHERE survey_id = ? AND phase = 'residual'",
        (card.survey_id,),
    )
    with pytest.raises(DamagedCardError, match="cannot be read"):
        workspace.card_context(card.id)
