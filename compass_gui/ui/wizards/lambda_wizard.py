"""The λ wizard: the deflector ashore, then aboard on eight headings."""

from __future__ import annotations

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import QCoreApplication
from PySide6.QtWidgets import QHBoxLayout, QLineEdit, QPushButton, QWidget

from compass_gui.core.angles import format_deviation, format_heading
from compass_gui.core.errors import CompassError, InputError, error_text
from compass_gui.core.i18n import format_text, number
from compass_gui.core.shielding import LAMBDA_REQUIRED_REL
from compass_gui.survey.shielding_flow import SHIP_HEADINGS_NEEDED, LambdaFlow
from compass_gui.survey.workspace import StoreError
from compass_gui.ui.palettes import PaletteManager
from compass_gui.ui.plots import style_axes
from compass_gui.ui.text import escape
from compass_gui.ui.wizards.common import (
    EntryEditor,
    EntryListPage,
    FinishPage,
    FlowPage,
    FlowWizard,
    ObservationList,
    enter_records,
    field_here_text,
    label,
    observer_form,
)

__all__ = ["LambdaWizard", "ReadingsPage"]


def _lambda(page: FlowPage) -> LambdaFlow:
    """The flow of this wizard's pages, as its own kind."""
    flow = page.flow
    assert isinstance(flow, LambdaFlow)
    return flow


class _Start(FlowPage):
    def __init__(self, flow: LambdaFlow) -> None:
        super().__init__(
            flow,
            "start",
            self.tr("λ from the deflector"),
            self.tr(
                "The shielding coefficient λ must be known to 0.8 % for single-heading updates."
            ),
        )
        card = flow.card
        assert card is not None
        lam = number(card.lam, ".4f") if card.lam is not None else self.tr("not determined")
        self.body.addWidget(
            label(
                self.tr("<b>{vessel}</b> — {compass}<br>Card of {date}; λ now {lam}.").format(
                    vessel=escape(flow.vessel.name),
                    compass=escape(flow.compass.label),
                    date=card.issued.isoformat(),
                    lam=lam,
                ),
                rich=True,
            )
        )
        self.observer, self.place = observer_form(self, who=self.tr("&Observer:"))
        self.finish_layout()


class ReadingsPage(FlowPage):
    """Shore readings: type one or several, Add (or Enter); each is in the log at once."""

    def __init__(
        self, flow: LambdaFlow, page: str = "shore", title: str = "", subtitle: str = ""
    ) -> None:
        super().__init__(
            flow,
            page,
            title or self.tr("The deflector ashore"),
            subtitle
            or self.tr(
                "Read the deflector ashore, away from any iron, as many times as you like; the readings are averaged."
            ),
        )
        row = QHBoxLayout()
        self.entry = QLineEdit(flow.field("shore_entry"))
        self.entry.setPlaceholderText(" ".join(number(x, ".1f") for x in (44.4, 44.5)))
        self.entry.textEdited.connect(
            lambda text: (flow.set_field("shore_entry", text), self.refresh())
        )
        enter_records(self.entry, self.add)
        self.add_button = QPushButton(self.tr("&Add reading"))
        self.add_button.setAutoDefault(False)
        self.add_button.clicked.connect(self.add)
        entry_title = label(self.tr("Shore &reading(s):"), wrap=False)
        entry_title.setBuddy(self.entry)  # Alt+R: the field (and no "&" shown)
        row.addWidget(entry_title)
        row.addWidget(self.entry, 1)
        row.addWidget(self.add_button)
        self.body.addLayout(row)
        self.list = ObservationList([self.tr("Entered (time)"), self.tr("Deflector readings")])
        self.summary = label("", name="result")
        self.field_here = label("", name="fieldHere")
        self.body.addWidget(self.list)
        self.body.addWidget(self.summary)
        self.body.addWidget(self.field_here)
        self.finish_layout()

    def initializePage(self) -> None:  # noqa: N802 - Qt's name
        # the model's H where the survey is, beside the readings (the feed's position, if fresh)
        self.field_here.setText(field_here_text(self.flow))
        self.field_here.setVisible(bool(self.field_here.text()))
        # Next recorded what was typed and emptied the field in the flow: show it so (after Back)
        self.entry.setText(self.flow.field("shore_entry"))
        super().initializePage()

    def add(self) -> None:
        try:
            self.flow.add_shore()
        except InputError as error:
            self.problem.setText(error.translated_message())
            return
        except StoreError as error:  # a full disk: the entry stays as typed
            self.problem.setText(self.tr("Not recorded: {reason}").format(reason=error_text(error)))
            return
        self.entry.clear()
        self.refresh()

    def refresh(self) -> None:
        flow = self.flow
        self.list.show_rows(
            flow.observations("shore"),
            lambda o: (o.entered.strftime("%H:%M"), " ".join(number(v, "g") for v in o.forces)),
        )
        shore = flow.shore_readings()
        if shore is None:
            self.summary.setText("")
        else:
            count = len(shore.values)
            template = (
                self.tr("Shore: mean {mean:.2f} of %n reading(s), spread {spread:.2f}.", "", count)
                if shore.spread is not None
                else self.tr("Shore: mean {mean:.2f} of %n reading(s).", "", count)
            )
            self.summary.setText(format_text(template, mean=shore.mean, spread=shore.spread))
        super().refresh()


def _ship_page(flow: LambdaFlow) -> EntryListPage:
    return EntryListPage(
        flow,
        "ship",
        QCoreApplication.translate("LambdaWizard", "The deflector aboard"),
        QCoreApplication.translate(
            "LambdaWizard",
            "On eight headings spread round the compass: the compass heading and the deflector's reading(s); the deviation if known (the card predicts it otherwise).",
        ),
        prefix="ship",
        phase="ship",
        editor=EntryEditor(with_readings=True, readings_optional=False, deviation_optional=True),
        add=flow.add_ship,
        check=flow.check_ship_entry,
        typed=lambda: any(flow.entry("ship").text(n) for n in ("compass", "readings")),
        columns=[
            QCoreApplication.translate("LambdaWizard", "Compass heading (°)"),
            QCoreApplication.translate("LambdaWizard", "Deflector readings"),
            QCoreApplication.translate("LambdaWizard", "Mean reading"),
            QCoreApplication.translate("LambdaWizard", "Deviation (°)"),
            QCoreApplication.translate("LambdaWizard", "Note"),
        ],
        row=lambda o: (
            format_heading(o.compass_deg, 1),  # type: ignore[arg-type]
            " ".join(number(v, "g") for v in o.forces),
            number(o.force, ".2f") if o.force else "",
            format_deviation(o.deviation_deg)
            if o.deviation_deg is not None
            else QCoreApplication.translate("LambdaWizard", "from the card"),
            o.note,
        ),
        count=lambda: QCoreApplication.translate(
            "LambdaWizard", "{done} of {needed} headings"
        ).format(done=flow.headings_done(), needed=SHIP_HEADINGS_NEEDED),
    )


class _Result(FlowPage):
    def __init__(self, flow: LambdaFlow, palettes: PaletteManager) -> None:
        super().__init__(
            flow,
            "result",
            self.tr("λ"),
            self.tr(
                "By the exact fit of the readings (with the deviations), and by the simplified formula: "
                "the mean of the readings aboard over the reading ashore."
            ),
        )
        self.palettes = palettes
        self.numbers = label("", name="result", rich=True)
        self.plot = pg.PlotWidget()
        item = self.plot.getPlotItem()
        item.setLabel("bottom", self.tr("Compass heading"), units="°")
        item.setLabel("left", self.tr("Deflector aboard / ashore"))
        item.getAxis("left").enableAutoSIPrefix(False)
        item.getAxis("bottom").setTicks([[(h, f"{h % 360:03d}") for h in range(0, 361, 45)]])
        item.setMenuEnabled(False)
        item.hideButtons()
        self.curve = item.plot([], [])
        self.points = pg.ScatterPlotItem(size=9)
        item.addItem(self.points)
        self.plot.setMinimumHeight(200)
        self.body.addWidget(self.numbers)
        self.body.addWidget(self.plot, 1)
        self.finish_layout()

    def initializePage(self) -> None:  # noqa: N802 - Qt's name
        flow = _lambda(self)
        colours = self.palettes.colours
        self.plot.setBackground(colours.plot_background)
        style_axes(self.plot.getPlotItem(), colours)
        try:
            fit = flow.result()
        except CompassError as error:
            self.numbers.setText(escape(error_text(error)))
            super().initializePage()
            return
        relative = fit.relative_std
        verdict = format_text(
            self.tr(
                "<b>Known well enough</b> for single-heading updates (better than {limit:.1f} %)."
            )
            if fit.adequate
            else self.tr(
                "<b>Not known well enough</b> for single-heading updates (needs {limit:.1f} %): read the deflector again, more carefully, or on more headings."
            ),
            limit=100 * LAMBDA_REQUIRED_REL,
        )
        std = (
            format_text(" ± {std:.4f} ({rel:.2f} %)", std=fit.lambda_std, rel=100 * relative)
            if relative is not None
            else ""
        )
        shore = (
            format_text(
                self.tr("Deflector ashore: {shore:.2f}, spread {s:.2f}"),
                shore=fit.shore.mean,
                s=fit.shore.spread,
            )
            if fit.shore.spread is not None
            else format_text(self.tr("Deflector ashore: {shore:.2f}"), shore=fit.shore.mean)
        )
        lines = [
            format_text(self.tr("λ exact = <b>{lam:.4f}</b>{std}"), lam=fit.lam, std=std),
            format_text(
                self.tr(
                    "λ by the simplified formula (mean aboard / ashore) = {mean:.4f} (differs by {diff:+.2f} %)"
                ),
                mean=fit.lambda_mean,
                diff=100 * fit.mean_error_rel,
            ),
            shore,
            verdict,
        ]
        self.numbers.setText(
            "<br>".join(lines) + "".join(f"<br>⚠ {escape(w)}" for w in fit.warnings)
        )
        headings = np.arange(0.0, 360.5, 2.0)
        self.curve.setData(
            headings, flow.ratio_curve(fit, headings), pen=pg.mkPen(colours.curve, width=2)
        )
        observations = flow.ship_observations()
        self.points.setData(
            [o.compass_deg for o in observations],
            list(flow.ratios()),
            brush=pg.mkBrush(colours.points),
            pen=pg.mkPen(colours.points),
        )
        super().initializePage()


class _Finish(FinishPage):
    def __init__(self, flow: LambdaFlow) -> None:
        super().__init__(
            flow,
            self.tr("The card with λ"),
            self.tr(
                "Finish stores λ on a new version of the compass's current card; the old one stays."
            ),
        )


class LambdaWizard(FlowWizard):
    def __init__(
        self, flow: LambdaFlow, palettes: PaletteManager, parent: QWidget | None = None
    ) -> None:
        super().__init__(
            flow,
            palettes,
            self.tr("λ from the deflector — {compass}").format(compass=flow.compass.label),
            parent,
        )
        self.add_pages(
            [
                _Start(flow),
                ReadingsPage(flow),
                _ship_page(flow),
                _Result(flow, palettes),
                _Finish(flow),
            ]
        )
