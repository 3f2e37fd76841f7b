"""File → Restore from backup…: the backups listed, one chosen, a confirmation; and the offer after damage.

The window gets the backups from the Workspace and hands the chosen one back
to it; this module only shows them and asks. Every text is plain (a folder
name may hold anything).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

from PySide6.QtCore import QCoreApplication, Qt
from PySide6.QtWidgets import (
    QAbstractItemView,
    QDialog,
    QDialogButtonBox,
    QHeaderView,
    QLabel,
    QMessageBox,
    QPushButton,
    QTableWidget,
    QTableWidgetItem,
    QVBoxLayout,
    QWidget,
)

from compass_gui.core.i18n import format_text
from compass_gui.survey.workspace import BackupInfo

if TYPE_CHECKING:
    from compass_gui.ui.main_window import MainWindow

__all__ = ["BackupDialog", "confirm_restore", "format_size", "offer_restore_after_damage"]


def format_size(size: int) -> str:
    """A file size as people read it: 812 bytes, 56 kB, 1.3 MB."""
    if size < 1000:
        return QCoreApplication.translate("BackupDialog", "%n byte(s)", None, size)
    if size < 1_000_000:
        return format_text(
            QCoreApplication.translate("BackupDialog", "{size:.0f} kB"), size=size / 1000
        )
    return format_text(
        QCoreApplication.translate("BackupDialog", "{size:.1f} MB"), size=size / 1_000_000
    )


def _when(backup: BackupInfo) -> str:
    return backup.taken_local.strftime("%Y-%m-%d %H:%M:%S")


class BackupDialog(QDialog):
    """The backups, newest first; the newest readable one is selected."""

    def __init__(self, backups: Sequence[BackupInfo], parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setWindowTitle(self.tr("Restore from backup"))
        self.resize(620, 380)
        self._backups = list(backups)
        layout = QVBoxLayout(self)
        intro = QLabel(
            self.tr(
                "Choose the backup to put back in place of the compass log. The log as it is "
                "now is backed up first, so a restore can be undone by restoring that backup."
            )
        )
        intro.setWordWrap(True)
        intro.setTextFormat(Qt.TextFormat.PlainText)
        layout.addWidget(intro)

        self.table = QTableWidget(len(self._backups), 4)
        self.table.setHorizontalHeaderLabels(
            [self.tr("Taken"), self.tr("Size"), self.tr("Cards"), self.tr("Vessels")]
        )
        self.table.verticalHeader().hide()
        self.table.setSelectionBehavior(QAbstractItemView.SelectionBehavior.SelectRows)
        self.table.setSelectionMode(QAbstractItemView.SelectionMode.SingleSelection)
        self.table.setEditTriggers(QAbstractItemView.EditTrigger.NoEditTriggers)
        self.table.horizontalHeader().setSectionResizeMode(0, QHeaderView.ResizeMode.Stretch)
        for row, backup in enumerate(self._backups):
            cells = [
                _when(backup),
                format_size(backup.size),
                "—" if backup.cards is None else str(backup.cards),
                "—" if backup.vessels is None else str(backup.vessels),
            ]
            for column, text in enumerate(cells):
                item = QTableWidgetItem(text)
                if column:
                    item.setTextAlignment(
                        Qt.AlignmentFlag.AlignRight | Qt.AlignmentFlag.AlignVCenter
                    )
                if not backup.usable:
                    item.setFlags(Qt.ItemFlag.NoItemFlags)  # shown, not choosable
                    item.setToolTip(backup.problem)
                self.table.setItem(row, column, item)
        layout.addWidget(self.table)
        self.folder = QLabel(
            format_text(self.tr("In {folder}"), folder=str(self._backups[0].path.parent))
            if self._backups
            else ""
        )
        self.folder.setTextFormat(Qt.TextFormat.PlainText)
        layout.addWidget(self.folder)

        self.buttons = QDialogButtonBox(QDialogButtonBox.StandardButton.Cancel)
        self.restore_button: QPushButton = self.buttons.addButton(
            self.tr("&Restore…"), QDialogButtonBox.ButtonRole.AcceptRole
        )
        self.buttons.accepted.connect(self.accept)
        self.buttons.rejected.connect(self.reject)
        layout.addWidget(self.buttons)
        self.table.itemSelectionChanged.connect(self._selection_changed)
        self.table.doubleClicked.connect(lambda _: self.chosen() and self.accept())
        first = next((i for i, b in enumerate(self._backups) if b.usable), None)
        if first is not None:
            self.table.selectRow(first)
        self._selection_changed()

    def select(self, backup: BackupInfo) -> None:
        """Select ``backup``'s row (as a click would)."""
        self.table.selectRow(self._backups.index(backup))

    def chosen(self) -> BackupInfo | None:
        rows = self.table.selectionModel().selectedRows()
        if not rows:
            return None
        backup = self._backups[rows[0].row()]
        return backup if backup.usable else None

    def _selection_changed(self) -> None:
        self.restore_button.setEnabled(self.chosen() is not None)


def _plain_box(parent: QWidget, icon: QMessageBox.Icon, title: str, text: str) -> QMessageBox:
    box = QMessageBox(icon, title, text, QMessageBox.StandardButton.NoButton, parent)
    box.setTextFormat(Qt.TextFormat.PlainText)
    return box


def confirm_restore(parent: QWidget, backup: BackupInfo) -> bool:
    """Ask before the log is replaced; the default answer is No."""
    box = _plain_box(
        parent,
        QMessageBox.Icon.Question,
        QCoreApplication.translate("BackupDialog", "Restore from backup"),
        format_text(
            QCoreApplication.translate(
                "BackupDialog",
                "Replace the compass log with {backup}?\n\n"
                "The log as it is now is backed up first: restoring that backup undoes this.",
            ),
            backup=backup.describe(),
        ),
    )
    box.setStandardButtons(QMessageBox.StandardButton.Yes | QMessageBox.StandardButton.No)
    box.setDefaultButton(QMessageBox.StandardButton.No)
    box.exec()
    return box.clickedButton() is box.button(QMessageBox.StandardButton.Yes)


def offer_restore_after_damage(window: MainWindow) -> bool:
    """Tell which damaged file was set aside and where; offer the latest backup (Yes restores it)."""
    workspace = window.workspace
    report = workspace.recovery
    if report is None:
        return False
    latest = workspace.latest_backup()
    text = report.describe()
    if latest is not None:
        text += "\n\n" + format_text(
            QCoreApplication.translate("BackupDialog", "Restore the latest backup, {backup}?"),
            backup=latest.describe(),
        )
    else:
        text += "\n\n" + QCoreApplication.translate(
            "BackupDialog", "There is no backup to restore."
        )
    box = _plain_box(
        window,
        QMessageBox.Icon.Warning,
        QCoreApplication.translate("BackupDialog", "The compass log was damaged"),
        text,
    )
    if latest is None:
        box.setStandardButtons(QMessageBox.StandardButton.Ok)
        box.exec()
        return False
    box.setStandardButtons(QMessageBox.StandardButton.Yes | QMessageBox.StandardButton.No)
    box.setDefaultButton(QMessageBox.StandardButton.Yes)
    box.exec()
    if box.clickedButton() is not box.button(QMessageBox.StandardButton.Yes):
        return False
    return window.restore_backup(latest, confirm=False)
