"""Error analysis of the single-heading update: m_B and m_C against compass heading (the seed's Fig. 1).

The analytic curves (eq. 16, with the card's exact sensitivities) draw at
once; the Monte Carlo check runs off the GUI thread and is drawn over them.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import Qt, Signal
from PySide6.QtWidgets import (
    QDoubleSpinBox,
    QFormLayout,
    QHBoxLayout,
    QLabel,
    QPushButton,
    QSpinBox,
    QVBoxLayout,
    QWidget,
)

from compass_gui.core.accuracy import (
    InstrumentErrors,
    UpdateErrors,
    monte_carlo_update_errors,
    update_errors,
)
from compass_gui.core.angles import format_heading
from compass_gui.core.coefficients import ExactCoefficients
from compass_gui.core.records import IssuedCard
from compass_gui.ui.palettes import Colours, PaletteManager
from compass_gui.ui.plots import colour_legend, style_axes
from compass_gui.ui.tasks import TaskRunner

__all__ = ["AccuracyView"]

HEADINGS = np.arange(0.0, 360.0, 5.0)
MC_HEADINGS = np.arange(0.0, 360.0, 15.0)


class AccuracyView(QWidget):
    print_requested = Signal()
    pdf_requested = Signal()

    def __init__(
        self, palettes: PaletteManager, tasks: TaskRunner, parent: QWidget | None = None
    ) -> None:
        super().__init__(parent)
        self._palettes = palettes
        self._tasks = tasks
        self._coefficients: ExactCoefficients | None = None
        self.analytic: UpdateErrors | None = None
        self.simulated: UpdateErrors | None = None

        def spin(value: float, decimals: int, maximum: float, suffix: str) -> QDoubleSpinBox:
            box = QDoubleSpinBox()
            box.setDecimals(decimals)
            box.setRange(0.0, maximum)
            box.setSingleStep(0.1)
            box.setValue(value)
            box.setSuffix(suffix)
            box.valueChanged.connect(self._recompute)
            return box

        self.m_delta = spin(0.5, 2, 5.0, " °")
        self.m_force = spin(1.0, 2, 20.0, " %")
        self.m_shore = spin(1.0, 2, 20.0, " %")
        self.m_lambda = spin(1.0, 2, 20.0, " %")
        self.trials = QSpinBox()
        self.trials.setRange(1000, 5_000_000)
        self.trials.setSingleStep(50_000)
        self.trials.setValue(200_000)
        self.run_button = QPushButton(self.tr("Check by &Monte Carlo"))
        self.run_button.clicked.connect(self.run_monte_carlo)
        form = QFormLayout()
        form.addRow(self.tr("Deviation error m_δ:"), self.m_delta)
        form.addRow(self.tr("Deflector aboard m_Hk/H_k:"), self.m_force)
        form.addRow(self.tr("Deflector ashore m_H/H:"), self.m_shore)
        form.addRow(self.tr("λ known to m_λ/λ:"), self.m_lambda)
        form.addRow(self.tr("Trials per heading:"), self.trials)
        form.addRow(self.run_button)
        self.print_button = QPushButton(self.tr("&Print the plot…"))
        self.pdf_button = QPushButton(self.tr("Save the plot as P&DF…"))
        self.print_button.clicked.connect(self.print_requested)
        self.pdf_button.clicked.connect(self.pdf_requested)
        buttons = QHBoxLayout()
        buttons.addWidget(self.print_button)
        buttons.addWidget(self.pdf_button)
        form.addRow(buttons)
        self.result = QLabel()
        self.result.setTextFormat(Qt.TextFormat.PlainText)  # a failure's message is shown as is
        self.result.setWordWrap(True)
        side = QVBoxLayout()
        side.addLayout(form)
        side.addWidget(self.result)
        side.addStretch(1)
        side_widget = QWidget()
        side_widget.setLayout(side)
        side_widget.setMaximumWidth(340)

        self.plot = pg.PlotWidget()
        item = self.plot.getPlotItem()
        item.setLabel("bottom", self.tr("Compass heading of the update"), units="°")
        item.setLabel("left", self.tr("Error of B and C"), units="°")
        item.getAxis("bottom").setTicks([[(h, f"{h % 360:03d}") for h in range(0, 361, 45)]])
        item.setXRange(0, 360, padding=0.01)
        item.setMenuEnabled(False)
        item.hideButtons()
        self.legend = item.addLegend(offset=(-10, 10))
        self.curve_b = item.plot([], [], name="m_B")
        self.curve_c = item.plot([], [], name="m_C")
        self.mc_b = pg.ScatterPlotItem(size=7, symbol="o", name="m_B (Monte Carlo)")
        self.mc_c = pg.ScatterPlotItem(size=7, symbol="s", name="m_C (Monte Carlo)")
        item.addItem(self.mc_b)
        item.addItem(self.mc_c)
        self.best_line = pg.InfiniteLine(angle=90)
        self.worst_line = pg.InfiniteLine(angle=90)
        item.addItem(self.best_line)
        item.addItem(self.worst_line)

        layout = QHBoxLayout(self)
        layout.addWidget(side_widget)
        layout.addWidget(self.plot, 1)
        palettes.changed.connect(self._restyle)
        self._restyle(palettes.colours)
        self._recompute()

    def errors(self) -> InstrumentErrors:
        return InstrumentErrors(
            self.m_delta.value(),
            self.m_force.value() / 100.0,
            self.m_shore.value() / 100.0,
            self.m_lambda.value() / 100.0,
        )

    def set_context(self, context: IssuedCard | None) -> None:
        self._coefficients = context.card.coefficients if context is not None else None
        self._recompute()

    def _recompute(self) -> None:
        self.analytic = update_errors(HEADINGS, self.errors(), coefficients=self._coefficients)
        self.simulated = None
        self._redraw()

    def run_monte_carlo(self, *, on_finished: Callable[[], None] | None = None) -> None:
        errors = self.errors()
        trials = self.trials.value()
        coefficients = self._coefficients
        self.run_button.setEnabled(False)

        def work(progress: Callable[[float], None]) -> UpdateErrors:
            return monte_carlo_update_errors(
                MC_HEADINGS, errors, trials, coefficients=coefficients, progress=progress
            )

        def done(result: UpdateErrors) -> None:
            self.run_button.setEnabled(True)
            if errors == self.errors() and coefficients == self._coefficients:
                self.simulated = result
                self._redraw()
            if on_finished:
                on_finished()

        def failed(message: str) -> None:
            self.run_button.setEnabled(True)
            self.result.setText(
                self.tr("The Monte Carlo check failed: {message}").format(message=message)
            )

        self._tasks.run(self.tr("Monte Carlo check of m_B, m_C"), work, done, failed)

    def _restyle(self, colours: Colours) -> None:
        self.plot.setBackground(colours.plot_background)
        style_axes(self.plot.getPlotItem(), colours)
        colour_legend(self.legend, colours.plot_foreground)
        self.best_line.setPen(pg.mkPen(colours.good, width=2, style=Qt.PenStyle.DashLine))
        self.worst_line.setPen(pg.mkPen(colours.warning, width=2, style=Qt.PenStyle.DashLine))
        self._redraw()

    def _redraw(self) -> None:
        colours = self._palettes.colours
        analytic = self.analytic
        if analytic is None:
            return
        self.curve_b.setData(
            analytic.compass_deg, analytic.m_B_deg, pen=pg.mkPen(colours.series[1], width=2)
        )
        self.curve_c.setData(
            analytic.compass_deg, analytic.m_C_deg, pen=pg.mkPen(colours.series[2], width=2)
        )
        if self.simulated is not None:
            self.mc_b.setData(
                self.simulated.compass_deg,
                self.simulated.m_B_deg,
                brush=pg.mkBrush(colours.series[1]),
                pen=pg.mkPen(colours.plot_background),
            )
            self.mc_c.setData(
                self.simulated.compass_deg,
                self.simulated.m_C_deg,
                brush=pg.mkBrush(colours.series[2]),
                pen=pg.mkPen(colours.plot_background),
            )
        else:
            self.mc_b.setData([], [])
            self.mc_c.setData([], [])
        best, worst = analytic.best_heading(), analytic.worst_heading()
        self.best_line.setPos(best)
        self.worst_line.setPos(worst)
        top = float(max(analytic.m_B_deg.max(), analytic.m_C_deg.max()))
        self.plot.getPlotItem().setYRange(0.0, top * 1.45 if top > 0 else 1.0, padding=0)
        text = [
            self.tr("M_δ = {value:.2f}° (eq. 18).").format(value=float(analytic.M_deg.max())),
            self.tr(
                "Best heading for an update with these instruments: {best} (green); worst: {worst} (red)."
            ).format(best=format_heading(best, 0), worst=format_heading(worst, 0)),
        ]
        if self.simulated is not None:
            analytic_at = update_errors(
                self.simulated.compass_deg, self.errors(), coefficients=self._coefficients
            )
            gap = self.simulated.largest_gap(analytic_at)
            text.append(self.tr("Monte Carlo agrees within {gap:.3f}°.").format(gap=gap))
        self.result.setText("\n".join(text))
