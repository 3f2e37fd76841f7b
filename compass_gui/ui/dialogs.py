"""Small dialogs: a vessel, a compass, the settings, and confirmations that never delete silently."""

from __future__ import annotations

from typing import Any

from PySide6.QtCore import QCoreApplication, Qt
from PySide6.QtGui import QShowEvent
from PySide6.QtWidgets import (
    QComboBox,
    QDialog,
    QDialogButtonBox,
    QDoubleSpinBox,
    QFormLayout,
    QLabel,
    QLineEdit,
    QMessageBox,
    QSpinBox,
    QVBoxLayout,
    QWidget,
)

from compass_gui.core.errors import InputError
from compass_gui.core.i18n import format_text
from compass_gui.core.records import COMPASS_POSITIONS, check_imo
from compass_gui.core.settings import ALL_SETTINGS, Setting
from compass_gui.survey.workspace import RecordCount
from compass_gui.ui.numbers import DecimalSpinBox
from compass_gui.ui.text import message_box

__all__ = ["LANGUAGE_NAMES", "CompassDialog", "SettingsDialog", "VesselDialog", "confirm_delete"]

# Each language by its own name, never translated: a user who cannot read the language shown
# still finds their own. "" is the system's language (its words are translated).
LANGUAGE_NAMES = {"en": "English", "ru": "Русский", "pl": "Polski"}


class _FormDialog(QDialog):
    def __init__(self, title: str, parent: QWidget | None) -> None:
        super().__init__(parent)
        self.setWindowTitle(title)
        self.form = QFormLayout()
        self.message = QLabel()
        self.message.setObjectName("formMessage")
        self.message.setTextFormat(Qt.TextFormat.PlainText)  # a problem may quote what was typed
        self.message.setWordWrap(True)
        self.buttons = QDialogButtonBox(
            QDialogButtonBox.StandardButton.Ok | QDialogButtonBox.StandardButton.Cancel
        )
        self.buttons.accepted.connect(self._try_accept)
        self.buttons.rejected.connect(self.reject)
        layout = QVBoxLayout(self)
        layout.addLayout(self.form)
        layout.addWidget(self.message)
        layout.addWidget(self.buttons)

    def first_field(self) -> QWidget | None:
        """The field the cursor is in when the dialog opens: the form's first."""
        if self.form.rowCount() == 0:
            return None
        item = self.form.itemAt(0, QFormLayout.ItemRole.FieldRole)
        return item.widget() if item is not None else None

    def showEvent(self, event: QShowEvent) -> None:  # noqa: N802 - Qt's name
        super().showEvent(event)
        # the cursor in the first field, not on OK: typing starts at once
        field = self.first_field()
        if field is not None:
            field.setFocus(Qt.FocusReason.ActiveWindowFocusReason)

    def problem(self) -> str:
        """What is wrong with the entries, or '' if they can be saved."""
        return ""

    def _try_accept(self) -> None:
        problem = self.problem()
        self.message.setText(problem)
        if not problem:
            self.accept()


class VesselDialog(_FormDialog):
    def __init__(
        self,
        parent: QWidget | None = None,
        *,
        name: str = "",
        imo: str = "",
        call_sign: str = "",
        title: str = "",
    ) -> None:
        super().__init__(title or self.tr("Vessel"), parent)
        self.name = QLineEdit(name)
        self.name.setPlaceholderText(self.tr("e.g. Nordic Star"))
        self.imo = QLineEdit(imo)
        self.imo.setPlaceholderText(self.tr("7 digits, e.g. 9074729"))
        self.call_sign = QLineEdit(call_sign)
        self.form.addRow(self.tr("&Name:"), self.name)
        self.form.addRow(self.tr("&IMO number:"), self.imo)
        self.form.addRow(self.tr("&Call sign:"), self.call_sign)

    def problem(self) -> str:
        if not self.name.text().strip():
            return self.tr("A vessel needs a name.")
        try:
            check_imo(self.imo.text())
        except InputError as error:
            return format_text(self.tr("IMO number: {message}"), message=error.translated_message())
        return ""

    def values(self) -> tuple[str, str, str]:
        return self.name.text().strip(), check_imo(self.imo.text()), self.call_sign.text().strip()


class CompassDialog(_FormDialog):
    def __init__(
        self,
        parent: QWidget | None = None,
        *,
        position: str = "standard",
        maker: str = "",
        model: str = "",
        serial: str = "",
        title: str = "",
    ) -> None:
        super().__init__(title or self.tr("Compass"), parent)
        self.position = QComboBox()
        labels = {
            "standard": self.tr("Standard"),
            "steering": self.tr("Steering"),
            "spare": self.tr("Spare"),
        }
        for key in COMPASS_POSITIONS:
            self.position.addItem(labels[key], key)
        self.position.setCurrentIndex(max(self.position.findData(position), 0))
        self.maker = QLineEdit(maker)
        self.model = QLineEdit(model)
        self.serial = QLineEdit(serial)
        self.form.addRow(self.tr("&Position:"), self.position)
        self.form.addRow(self.tr("&Maker:"), self.maker)
        self.form.addRow(self.tr("M&odel:"), self.model)
        self.form.addRow(self.tr("&Serial number:"), self.serial)

    def values(self) -> tuple[str, str, str, str]:
        return (
            str(self.position.currentData()),
            self.maker.text().strip(),
            self.model.text().strip(),
            self.serial.text().strip(),
        )


class SettingsDialog(_FormDialog):
    """Every declared setting, with the editor its type calls for."""

    def __init__(self, values: dict[str, Any], parent: QWidget | None = None) -> None:
        super().__init__(self.tr("Settings"), parent)
        self.editors: dict[str, QWidget] = {}
        # the language first: found at once by one who cannot read the language shown
        for setting in sorted(ALL_SETTINGS, key=lambda s: s.key != "language"):
            if setting.key == "palette":
                continue  # chosen from the View menu
            editor = self._editor(setting, values.get(setting.key, setting.default))
            self.editors[setting.key] = editor
            # one line each: a wrapped label in a form is cut off (Qt does not give it the
            # height its second line needs); the dialog is as wide as the longest instead
            label = QLabel(self.translated(setting.description) + ":")
            label.setTextFormat(Qt.TextFormat.PlainText)
            label.setBuddy(editor)
            self.form.addRow(label, editor)
        self.form.setFieldGrowthPolicy(QFormLayout.FieldGrowthPolicy.AllNonFixedFieldsGrow)

    def translated(self, text: str) -> str:
        return QCoreApplication.translate("settings", text)

    def _editor(self, setting: Setting[Any], value: Any) -> QWidget:
        if setting.choices:
            box = QComboBox()
            for choice in setting.choices:
                box.addItem(self._choice_text(setting.key, choice), choice)
            box.setCurrentIndex(max(box.findData(value), 0))
            return box
        if setting.type is int:
            spin = QSpinBox()
            spin.setRange(int(setting.minimum or 0), int(setting.maximum or 100000))
            spin.setValue(int(value))
            return spin
        if setting.type is float:
            dspin = DecimalSpinBox()  # "1.5" and "1,5" in every language
            dspin.setDecimals(1)
            dspin.setSingleStep(0.5)
            dspin.setRange(float(setting.minimum or 0.0), float(setting.maximum or 1000.0))
            dspin.setValue(float(value))
            return dspin
        return QLineEdit(str(value))

    def _choice_text(self, key: str, choice: object) -> str:
        """A choice in words where its stored value is a code (the value stored stays the code)."""
        if key == "language":
            if not choice:
                return self.tr("System language")
            return LANGUAGE_NAMES.get(str(choice), str(choice))
        words: dict[str, dict[object, str]] = {
            "angle_format": {
                "decimal": self.tr("decimal degrees (12.5°)"),
                "dm": self.tr("degrees and minutes (12°30′)"),
            },
            "palette": {
                "day": self.tr("day"),
                "dusk": self.tr("dusk"),
                "night": self.tr("night"),
            },
            "paper": {
                "A4": self.tr("A4"),
                "Letter": self.tr("Letter"),
            },
            "feed_source": {
                "off": self.tr("off"),
                "udp": self.tr("UDP (the bridge network)"),
                "serial": self.tr("serial port"),
            },
            "feed_send": {0: self.tr("off"), 1: self.tr("on")},
        }
        return words.get(key, {}).get(choice, str(choice))

    def values(self) -> dict[str, Any]:
        result: dict[str, Any] = {}
        for key, editor in self.editors.items():
            if isinstance(editor, QComboBox):
                result[key] = editor.currentData()
            elif isinstance(editor, QSpinBox | QDoubleSpinBox):
                result[key] = editor.value()
            elif isinstance(editor, QLineEdit):
                result[key] = editor.text().strip()
        return result


def confirm_delete(parent: QWidget, what: str, count: RecordCount) -> bool:
    """Ask before deleting; say plainly what would go with it. Cancel is the default."""
    if count.has_records:
        box = message_box(  # plain text: ``what`` names a vessel or a compass as the user typed it
            parent,
            QMessageBox.Icon.Warning,
            QCoreApplication.translate("ConfirmDelete", "Delete"),
            format_text(
                QCoreApplication.translate(
                    "ConfirmDelete", "Delete {what} and everything recorded on it?"
                ),
                what=what,
            ),
            format_text(
                QCoreApplication.translate(
                    "ConfirmDelete",
                    "It has {records}. They will be deleted from the compass log for good; "
                    "export them first to keep a copy.",
                ),
                records=count.describe(),
            ),
        )
    else:
        box = message_box(
            parent,
            QMessageBox.Icon.Warning,
            QCoreApplication.translate("ConfirmDelete", "Delete"),
            format_text(QCoreApplication.translate("ConfirmDelete", "Delete {what}?"), what=what),
        )
    delete = box.addButton(
        QCoreApplication.translate("ConfirmDelete", "Delete"),
        QMessageBox.ButtonRole.DestructiveRole,
    )
    cancel = box.addButton(QMessageBox.StandardButton.Cancel)
    box.setDefaultButton(cancel)
    box.exec()
    return box.clickedButton() is delete
