"""The history of a compass's cards: drift is measured against the card in force before."""

from __future__ import annotations

import datetime as dt

import pytest

from compass_gui.core.coefficients import ExactCoefficients
from compass_gui.core.history import card_history
from compass_gui.core.records import Card, UpdateRecord

TODAY = dt.date(2026, 12, 13)
FULL = ExactCoefficients.from_degrees(A=0.2, B=1.0, C=-0.5, D=1.5, E=0.3)


def _update(card_id: int, previous_id: int, found_b: float, *, adjusted: bool) -> Card:
    """An update that found B at ``found_b`` (C unchanged); the table keeps the card or takes B as found."""
    found = FULL.degrees() | {"B": found_b}
    record = UpdateRecord(
        63.0, 2.0, 40.0, 44.0, found_b, -0.5, 1.0 - found_b, 0.0, adjusted, "transit"
    )
    coefficients = FULL if adjusted else ExactCoefficients.from_degrees(**found)
    return Card(
        1, dt.date(2026, 6, 1), "update", coefficients, 0.88, previous_id=previous_id,
        update=record, id=card_id,
    )  # fmt: skip


def _full(card_id: int = 1) -> Card:
    return Card(1, dt.date(2025, 6, 1), "full", FULL, 0.88, id=card_id)


@pytest.mark.parametrize("adjusted", [True, False])
def test_b_as_found_is_compared_with_the_card_in_force_before(adjusted: bool) -> None:
    # B found 2.8° above the card's 1.0°, tolerance 1°: marked, whether or not it was restored
    history = card_history([_full(), _update(2, 1, 3.8, adjusted=adjusted)], TODAY)
    point = history.points[-1]
    assert point.moved_deg["B"] == pytest.approx(2.8)
    assert point.moved_deg["C"] == pytest.approx(0.0, abs=1e-12)
    assert point.drifted == ("B",)


def test_a_small_move_is_not_marked() -> None:
    history = card_history([_full(), _update(2, 1, 1.6, adjusted=False)], TODAY)
    assert history.points[-1].drifted == ()
    assert history.points[-1].moved_deg["B"] == pytest.approx(0.6)


def test_full_compensations_compare_every_coefficient_with_the_card_before() -> None:
    second = Card(
        1, dt.date(2026, 1, 1), "full", ExactCoefficients.from_degrees(
            A=0.2, B=1.0, C=-0.5, D=3.0, E=0.3
        ), 0.88, id=2,
    )  # fmt: skip
    history = card_history([second, _full()], TODAY)  # any order: sorted by date
    assert history.points[0].moved_deg == {}
    assert history.points[1].moved_deg["D"] == pytest.approx(1.5)
    assert history.points[1].drifted == ("D",)
