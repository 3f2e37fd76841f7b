"""The single-heading update wizard: the officer on the leading line, ten minutes, one heading."""

from __future__ import annotations

from PySide6.QtCore import QCoreApplication
from PySide6.QtWidgets import (
    QButtonGroup,
    QFormLayout,
    QGridLayout,
    QLabel,
    QLineEdit,
    QRadioButton,
    QWidget,
)

from compass_gui.core.angles import angle_difference, format_deviation, format_heading
from compass_gui.core.coefficients import ShieldingConstants
from compass_gui.core.correctors import Advice
from compass_gui.core.errors import CompassError, error_text
from compass_gui.core.i18n import format_text, number
from compass_gui.core.model import DeviationModel
from compass_gui.core.swing import Observation
from compass_gui.survey.update import ERROR_FIELDS, AdjustTarget, UpdateFlow
from compass_gui.ui.palettes import PaletteManager
from compass_gui.ui.plots import DeviationPlot
from compass_gui.ui.text import escape
from compass_gui.ui.wizards.common import (
    EntryEditor,
    FinishPage,
    FlowPage,
    FlowWizard,
    field_here_text,
    label,
    result_table,
)

__all__ = ["UpdateWizard"]


def prefilled_label(page: FlowPage) -> QLabel:
    """The line that says the page holds a check of the book's, not what is observed now (hidden if not)."""
    flow = _update(page)
    text = (
        QCoreApplication.translate(
            "UpdateWizard",
            "Prefilled from the book's check of {utc}: check the values, they are from then.",
        ).format(utc=flow.prefilled_from)
        if flow.prefilled_from
        else ""
    )
    line = label(text, name="prefilled")
    line.setVisible(bool(text))
    return line


def _update(page: FlowPage) -> UpdateFlow:
    """The flow of this wizard's pages, as its own kind."""
    flow = page.flow
    assert isinstance(flow, UpdateFlow)
    return flow


def advice_text(item: Advice) -> str:
    """A corrector's move in plain words (translated): one sentence each, joined."""
    amount = number(abs(item.change_deg), ".1f") + "°"
    if item.negligible:
        return QCoreApplication.translate("UpdateWizard", "{c}: no change needed.").format(
            c=item.coefficient
        )
    reducing = item.change_deg < 0
    change = (
        QCoreApplication.translate(
            "UpdateWizard", "<b>{c}: reduce by {amount}</b> (Δ{c} = {delta})."
        )
        if reducing
        else QCoreApplication.translate(
            "UpdateWizard", "<b>{c}: increase by {amount}</b> (Δ{c} = {delta})."
        )
    )
    scale = (
        QCoreApplication.translate(
            "UpdateWizard", "With a corrector scale in degrees: lower its reading by {amount}."
        )
        if reducing
        else QCoreApplication.translate(
            "UpdateWizard", "With a corrector scale in degrees: raise its reading by {amount}."
        )
    )
    loose = {
        ("B", "forward"): QCoreApplication.translate(
            "UpdateWizard",
            "With loose magnets: strengthen the fore-and-aft magnets laid red end forward (raise them or add one), "
            "or weaken those laid red end aft (lower them or take one out).",
        ),
        ("B", "aft"): QCoreApplication.translate(
            "UpdateWizard",
            "With loose magnets: strengthen the fore-and-aft magnets laid red end aft (raise them or add one), "
            "or weaken those laid red end forward (lower them or take one out).",
        ),
        ("C", "port"): QCoreApplication.translate(
            "UpdateWizard",
            "With loose magnets: strengthen the athwartship magnets laid red end to port (raise them or add one), "
            "or weaken those laid red end to starboard (lower them or take one out).",
        ),
        ("C", "starboard"): QCoreApplication.translate(
            "UpdateWizard",
            "With loose magnets: strengthen the athwartship magnets laid red end to starboard (raise them or add one), "
            "or weaken those laid red end to port (lower them or take one out).",
        ),
    }
    sentences = [
        change.format(
            c=item.coefficient, amount=amount, delta=format_deviation(item.change_deg, 2)
        ),
        scale.format(amount=amount),
    ]
    magnets = loose.get((item.coefficient, item.strengthen))
    if magnets is not None:
        sentences.append(magnets)
    return " ".join(sentences)


class _Start(FlowPage):
    def __init__(self, flow: UpdateFlow) -> None:
        super().__init__(
            flow,
            "start",
            self.tr("Single-heading update of B and C"),
            self.tr(
                "Restore the card's B and C on whatever heading the ship is on, typically on the leading line leaving port."
            ),
        )
        card = flow.card
        assert card is not None
        c = card.coefficients.degrees()
        k = ShieldingConstants.from_coefficients(card.coefficients).as_dict()
        self.body.addWidget(
            label(
                format_text(
                    self.tr(
                        "<b>{vessel}</b> — {compass}<br>Card of {date}: A {A}, D {D}, E {E}, λ {lam:.4f}; "
                        "the card's B {B}, C {C}.<br>Constants of the simplified formula: M {M:+.2f}°, N {N:.4f}, U {U:+.2f}°, V {V:.4f}."
                    ),
                    vessel=escape(flow.vessel.name),
                    compass=escape(flow.compass.label),
                    date=card.issued.isoformat(),
                    A=format_deviation(c["A"], 2),
                    D=format_deviation(c["D"], 2),
                    E=format_deviation(c["E"], 2),
                    B=format_deviation(c["B"], 2),
                    C=format_deviation(c["C"], 2),
                    lam=card.lam,
                    **k,
                ),
                rich=True,
            )
        )
        form = QFormLayout()
        self.observer = QLineEdit(flow.field("observer"))
        self.place = QLineEdit(flow.field("place"))
        self.place.setPlaceholderText(self.tr("e.g. leading line 063°, Gdańsk outer port"))
        form.addRow(self.tr("&Observer:"), self.observer)
        form.addRow(self.tr("&Place:"), self.place)
        self.body.addLayout(form)
        self.observer.textEdited.connect(
            lambda text: (flow.set_field("observer", text), self.refresh())
        )
        self.place.textEdited.connect(lambda text: flow.set_field("place", text))
        self.finish_layout()


class _Shore(FlowPage):
    def __init__(self, flow: UpdateFlow) -> None:
        super().__init__(
            flow,
            "shore",
            self.tr("The deflector ashore"),
            self.tr(
                "Read the same deflector ashore, away from any iron. Several readings are averaged."
            ),
        )
        self.prefilled = prefilled_label(self)
        self.body.addWidget(self.prefilled)
        form = QFormLayout()
        self.readings = QLineEdit(flow.field("shore_readings"))
        self.readings.setPlaceholderText(" ".join(number(x, ".1f") for x in (44.4, 44.5, 44.3)))
        form.addRow(self.tr("Shore &readings:"), self.readings)
        self.body.addLayout(form)
        self.field_here = label("", name="fieldHere")
        self.body.addWidget(self.field_here)
        self.readings.textEdited.connect(
            lambda text: (flow.set_field("shore_readings", text), self.refresh())
        )
        self.finish_layout()

    def initializePage(self) -> None:  # noqa: N802 - Qt's name
        # the model's H where the survey is, beside the reading (the feed's position, if fresh)
        self.field_here.setText(field_here_text(self.flow))
        self.field_here.setVisible(bool(self.field_here.text()))
        super().initializePage()


class _Observation(FlowPage):
    def __init__(self, flow: UpdateFlow) -> None:
        super().__init__(
            flow,
            "observation",
            self.tr("The observation"),
            self.tr("Steady on the heading; observe the deviation and read the deflector aboard."),
        )
        self.prefilled = prefilled_label(self)
        if flow.prefilled_from:
            self.prefilled.setText(
                self.prefilled.text()
                + " "
                + self.tr(
                    "The update's observation is the one on the heading the ship is on now: "
                    "observe it, correct what differs (the time too, or empty it for now), and "
                    "Next records it."
                )
            )
        self.body.addWidget(self.prefilled)
        self.editor = EntryEditor(with_readings=True, readings_optional=False, flow=flow)
        self.editor.set_entry(flow.entry("update"))
        self.editor.changed.connect(self._changed)
        self.body.addWidget(self.editor)
        errors = QGridLayout()
        errors.addWidget(
            label(
                self.tr("<b>Errors of the instruments</b> (for the expected error of B and C):"),
                rich=True,
            ),
            0,
            0,
            1,
            4,
        )
        self.errors: dict[str, QLineEdit] = {}
        titles = {
            "m_deviation": self.tr("Error of the deviation (°)"),
            "m_force": self.tr("Error of the deflector aboard (%)"),
            "m_shore": self.tr("Error of the deflector ashore (%)"),
            "m_lambda": self.tr("Error of λ (%)"),
        }
        for column, (name, default) in enumerate(ERROR_FIELDS.items()):
            edit = QLineEdit(flow.field(name, default))
            edit.setObjectName(name)
            edit.textEdited.connect(lambda text, n=name: (flow.set_field(n, text), self.refresh()))
            self.errors[name] = edit
            title = label(titles[name])
            title.setBuddy(edit)
            errors.addWidget(title, 1, column)
            errors.addWidget(edit, 2, column)
        self.body.addLayout(errors)
        self.finish_layout()

    def initializePage(self) -> None:  # noqa: N802 - Qt's name
        self.editor.set_entry(self.flow.entry("update"))
        super().initializePage()

    def _changed(self) -> None:
        self.flow.set_entry("update", self.editor.entry())
        self.refresh()

    def refresh(self) -> None:
        self.editor.show_check(_update(self).check_observation())
        super().refresh()


class _Result(FlowPage):
    def __init__(self, flow: UpdateFlow, palettes: PaletteManager) -> None:
        super().__init__(
            flow,
            "result",
            self.tr("B and C found"),
            self.tr("Exact, with the simplified formula beside it for comparison."),
        )
        self.numbers = label("", name="result", rich=True)
        self.decision = label("", name="result", rich=True)
        self.plot = DeviationPlot(palettes)
        self.plot.setMinimumHeight(200)
        self.body.addWidget(self.numbers)
        self.body.addWidget(self.decision)
        self.body.addWidget(self.plot, 1)
        self.body.addWidget(
            label(
                self.tr(
                    "Solid: the card's deviation curve. Dashed: the curve with B and C as found now. The dot: the deviation observed."
                )
            )
        )
        self.finish_layout()

    def initializePage(self) -> None:  # noqa: N802 - Qt's name
        flow = _update(self)
        try:
            result = flow.result()
        except CompassError as error:
            self.numbers.setText(escape(error_text(error)))
            super().initializePage()
            return
        rows = "".join(
            f"<tr><td><b>{name}</b></td><td align=right>{format_deviation(found, 2)}</td><td align=right>{format_deviation(simple, 2)}</td>"
            f"<td align=right>{format_deviation(card, 2)}</td><td align=right><b>{format_deviation(delta, 2)}</b></td><td align=right>± {number(m, '.2f')}°</td></tr>"
            for name, found, simple, card, delta, m in (
                (
                    "B",
                    result.B_deg,
                    result.simplified_B_deg,
                    result.card_B_deg,
                    result.delta_B_deg,
                    result.m_B_deg,
                ),
                (
                    "C",
                    result.C_deg,
                    result.simplified_C_deg,
                    result.card_C_deg,
                    result.delta_C_deg,
                    result.m_C_deg,
                ),
            )
        )
        heads = (
            self.tr("Coefficient"),
            self.tr("Found now, exact (°)"),
            self.tr("Simplified formula (°)"),
            self.tr("Card (°)"),
            self.tr("Change = card − now (°)"),
            self.tr("Expected error (°)"),
        )
        self.numbers.setText(
            result_table(heads, rows)
            + format_text(
                self.tr(
                    "Expected error of the deviation after the update: ± {M:.2f}°. "
                    "Deflector aboard / (λ × ashore) = {ratio:.4f}."
                ),
                M=result.M_deg,
                ratio=result.force_ratio,
            )
        )
        if result.within_tolerance:
            text = self.tr(
                "<b>Within tolerance:</b> if nothing is moved the card is off by at most {change:.1f}° (tolerance {tol:g}°). No adjustment; unless a check observation contradicts it, the card's validity is extended."
            )
        else:
            text = self.tr(
                "<b>Beyond tolerance:</b> the card is off by up to {change:.1f}° (tolerance {tol:g}°). Restore B and C with the correctors on the next page; "
                "the card's validity is extended only when a check observation confirms the restored card."
            )
        if not result.significant:
            text += self.tr(
                " The change is within twice its own expected error: it may be measurement error — observe again (on another heading, or with better readings) before moving the correctors."
            )
        self.decision.setText(
            format_text(text, change=result.table_change_deg, tol=result.tolerance_deg)
        )
        observation = flow.observations("update")[-1]
        self.plot.show_curve(
            DeviationModel(flow.card.coefficients),  # type: ignore[union-attr]
            [Observation(observation.compass_deg, observation.deviation_deg)],  # type: ignore[arg-type]
            max(result.tolerance_deg, 1.0),
            second=DeviationModel(result.measured),
        )
        super().initializePage()


class _Adjust(FlowPage):
    def __init__(self, flow: UpdateFlow) -> None:
        super().__init__(
            flow,
            "adjust",
            self.tr("Restore B and C"),
            self.tr("Move the B and C correctors; the ship stays on the same heading."),
        )
        self.b = label("", rich=True)
        self.c = label("", rich=True)
        self.expected = label("", name="result")
        self.moved = QRadioButton(self.tr("I &moved the correctors as asked"))
        self.not_moved = QRadioButton(
            self.tr(
                "I &cannot move them now: a table with B and C as found (compass needs adjusting, validity not extended)"
            )
        )
        group = QButtonGroup(self)
        group.addButton(self.moved)
        group.addButton(self.not_moved)
        for widget in (self.b, self.c, self.expected, self.moved, self.not_moved):
            self.body.addWidget(widget)
        self.moved.toggled.connect(lambda on: on and self._choose("yes"))
        self.not_moved.toggled.connect(lambda on: on and self._choose("no"))
        self.finish_layout()

    def _choose(self, value: str) -> None:
        self.flow.set_field("adjusted", value)
        self.refresh()

    def _target(self, item: Advice, target: AdjustTarget, after_b: bool = False) -> str:
        """The reading to aim for while this corrector is moved (as Airy's pages give it).

        B is moved first; C then, or alone (``after_b``: B is moved before it).
        """
        if item.negligible:
            return ""
        watch = (
            self.tr("watch the compass: this corrector moves it most on this heading")
            if target.watch == "compass"
            else self.tr(
                "watch the deflector: on this heading this corrector moves the compass little"
            )
        )
        if item.coefficient == "B":
            template = self.tr(
                "First move the fore-and-aft (B) magnets until the compass reads <b>{compass}</b> and the deflector about <b>{reading:.1f}</b> ({watch})."
            )
        elif after_b:
            template = self.tr(
                "Then move the athwartship (C) magnets until the compass reads <b>{compass}</b> and the deflector about <b>{reading:.1f}</b> ({watch})."
            )
        else:
            template = self.tr(
                "Move the athwartship (C) magnets until the compass reads <b>{compass}</b> and the deflector about <b>{reading:.1f}</b> ({watch})."
            )
        text = format_text(
            template,
            compass=format_heading(target.compass_deg),
            reading=target.deflector,
            watch=watch,
        )
        return "<br>" + text

    def initializePage(self) -> None:  # noqa: N802 - Qt's name
        flow = _update(self)
        b, c = flow.advice()
        target_b, target_c = flow.adjust_targets()
        self.b.setText(advice_text(b) + self._target(b, target_b))
        self.c.setText(advice_text(c) + self._target(c, target_c, after_b=not b.negligible))
        observation = flow.update_observation()
        self.expected.setText(
            format_text(
                self.tr(
                    "Keep the ship steady on the same heading (magnetic {magnetic}): the compass now reads {compass}. "
                    "When both are set it reads {final} and the deflector about {reading:.1f}; the deviation there is then the card's {deviation}."
                ),
                magnetic=format_heading(observation.compass_deg + observation.deviation_deg),
                compass=format_heading(observation.compass_deg),
                final=format_heading(target_c.compass_deg),
                reading=target_c.deflector,
                deviation=format_deviation(
                    angle_difference(
                        observation.compass_deg + observation.deviation_deg,
                        target_c.compass_deg,
                    )
                ),
            )
        )
        self.moved.setChecked(flow.field("adjusted") == "yes")
        self.not_moved.setChecked(flow.field("adjusted") == "no")
        super().initializePage()


class _Check(FlowPage):
    def __init__(self, flow: UpdateFlow) -> None:
        super().__init__(
            flow,
            "check",
            self.tr("Check observation (optional)"),
            self.tr(
                "Observe the deviation once more, on this or another heading, to confirm the card. Leave empty to skip."
            ),
        )
        self.editor = EntryEditor(with_readings=False, flow=flow)
        self.editor.set_entry(flow.entry("check"))
        self.editor.changed.connect(self._changed)
        self.verdict = label("", name="result")
        self.body.addWidget(self.editor)
        self.body.addWidget(self.verdict)
        self.finish_layout()

    def initializePage(self) -> None:  # noqa: N802 - Qt's name
        # the update's source of δ, its variation and gyro error: typed once, on the observation
        self.editor.set_entry(self.flow.entry("check"))
        super().initializePage()

    def _changed(self) -> None:
        self.flow.set_entry("check", self.editor.entry())
        self.refresh()

    def refresh(self) -> None:
        flow = _update(self)
        check = flow.check_check()
        self.editor.show_check(check, show_problem=flow.check_typed())
        if check.ok and check.deviation_deg is not None and check.compass_deg is not None:
            expected = flow.expected_deviation(check.compass_deg)
            self.verdict.setText(
                self.tr("The card expects {expected} there; observed {observed}.").format(
                    expected=format_deviation(expected),
                    observed=format_deviation(check.deviation_deg),
                )
            )
        else:
            self.verdict.setText("")
        super().refresh()


class _Finish(FinishPage):
    def __init__(self, flow: UpdateFlow) -> None:
        super().__init__(
            flow,
            self.tr("The updated card"),
            self.tr(
                "Finish makes a new card marked “updated on one heading”; the old card stays in the log."
            ),
        )

    def summary_text(self) -> str:
        text = super().summary_text()
        if _update(self).check_confirms() is False:
            text += "<br>" + self.tr("<b>The check does not confirm the card: swing the ship.</b>")
        return text


class UpdateWizard(FlowWizard):
    def __init__(
        self, flow: UpdateFlow, palettes: PaletteManager, parent: QWidget | None = None
    ) -> None:
        super().__init__(
            flow,
            palettes,
            self.tr("Single-heading update — {compass}").format(compass=flow.compass.label),
            parent,
        )
        self.add_pages(
            [
                _Start(flow),
                _Shore(flow),
                _Observation(flow),
                _Result(flow, palettes),
                _Adjust(flow),
                _Check(flow),
                _Finish(flow),
            ]
        )
