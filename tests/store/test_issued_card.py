"""The log hands out a card with its number, the card before it and whether it is in force: computed once, here."""

from __future__ import annotations

import datetime as dt
from pathlib import Path

from compass_gui.core.records import MAIN_PHASE, main_observations
from compass_gui.store.log import CompassLog
from compass_gui.survey.demo import seed_demo

TODAY = dt.date(2026, 12, 13)


def test_issued_cards_are_numbered_and_linked_to_the_card_before(tmp_path: Path) -> None:
    with CompassLog.open(tmp_path) as log:
        demo = seed_demo(log, TODAY)
        (compass,) = log.compasses(demo.id)
        cards = log.cards(compass.id)
        issued = [log.issued_card(c.id) for c in cards]
        assert [i.number for i in issued] == [1, 2, 3]
        assert issued[0].previous is None
        assert issued[2].previous == (2, cards[1].issued.isoformat())
        assert [i.is_current for i in issued] == [False, False, True]
        assert issued[0].vessel == demo and issued[0].compass == compass
        assert len(issued[0].observations) == 8  # the residual swing the card was made from
        assert issued[0].model.coefficients == cards[0].coefficients
        record = log.survey_record(cards[0].survey_id)
        assert record.survey.id == cards[0].survey_id and record.vessel == demo
        assert list(issued[0].observations) == main_observations(record.log, record.survey.kind)


def test_one_table_of_main_phases() -> None:
    assert MAIN_PHASE == {"full": "residual", "lambda": "ship", "update": "update"}
