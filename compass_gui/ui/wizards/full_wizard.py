"""The full compensation wizard: preparation, Airy's sequence, the residual swing, the fit, the card."""

from __future__ import annotations

from typing import Any

from PySide6.QtCore import QCoreApplication, Signal
from PySide6.QtWidgets import (
    QCheckBox,
    QComboBox,
    QFormLayout,
    QGroupBox,
    QHBoxLayout,
    QLabel,
    QLineEdit,
    QPushButton,
    QSpinBox,
    QStackedWidget,
    QTableWidgetItem,
    QVBoxLayout,
    QWidget,
)

from compass_gui.core.angles import format_deviation, format_heading
from compass_gui.core.coefficients import COEFFICIENT_NAMES, ShieldingConstants
from compass_gui.core.errors import CompassError, InputError, error_text
from compass_gui.core.i18n import QT_TRANSLATE_NOOP, format_text, number
from compass_gui.core.records import Correctors, MagnetSet, red_end_text
from compass_gui.survey.full import (
    AIRY_SEQUENCE,
    CHECKLIST,
    RESIDUAL_HEADINGS_NEEDED,
    FullCompensationFlow,
)
from compass_gui.survey.workspace import StoreError
from compass_gui.ui.palettes import PaletteManager
from compass_gui.ui.plots import DeviationPlot
from compass_gui.ui.text import escape
from compass_gui.ui.wizards.common import (
    EntryEditor,
    EntryListPage,
    FinishPage,
    FlowPage,
    FlowWizard,
    ObservationList,
    enter_records,
    label,
    observer_form,
    result_table,
    source_name,
)
from compass_gui.ui.wizards.lambda_wizard import ReadingsPage

__all__ = ["FullWizard", "MagnetSetEditor"]


def _typed_set(flow: FullCompensationFlow, key: str) -> dict[str, Any]:
    """A magnet set's position as typed on the Airy page (or as recorded last)."""
    value = flow.typed_positions(key)
    assert isinstance(value, dict)
    return value


def _full(page: FlowPage) -> FullCompensationFlow:
    """The flow of this wizard's pages, as its own kind."""
    flow = page.flow
    assert isinstance(flow, FullCompensationFlow)
    return flow


# marked for lupdate here, translated where shown
_CORRECTOR: dict[str, str] = {
    "B": QT_TRANSLATE_NOOP("FullWizard", "fore-and-aft magnets (B)"),
    "C": QT_TRANSLATE_NOOP("FullWizard", "athwartship magnets (C)"),
    "D": QT_TRANSLATE_NOOP("FullWizard", "spheres (D)"),
}


def _corrector(coefficient: str) -> str:
    return QCoreApplication.translate("FullWizard", _CORRECTOR[coefficient])


class MagnetSetEditor(QWidget):
    """Count, size, position and red-end direction of one set of corrector magnets."""

    changed = Signal()  # anything in it was changed by the user

    def __init__(
        self, directions: tuple[str, str], magnets: MagnetSet, parent: QWidget | None = None
    ) -> None:
        super().__init__(parent)
        layout = QHBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        self.count = QSpinBox()
        self.count.setRange(0, 20)
        self.count.setValue(magnets.count)
        self.magnet_size = QLineEdit(magnets.size)  # not `size`: that is QWidget.size()
        self.magnet_size.setPlaceholderText(self.tr("size, e.g. 10 cm"))
        self.position = QLineEdit(magnets.position)
        self.position.setPlaceholderText(self.tr("tray / distance below the card"))
        self.red_end = QComboBox()
        self.red_end.addItem("—", "")
        for direction in directions:
            self.red_end.addItem(red_end_text(direction), direction)
        self.red_end.setCurrentIndex(max(self.red_end.findData(magnets.red_end), 0))
        self.count.setToolTip(self.tr("number of magnets"))
        self.count.setSuffix(self.tr(" magnets"))
        for name, widget in (
            ("count", self.count),
            ("magnet_size", self.magnet_size),
            ("position", self.position),
            ("red_end", self.red_end),
        ):
            widget.setObjectName(name)
            layout.addWidget(widget)
        self.count.valueChanged.connect(self.changed)
        self.magnet_size.textEdited.connect(self.changed)
        self.position.textEdited.connect(self.changed)
        self.red_end.currentIndexChanged.connect(self.changed)

    def fields(self) -> tuple[QWidget, ...]:
        return (self.count, self.magnet_size, self.position, self.red_end)

    def set_value(self, magnets: MagnetSet) -> None:
        """Show a position (no ``changed``: it is not typed)."""
        self.blockSignals(True)
        self.count.setValue(magnets.count)
        self.magnet_size.setText(magnets.size)
        self.position.setText(magnets.position)
        self.red_end.setCurrentIndex(max(self.red_end.findData(magnets.red_end), 0))
        self.blockSignals(False)

    def value(self) -> MagnetSet:
        return MagnetSet(
            self.count.value(),
            self.magnet_size.text().strip(),
            self.position.text().strip(),
            str(self.red_end.currentData()),
        )


class _Start(FlowPage):
    def __init__(self, flow: FullCompensationFlow) -> None:
        super().__init__(
            flow,
            "start",
            self.tr("Full compensation"),
            self.tr(
                "All five coefficients: reduce the deviation with the correctors by Airy's sequence, swing for the residual deviation, issue the card."
            ),
        )
        card = flow.card
        kinds = {
            "full": self.tr("full"),
            "update": self.tr("update"),
            "lambda": self.tr("lambda"),
            "imported": self.tr("imported"),
        }
        previous = (
            self.tr("Previous card: {date} ({kind}).").format(
                date=card.issued.isoformat(), kind=kinds.get(card.kind, card.kind)
            )
            if card
            else self.tr("No previous card.")
        )
        self.body.addWidget(
            label(
                f"<b>{escape(flow.vessel.name)}</b> — {escape(flow.compass.label)}<br>{escape(previous)}",
                rich=True,
            )
        )
        self.observer, self.place = observer_form(
            self, who=self.tr("&Adjuster:"), place_hint=self.tr("swinging ground, roads")
        )
        self.finish_layout()


class _Checklist(FlowPage):
    def __init__(self, flow: FullCompensationFlow) -> None:
        super().__init__(
            flow, "checklist", self.tr("Preparation"), self.tr("Tick each when it is done.")
        )
        texts = {
            "binnacle": self.tr("Binnacle secure, lubber line on the fore-and-aft line"),
            "flinders": self.tr("Flinders bar set (length recorded)"),
            "spheres": self.tr("Spheres set and free of permanent magnetism"),
            "heeling": self.tr("Heeling magnet set"),
            "keel": self.tr("Ship upright, on an even keel"),
            "iron": self.tr("No moving iron near the compass (cranes, derricks, boats, cargo)"),
        }
        ticked = flow.state.get("checklist", {})
        self.boxes: dict[str, QCheckBox] = {}
        for key, _ in CHECKLIST:
            box = QCheckBox(texts[key])
            box.setChecked(bool(ticked.get(key)))
            box.toggled.connect(lambda on, k=key: (flow.tick(k, on), self.refresh()))
            self.boxes[key] = box
            self.body.addWidget(box)
        self.finish_layout()


class _Airy(FlowPage):
    def __init__(self, flow: FullCompensationFlow) -> None:
        super().__init__(
            flow,
            "airy",
            self.tr("Airy's sequence"),
            self.tr(
                "On each heading: steady on the magnetic heading, observe, then move the corrector as asked."
            ),
        )
        self.step_label = label("", name="result", rich=True)
        self.editor = EntryEditor(with_readings=False, flow=flow)
        self.editor.consume_enter = True
        self.editor.set_entry(flow.entry("airy"))
        self.editor.changed.connect(self._changed)
        self.editor.submitted.connect(self.observe)
        self.observe_button = QPushButton(self.tr("&Record the deviation"))
        self.observe_button.setAutoDefault(False)
        self.observe_button.clicked.connect(self.observe)
        self.instruction = label("", name="result", rich=True)
        self.positions = QStackedWidget()
        self.b_editor = MagnetSetEditor(
            ("forward", "aft"), MagnetSet.from_dict(_typed_set(flow, "b_magnets"))
        )
        self.c_editor = MagnetSetEditor(
            ("starboard", "port"), MagnetSet.from_dict(_typed_set(flow, "c_magnets"))
        )
        self.spheres = QLineEdit(str(flow.typed_positions("spheres")))
        self.spheres.setObjectName("spheres")
        self.spheres.setPlaceholderText(
            self.tr("size and distance, e.g. 2 × 12 cm, 31 cm from the card")
        )
        # every position is kept as it is typed: closed before "Corrector set", it is shown again
        self.b_editor.changed.connect(
            lambda: flow.set_typed_positions("b_magnets", self.b_editor.value().as_dict())
        )
        self.c_editor.changed.connect(
            lambda: flow.set_typed_positions("c_magnets", self.c_editor.value().as_dict())
        )
        self.spheres.textEdited.connect(lambda text: flow.set_typed_positions("spheres", text))
        for widget in (self.b_editor, self.c_editor, self.spheres):
            self.positions.addWidget(widget)
        # Enter in a position field means "the corrector is set, this is where": the next step
        for field in (*self.b_editor.fields(), *self.c_editor.fields(), self.spheres):
            if isinstance(field, QLineEdit | QSpinBox):
                enter_records(field, lambda: self.confirm(True))
        self.done_button = QPushButton(self.tr("Corrector &set — next step"))
        self.not_moved_button = QPushButton(self.tr("Corrector &not moved"))
        self.skip_button = QPushButton(self.tr("S&kip the rest of the sequence"))
        for button in (self.done_button, self.not_moved_button, self.skip_button):
            button.setAutoDefault(False)
        self.done_button.clicked.connect(lambda: self.confirm(True))
        self.not_moved_button.clicked.connect(lambda: self.confirm(False))
        self.skip_button.clicked.connect(self.skip)
        self.position_box = QGroupBox(self.tr("Position of the corrector now"))
        box = QVBoxLayout(self.position_box)
        box.addWidget(self.positions)
        buttons = QHBoxLayout()
        buttons.addWidget(self.done_button)
        buttons.addWidget(self.not_moved_button)
        buttons.addStretch(1)
        box.addLayout(buttons)
        self.history = ObservationList(
            [
                self.tr("Magnetic heading"),
                self.tr("Observed deviation (°)"),
                self.tr("Corrector"),
                self.tr("Change (°)"),
                self.tr("Set"),
            ]
        )
        row = QHBoxLayout()
        row.addWidget(self.observe_button)
        row.addStretch(1)
        row.addWidget(self.skip_button)
        # the step and its entry on the left, the steps done on the right (a small, wide screen)
        left = QVBoxLayout()
        for item in (self.step_label, self.editor):
            left.addWidget(item)
        left.addLayout(row)
        left.addWidget(self.instruction)
        left.addWidget(self.position_box)
        left.addWidget(self.problem)
        left.addStretch(1)
        columns = QHBoxLayout()
        columns.addLayout(left, 3)
        columns.addWidget(self.history, 2)
        self.body.addLayout(columns, 1)

    def initializePage(self) -> None:  # noqa: N802 - Qt's name
        self.editor.set_entry(self.flow.entry("airy"))
        super().initializePage()

    def _changed(self) -> None:
        self.flow.set_entry("airy", self.editor.entry())
        self.refresh()

    def observe(self) -> None:
        try:
            _full(self).observe_airy()
        except InputError as error:
            self.problem.setText(error.translated_message())
            return
        except StoreError as error:  # a full disk: the entry stays as typed
            self.problem.setText(self.tr("Not recorded: {reason}").format(reason=error_text(error)))
            return
        self.editor.set_entry(self.flow.entry("airy"))
        self.refresh()
        self.focus_first()  # the entry is closed now: the cursor goes to the corrector's position

    def confirm(self, adjusted: bool) -> None:
        flow = _full(self)
        instruction = flow.pending_instruction()
        if instruction is None:
            return
        key = {"B": "b_magnets", "C": "c_magnets", "D": "spheres"}[instruction.step.coefficient]
        value: Any = (
            self.spheres.text().strip()
            if key == "spheres"
            else (self.b_editor if key == "b_magnets" else self.c_editor).value().as_dict()
        )
        flow.confirm_airy({key: value}, adjusted=adjusted)
        self.editor.first_field().setFocus()
        self.refresh()

    def skip(self) -> None:
        try:
            _full(self).skip_airy()
        except InputError as error:
            self.problem.setText(error.translated_message())
            return
        self.refresh()

    def refresh(self) -> None:
        flow = _full(self)
        step = flow.airy_step()
        pending = flow.pending_instruction()
        if step is None:
            self.step_label.setText(self.tr("Airy's sequence is done. Next: the residual swing."))
        else:
            template = (
                self.tr(
                    "Step {n} of {total}: steady on <b>magnetic {heading:03.0f}° ({name})</b>. The {corrector} remove all of the deviation. Expected here: about {expected}."
                )
                if step.fraction == 1.0
                else self.tr(
                    "Step {n} of {total}: steady on <b>magnetic {heading:03.0f}° ({name})</b>. The {corrector} remove half of the deviation. Expected here: about {expected}."
                )
            )
            self.step_label.setText(
                format_text(
                    template,
                    n=AIRY_SEQUENCE.index(step) + 1,
                    total=len(AIRY_SEQUENCE),
                    heading=step.magnetic_deg,
                    name=step.name,
                    corrector=_corrector(step.coefficient),
                    expected=format_deviation(flow.predicted(step.magnetic_deg)),
                )
            )
        observing = step is not None and pending is None
        self.editor.setEnabled(observing)
        self.observe_button.setEnabled(observing)
        self.skip_button.setEnabled(pending is None and step is not None)
        self.position_box.setVisible(pending is not None)
        if pending is not None:
            self.positions.setCurrentIndex({"B": 0, "C": 1, "D": 2}[pending.step.coefficient])
            template = (
                self.tr(
                    "Observed {observed} (compass {compass}). Remove all, {remove}, with the {corrector}: {advice}. Set it until the compass reads <b>{target}</b>; then record the corrector's position."
                )
                if pending.step.fraction == 1.0
                else self.tr(
                    "Observed {observed} (compass {compass}). Remove half, {remove}, with the {corrector}: {advice}. Set it until the compass reads <b>{target}</b>; then record the corrector's position."
                )
            )
            self.instruction.setText(
                template.format(
                    observed=format_deviation(pending.observed_deg),
                    compass=format_heading(pending.compass_deg),
                    remove=format_deviation(pending.remove_deg),
                    corrector=_corrector(pending.step.coefficient),
                    advice=pending.advice.describe(),
                    target=format_heading(pending.target_compass_deg),
                )
            )
        else:
            self.instruction.setText("")
        if observing:
            self.editor.show_check(
                flow.check_airy_entry(), show_problem=bool(flow.entry("airy").text("compass"))
            )
        rows = flow.airy_history()
        self.history.setRowCount(len(rows))
        for index, instruction in enumerate(rows):
            record = instruction.record
            cells = (
                f"{number(instruction.step.magnetic_deg, '03.0f')}° {instruction.step.name}",
                format_deviation(instruction.observed_deg),
                _corrector(instruction.step.coefficient),
                format_deviation(instruction.advice.change_deg)
                if record.adjusted
                else self.tr("not moved"),
                self.tr("yes") if record.confirmed else "…",
            )
            for column, text in enumerate(cells):
                self.history.setItem(index, column, QTableWidgetItem(text))
        super().refresh()


def _swing_page(flow: FullCompensationFlow) -> EntryListPage:
    return EntryListPage(
        flow,
        "swing",
        QCoreApplication.translate("FullWizard", "Residual swing"),
        QCoreApplication.translate(
            "FullWizard",
            "The deviation on at least eight headings — any headings, more is better — with the deflector's readings if you have them.",
        ),
        prefix="swing",
        phase="residual",
        editor=EntryEditor(with_readings=True, readings_optional=True),
        add=flow.add_swing,
        check=flow.check_swing_entry,
        typed=lambda: bool(flow.entry("swing").text("compass")),
        columns=[
            QCoreApplication.translate("FullWizard", "Compass heading (°)"),
            QCoreApplication.translate("FullWizard", "Deviation (°)"),
            QCoreApplication.translate("FullWizard", "From"),
            QCoreApplication.translate("FullWizard", "Deflector readings"),
            QCoreApplication.translate("FullWizard", "Note"),
        ],
        row=lambda o: (
            format_heading(o.compass_deg),  # type: ignore[arg-type]
            format_deviation(o.deviation_deg),  # type: ignore[arg-type]
            source_name(o.source),
            " ".join(number(v, "g") for v in o.forces),
            o.note,
        ),
        count=lambda: QCoreApplication.translate(
            "FullWizard", "%n heading(s) (at least {needed})", None, flow.headings_done()
        ).format(needed=RESIDUAL_HEADINGS_NEEDED),
    )


class _Fit(FlowPage):
    def __init__(self, flow: FullCompensationFlow, palettes: PaletteManager) -> None:
        super().__init__(
            flow,
            "fit",
            self.tr("The coefficients"),
            self.tr(
                "The exact coefficients fitted to the residual swing, with their standard errors."
            ),
        )
        self.numbers = label("", name="result", rich=True)
        self.plot = DeviationPlot(palettes)
        self.residuals = ObservationList(
            [
                self.tr("Compass heading (°)"),
                self.tr("Observed (°)"),
                self.tr("Fitted (°)"),
                self.tr("Residual (°)"),
                self.tr("Suspect"),
            ]
        )
        self.body.addWidget(self.numbers)
        row = QHBoxLayout()
        row.addWidget(self.plot, 3)
        row.addWidget(self.residuals, 2)
        self.body.addLayout(row, 1)
        self.finish_layout()

    def initializePage(self) -> None:  # noqa: N802 - Qt's name
        flow = _full(self)
        try:
            fit = flow.fit()
        except CompassError as error:
            self.numbers.setText(escape(error_text(error)))
            super().initializePage()
            return
        exact = fit.coefficients.degrees()
        harmonics = fit.harmonics.as_dict()
        std = fit.std_deg
        cells = "".join(
            f"<tr><td><b>{n}</b></td><td align=right>{format_deviation(exact[n], 2)}</td><td align=right>{'± ' + number(std[n], '.2f') + '°' if std else ''}</td><td align=right>{format_deviation(harmonics[n], 2)}</td></tr>"
            for n in COEFFICIENT_NAMES
        )
        heads = (
            self.tr("Coefficient"),
            self.tr("Exact (°)"),
            self.tr("Standard error (°)"),
            self.tr("As an old card prints it (°)"),
        )
        lines = [result_table(heads, cells)]
        if fit.lam is not None:
            k = ShieldingConstants.from_coefficients(fit.coefficients).as_dict()
            lam_std = " ± " + number(fit.lambda_std, ".4f") if fit.lambda_std is not None else ""
            lines.append(
                format_text(
                    self.tr(
                        "λ = {lam:.4f}{std}; constants of the simplified formula: M {M:+.2f}°, N {N:.4f}, U {U:+.2f}°, V {V:.4f}"
                    ),
                    lam=fit.lam,
                    std=lam_std,
                    **k,
                )
            )
        elif flow.card is not None and flow.card.lam is not None:
            lines.append(
                format_text(
                    self.tr(
                        "⚠ The deflector was not read: the card carries over λ = {lam:.4f} from the card of {date}. "
                        "If the spheres or the Flinders bar were moved, determine λ anew (Compass → λ from the deflector)."
                    ),
                    lam=flow.card.lam,
                    date=flow.card.issued.isoformat(),
                )
            )
        else:
            lines.append(
                self.tr(
                    "⚠ No λ: the deflector was not read, so the card will have no λ. Single-heading updates need it: "
                    "determine it now (Back to the shore page and read the deflector with each heading), or later with "
                    "Compass → λ from the deflector."
                )
            )
        if fit.sigma_deg is not None:
            lines.append(
                format_text(
                    self.tr(
                        "σ of one deviation {sigma:.2f}° (%n degree(s) of freedom)", "", fit.dof
                    ),
                    sigma=fit.sigma_deg,
                )
            )
        lines += [f"⚠ {escape(w)}" for w in fit.warnings]
        if not fit.warnings:
            lines.append(self.tr("No warnings: the swing is well spread and every reading fits."))
        self.numbers.setText("<br>".join(lines))
        self.plot.show_curve(fit.model, flow.swing_observations(), flow.residual_tolerance_deg)
        rows = flow.residual_table()
        self.residuals.setRowCount(len(rows))
        for index, row in enumerate(rows):
            for column, text in enumerate(
                (
                    format_heading(row.compass_deg),
                    format_deviation(row.observed_deg, 2),
                    format_deviation(row.fitted_deg, 2),
                    format_deviation(row.residual_deg, 2),
                    self.tr("suspect") if row.suspect else "",
                )
            ):
                self.residuals.setItem(index, column, QTableWidgetItem(text))
        super().initializePage()


class _Correctors(FlowPage):
    def __init__(self, flow: FullCompensationFlow) -> None:
        super().__init__(
            flow,
            "correctors",
            self.tr("Final corrector positions"),
            self.tr("As they are now: they go on the card."),
        )
        self.form = QFormLayout()
        self.body.addLayout(self.form)
        self.b_editor: MagnetSetEditor | None = None
        self.finish_layout()

    def initializePage(self) -> None:  # noqa: N802 - Qt's name
        flow = _full(self)
        while self.form.rowCount():
            self.form.removeRow(0)
        correctors = flow.correctors()
        self.b_editor = MagnetSetEditor(("forward", "aft"), correctors.b_magnets)
        self.c_editor = MagnetSetEditor(("starboard", "port"), correctors.c_magnets)
        self.spheres = QLineEdit(correctors.spheres)
        self.flinders = QLineEdit(correctors.flinders_bar)
        self.flinders.setPlaceholderText(self.tr("length, e.g. 15 cm forward"))
        self.heeling = QLineEdit(correctors.heeling_magnet)
        self.heeling.setPlaceholderText(self.tr("e.g. 1, red end up, 26 cm below the card"))
        self.note = QLineEdit(correctors.note)
        for name, edit in (
            ("spheres", self.spheres),
            ("flinders", self.flinders),
            ("heeling", self.heeling),
            ("note", self.note),
        ):
            edit.setObjectName(name)
            edit.textEdited.connect(self._keep)
        self.b_editor.setObjectName("b_magnets")
        self.c_editor.setObjectName("c_magnets")
        self.b_editor.changed.connect(self._keep)
        self.c_editor.changed.connect(self._keep)
        self.form.addRow(self.tr("Fore-and-aft magnets (&B):"), self.b_editor)
        self.form.addRow(self.tr("Athwartship magnets (&C):"), self.c_editor)
        for editor in (self.b_editor, self.c_editor):
            title = self.form.labelForField(editor)
            if isinstance(title, QLabel):
                title.setBuddy(editor.count)
        self.form.addRow(self.tr("&Spheres (D):"), self.spheres)
        self.form.addRow(self.tr("&Flinders bar:"), self.flinders)
        self.form.addRow(self.tr("&Heeling magnet:"), self.heeling)
        self.form.addRow(self.tr("N&ote:"), self.note)
        super().initializePage()

    def _keep(self) -> None:
        """Every change is kept at once (a wizard closed here shows it again when resumed)."""
        if self.b_editor is not None:
            _full(self).set_correctors(
                Correctors(
                    self.b_editor.value(),
                    self.c_editor.value(),
                    self.spheres.text().strip(),
                    self.flinders.text().strip(),
                    self.heeling.text().strip(),
                    self.note.text().strip(),
                )
            )

    def validatePage(self) -> bool:  # noqa: N802 - Qt's name
        self._keep()
        return super().validatePage()


class _Finish(FinishPage):
    def __init__(self, flow: FullCompensationFlow) -> None:
        super().__init__(
            flow,
            self.tr("The new card"),
            self.tr("Finish issues the card; the previous one stays in the log."),
        )


class FullWizard(FlowWizard):
    def __init__(
        self, flow: FullCompensationFlow, palettes: PaletteManager, parent: QWidget | None = None
    ) -> None:
        super().__init__(
            flow,
            palettes,
            self.tr("Full compensation — {compass}").format(compass=flow.compass.label),
            parent,
        )
        shore = ReadingsPage(
            flow,  # type: ignore[arg-type]
            "shore",
            self.tr("The deflector ashore (optional)"),
            self.tr(
                "For λ: read the deflector ashore, away from iron; then read it aboard with each heading of the swing. Leave empty to skip."
            ),
        )
        self.add_pages(
            [
                _Start(flow),
                _Checklist(flow),
                _Airy(flow),
                shore,
                _swing_page(flow),
                _Fit(flow, palettes),
                _Correctors(flow),
                _Finish(flow),
            ]
        )
