"""The history shows how the compass error book's B and C moved since the card, check by check."""

from __future__ import annotations

import datetime as dt
import math
from pathlib import Path

import pytest
from PySide6.QtCore import Qt
from PySide6.QtGui import QColor
from pytestqt.qtbot import QtBot

from compass_gui.ui.main_window import MainWindow
from tests.ui.test_book_view import (
    _book,
    _card_deviation,
    _own_vessel,
    _typed,
    add_checks_b_moved,
)

HEADINGS = (0.0, 90.0, 180.0, 270.0, 45.0, 135.0, 225.0)  # then 315° typed: eight checks
LEGEND = "B, C by the compass error book"


def _drifting_checks(window: MainWindow, compass_id: int, moved_b: float = 3.0) -> None:
    """Checks a watch apart as if B grew steadily from the card's by up to ``moved_b`` degrees."""
    start = dt.datetime.now(dt.UTC) - dt.timedelta(hours=4 * len(HEADINGS))
    count = len(HEADINGS)
    moved = [moved_b * (k + 1) / (count + 1) for k in range(count)]
    times = [start + dt.timedelta(hours=4 * k) for k in range(count)]
    add_checks_b_moved(window, compass_id, HEADINGS, moved, times)


def test_the_history_draws_the_books_b_and_c_at_each_check_since_the_card(
    window: MainWindow, qtbot: QtBot, tmp_path: Path
) -> None:
    compass_id = _own_vessel(window, tmp_path)
    view = _book(window)
    _drifting_checks(window, compass_id)
    moved = 3.0 * math.sin(math.radians(315.0))
    _typed(qtbot, view, compass="315", deviation=f"{_card_deviation(window, 315.0) + moved:.2f}")
    qtbot.keyClick(view.editor.edits["deviation"], Qt.Key.Key_Return)
    assert len(window.workspace.checks_since_card(compass_id)) == 8

    window.tabs.setCurrentWidget(window.history_view)
    plot = window.history_view.plot
    expected = window.workspace.book_history(compass_id)
    # the first check alone cannot separate B and C: every later one gives a point
    assert len(expected) == 7
    assert plot.book_points() == len(expected)
    for name in ("B", "C"):
        x, y, sigma = plot.book_data(name)
        assert x == pytest.approx([when.timestamp() for when, _ in expected])
        assert y == pytest.approx([getattr(e, f"{name}_deg") for _, e in expected])
        assert sigma == pytest.approx([getattr(e, f"std_{name}_deg") for _, e in expected])
    # the last is the book's estimate now, as the book tab and the summary line say
    verdict = view.verdict
    assert verdict is not None and verdict.estimate is not None
    assert expected[-1][1].B_deg == pytest.approx(verdict.estimate.B_deg)
    assert expected[-1][1].C_deg == pytest.approx(verdict.estimate.C_deg)
    line = window.history_view.book_line.text()
    assert f"B {window.workspace.options().deviation(verdict.estimate.B_deg, 2)}" in line
    assert "from 8 checks" in line
    # B drifts: the estimate (from every check since the card) moves up towards the card's + 3°
    card = window.workspace.current_card_context(compass_id)
    assert card is not None
    card_b = card.card.coefficients.degrees()["B"]
    _, b_values, _ = plot.book_data("B")
    assert 1.0 < b_values[-1] - card_b < 3.0
    assert b_values[-1] > b_values[0] + 0.5
    # one legend entry for both series
    legend = plot.coefficients.legend
    assert [label.text for _, label in legend.items].count(LEGEND) == 1


def test_the_books_series_follow_the_palette_and_leave_with_the_checks(
    window: MainWindow, qtbot: QtBot, tmp_path: Path
) -> None:
    compass_id = _own_vessel(window, tmp_path)
    view = _book(window)
    _drifting_checks(window, compass_id)
    view.reload()
    view.book_changed.emit()
    window.tabs.setCurrentWidget(window.history_view)
    plot = window.history_view.plot
    assert plot.book_points() == len(window.workspace.book_history(compass_id)) == 6

    def colours() -> tuple[str, str]:
        return tuple(  # type: ignore[return-value]
            QColor(plot.book_series[name].opts["pen"].color()).name() for name in ("B", "C")
        )

    assert colours() == tuple(window.palettes.colours.series[1:3])
    window.palettes.apply("night")
    try:
        assert colours() == tuple(window.palettes.colours.series[1:3])
        assert (
            QColor(plot.book_bars["C"].opts["pen"].color()).name()
            == (window.palettes.colours.series[2])
        )
    finally:
        window.palettes.apply("day")

    # every check left out: no estimate, no series
    window.tabs.setCurrentWidget(view)
    for check in window.workspace.checks_since_card(compass_id):
        window.workspace.set_check_excluded(check.key, True)
    view.reload()
    view.book_changed.emit()
    window.tabs.setCurrentWidget(window.history_view)
    assert plot.book_points() == 0
    assert not window.history_view.book_line.isVisibleTo(window.history_view)
