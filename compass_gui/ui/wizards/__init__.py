"""The three wizards, and opening one for a compass (resuming an unfinished survey if asked)."""

from __future__ import annotations

from typing import TYPE_CHECKING

from PySide6.QtCore import QCoreApplication, Qt
from PySide6.QtWidgets import QMessageBox, QWidget

from compass_gui.core.errors import error_text
from compass_gui.survey.update import UpdateFlow
from compass_gui.survey.workspace import FlowError, RecordNotFoundError, StoreError, Workspace
from compass_gui.ui.palettes import PaletteManager
from compass_gui.ui.text import message_box, plain_message
from compass_gui.ui.wizards.common import FlowWizard
from compass_gui.ui.wizards.full_wizard import FullWizard
from compass_gui.ui.wizards.lambda_wizard import LambdaWizard
from compass_gui.ui.wizards.update_wizard import UpdateWizard

if TYPE_CHECKING:
    from compass_gui.core.records import CompassCheck

__all__ = ["WIZARDS", "open_wizard"]

WIZARDS: dict[str, type[FlowWizard]] = {
    "full": FullWizard,
    "lambda": LambdaWizard,
    "update": UpdateWizard,
}


def open_wizard(
    kind: str,
    workspace: Workspace,
    compass_id: int,
    palettes: PaletteManager,
    parent: QWidget,
    *,
    resume: int | None = None,
    prefill: CompassCheck | None = None,
) -> FlowWizard | None:
    """Start (or resume) a procedure on a compass and show its wizard; None if it cannot start.

    With ``resume`` (a survey's id) that unfinished survey goes on where it was
    left, without asking; otherwise an unfinished one of this kind is offered
    to be resumed or ended. ``prefill`` (a check of the compass error book)
    fills a single-heading update started anew as if typed from the check
    (:meth:`UpdateFlow.prefill`); a survey resumed keeps what it holds.
    """
    flow = None
    if resume is not None:
        try:
            flow = workspace.resume_flow(kind, resume)
        except (FlowError, RecordNotFoundError, StoreError) as error:  # ended, gone, unreadable
            plain_message(
                parent,
                QMessageBox.Icon.Information,
                QCoreApplication.translate("FlowWizard", "Cannot resume"),
                error_text(error).capitalize() + ".",
            )
            return None
    unfinished = workspace.unfinished_survey(kind, compass_id) if flow is None else None
    if unfinished is not None:
        survey, count = unfinished
        box = message_box(
            parent,
            QMessageBox.Icon.Question,
            QCoreApplication.translate("FlowWizard", "Unfinished survey"),
            QCoreApplication.translate(
                "FlowWizard",
                "An unfinished survey of {date} was found (%n observation(s) recorded).",
                None,
                count,
            ).format(date=survey.started.strftime("%Y-%m-%d %H:%M")),
            QCoreApplication.translate(
                "FlowWizard",
                "Resume it where you were, or start anew (the unfinished one is kept in the log, marked abandoned)?",
            ),
        )
        go_on = box.addButton(
            QCoreApplication.translate("FlowWizard", "&Resume"), QMessageBox.ButtonRole.AcceptRole
        )
        anew = box.addButton(
            QCoreApplication.translate("FlowWizard", "Start &anew"),
            QMessageBox.ButtonRole.DestructiveRole,
        )
        box.addButton(QMessageBox.StandardButton.Cancel)
        box.setDefaultButton(go_on)
        box.exec()
        if box.clickedButton() is go_on:
            flow = workspace.resume_flow(kind, survey.key)
        elif box.clickedButton() is anew:
            workspace.abandon_survey(kind, survey)
        else:
            return None
    if flow is None:
        try:
            flow = workspace.start_flow(kind, compass_id)
        except FlowError as error:
            plain_message(
                parent,
                QMessageBox.Icon.Information,
                QCoreApplication.translate("FlowWizard", "Cannot start"),
                error_text(error).capitalize() + ".",
            )
            return None
        if (
            prefill is not None
            and isinstance(flow, UpdateFlow)
            and prefill.compass_id in (None, compass_id)
        ):
            flow.prefill(prefill)
    wizard = WIZARDS[kind](flow, palettes, parent)  # type: ignore[arg-type]
    wizard.setWindowModality(Qt.WindowModality.WindowModal)
    wizard.setAttribute(Qt.WidgetAttribute.WA_DeleteOnClose)
    wizard.show()
    return wizard
