"""The three wizards, and opening one for a compass (resuming an unfinished survey if asked)."""

from __future__ import annotations

from PySide6.QtCore import Qt
from PySide6.QtWidgets import QMessageBox, QWidget

from compass_gui.store.log import CompassLog
from compass_gui.survey.flow import FlowError, SurveyFlow
from compass_gui.survey.full import FullCompensationFlow
from compass_gui.survey.shielding_flow import LambdaFlow
from compass_gui.survey.update import UpdateFlow
from compass_gui.ui.palettes import PaletteManager
from compass_gui.ui.text import plain_message
from compass_gui.ui.wizards.common import FlowWizard
from compass_gui.ui.wizards.full_wizard import FullWizard
from compass_gui.ui.wizards.lambda_wizard import LambdaWizard
from compass_gui.ui.wizards.update_wizard import UpdateWizard

__all__ = ["FLOWS", "open_wizard"]

FLOWS: dict[str, tuple[type[SurveyFlow], type[FlowWizard]]] = {
    "full": (FullCompensationFlow, FullWizard),
    "lambda": (LambdaFlow, LambdaWizard),
    "update": (UpdateFlow, UpdateWizard),
}


def open_wizard(
    kind: str, log: CompassLog, compass_id: int, palettes: PaletteManager, parent: QWidget
) -> FlowWizard | None:
    """Start (or resume) a procedure on a compass and show its wizard; None if it cannot start."""
    flow_class, wizard_class = FLOWS[kind]
    flow: SurveyFlow | None = None
    unfinished = flow_class.resumable(log, compass_id)
    if unfinished is not None:
        count = len(log.observations(unfinished.id))  # type: ignore[arg-type]
        box = QMessageBox(parent)
        box.setIcon(QMessageBox.Icon.Question)
        box.setWindowTitle(parent.tr("Unfinished survey"))
        box.setTextFormat(Qt.TextFormat.PlainText)
        box.setText(
            parent.tr(
                "An unfinished survey of {date} was found ({count} observations recorded)."
            ).format(date=unfinished.started.strftime("%Y-%m-%d %H:%M"), count=count)
        )
        box.setInformativeText(
            parent.tr(
                "Resume it where you were, or start anew (the unfinished one is kept in the log, marked abandoned)?"
            )
        )
        resume = box.addButton(parent.tr("&Resume"), QMessageBox.ButtonRole.AcceptRole)
        anew = box.addButton(parent.tr("Start &anew"), QMessageBox.ButtonRole.DestructiveRole)
        box.addButton(QMessageBox.StandardButton.Cancel)
        box.setDefaultButton(resume)
        box.exec()
        if box.clickedButton() is resume:
            flow = flow_class.resume(log, unfinished.id)  # type: ignore[arg-type]
        elif box.clickedButton() is anew:
            flow_class(log, unfinished).abandon()
        else:
            return None
    if flow is None:
        try:
            flow = flow_class.start(log, compass_id)
        except FlowError as error:
            plain_message(
                parent,
                QMessageBox.Icon.Information,
                parent.tr("Cannot start"),
                str(error).capitalize() + ".",
            )
            return None
    wizard = wizard_class(flow, palettes, parent)  # type: ignore[arg-type]
    wizard.setWindowModality(Qt.WindowModality.WindowModal)
    wizard.setAttribute(Qt.WidgetAttribute.WA_DeleteOnClose)
    wizard.show()
    return wizard
