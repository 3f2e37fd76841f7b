"""Error analysis of the single-heading update: m_B and m_C against compass heading (the seed's Fig. 1).

On screen they are "the expected errors of B and C"; the equations are in the
manual and the printed report.

The analytic curves (eq. 16, with the card's exact sensitivities) draw at
once; the Monte Carlo check runs off the GUI thread and is drawn over them.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING, cast

import numpy as np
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
from compass_gui.core.i18n import format_text
from compass_gui.core.records import IssuedCard
from compass_gui.ui.lazy_plot import LazyPlot
from compass_gui.ui.numbers import DecimalSpinBox
from compass_gui.ui.palettes import PaletteManager
from compass_gui.ui.tasks import TaskRunner

if TYPE_CHECKING:
    from compass_gui.ui.plots import ErrorPlot

__all__ = ["AccuracyView"]

HEADINGS = np.arange(0.0, 360.0, 5.0)
MC_HEADINGS = np.arange(0.0, 360.0, 15.0)


def _error_plot(palettes: PaletteManager) -> QWidget:
    from compass_gui.ui.plots import ErrorPlot  # pyqtgraph: after the first paint

    return ErrorPlot(palettes)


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
            box = DecimalSpinBox()  # "0.5" and "0,5" alike, in every language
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
        self.m_delta.setToolTip(self.tr("Expected error of the deviation observed, in degrees"))
        self.m_force.setToolTip(
            self.tr("Expected error of a deflector reading aboard, in per cent")
        )
        self.m_shore.setToolTip(
            self.tr("Expected error of the deflector reading ashore, in per cent")
        )
        self.m_lambda.setToolTip(self.tr("How well λ is known, in per cent"))
        intro = QLabel(self.tr("<b>Your instruments</b> — expected errors:"))
        form = QFormLayout()
        form.setRowWrapPolicy(QFormLayout.RowWrapPolicy.WrapLongRows)
        form.addRow(intro)
        form.addRow(self.tr("Deviation &observed:"), self.m_delta)
        form.addRow(self.tr("Deflector a&board:"), self.m_force)
        form.addRow(self.tr("Deflector a&shore:"), self.m_shore)
        form.addRow(self.tr("λ &known to:"), self.m_lambda)
        form.addRow(self.tr("T&rials per heading:"), self.trials)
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
        side_widget.setMinimumWidth(260)
        side_widget.setMaximumWidth(340)

        self.plot_slot = LazyPlot(lambda: _error_plot(palettes), palettes)

        layout = QHBoxLayout(self)
        layout.addWidget(side_widget)
        layout.addWidget(self.plot_slot, 1)
        self._recompute()

    def plot_widget(self) -> ErrorPlot:
        """The plot, built now if the window has not been painted yet (it is built after that)."""
        return cast("ErrorPlot", self.plot_slot.widget())

    @property
    def plot(self) -> ErrorPlot:
        """The plot (built now if it was not yet): :meth:`plot_widget`."""
        return self.plot_widget()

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

        self._tasks.run(
            self.tr("Monte Carlo check of the expected errors of B and C"), work, done, failed
        )

    def _redraw(self) -> None:
        analytic = self.analytic
        if analytic is None:
            return
        self.plot_slot.call("show_errors", analytic, self.simulated)
        best, worst = analytic.best_heading(), analytic.worst_heading()
        text = [
            format_text(
                self.tr(
                    "Expected error of B: {b_low:.2f}° to {b_high:.2f}°, of C: {c_low:.2f}° to {c_high:.2f}°, depending on the heading."
                ),
                b_low=float(analytic.m_B_deg.min()),
                b_high=float(analytic.m_B_deg.max()),
                c_low=float(analytic.m_C_deg.min()),
                c_high=float(analytic.m_C_deg.max()),
            ),
            format_text(
                self.tr("Combined expected error of B and C: {value:.2f}°."),
                value=float(analytic.M_deg.max()),
            ),
            self.tr(
                "Best heading for an update with these instruments: {best}; worst: {worst} (the dashed lines)."
            ).format(best=format_heading(best, 0), worst=format_heading(worst, 0)),
        ]
        if self.simulated is not None:
            analytic_at = update_errors(
                self.simulated.compass_deg, self.errors(), coefficients=self._coefficients
            )
            gap = self.simulated.largest_gap(analytic_at)
            text.append(
                format_text(
                    self.tr("The Monte Carlo check agrees within {gap:.3f}°."), gap=float(gap)
                )
            )
        self.result.setText("\n".join(text))
