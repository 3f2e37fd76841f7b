"""The history of a compass: every card's coefficients over time, drift and age marked."""

from __future__ import annotations

import datetime as dt
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING, Any, cast

from PySide6.QtCore import Qt
from PySide6.QtGui import QColor
from PySide6.QtWidgets import (
    QAbstractItemView,
    QHeaderView,
    QLabel,
    QSplitter,
    QTableWidget,
    QTableWidgetItem,
    QVBoxLayout,
    QWidget,
)

from compass_gui.core.coefficients import COEFFICIENT_NAMES
from compass_gui.core.errors import CompassError
from compass_gui.core.history import CardHistory
from compass_gui.core.i18n import format_text, number
from compass_gui.survey.workspace import DisplayOptions, StoreError
from compass_gui.ui.lazy_plot import LazyPlot
from compass_gui.ui.palettes import PaletteManager

if TYPE_CHECKING:
    from compass_gui.core.book import BookEstimate
    from compass_gui.ui.plots import HistoryPlot

__all__ = ["HistoryView"]


def _history_plot(palettes: PaletteManager) -> QWidget:
    from compass_gui.ui.plots import HistoryPlot  # pyqtgraph: after the first paint

    return HistoryPlot(palettes)


class HistoryView(QWidget):
    def __init__(self, palettes: PaletteManager, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self._palettes = palettes
        self.summary = QLabel()
        self.summary.setWordWrap(True)
        self.summary.setTextFormat(Qt.TextFormat.PlainText)
        self.plot_slot = LazyPlot(lambda: _history_plot(palettes), palettes)
        self.table = QTableWidget(0, 9)
        self.table.setHorizontalHeaderLabels(
            [
                self.tr("Issued"),
                self.tr("Card"),
                *(f"{name} (°)" for name in COEFFICIENT_NAMES),
                "λ",
                self.tr("Moved since the card before"),
            ]
        )
        self.table.verticalHeader().setVisible(False)
        self.table.setEditTriggers(QAbstractItemView.EditTrigger.NoEditTriggers)
        self.table.setSelectionBehavior(QAbstractItemView.SelectionBehavior.SelectRows)
        self.table.horizontalHeader().setSectionResizeMode(QHeaderView.ResizeMode.ResizeToContents)
        self.table.horizontalHeader().setStretchLastSection(True)
        splitter = QSplitter(Qt.Orientation.Vertical)
        splitter.addWidget(self.plot_slot)
        splitter.addWidget(self.table)
        splitter.setStretchFactor(0, 3)
        splitter.setStretchFactor(1, 1)
        layout = QVBoxLayout(self)
        layout.addWidget(self.summary)
        self.book_line = QLabel()  # the book's B and C now, beside the cards'
        self.book_line.setObjectName("bookEstimate")
        self.book_line.setWordWrap(True)
        self.book_line.setTextFormat(Qt.TextFormat.PlainText)
        self.book_line.hide()
        layout.addWidget(self.book_line)
        layout.addWidget(splitter, 1)
        self._options = DisplayOptions()
        self._drifted_rows: list[int] = []  # their last cell is in the warning colour
        # the book's estimate now, and how it moved since the card (None: to be asked when shown)
        self._book_estimate: tuple[BookEstimate, dt.date] | None = None
        self._book_history: Callable[[], Sequence[tuple[dt.datetime, BookEstimate]]] | None = None
        self._book_stale = False
        palettes.changed.connect(self._recolour)

    def _recolour(self, *_: object) -> None:
        """The drift cells in the palette's warning colour, again after a palette change."""
        colour = QColor(self._palettes.colours.warning)
        last = self.table.columnCount() - 1
        for row in self._drifted_rows:
            item = self.table.item(row, last)
            if item is not None:
                item.setForeground(colour)

    def plot_widget(self) -> HistoryPlot:
        """The plot, built now if the window has not been painted yet (it is built after that)."""
        return cast("HistoryPlot", self.plot_slot.widget())

    @property
    def plot(self) -> HistoryPlot:
        """The plot (built now if it was not yet): :meth:`plot_widget`."""
        return self.plot_widget()

    def show_book_estimate(
        self,
        estimate: BookEstimate | None,
        day: dt.date | None,
        history: Callable[[], Sequence[tuple[dt.datetime, BookEstimate]]] | None = None,
    ) -> None:
        """The book's estimate of B and C (as of its newest check), said, and on the plot over time.

        ``history`` gives how the estimate moved since the card (the window passes
        Workspace.book_history for the book's compass, oldest first, the last
        being ``estimate``); it is called only when this view is shown (it costs
        about a millisecond a check). None: the estimate alone is drawn.
        """
        shown = estimate is not None and day is not None
        self._book_estimate = (estimate, day) if estimate is not None and day is not None else None
        self._book_history = history if shown else None
        self._book_stale = True
        if self.isVisible():
            self._draw_book_history()
        self.book_line.setVisible(shown)
        if estimate is None or day is None:
            self.book_line.setText("")
            return
        options = self._options
        self.book_line.setText(
            format_text(
                self.tr(
                    "The compass error book on {date}: B {b} ± {sb:.2f}°, C {c} ± {sc:.2f}° "
                    "from %n check(s) "
                    "(the stars on the plot: its estimate at each check since the card).",
                    "",
                    estimate.used,
                ),
                date=day.isoformat(),
                b=options.deviation(estimate.B_deg, 2),
                sb=float(estimate.std_B_deg),
                c=options.deviation(estimate.C_deg, 2),
                sc=float(estimate.std_C_deg),
            )
        )

    def showEvent(self, event: Any) -> None:  # noqa: N802 - Qt's name
        super().showEvent(event)
        if self._book_stale:
            self._draw_book_history()

    def _draw_book_history(self) -> None:
        self._book_stale = False
        asked = self._book_history
        history: Sequence[tuple[dt.datetime, BookEstimate]] = ()
        if asked is not None:
            try:
                history = asked()
            except (CompassError, StoreError):  # the history is a picture: never a failure
                history = ()
        if not history and self._book_estimate is not None:
            estimate, day = self._book_estimate
            history = [(dt.datetime.combine(day, dt.time(12, 0)), estimate)]
        self.plot_slot.call("show_book_history", list(history or ()))

    def show_history(self, history: CardHistory | None, options: DisplayOptions) -> None:
        self._options = options
        self.plot_slot.call("show_history", history)
        if history is None or not history.points:
            self.summary.setText(self.tr("No cards yet for this compass."))
            self.table.setRowCount(0)
            self._drifted_rows = []
            return
        kinds = {
            "full": self.tr("full compensation"),
            "update": self.tr("single-heading update"),
            "lambda": self.tr("λ"),
            "imported": self.tr("imported"),
        }
        self.table.setRowCount(len(history.points))
        drifted: list[int] = []
        for row, point in enumerate(reversed(history.points)):
            moved = ", ".join(
                f"{name} {options.deviation(change, 2)}"
                for name, change in point.moved_deg.items()
                if abs(change) >= 0.005
            )
            if point.drifted:
                moved = "⚠ " + moved
            cells = [
                point.card.issued.isoformat(),
                kinds[point.card.kind],
                *(options.deviation(point.coefficients_deg[name], 2) for name in COEFFICIENT_NAMES),
                number(point.card.lam, ".4f") if point.card.lam is not None else "—",
                moved,
            ]
            for column, text in enumerate(cells):
                self.table.setItem(row, column, QTableWidgetItem(text))
            if point.drifted:
                drifted.append(row)
        self._drifted_rows = drifted
        self._recolour()
        lines = [
            self.tr("%n card(s) since {first}.", "", len(history.points)).format(
                first=history.points[0].card.issued.isoformat()
            )
            + " "
            + self.tr(
                "The card in force is %n day(s) old (limit {limit}).", "", history.age_days or 0
            ).format(limit=history.age_limit_days)
        ]
        if history.is_old:
            lines.append(
                self.tr(
                    "⚠ The card is old: check B and C with a single-heading update, or swing the ship."
                )
            )
        beyond = [p for p in history.points if p.drifted]
        if beyond:
            last = beyond[-1]
            names = list(last.drifted)
            together = (
                self.tr("{names} and {last}").format(names=", ".join(names[:-1]), last=names[-1])
                if len(names) > 1
                else "".join(names)
            )
            lines.append(
                self.tr("⚠ On {date} {names} had moved beyond the tolerance.").format(
                    date=last.card.issued.isoformat(), names=together
                )
            )
        self.summary.setText(" ".join(lines))
