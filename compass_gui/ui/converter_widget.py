"""The quick converter, always at hand: compass ↔ magnetic ↔ true for the card in view."""

from __future__ import annotations

from PySide6.QtCore import Qt
from PySide6.QtWidgets import QFormLayout, QLabel, QLineEdit, QVBoxLayout, QWidget

from compass_gui.core.angles import parse_heading, parse_signed_angle
from compass_gui.core.converter import convert
from compass_gui.core.errors import CompassError
from compass_gui.core.records import IssuedCard
from compass_gui.survey.workspace import DisplayOptions

__all__ = ["ConverterWidget"]


class ConverterWidget(QWidget):
    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self._context: IssuedCard | None = None
        self._options = DisplayOptions()
        self.variation = QLineEdit("0")
        self.variation.setPlaceholderText("3.5E, 2°30'W")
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
        self.deviation = QLabel("—")
        self.message = QLabel()
        self.message.setWordWrap(True)
        self.card_label = QLabel()
        self.card_label.setWordWrap(True)
        for shown in (self.deviation, self.message, self.card_label):
            shown.setTextFormat(Qt.TextFormat.PlainText)  # errors quote what was typed
        form = QFormLayout()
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
        self._last = "compass"
        self.compass.textEdited.connect(lambda: self._recompute("compass"))
        self.magnetic.textEdited.connect(lambda: self._recompute("magnetic"))
        self.true.textEdited.connect(lambda: self._recompute("true"))
        self.variation.textEdited.connect(lambda: self._recompute(self._last))
        self.set_context(None, self._options)

    def set_context(self, context: IssuedCard | None, options: DisplayOptions) -> None:
        self._context = context
        self._options = options
        enabled = context is not None
        for edit in (self.compass, self.magnetic, self.true, self.variation):
            edit.setEnabled(enabled)
        if context is None:
            self.card_label.setText(self.tr("No card selected."))
        else:
            self.card_label.setText(
                self.tr("With card {number} of {date}").format(
                    number=context.number, date=context.card.issued.isoformat()
                )
            )
        self._recompute(self._last)

    def _recompute(self, source: str) -> None:
        self._last = source
        edits = {"compass": self.compass, "magnetic": self.magnetic, "true": self.true}
        text = edits[source].text().strip()
        if self._context is None or not text:
            self.message.setText("")
            if not text:
                for name, edit in edits.items():
                    if name != source:
                        edit.clear()
                self.deviation.setText("—")
            return
        try:
            variation = parse_signed_angle(self.variation.text() or "0", self.tr("Variation"))
            heading = parse_heading(
                text,
                {
                    "compass": self.tr("Compass"),
                    "magnetic": self.tr("Magnetic"),
                    "true": self.tr("True"),
                }[source],
            )
            result = convert(self._context.model, variation, **{source: heading})
        except CompassError as error:
            self.message.setText(str(error))
            return
        self.message.setText("")
        values = {
            "compass": result.compass_deg,
            "magnetic": result.magnetic_deg,
            "true": result.true_deg,
        }
        for name, edit in edits.items():
            if name != source:
                edit.setText(self._options.heading(values[name]))
        self.deviation.setText(self._options.deviation(result.deviation_deg))
