"""Number fields that take a decimal point and a decimal comma alike.

Qt's QDoubleSpinBox reads only the separator of its locale: in Russian or
Polish a "0.5" typed from habit (or from the English manual) is refused
without a word. Here either is read, and shown in the language's own way.
"""

from __future__ import annotations

from PySide6.QtGui import QValidator
from PySide6.QtWidgets import QDoubleSpinBox

__all__ = ["DecimalSpinBox"]


class DecimalSpinBox(QDoubleSpinBox):
    """A QDoubleSpinBox that reads "0.5" and "0,5" in every language."""

    def _own(self, text: str) -> str:
        decimal = self.locale().decimalPoint()
        other = "," if decimal == "." else "."
        return text.replace(other, decimal)

    def validate(self, text: str, pos: int) -> tuple[QValidator.State, str, int]:
        own = self._own(text)
        state, _, _ = super().validate(own, pos)
        return (state, own, pos) if state != QValidator.State.Invalid else (state, text, pos)

    def valueFromText(self, text: str) -> float:  # noqa: N802 - Qt's name
        return super().valueFromText(self._own(text))
