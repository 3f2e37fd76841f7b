"""The interactive plots: the deviation curve of a card, a compass's history, the update's errors.

Views take model objects (a card context, a card history, the errors of an
update) and redraw when given new ones or when the palette changes. The
numbers come from the core. Importing this module imports pyqtgraph (a
quarter of a second): the views reach it through
:class:`compass_gui.ui.lazy_plot.LazyPlot`, once the window has been painted.
"""

from __future__ import annotations

import datetime as dt
import math
from collections.abc import Sequence

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, Qt
from PySide6.QtGui import QColor, QFont

from compass_gui.core.accuracy import UpdateErrors
from compass_gui.core.book import BookEstimate
from compass_gui.core.history import CardHistory
from compass_gui.core.i18n import decimal_separator, number
from compass_gui.core.model import DeviationModel
from compass_gui.core.records import CompassCheck, IssuedCard
from compass_gui.core.swing import Observation
from compass_gui.ui.palettes import Colours, PaletteManager

__all__ = [
    "DecimalAxis",
    "DeviationPlot",
    "ErrorPlot",
    "HistoryPlot",
    "colour_legend",
    "style_axes",
    "timestamp",
]

pg.setConfigOptions(antialias=True)
# pyqtgraph's own word on a plot (its scene's context menu), translated in pyqtgraph's context
QT_TRANSLATE_NOOP("GraphicsScene", "Export...")
_CURVE_HEADINGS = np.arange(0.0, 360.5, 1.0)
_HEADING_TICKS = [[(h, f"{h % 360:03d}") for h in range(0, 361, 45)]]


def timestamp(day: dt.date) -> float:
    """Seconds since the epoch at noon of the day (DST never moves a card to another day)."""
    return dt.datetime.combine(day, dt.time(12, 0)).timestamp()


class DecimalAxis(pg.AxisItem):
    """An axis whose tick labels have the language's decimal separator (3,5 in Russian and Polish).

    With the decimal point (English) it is pyqtgraph's own axis: nothing more is done.
    """

    def tickStrings(self, values: list[float], scale: float, spacing: float) -> list[str]:  # noqa: N802 - pyqtgraph's name
        if self.logMode or decimal_separator() == ".":
            return super().tickStrings(values, scale, spacing)
        places = max(0, math.ceil(-math.log10(spacing * scale)))
        strings = []
        for value in values:
            shown = value * scale
            if abs(shown) < 0.001 or abs(shown) >= 10000:
                strings.append(number(shown, "g"))
            else:
                strings.append(number(shown, f".{places}f"))
        return strings


def colour_legend(legend: pg.LegendItem | None, colour: str) -> None:
    """Recolour a legend's labels (pyqtgraph sets the colour but does not redraw them)."""
    if legend is None:
        return
    legend.setLabelTextColor(colour)
    for _, label in legend.items:
        label.setText(label.text)


def no_si_prefix(plot: pg.PlotItem) -> None:
    """Degrees and λ take no SI prefix ("m°" is not a unit), and each relabelling cost a re-layout."""
    for name in ("left", "bottom", "right", "top"):
        plot.getAxis(name).enableAutoSIPrefix(False)


def style_axes(plot: pg.PlotItem, colours: Colours) -> None:
    for name in ("left", "bottom", "right", "top"):
        axis = plot.getAxis(name)
        axis.setPen(pg.mkPen(colours.plot_foreground))
        axis.setTextPen(pg.mkPen(colours.plot_foreground))
    plot.showGrid(x=True, y=True, alpha=colours.grid_alpha)


class DeviationPlot(pg.PlotWidget):
    """δ against compass heading from the exact model, with the observed points and their residuals."""

    def __init__(self, palettes: PaletteManager, parent: object = None) -> None:
        # no menu: not even built (9 ms a plot)
        super().__init__(parent, enableMenu=False, axisItems={"left": DecimalAxis("left")})
        self._palettes = palettes
        self._model: DeviationModel | None = None
        self._second: DeviationModel | None = None
        self._observations: tuple[Observation, ...] = ()
        self._checks: tuple[CompassCheck, ...] = ()
        self._tolerance = 3.0
        plot = self.getPlotItem()
        no_si_prefix(plot)
        plot.setLabel("bottom", QCoreApplication.translate("plots", "Compass heading"), units="°")
        plot.setLabel(
            "left", QCoreApplication.translate("plots", "Deviation, easterly +"), units="°"
        )
        plot.getAxis("bottom").setTicks(_HEADING_TICKS)
        plot.setXRange(0, 360, padding=0.02)
        plot.setMenuEnabled(False)
        plot.hideButtons()
        self.setMinimumHeight(220)
        self.curve = plot.plot([], [])
        self.second_curve = plot.plot([], [])
        self.points = pg.ScatterPlotItem(size=8)
        self.residuals = pg.PlotDataItem([], [], connect="pairs")
        plot.addItem(self.residuals)
        plot.addItem(self.points)
        # the compass error book's checks since the card: diamonds (hollow: left out)
        self.checks = pg.ScatterPlotItem(size=11, symbol="d")
        plot.addItem(self.checks)
        self._zero = pg.InfiniteLine(pos=0.0, angle=0)
        plot.addItem(self._zero)
        self._bands = [pg.InfiniteLine(pos=sign * self._tolerance, angle=0) for sign in (1, -1)]
        for band in self._bands:
            plot.addItem(band)
        palettes.changed.connect(self._restyle)
        self._restyle(palettes.colours)

    def show_card(self, context: IssuedCard | None, tolerance_deg: float = 3.0) -> None:
        self.show_curve(
            context.model if context else None,
            context.observations if context else (),
            tolerance_deg,
        )

    def show_checks(self, checks: Sequence[CompassCheck]) -> None:
        """The book's checks as points on the card's curve (those left out hollow)."""
        self._checks = tuple(checks)
        self._redraw()

    def check_count(self) -> int:
        """How many of the book's checks are drawn."""
        x, _ = self.checks.getData()
        return 0 if x is None else len(x)

    def show_curve(
        self,
        model: DeviationModel | None,
        observations: Sequence[Observation] = (),
        tolerance_deg: float = 3.0,
        *,
        second: DeviationModel | None = None,
    ) -> None:
        """The curve of ``model`` with the observed points (and a second curve to compare, dashed)."""
        self._model = model
        self._observations = tuple(observations)
        self._second = second
        self._tolerance = tolerance_deg
        self._redraw()

    def _restyle(self, colours: Colours) -> None:
        self.setBackground(colours.plot_background)
        style_axes(self.getPlotItem(), colours)
        self._zero.setPen(pg.mkPen(colours.plot_foreground, width=1))
        for band in self._bands:
            band.setPen(pg.mkPen(colours.warning, width=1, style=Qt.PenStyle.DashLine))
        self._redraw()

    def _redraw(self) -> None:
        colours = self._palettes.colours
        model = self._model
        for sign, band in zip((1, -1), self._bands, strict=True):
            band.setPos(sign * self._tolerance)
        if model is None:
            for item in (self.curve, self.second_curve, self.points, self.residuals, self.checks):
                item.setData([], [])
            return
        deviation, _ = model.deviation_by_compass(_CURVE_HEADINGS)
        self.curve.setData(_CURVE_HEADINGS, deviation, pen=pg.mkPen(colours.curve, width=2))
        if self._second is not None:
            other, _ = self._second.deviation_by_compass(_CURVE_HEADINGS)
            self.second_curve.setData(
                _CURVE_HEADINGS,
                other,
                pen=pg.mkPen(colours.residual, width=2, style=Qt.PenStyle.DashLine),
            )
            deviation = np.concatenate([deviation, other])
        else:
            self.second_curve.setData([], [])
        observed = [o for o in self._observations if o.deviation_deg is not None]
        if observed:
            x = np.array([o.compass_deg for o in observed])
            y = np.array([o.deviation_deg for o in observed])
            fitted, _ = model.deviation_by_compass(x)
            self.points.setData(
                x, y, brush=pg.mkBrush(colours.points), pen=pg.mkPen(colours.points)
            )
            self.residuals.setData(
                np.repeat(x, 2),
                np.column_stack([fitted, y]).ravel(),
                pen=pg.mkPen(colours.residual, width=2),
            )
        else:
            self.points.setData([], [])
            self.residuals.setData([], [])
        if self._checks:
            colour = colours.series[1]
            self.checks.setData(
                [c.compass_deg for c in self._checks],
                [c.deviation_deg for c in self._checks],
                brush=[pg.mkBrush(None if c.excluded else colour) for c in self._checks],
                pen=pg.mkPen(colour, width=1.5),
            )
            deviation = np.concatenate([deviation, [c.deviation_deg for c in self._checks]])
        else:
            self.checks.setData([], [])
        span = max(float(np.max(np.abs(deviation))), self._tolerance, 1.0) * 1.15
        self.getPlotItem().setYRange(-span, span, padding=0)


class HistoryPlot(pg.GraphicsLayoutWidget):
    """B and C (and A, D, E) of every card over time, λ below; drift and age marked."""

    NAMES = ("A", "B", "C", "D", "E")

    def __init__(self, palettes: PaletteManager, parent: object = None) -> None:
        super().__init__(parent)
        self._palettes = palettes
        self._history: CardHistory | None = None
        self.coefficients = self.addPlot(
            row=0,
            col=0,
            axisItems={"bottom": pg.DateAxisItem(), "left": DecimalAxis("left")},
            enableMenu=False,
        )
        no_si_prefix(self.coefficients)
        self.coefficients.setLabel(
            "left", QCoreApplication.translate("plots", "Coefficient"), units="°"
        )
        self.coefficients.addLegend(offset=(10, 10))
        self.lam = self.addPlot(
            row=1,
            col=0,
            axisItems={"bottom": pg.DateAxisItem(), "left": DecimalAxis("left")},
            enableMenu=False,
        )
        no_si_prefix(self.lam)
        self.lam.setLabel("left", "λ")
        self.lam.setXLink(self.coefficients)
        self.ci.layout.setRowStretchFactor(0, 3)
        self.ci.layout.setRowStretchFactor(1, 1)
        for plot in (self.coefficients, self.lam):
            plot.setMenuEnabled(False)
            plot.hideButtons()
        self.series: dict[str, pg.PlotDataItem] = {}
        for name in (*self.NAMES, "lambda"):
            target = self.lam if name == "lambda" else self.coefficients
            self.series[name] = target.plot(
                [], [], name=name if name != "lambda" else None, symbol="o", symbolSize=7
            )
        self.found = pg.ScatterPlotItem(size=10, symbol="t")
        self.found_links = pg.PlotDataItem([], [], connect="pairs")
        self.drift = pg.ScatterPlotItem(size=16, symbol="o")
        for item in (self.found_links, self.found, self.drift):
            self.coefficients.addItem(item)
        self.today_line = pg.InfiniteLine(angle=90)
        self.old_region = pg.LinearRegionItem(movable=False)
        self.coefficients.addItem(self.old_region)
        self.coefficients.addItem(self.today_line)
        # the compass error book's B and C since the card, check by check: stars joined by
        # dashed lines, with their ± 1 σ (the last is the book's estimate now); one legend entry
        self.book_bars = {
            name: pg.ErrorBarItem(x=np.array([]), y=np.array([]), height=np.array([]))
            for name in ("B", "C")
        }
        for bars in self.book_bars.values():
            self.coefficients.addItem(bars)
        self.book_series = {
            "B": self.coefficients.plot(
                [],
                [],
                name=QCoreApplication.translate("plots", "B, C by the compass error book"),
                symbol="star",
                symbolSize=12,
            ),
            "C": self.coefficients.plot([], [], symbol="star", symbolSize=12),
        }
        self._book_history: tuple[tuple[dt.datetime, BookEstimate], ...] = ()
        self.age_label = pg.TextItem(anchor=(1, 0))
        self.age_label.setFont(QFont(self.font().family(), 10))
        self.coefficients.addItem(self.age_label, ignoreBounds=True)
        palettes.changed.connect(self._restyle)
        self._restyle(palettes.colours)

    def show_history(self, history: CardHistory | None) -> None:
        self._history = history
        self._redraw()

    def show_book_history(self, history: Sequence[tuple[dt.datetime, BookEstimate]]) -> None:
        """The book's B and C (with ± 1 σ) at each check since the card, oldest first; () none."""
        self._book_history = tuple(history)
        self._redraw()

    def book_points(self) -> int:
        """How many points each of the book's series (B, C) holds: one per estimable check."""
        x, _ = self.book_series["B"].getData()
        return 0 if x is None else len(x)

    def book_data(self, name: str) -> tuple[list[float], list[float], list[float]]:
        """The book's series of ``name`` ("B" or "C") as drawn: times (s), values and 1 σ (°)."""
        x, y = self.book_series[name].getData()
        if x is None or y is None or not len(x):
            return [], [], []
        heights = self.book_bars[name].opts["height"]
        return [float(v) for v in x], [float(v) for v in y], [float(h) / 2.0 for h in heights]

    def _redraw_book(self, colours: Colours) -> list[float]:
        history = self._book_history
        if not history:
            for series in self.book_series.values():
                series.setData([], [])
            for bars in self.book_bars.values():
                bars.setData(x=np.array([]), y=np.array([]), height=np.array([]))
            return []
        x = np.array([when.timestamp() for when, _ in history])
        gaps = np.diff(np.unique(x))
        beam = min(86400.0 * 4, 0.8 * float(gaps.min())) if len(gaps) else 86400.0 * 4
        tops: list[float] = []
        for index, name in ((1, "B"), (2, "C")):
            colour = colours.series[index]
            values = np.array([getattr(e, f"{name}_deg") for _, e in history])
            sigmas = np.array([getattr(e, f"std_{name}_deg") for _, e in history])
            self.book_series[name].setData(
                x,
                values,
                pen=pg.mkPen(colour, width=1.5, style=Qt.PenStyle.DashLine),
                symbolBrush=pg.mkBrush(colour),
                symbolPen=pg.mkPen(colours.plot_foreground),
            )
            self.book_bars[name].setData(
                x=x, y=values, height=2.0 * sigmas, beam=beam, pen=pg.mkPen(colour, width=1)
            )
            tops += (values + sigmas).tolist()
        return tops

    def point_count(self, name: str) -> int:
        """How many points the series shows (one per card)."""
        x, _ = self.series[name].getData()
        return 0 if x is None else len(x)

    def _restyle(self, colours: Colours) -> None:
        self.setBackground(colours.plot_background)
        for plot in (self.coefficients, self.lam):
            style_axes(plot, colours)
        self.today_line.setPen(pg.mkPen(colours.plot_foreground, style=Qt.PenStyle.DotLine))
        warning = QColor(colours.warning)
        warning.setAlpha(40)
        self.old_region.setBrush(pg.mkBrush(warning))
        for line in self.old_region.lines:
            line.setPen(pg.mkPen(None))
        self.age_label.setColor(colours.warning)
        colour_legend(self.coefficients.legend, colours.plot_foreground)
        self._redraw()

    def _redraw(self) -> None:
        colours = self._palettes.colours
        history = self._history
        if history is None or not history.points:
            for item in self.series.values():
                item.setData([], [])
            for scatter in (self.found, self.drift):
                scatter.setData([], [])
            self.found_links.setData([], [])
            self.old_region.hide()
            self.age_label.setText("")
            self._redraw_book(colours)
            return
        book_tops = self._redraw_book(colours)
        for index, name in enumerate((*self.NAMES, "lambda")):
            data = history.series(name)
            colour = colours.series[index]
            width = 3 if name in ("B", "C") else 1
            self.series[name].setData(
                [timestamp(day) for day, _ in data],
                [value for _, value in data],
                pen=pg.mkPen(colour, width=width),
                symbolBrush=pg.mkBrush(colour),
                symbolPen=pg.mkPen(colour),
            )
        found_x, found_y, links_x, links_y, drift_x, drift_y = [], [], [], [], [], []
        for point in history.points:
            x = timestamp(point.card.issued)
            if point.found_deg is not None:
                for name, value in point.found_deg.items():
                    found_x.append(x)
                    found_y.append(value)
                    links_x += [x, x]
                    links_y += [point.coefficients_deg[name], value]
            for name in point.drifted:
                drift_x.append(x)
                drift_y.append(
                    point.found_deg[name]
                    if point.found_deg and name in point.found_deg
                    else point.coefficients_deg[name]
                )
        self.found.setData(
            found_x,
            found_y,
            brush=pg.mkBrush(None),
            pen=pg.mkPen(colours.plot_foreground, width=1.5),
        )
        self.found_links.setData(
            links_x, links_y, pen=pg.mkPen(colours.plot_foreground, style=Qt.PenStyle.DashLine)
        )
        self.drift.setData(
            drift_x, drift_y, brush=pg.mkBrush(None), pen=pg.mkPen(colours.warning, width=2.5)
        )
        today = timestamp(history.today)
        self.today_line.setPos(today)
        current = history.current
        assert current is not None
        limit = current.card.issued + dt.timedelta(days=history.age_limit_days)
        if current.card.valid_until is not None:
            limit = min(limit, current.card.valid_until)
        if history.is_old:
            self.old_region.setRegion((timestamp(limit), today))
            self.old_region.show()
            self.age_label.setText(
                QCoreApplication.translate(
                    "plots", "card %n day(s) old", None, history.age_days or 0
                )
            )
        else:
            self.old_region.hide()
            self.age_label.setText("")
        first = timestamp(history.points[0].card.issued)
        margin = max((today - first) * 0.06, 86400.0 * 20)
        self.coefficients.setXRange(first - margin, today + margin, padding=0)
        values = [v for p in history.points for v in p.coefficients_deg.values()] + found_y
        values += book_tops
        top = max(values) if values else 1.0
        self.age_label.setPos(today, top)


class ErrorPlot(pg.PlotWidget):
    """m_B and m_C of a single-heading update against its compass heading, best and worst marked."""

    def __init__(self, palettes: PaletteManager, parent: object = None) -> None:
        super().__init__(parent, enableMenu=False, axisItems={"left": DecimalAxis("left")})
        self._palettes = palettes
        self._analytic: UpdateErrors | None = None
        self._simulated: UpdateErrors | None = None
        item = self.getPlotItem()
        no_si_prefix(item)
        item.setLabel(
            "bottom",
            QCoreApplication.translate("AccuracyView", "Compass heading of the update"),
            units="°",
        )
        item.setLabel(
            "left", QCoreApplication.translate("AccuracyView", "Error of B and C"), units="°"
        )
        item.getAxis("bottom").setTicks(_HEADING_TICKS)
        item.setXRange(0, 360, padding=0.01)
        item.setMenuEnabled(False)
        item.hideButtons()
        self.legend = item.addLegend(offset=(-10, 10))
        self.curve_b = item.plot(
            [], [], name=QCoreApplication.translate("AccuracyView", "expected error of B")
        )
        self.curve_c = item.plot(
            [], [], name=QCoreApplication.translate("AccuracyView", "expected error of C")
        )
        self.mc_b = pg.ScatterPlotItem(
            size=7,
            symbol="o",
            name=QCoreApplication.translate("AccuracyView", "error of B, simulated"),
        )
        self.mc_c = pg.ScatterPlotItem(
            size=7,
            symbol="s",
            name=QCoreApplication.translate("AccuracyView", "error of C, simulated"),
        )
        item.addItem(self.mc_b)
        item.addItem(self.mc_c)
        self.best_line = pg.InfiniteLine(angle=90)
        self.worst_line = pg.InfiniteLine(angle=90)
        item.addItem(self.best_line)
        item.addItem(self.worst_line)
        palettes.changed.connect(self._restyle)
        self._restyle(palettes.colours)

    def show_errors(self, analytic: UpdateErrors | None, simulated: UpdateErrors | None) -> None:
        """The analytic curves (eq. 16) and, when there is one, the Monte Carlo check over them."""
        self._analytic = analytic
        self._simulated = simulated
        self._redraw()

    def _restyle(self, colours: Colours) -> None:
        self.setBackground(colours.plot_background)
        style_axes(self.getPlotItem(), colours)
        colour_legend(self.legend, colours.plot_foreground)
        self.best_line.setPen(pg.mkPen(colours.good, width=2, style=Qt.PenStyle.DashLine))
        self.worst_line.setPen(pg.mkPen(colours.warning, width=2, style=Qt.PenStyle.DashLine))
        # the legend's swatches show these before any Monte Carlo run: the palette's, not pyqtgraph's grey
        for points, colour in ((self.mc_b, colours.series[1]), (self.mc_c, colours.series[2])):
            points.setBrush(pg.mkBrush(colour))
            points.setPen(pg.mkPen(colours.plot_background))
        self._redraw()

    def _redraw(self) -> None:
        colours = self._palettes.colours
        analytic = self._analytic
        if analytic is None:
            return
        self.curve_b.setData(
            analytic.compass_deg, analytic.m_B_deg, pen=pg.mkPen(colours.series[1], width=2)
        )
        self.curve_c.setData(
            analytic.compass_deg, analytic.m_C_deg, pen=pg.mkPen(colours.series[2], width=2)
        )
        simulated = self._simulated
        if simulated is not None:
            self.mc_b.setData(
                simulated.compass_deg,
                simulated.m_B_deg,
                brush=pg.mkBrush(colours.series[1]),
                pen=pg.mkPen(colours.plot_background),
            )
            self.mc_c.setData(
                simulated.compass_deg,
                simulated.m_C_deg,
                brush=pg.mkBrush(colours.series[2]),
                pen=pg.mkPen(colours.plot_background),
            )
        else:
            self.mc_b.setData([], [])
            self.mc_c.setData([], [])
        self.best_line.setPos(analytic.best_heading())
        self.worst_line.setPos(analytic.worst_heading())
        top = float(max(analytic.m_B_deg.max(), analytic.m_C_deg.max()))
        self.getPlotItem().setYRange(0.0, top * 1.45 if top > 0 else 1.0, padding=0)
