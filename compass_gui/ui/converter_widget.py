"""The quick converter, always at hand: compass ↔ magnetic ↔ true for the card in view.

It converts with the card the navigator has selected (or the compass's card in
force), and nothing without one. A bad entry clears the results and the line
under the fields says which field and what is wrong: never a stale number
beside a bad entry.
"""

from __future__ import annotations

import datetime as dt

from PySide6.QtCore import QEvent, QObject, Qt
from PySide6.QtGui import QKeyEvent
from PySide6.QtWidgets import QFormLayout, QLabel, QLineEdit, QVBoxLayout, QWidget

from compass_gui.core.angles import format_deviation, parse_heading, parse_signed_angle
from compass_gui.core.converter import convert
from compass_gui.core.errors import CompassError, error_text
from compass_gui.core.i18n import format_text
from compass_gui.core.position import POSITION_EXAMPLE, parse_position
from compass_gui.core.records import IssuedCard
from compass_gui.survey.workspace import DisplayOptions
from compass_gui.ui.palettes import Colours, PaletteManager

__all__ = ["ConverterWidget"]

EMPTY = "—"


class ConverterWidget(QWidget):
    def __init__(
        self, palettes: PaletteManager | None = None, parent: QWidget | None = None
    ) -> None:
        super().__init__(parent)
        self._context: IssuedCard | None = None
        self._options = DisplayOptions()
        # the ship's position, optional: the World Magnetic Model's variation there, offered
        self.position = QLineEdit()
        self.position.setPlaceholderText(self.tr("53 25.8 N 14 33 E"))
        self.position.setToolTip(
            format_text(
                self.tr("The ship's position ({example}): the model's variation there is offered"),
                example=POSITION_EXAMPLE,
            )
        )
        self.model_note = QLabel()
        self.model_note.setWordWrap(True)
        self.model_variation: float | None = None  # the model's, at the position typed
        self.variation = QLineEdit("0")
        self.variation.setPlaceholderText(self.tr("3.5E, 2°30'W"))
        self.variation.setToolTip(
            self.tr("Variation (declination) from the chart: 3.5E, -2, 2°30'W")
        )
        self.compass = QLineEdit()
        self.magnetic = QLineEdit()
        self.true = QLineEdit()
        for edit in (self.compass, self.magnetic, self.true):
            edit.setToolTip(
                self.tr("Type a heading here (045, 45.5 or 045°30'); the other two follow")
            )
        self._names = {
            "compass": self.tr("Compass heading"),
            "magnetic": self.tr("Magnetic heading"),
            "true": self.tr("True heading"),
        }
        self.deviation = QLabel(EMPTY)
        self.message = QLabel()  # what is wrong with an entry, or why nothing is converted
        self.message.setObjectName("converterMessage")
        self.message.setWordWrap(True)
        self.card_label = QLabel()
        self.card_label.setWordWrap(True)
        for shown in (self.deviation, self.message, self.card_label, self.model_note):
            shown.setTextFormat(Qt.TextFormat.PlainText)  # errors quote what was typed
        form = QFormLayout()
        form.setRowWrapPolicy(QFormLayout.RowWrapPolicy.WrapLongRows)
        form.addRow(self.tr("&Position:"), self.position)
        form.addRow(self.model_note)
        form.addRow(self.tr("&Variation:"), self.variation)
        form.addRow(self.tr("&Compass:"), self.compass)
        form.addRow(self.tr("&Magnetic:"), self.magnetic)
        form.addRow(self.tr("&True:"), self.true)
        form.addRow(self.tr("Deviation:"), self.deviation)
        layout = QVBoxLayout(self)
        layout.addWidget(self.card_label)
        layout.addLayout(form)
        layout.addWidget(self.message)
        layout.addStretch(1)
        self.setMinimumWidth(190)
        self._last = "compass"
        self.compass.textEdited.connect(lambda: self._recompute("compass"))
        self.magnetic.textEdited.connect(lambda: self._recompute("magnetic"))
        self.true.textEdited.connect(lambda: self._recompute("true"))
        self.variation.textEdited.connect(lambda: self._recompute(self._last))
        self.position.textEdited.connect(self._position_changed)
        for edit in (self.position, self.variation, self.compass, self.magnetic, self.true):
            edit.installEventFilter(self)  # Ctrl+M in any of them: the model's variation
        self._palettes = palettes
        if palettes is not None:
            palettes.changed.connect(self._restyle)
            self._restyle(palettes.colours)
        self.set_context(None, self._options)

    def set_context(self, context: IssuedCard | None, options: DisplayOptions) -> None:
        """Convert with this card from now on (None: there is none, and nothing is converted)."""
        self._context = context
        self._options = options
        enabled = context is not None
        for edit in (self.compass, self.magnetic, self.true, self.variation, self.position):
            edit.setEnabled(enabled)
        if context is None:
            self.card_label.setText(self.tr("No card in view."))
        else:
            self.card_label.setText(
                format_text(
                    self.tr("With card {number} of {date}"),
                    number=context.number,
                    date=context.card.issued.isoformat(),
                )
            )
        self._recompute(self._last)

    def _position_changed(self) -> None:
        """The model's variation at the position typed, offered beside the chart's (Ctrl+M)."""
        self.model_variation = None
        text = self.position.text().strip()
        if not text:
            self.model_note.setText("")
            return
        try:
            from compass_gui.core.geomag import earth_field  # pygeomag: when first asked

            field = earth_field(parse_position(text), dt.datetime.now(dt.UTC))
        except CompassError as error:
            self.model_note.setText(error_text(error))
            return
        self.model_variation = field.declination_deg
        # short: the dock is narrow; what it means is in the tooltip
        note = format_text(
            self.tr("{model}: {value} ± {sigma:.1f}° (Ctrl+M)"),
            model=field.model,
            value=format_deviation(field.declination_deg, style="letter"),
            sigma=field.declination_sigma_deg,
        )
        self.model_note.setToolTip(
            self.tr(
                "The World Magnetic Model's variation at this position today; Ctrl+M puts it "
                "into the variation field. The chart's value, typed, overrides it."
            )
        )
        self.model_note.setText(" ".join([note, *field.warnings]))

    def eventFilter(self, watched: QObject, event: QEvent) -> bool:  # noqa: N802 - Qt's name
        if (
            event.type() == QEvent.Type.KeyPress
            and isinstance(event, QKeyEvent)
            and event.key() == Qt.Key.Key_M
            and event.modifiers() & Qt.KeyboardModifier.ControlModifier
        ):
            self.use_model()
            return True
        return super().eventFilter(watched, event)

    def use_model(self) -> None:
        """Put the model's variation at the position typed into the variation field."""
        if self.model_variation is None:
            return
        self.variation.setText(format_deviation(self.model_variation, style="letter"))
        self._recompute(self._last)

    def _edits(self) -> dict[str, QLineEdit]:
        return {"compass": self.compass, "magnetic": self.magnetic, "true": self.true}

    def _clear_results(self, source: str) -> None:
        """Empty every heading but the one typed, and the deviation."""
        for name, edit in self._edits().items():
            if name != source:
                edit.clear()
        self.deviation.setText(EMPTY)

    def _recompute(self, source: str) -> None:
        self._last = source
        text = self._edits()[source].text().strip()
        if self._context is None:
            self._clear_results(source)
            self.message.setText(
                self.tr(
                    "Nothing is converted: select a card, or a compass that has one, in the navigator."
                )
            )
            return
        if not text:
            self._clear_results(source)
            self.message.setText("")
            return
        try:
            variation = parse_signed_angle(self.variation.text() or "0", self.tr("Variation"))
            heading = parse_heading(text, self._names[source])
            result = convert(self._context.model, variation, **{source: heading})
        except CompassError as error:
            self._clear_results(source)
            self.message.setText(error_text(error))
            return
        self.message.setText("")
        values = {
            "compass": result.compass_deg,
            "magnetic": result.magnetic_deg,
            "true": result.true_deg,
        }
        for name, edit in self._edits().items():
            if name != source:
                edit.setText(self._options.heading(values[name]))
        self.deviation.setText(self._options.deviation(result.deviation_deg))

    def _restyle(self, colours: Colours) -> None:
        self.message.setStyleSheet(f"color: {colours.warning};")
