"""A compass's cards over time: drift of the coefficients and the age of the card.

After a storm, ice or a cargo of steel, B and C move. The history puts every
card's coefficients side by side and marks what deserves a look: a card older
than the limit, a coefficient that moved more than the tolerance (between
two cards, or as found by a single-heading update before it was restored).
"""

from __future__ import annotations

import datetime as dt
from collections.abc import Sequence
from dataclasses import dataclass

from compass_gui.core.coefficients import COEFFICIENT_NAMES
from compass_gui.core.records import Card

__all__ = ["CardHistory", "HistoryPoint", "card_history"]


@dataclass(frozen=True)
class HistoryPoint:
    """One card in the history: its coefficients (degrees) and what changed."""

    card: Card
    coefficients_deg: dict[str, float]
    moved_deg: dict[str, float]  # how far each coefficient moved from the card in force before
    drifted: tuple[str, ...]  # names of coefficients that moved beyond the tolerance

    @property
    def found_deg(self) -> dict[str, float] | None:
        """B and C as a single-heading update found them, before any adjustment."""
        if self.card.update is None:
            return None
        return {"B": self.card.update.found_B_deg, "C": self.card.update.found_C_deg}


@dataclass(frozen=True)
class CardHistory:
    points: tuple[HistoryPoint, ...]
    today: dt.date
    age_limit_days: int

    @property
    def current(self) -> HistoryPoint | None:
        return self.points[-1] if self.points else None

    @property
    def age_days(self) -> int | None:
        return self.current.card.age_days(self.today) if self.current else None

    @property
    def is_old(self) -> bool:
        """The card in force is older than the limit, or past its validity."""
        if self.current is None:
            return False
        card = self.current.card
        expired = card.valid_until is not None and card.valid_until < self.today
        return expired or card.age_days(self.today) > self.age_limit_days

    def series(self, name: str) -> list[tuple[dt.date, float]]:
        """(date, value) of one coefficient (degrees) or of ``"lambda"`` across the cards."""
        if name == "lambda":
            return [(p.card.issued, p.card.lam) for p in self.points if p.card.lam is not None]
        return [(p.card.issued, p.coefficients_deg[name]) for p in self.points]


def card_history(
    cards: Sequence[Card],
    today: dt.date,
    *,
    age_limit_days: int = 365,
    drift_tolerance_deg: float = 1.0,
) -> CardHistory:
    """The history of a compass's cards (oldest first).

    A coefficient has *moved* by the difference from the card in force before:
    for a single-heading update, B and C as found against that card's (the
    one it updated, else the card before it), whether or not the correctors
    were then moved; for any other card, every coefficient against the card
    before it.
    """
    ordered = sorted(cards, key=lambda c: (c.issued, c.id or 0))
    by_id = {card.id: card for card in ordered if card.id is not None}
    points: list[HistoryPoint] = []
    previous: Card | None = None
    for card in ordered:
        values = card.coefficients.degrees()
        moved: dict[str, float] = {}
        if card.update is not None:
            before = by_id.get(card.previous_id, previous) if card.previous_id else previous
            base = before.coefficients.degrees() if before is not None else values
            moved = {
                "B": card.update.found_B_deg - base["B"],
                "C": card.update.found_C_deg - base["C"],
            }
        elif previous is not None:
            base = previous.coefficients.degrees()
            moved = {name: values[name] - base[name] for name in COEFFICIENT_NAMES}
        drifted = tuple(name for name, change in moved.items() if abs(change) > drift_tolerance_deg)
        points.append(HistoryPoint(card, values, moved, drifted))
        previous = card
    return CardHistory(tuple(points), today, age_limit_days)
