"""The main window: a thin frame that wires the navigator to the views.

It asks the :class:`Workspace` for what to show and hands model objects to
the views; files, records and numbers are the workspace's business.
"""

from __future__ import annotations

import sys
from collections.abc import Callable, Iterator
from contextlib import contextmanager, suppress
from pathlib import Path
from typing import TYPE_CHECKING

from PySide6.QtCore import QSize, Qt, QTimer
from PySide6.QtGui import (
    QAction,
    QActionGroup,
    QCloseEvent,
    QGuiApplication,
    QKeySequence,
    QPageLayout,
    QPainter,
    QPaintEvent,
)
from PySide6.QtPrintSupport import QPrintPreviewDialog
from PySide6.QtWidgets import (
    QApplication,
    QDockWidget,
    QFileDialog,
    QGridLayout,
    QLabel,
    QMainWindow,
    QMessageBox,
    QProgressBar,
    QPushButton,
    QTabWidget,
    QVBoxLayout,
    QWidget,
)

from compass_gui import __version__
from compass_gui.core.card_check import DamagedCardError
from compass_gui.core.errors import CompassError, error_text
from compass_gui.core.i18n import format_text
from compass_gui.core.records import Card, IssuedCard
from compass_gui.core.settings import (
    ALL_SETTINGS,
    FEED_SOURCE,
    LANGUAGE,
    PALETTE,
    PAPER,
    TABLE_STEP,
)
from compass_gui.survey.workspace import (
    LARGE_IMPORT_BYTES,
    HasRecordsError,
    ImportDocument,
    RecordNotFoundError,
    StoreError,
    UnfinishedRow,
    Workspace,
    read_import,
)
from compass_gui.ui.accuracy_view import AccuracyView
from compass_gui.ui.book_view import BookView
from compass_gui.ui.card_view import CardView
from compass_gui.ui.converter_widget import ConverterWidget
from compass_gui.ui.dialogs import CompassDialog, SettingsDialog, VesselDialog, confirm_delete
from compass_gui.ui.history_view import HistoryView
from compass_gui.ui.language import current_language, resolve_language, switch_language
from compass_gui.ui.lazy_plot import build_after_first_paint
from compass_gui.ui.navigator import Navigator, NavigatorItem
from compass_gui.ui.palettes import PaletteManager
from compass_gui.ui.printing import Printing
from compass_gui.ui.tasks import TaskRunner
from compass_gui.ui.text import message_box, plain_message, plain_tooltip

if TYPE_CHECKING:
    from compass_gui.survey.flow import SurveyFlow
    from compass_gui.survey.workspace import BackupInfo
    from compass_gui.ui.wizards.common import FlowWizard

__all__ = ["MainWindow"]


# what is on screen → the manual's section for it (F1)
MANUAL_SECTIONS = {"card": "card", "history": "card", "accuracy": "update", "book": "book"}
DOCK_FEATURES = (
    QDockWidget.DockWidgetFeature.DockWidgetClosable
    | QDockWidget.DockWidgetFeature.DockWidgetMovable
    | QDockWidget.DockWidgetFeature.DockWidgetFloatable
)


class _ElidedLabel(QLabel):
    """A one-line label that shortens its text in the middle when narrow (a long folder path).

    The whole text is in its tooltip; it never holds the window wider than the screen.
    """

    def __init__(self, text: str) -> None:
        super().__init__(text)
        self.setTextFormat(Qt.TextFormat.PlainText)
        self.setToolTip(plain_tooltip(text))
        self.setMinimumWidth(80)

    def minimumSizeHint(self) -> QSize:  # noqa: N802 - Qt's name
        hint = super().minimumSizeHint()
        hint.setWidth(80)
        return hint

    def paintEvent(self, event: QPaintEvent) -> None:  # noqa: N802 - Qt's name
        painter = QPainter(self)
        rect = self.contentsRect()
        text = self.fontMetrics().elidedText(
            self.text(), Qt.TextElideMode.ElideMiddle, rect.width()
        )
        painter.drawText(
            rect, int(Qt.AlignmentFlag.AlignLeft | Qt.AlignmentFlag.AlignVCenter), text
        )
        painter.end()


def _size(path: str) -> int:
    try:
        return Path(path).stat().st_size
    except OSError:
        return 0  # read_import says why it cannot be read


def _landscape(dialog: QPrintPreviewDialog) -> None:
    """The book's pages are landscape: the preview's printer turned to match, then shown."""
    dialog.printer().setPageOrientation(QPageLayout.Orientation.Landscape)
    dialog.exec()


class MainWindow(QMainWindow):
    def __init__(
        self, workspace: Workspace, palettes: PaletteManager, parent: QWidget | None = None
    ) -> None:
        super().__init__(parent)
        self.workspace = workspace
        self.palettes = palettes
        self.tasks = TaskRunner(self)
        self.context: IssuedCard | None = None
        self.selected: NavigatorItem | None = None
        self.wizard: FlowWizard | None = None
        self._compass_id: int | None = None
        self._unfinished: dict[int, tuple[UnfinishedRow, ...]] = {}  # by compass, from the tree
        self.setWindowTitle(self.tr("Compass deviation — compass log"))
        self._fit_screen(1360, 860)

        self.navigator = Navigator()
        self.navigator.picked.connect(self._picked)
        self.navigator.resume_requested.connect(self._resume_row)
        self.card_view = CardView(palettes)
        self.card_view.step_changed.connect(self._step_changed)
        self.card_view.resume_requested.connect(self.resume_survey)
        self.history_view = HistoryView(palettes)
        self.accuracy_view = AccuracyView(palettes, self.tasks)
        self.converter = ConverterWidget(palettes)
        self.book_view = BookView(workspace, palettes)
        self.book_view.book_changed.connect(self._book_changed)
        self.book_view.update_requested.connect(self.start_update_from_book)
        self.book_view.new_card_requested.connect(self.new_card_from_book)
        self.book_view.print_requested.connect(self.print_book)
        self.book_view.pdf_requested.connect(self.save_book_pdf)

        self.tabs = QTabWidget()
        self.tabs.addTab(self.card_view, self.tr("&Card"))
        self.tabs.addTab(self.history_view, self.tr("&History"))
        self.tabs.addTab(self.accuracy_view, self.tr("&Accuracy of an update"))
        # last: Ctrl+1…3 keep the tabs they always opened
        self.tabs.addTab(self.book_view, self.tr("Compass error &book"))
        self.setCentralWidget(self.tabs)

        self._build_actions()
        # The side panels are dock widgets: on a small screen each can be closed (View brings
        # it back), floated onto another screen, or tabbed with the other; the card keeps the
        # middle. (A splitter could only squeeze them.)
        self.navigator_dock = self._build_navigator_dock()
        self.converter_dock = QDockWidget(self.tr("Converter"), self)
        self.converter_dock.setObjectName("converterDock")
        self.converter_dock.setWidget(self.converter)
        self.converter_dock.setFeatures(DOCK_FEATURES)
        # under the navigator, not on the right: on a laptop's 1280 px the card needs the width
        self.addDockWidget(
            Qt.DockWidgetArea.LeftDockWidgetArea, self.converter_dock, Qt.Orientation.Vertical
        )
        for dock, key in (
            (self.navigator_dock, "Ctrl+Shift+V"),
            (self.converter_dock, "Ctrl+Shift+K"),
        ):
            toggle = dock.toggleViewAction()
            toggle.setShortcut(QKeySequence(key))
            self.view_menu.addAction(toggle)

        self.busy = QProgressBar()
        self.busy.setMaximumWidth(220)
        self.busy.setRange(0, 100)
        self.busy.hide()
        self.busy_label = QLabel()
        self.statusBar().addPermanentWidget(self.busy_label)
        self.statusBar().addPermanentWidget(self.busy)
        self.statusBar().addWidget(
            _ElidedLabel(self.tr("Compass log: {folder}").format(folder=workspace.folder)), 1
        )
        self.tasks.busy_changed.connect(self._busy_changed)
        self.printing = Printing(self.tasks, lambda: workspace.setting(PAPER), self)
        self.printing.done.connect(lambda message: self.statusBar().showMessage(message, 10000))
        self.printing.failed.connect(
            lambda message: plain_message(
                self, QMessageBox.Icon.Warning, self.tr("Not printed"), message
            )
        )
        self.accuracy_view.print_requested.connect(self.print_errors)
        self.accuracy_view.pdf_requested.connect(self.save_errors_pdf)
        self.tasks.progress.connect(lambda fraction: self.busy.setValue(int(100 * fraction)))

        palettes.apply(workspace.setting(PALETTE))
        self._palette_actions[palettes.colours.name].setChecked(True)
        self.refresh()
        build_after_first_paint(self)  # the plots: pyqtgraph is not waited for
        if workspace.setting(FEED_SOURCE) != "off":  # off: neither QtNetwork nor pynmeagps loads
            from compass_gui.ui.feed_dialog import start_feed_after_first_paint

            start_feed_after_first_paint(self, workspace)

    # --- building -----------------------------------------------------------------------

    def _action(
        self,
        text: str,
        slot: object,
        shortcut: QKeySequence | QKeySequence.StandardKey | str | None = None,
        tip: str = "",
    ) -> QAction:
        action = QAction(text, self)
        action.triggered.connect(slot)
        if shortcut is not None:
            action.setShortcut(QKeySequence(shortcut))
        if tip:
            action.setStatusTip(tip)
        return action

    def _build_actions(self) -> None:
        menu = self.menuBar()
        file_menu = menu.addMenu(self.tr("&File"))
        self.import_action = self._action(
            self.tr("&Import card or survey…"), self.import_file, QKeySequence.StandardKey.Open
        )
        self.export_card_action = self._action(self.tr("&Export card…"), self.export_card, "Ctrl+E")
        self.export_survey_action = self._action(
            self.tr("Export the card's &survey…"), self.export_survey
        )
        file_menu.addActions(
            [self.import_action, self.export_card_action, self.export_survey_action]
        )
        file_menu.addSeparator()
        self.print_card_action = self._action(
            self.tr("&Print card…"), self.print_card, QKeySequence.StandardKey.Print
        )
        self.card_pdf_action = self._action(
            self.tr("Save card as P&DF…"), self.save_card_pdf, "Ctrl+Shift+P"
        )
        self.print_report_action = self._action(self.tr("Print survey &report…"), self.print_report)
        self.report_pdf_action = self._action(
            self.tr("Save survey report as PD&F…"), self.save_report_pdf
        )
        file_menu.addActions(
            [
                self.print_card_action,
                self.card_pdf_action,
                self.print_report_action,
                self.report_pdf_action,
            ]
        )
        file_menu.addSeparator()
        self.restore_action = self._action(
            self.tr("Restore from &backup…"),
            lambda: self.restore_backup(),
            tip=self.tr("Put a backup of the compass log back in its place"),
        )
        file_menu.addAction(self.restore_action)
        file_menu.addSeparator()
        file_menu.addAction(
            self._action(self.tr("&Quit"), self.close, QKeySequence.StandardKey.Quit)
        )

        records = menu.addMenu(self.tr("&Vessel"))
        self.add_vessel_action = self._action(
            self.tr("Add &vessel…"), self.add_vessel, QKeySequence.StandardKey.New
        )
        self.add_compass_action = self._action(
            self.tr("Add &compass…"), self.add_compass, "Ctrl+Shift+N"
        )
        self.edit_action = self._action(self.tr("&Edit…"), self.edit_selected, "F2")
        self.delete_action = self._action(
            self.tr("&Delete…"), self.delete_selected, QKeySequence.StandardKey.Delete
        )
        records.addActions(
            [self.add_vessel_action, self.add_compass_action, self.edit_action, self.delete_action]
        )

        procedures = menu.addMenu(self.tr("&Compass"))
        self.full_action = self._action(
            self.tr("&Full compensation…"), lambda: self.start_wizard("full"), "Ctrl+Shift+F"
        )
        self.lambda_action = self._action(
            self.tr("&λ from the deflector…"), lambda: self.start_wizard("lambda"), "Ctrl+Shift+L"
        )
        self.update_action = self._action(
            self.tr("&Single-heading update…"), lambda: self.start_wizard("update"), "Ctrl+Shift+U"
        )
        procedures.addActions([self.full_action, self.lambda_action, self.update_action])
        toolbar = self.addToolBar(self.tr("Procedures"))
        toolbar.setObjectName("procedures")
        toolbar.setMovable(False)
        toolbar.addActions([self.full_action, self.lambda_action, self.update_action])

        self.view_menu = menu.addMenu(self.tr("V&iew"))
        group = QActionGroup(self)
        self._palette_actions: dict[str, QAction] = {}
        for name, label, key in (
            ("day", self.tr("&Day"), "Ctrl+Shift+1"),
            ("dusk", self.tr("D&usk"), "Ctrl+Shift+2"),
            ("night", self.tr("&Night"), "Ctrl+Shift+3"),
        ):
            action = self._action(label, lambda _=False, n=name: self.set_palette(n), key)
            action.setCheckable(True)
            group.addAction(action)
            self.view_menu.addAction(action)
            self._palette_actions[name] = action
        self.view_menu.addSeparator()
        for index, key in enumerate(("Ctrl+1", "Ctrl+2", "Ctrl+3", "Ctrl+4")):
            tab = self.tabs.tabText(index).replace("&", "")
            self.view_menu.addAction(
                self._action(tab, lambda _=False, i=index: self.tabs.setCurrentIndex(i), key)
            )
        self.view_menu.addSeparator()

        tools = menu.addMenu(self.tr("&Tools"))
        tools.addAction(
            self._action(
                self.tr("&Settings…"), self.edit_settings, QKeySequence.StandardKey.Preferences
            )
        )
        tools.addAction(self._action(self.tr("&Heading feed…"), self.show_feed_dialog))
        help_menu = menu.addMenu(self.tr("&Help"))
        self.manual_action = self._action(
            self.tr("&Manual"),
            self.show_manual,
            QKeySequence.StandardKey.HelpContents,
            tip=self.tr("The manual, at the part about what is on screen"),
        )
        self.manual_action.setShortcutContext(Qt.ShortcutContext.ApplicationShortcut)
        help_menu.addAction(self.manual_action)
        help_menu.addAction(self._action(self.tr("&About"), self.about))

    def _fit_screen(self, width: int, height: int) -> None:
        """Open at ``width`` × ``height``, or the screen's free area if that is smaller."""
        screen = self.screen() or QGuiApplication.primaryScreen()
        if screen is not None:
            free = screen.availableGeometry()
            width, height = min(width, free.width()), min(height, free.height())
        self.resize(width, height)

    def _build_navigator_dock(self) -> QDockWidget:
        panel = QWidget()
        layout = QVBoxLayout(panel)
        layout.setContentsMargins(4, 4, 4, 4)
        layout.addWidget(self.navigator, 1)
        buttons = QGridLayout()  # two by two: the panel stays narrow
        for index, action in enumerate(
            (self.add_vessel_action, self.add_compass_action, self.edit_action, self.delete_action)
        ):
            button = QPushButton(action.text().replace("…", "").replace("&", ""))
            button.setToolTip(action.shortcut().toString(QKeySequence.SequenceFormat.NativeText))
            button.clicked.connect(action.trigger)
            buttons.addWidget(button, index // 2, index % 2)
        layout.addLayout(buttons)
        dock = QDockWidget(self.tr("Vessels and compasses"), self)
        dock.setObjectName("navigatorDock")
        dock.setWidget(panel)
        dock.setFeatures(DOCK_FEATURES)
        self.addDockWidget(Qt.DockWidgetArea.LeftDockWidgetArea, dock)
        return dock

    # --- showing -----------------------------------------------------------------------------

    def refresh(self, select: NavigatorItem | None = None) -> None:
        """Bring the navigator up to date with the log and show the selection (or the first vessel).

        Only the rows that changed are touched; the views are shown again when
        the row in view, or what its vessel holds, changed (the navigator says
        so with ``picked``), or when the window let go of its selection.
        """
        tree = self.workspace.tree()
        unfinished = {
            node.compass.key: node.unfinished
            for vessel in tree
            for node in vessel.compasses
            if node.unfinished
        }
        self._unfinished = unfinished  # a change to them changes their vessel's node: re-picked
        self.navigator.show_tree(tree, select or self.selected)
        current = self.navigator.current()
        if current != self.selected:  # e.g. after a delete or a restore set it to None
            self._picked(current)

    def _picked(self, item: NavigatorItem | None) -> None:
        self.selected = item
        workspace = self.workspace
        options = workspace.options()
        compass_id = item.compass_id if item else None
        if item is not None and item.kind == "vessel":
            compasses = workspace.compasses(item.vessel_id)
            compass_id = compasses[0].id if compasses else None
        context = None
        damaged = ""
        try:
            if item is not None and item.card_id is not None:
                context = workspace.card_context(item.card_id)
            elif compass_id is not None:
                context = workspace.current_card_context(compass_id)
        except DamagedCardError as error:  # never shown, never printed
            damaged = error_text(error)
        self.context = context
        self._tell_sender(context)
        heading = ""
        if item is not None and context is None:
            vessel = workspace.vessel(item.vessel_id)
            heading = (
                vessel.name
                if compass_id is None
                else f"{vessel.name} — {workspace.compass(compass_id).label}"
            )
            if damaged:
                self.card_view.empty.setText("⚠ " + damaged[0].upper() + damaged[1:] + ".")
            elif compass_id is None:
                self.card_view.empty.setText(
                    self.tr("No compass recorded for this vessel yet: add one with “Add compass”.")
                )
            else:
                self.card_view.empty.setText(
                    self.tr(
                        "No card yet for this compass. Start a full compensation, or import a card."
                    )
                )
        self.card_view.show_context(context, options, heading=heading)
        self.card_view.show_unfinished(
            self._unfinished.get(compass_id, ()) if compass_id is not None else ()
        )
        self.history_view.show_history(
            workspace.history(compass_id) if compass_id is not None else None, options
        )
        self.converter.set_context(context, options)
        self.accuracy_view.set_context(context)
        # the book compares with the card in force, whichever of the compass's cards is shown
        in_force = context if context is not None and context.is_current else None
        if in_force is None and context is not None and compass_id is not None:
            with suppress(DamagedCardError):
                in_force = workspace.current_card_context(compass_id)
        self.book_view.show_compass(
            compass_id, in_force, options, title=self._book_title(compass_id)
        )
        self._show_book()
        has_card = context is not None
        self.export_card_action.setEnabled(has_card)
        has_survey = has_card and context.card.survey_id is not None  # type: ignore[union-attr]
        self.export_survey_action.setEnabled(has_survey)
        for action in (self.print_card_action, self.card_pdf_action):
            action.setEnabled(has_card)
        for action in (self.print_report_action, self.report_pdf_action):
            action.setEnabled(has_survey)
        self.add_compass_action.setEnabled(item is not None)
        self.edit_action.setEnabled(item is not None and item.kind in ("vessel", "compass"))
        for action in (self.full_action, self.lambda_action, self.update_action):
            action.setEnabled(compass_id is not None)
        self._compass_id = compass_id
        self.delete_action.setEnabled(item is not None and item.kind in ("vessel", "compass"))

    def _book_title(self, compass_id: int | None) -> str:
        if compass_id is None:
            return self.tr("Compass error book")
        compass = self.workspace.compass(compass_id)
        vessel = self.workspace.vessel(compass.vessel_id)
        return self.tr("{vessel} — {compass}").format(vessel=vessel.name, compass=compass.label)

    def _show_book(self) -> None:
        """The book's verdict and checks on the card in force (not on an older card shown)."""
        view = self.book_view
        context = self.context
        shows_in_force = context is not None and context.is_current
        checks = []
        if shows_in_force and view.compass_id is not None:
            with self._not_read():
                checks = self.workspace.checks_since_card(view.compass_id)
        self.card_view.show_book(view.verdict if shows_in_force else None, checks)
        estimate = view.verdict.estimate if view.verdict is not None else None
        newest = next((c.observed.date() for c in view.checks() if not c.excluded), None)
        compass_id = view.compass_id
        history = (
            (lambda: self.workspace.book_history(compass_id)) if compass_id is not None else None
        )
        self.history_view.show_book_estimate(estimate, newest, history)

    def _book_changed(self) -> None:
        self._show_book()

    def _step_changed(self, step: int) -> None:
        with self._not_saved():
            self.workspace.set_setting(TABLE_STEP, step)
        self._picked(self.selected)

    def set_palette(self, name: str) -> None:
        self.palettes.apply(name)
        with self._not_saved():  # the colours change all the same
            self.workspace.set_setting(PALETTE, name)
        self._palette_actions[name].setChecked(True)

    def _busy_changed(self, busy: bool, label: str) -> None:
        self.busy.setVisible(busy)
        self.busy.setValue(0)
        self.busy_label.setText(label if busy else "")

    # --- vessels and compasses ------------------------------------------------------------------

    def _report(self, error: Exception) -> None:
        plain_message(self, QMessageBox.Icon.Warning, self.tr("Not done"), error_text(error))

    def add_vessel(self) -> None:
        dialog = VesselDialog(self, title=self.tr("Add vessel"))
        if dialog.exec():
            with self._not_saved():
                vessel = self.workspace.add_vessel(*dialog.values())
                self.refresh(NavigatorItem("vessel", vessel.key))

    def add_compass(self) -> None:
        if self.selected is None:
            return
        dialog = CompassDialog(self, title=self.tr("Add compass"))
        if dialog.exec():
            with self._not_saved():
                compass = self.workspace.add_compass(self.selected.vessel_id, *dialog.values())
                self.refresh(NavigatorItem("compass", self.selected.vessel_id, compass.id))

    def edit_selected(self) -> None:
        item = self.selected
        if item is None:
            return
        if item.kind == "vessel":
            vessel = self.workspace.vessel(item.vessel_id)
            dialog = VesselDialog(
                self,
                name=vessel.name,
                imo=vessel.imo,
                call_sign=vessel.call_sign,
                title=self.tr("Edit vessel"),
            )
            if dialog.exec():
                with self._not_saved():
                    self.workspace.update_vessel(item.vessel_id, *dialog.values())
                    self.refresh(item)
        elif item.kind == "compass" and item.compass_id is not None:
            compass = self.workspace.compass(item.compass_id)
            compass_dialog = CompassDialog(
                self,
                position=compass.position,
                maker=compass.maker,
                model=compass.model,
                serial=compass.serial,
                title=self.tr("Edit compass"),
            )
            if compass_dialog.exec():
                with self._not_saved():
                    self.workspace.update_compass(item.compass_id, *compass_dialog.values())
                    self.refresh(item)

    def delete_selected(self) -> None:
        item = self.selected
        if item is None or item.kind not in ("vessel", "compass"):
            return
        try:
            if item.kind == "vessel":
                vessel = self.workspace.vessel(item.vessel_id)
                count = self.workspace.vessel_records(item.vessel_id)
                if confirm_delete(
                    self, self.tr("the vessel {name}").format(name=vessel.name), count
                ):
                    self.workspace.delete_vessel(item.vessel_id, with_records=count.has_records)
                    self.selected = None
                    self.refresh()
            elif item.compass_id is not None:
                compass = self.workspace.compass(item.compass_id)
                count = self.workspace.compass_records(item.compass_id)
                if confirm_delete(self, compass.label, count):
                    self.workspace.delete_compass(item.compass_id, with_records=count.has_records)
                    self.refresh(NavigatorItem("vessel", item.vessel_id))
        except (HasRecordsError, RecordNotFoundError, StoreError) as error:
            self._report(error)

    # --- files ---------------------------------------------------------------------------------

    def import_file(self, path: str | None = None) -> bool:
        """Import a card or survey file; a large one is read off the GUI thread, with progress.

        Returns whether it was imported (for a large file: whether reading it began).
        """
        if not path:
            path, _ = QFileDialog.getOpenFileName(
                self,
                self.tr("Import a card or a survey"),
                "",
                self.tr("Cards and surveys (*.json);;All files (*)"),
            )
            if not path:
                return False
        if _size(path) > LARGE_IMPORT_BYTES:
            chosen = path

            def work(progress: Callable[[float], None]) -> ImportDocument:
                progress(0.05)
                read = read_import(chosen)
                progress(0.9)
                return read

            self.tasks.run(
                self.tr("Reading {name}…").format(name=Path(path).name),
                work,
                self._store_import,
                self._not_imported,
            )
            return True
        try:
            read = read_import(path)
        except CompassError as error:
            self._not_imported(error_text(error))
            return False
        return self._store_import(read)

    def _not_imported(self, error: str) -> None:
        plain_message(
            self,
            QMessageBox.Icon.Warning,
            self.tr("Not imported"),
            self.tr("{error}\n\nNothing was changed in the compass log.").format(error=error),
        )

    def _store_import(self, read: ImportDocument) -> bool:
        try:
            result = self.workspace.store_import(read)
        except (CompassError, StoreError) as error:
            self._not_imported(error_text(error))
            return False
        if result.card is not None:
            self.refresh(
                NavigatorItem("card", result.vessel.key, result.compass.key, result.card.key)
            )
            message = self.tr("Card of {date} added to {vessel}, {compass}.").format(
                date=result.card.issued.isoformat(),
                vessel=result.vessel.name,
                compass=result.compass.label,
            )
        else:
            self.refresh(NavigatorItem("compass", result.vessel.key, result.compass.key))
            message = self.tr("Survey added to {vessel}, {compass}.").format(
                vessel=result.vessel.name, compass=result.compass.label
            )
        self.statusBar().showMessage(message, 10000)
        if result.note:
            plain_message(
                self,
                QMessageBox.Icon.Information,
                self.tr("Imported"),
                f"{message}\n\n{result.note[0].upper()}{result.note[1:]}.",
            )
        return True

    def export_card(self, path: str | None = None) -> bool:
        if self.context is None or self.context.card.id is None:
            return False
        if not path:
            suggested = str(
                Path.home() / self.workspace.suggested_card_filename(self.context.card.key)
            )
            path, _ = QFileDialog.getSaveFileName(
                self, self.tr("Export the card"), suggested, self.tr("Cards (*.json)")
            )
            if not path:
                return False
        try:
            self.workspace.export_card(self.context.card.id, path)
        except OSError as error:
            self._report(error)
            return False
        self.statusBar().showMessage(self.tr("Card exported to {path}").format(path=path), 10000)
        return True

    def export_survey(self, path: str | None = None) -> bool:
        if self.context is None or self.context.card.survey_id is None:
            return False
        if not path:
            suggested = str(
                Path.home()
                / self.workspace.suggested_card_filename(self.context.card.key).replace(
                    "card-", "survey-"
                )
            )
            path, _ = QFileDialog.getSaveFileName(
                self, self.tr("Export the survey"), suggested, self.tr("Surveys (*.json)")
            )
            if not path:
                return False
        try:
            self.workspace.export_survey(self.context.card.survey_id, path)
        except OSError as error:
            self._report(error)
            return False
        self.statusBar().showMessage(self.tr("Survey exported to {path}").format(path=path), 10000)
        return True

    # --- backups -------------------------------------------------------------------------------

    def restore_backup(self, backup: BackupInfo | None = None, *, confirm: bool = True) -> bool:
        """Put a backup back in place of the log (chosen in a dialog unless given); True if done.

        The log as it was is backed up first (the workspace does it), so the
        status bar can say which backup undoes this.
        """
        from compass_gui.ui.backup_dialog import BackupDialog, confirm_restore

        if self.wizard is not None and self.wizard.isVisible():
            self._report(Exception(self.tr("Finish or close the procedure first.")))
            return False
        if backup is None:
            try:
                backups = self.workspace.backups()
            except (StoreError, OSError) as error:
                self._report(error)
                return False
            if not backups:
                QMessageBox.information(
                    self,
                    self.tr("Restore from backup"),
                    self.tr("There is no backup of the compass log yet."),
                )
                return False
            dialog = BackupDialog(backups, self)
            if not dialog.exec() or dialog.chosen() is None:
                return False
            backup = dialog.chosen()
            assert backup is not None
        if confirm and not confirm_restore(self, backup):
            return False
        try:
            safety = self.workspace.restore_backup(backup)
        except (StoreError, OSError) as error:
            self._report(error)
            return False
        self.selected = None
        self.refresh()
        message = self.tr("Restored {backup}.").format(backup=backup.describe())
        if safety is not None:
            message += " " + self.tr("The log as it was is kept as {backup}.").format(
                backup=safety.describe()
            )
        self.statusBar().showMessage(message, 30000)
        return True

    # --- the procedures --------------------------------------------------------------------------

    def start_wizard(self, kind: str) -> FlowWizard | None:
        """Open a procedure's wizard for the selected compass."""
        compass_id = self._compass_id
        if compass_id is None:
            return None
        from compass_gui.ui.wizards import open_wizard  # the wizards load when first wanted

        wizard = open_wizard(kind, self.workspace, compass_id, self.palettes, self)
        if wizard is not None:
            self._keep_wizard(wizard)
        return wizard

    def start_update_from_book(self) -> FlowWizard | None:
        """The book's "Single-heading update…": the update prefilled from the book's best check for it."""
        compass_id = self._compass_id
        if compass_id is None:
            return None
        from compass_gui.ui.wizards import open_wizard

        try:
            prefill = self.workspace.update_prefill(compass_id)
        except (CompassError, StoreError):  # the book cannot be read: the update starts empty
            prefill = None
        wizard = open_wizard(
            "update", self.workspace, compass_id, self.palettes, self, prefill=prefill
        )
        if wizard is not None:
            self._keep_wizard(wizard)
        return wizard

    def resume_survey(self, survey: UnfinishedRow) -> FlowWizard | None:
        """Open the wizard of an unfinished survey, going on where it was left (nothing asked)."""
        from compass_gui.ui.wizards import open_wizard

        if self.wizard is not None and self.wizard.isVisible():
            self.wizard.raise_()
            self.wizard.activateWindow()
            return None
        wizard = open_wizard(
            survey.kind,
            self.workspace,
            survey.compass_id,
            self.palettes,
            self,
            resume=survey.id,
        )
        if wizard is not None:
            self._keep_wizard(wizard)
        return wizard

    def _keep_wizard(self, wizard: FlowWizard) -> None:
        self.wizard = wizard
        wizard.card_made.connect(self._card_made)
        wizard.finished.connect(lambda _: self.refresh())

    def adopt_wizard(self, flow: SurveyFlow) -> FlowWizard:
        """Show the wizard of ``flow`` where it is (after a language switch: the same survey, page
        and fields, which the flow holds)."""
        from compass_gui.ui.wizards import WIZARDS

        wizard = WIZARDS[flow.KIND](flow, self.palettes, self)  # type: ignore[arg-type]
        wizard.setWindowModality(Qt.WindowModality.WindowModal)
        wizard.setAttribute(Qt.WidgetAttribute.WA_DeleteOnClose)
        wizard.show()
        self._keep_wizard(wizard)
        return wizard

    def _resume_row(self, item: NavigatorItem) -> None:
        rows = self._unfinished.get(item.compass_id or -1, ())
        row = next((r for r in rows if r.id == item.survey_id), None)
        if row is not None:
            self.resume_survey(row)

    def _card_made(self, card: Card) -> None:
        compass = self.workspace.compass(card.compass_id)
        vessel = self.workspace.vessel(compass.vessel_id)
        self.refresh(NavigatorItem("card", vessel.key, compass.key, card.key))
        self.statusBar().showMessage(
            self.tr("New card issued on {date}.").format(date=card.issued.isoformat()), 10000
        )

    # --- printing --------------------------------------------------------------------------------

    def _card_pages(self):
        assert self.context is not None and self.context.card.id is not None
        return self.printing.card_pages(
            self.workspace.card_context(self.context.card.id),  # read again and checked
            self.workspace.options().table_step_deg,
        )

    def _report_pages(self):
        assert self.context is not None and self.context.card.survey_id is not None
        return self.printing.report_pages(
            self.workspace.survey_record(self.context.card.survey_id),
            self.workspace.card_context(self.context.card.key),
            self.workspace.options().table_step_deg,
        )

    @contextmanager
    def _not_read(self) -> Iterator[None]:
        """A book that cannot be read shows nothing; the status bar says why."""
        try:
            yield
        except (CompassError, StoreError) as error:
            self.statusBar().showMessage(error_text(error), 10000)

    @contextmanager
    def _not_saved(self) -> Iterator[None]:
        """A write the log could not take (a full disk, a read-only folder): say what and why."""
        try:
            yield
        except StoreError as error:
            plain_message(self, QMessageBox.Icon.Warning, self.tr("Not saved"), error_text(error))

    @contextmanager
    def _refused(self) -> Iterator[None]:
        """A card that fails its check (or a log that cannot be read) is not printed: say why."""
        try:
            yield
        except (CompassError, StoreError) as error:
            QMessageBox.warning(self, self.tr("Not printed"), error_text(error))

    def _pdf_path(self, title: str, suggested: str) -> str:
        path, _ = QFileDialog.getSaveFileName(
            self, title, str(Path.home() / suggested), self.tr("PDF (*.pdf)")
        )
        return path

    def print_card(self) -> None:
        if self.context is not None:
            with self._refused():
                self.printing.preview(self._card_pages())

    def save_card_pdf(self, path: str | None = None) -> None:
        if self.context is None or self.context.card.id is None:
            return
        path = path or self._pdf_path(
            self.tr("Save the card as PDF"),
            self.workspace.suggested_card_filename(self.context.card.key).replace(".json", ".pdf"),
        )
        if path:
            with self._refused():
                self.printing.save_pdf(self._card_pages(), path)

    def print_report(self) -> None:
        if self.context is not None and self.context.card.survey_id is not None:
            with self._refused():
                self.printing.preview(self._report_pages())

    def save_report_pdf(self, path: str | None = None) -> None:
        if self.context is None or self.context.card.survey_id is None:
            return
        suggested = (
            self.workspace.suggested_card_filename(self.context.card.key)
            .replace("card-", "report-")
            .replace(".json", ".pdf")
        )
        path = path or self._pdf_path(self.tr("Save the survey report as PDF"), suggested)
        if path:
            with self._refused():
                self.printing.save_pdf(self._report_pages(), path)

    def _error_pages(self):
        view = self.accuracy_view
        title = self.tr("Accuracy of a single-heading update")
        if self.context is not None:
            title += f" — {self.context.vessel.name}, {self.context.compass.label}"
        return self.printing.error_pages(
            view.errors(),
            self.context.card.coefficients if self.context else None,
            view.simulated,
            title,
        )

    def print_errors(self) -> None:
        self.printing.preview(self._error_pages())

    def save_errors_pdf(self, path: str | None = None) -> None:
        path = path or self._pdf_path(self.tr("Save the error plot as PDF"), "update-accuracy.pdf")
        if path:
            self.printing.save_pdf(self._error_pages(), path)

    # --- the compass error book ----------------------------------------------------------------

    def _book_pages(self):
        view = self.book_view
        assert view.compass_id is not None
        compass = self.workspace.compass(view.compass_id)
        vessel = self.workspace.vessel(compass.vessel_id)
        checks = self.workspace.checks(view.compass_id)  # read again for the printer
        in_force = self.workspace.current_card_context(view.compass_id)
        card = in_force.card if in_force is not None else None
        number = in_force.number if in_force is not None else None
        verdict = self.workspace.book_verdict(view.compass_id)
        unreadable = len(self.workspace.unreadable_checks(view.compass_id))
        paper = self.workspace.setting(PAPER)

        def pages() -> list[object]:
            from compass_gui.report.book import render_book  # matplotlib: in the worker

            return list(
                render_book(
                    vessel,
                    compass,
                    checks,
                    card,
                    paper,
                    verdict=verdict,
                    card_number=number,
                    unreadable=unreadable,
                )
            )

        return pages

    def print_book(self) -> None:
        if self.book_view.compass_id is not None:
            with self._refused():
                self.printing.preview(self._book_pages(), on_ready=_landscape)

    def save_book_pdf(self, path: str | None = None) -> None:
        view = self.book_view
        if view.compass_id is None:
            return
        compass = self.workspace.compass(view.compass_id)
        vessel = self.workspace.vessel(compass.vessel_id)
        name = "".join(ch if ch.isalnum() else "-" for ch in vessel.name).strip("-") or "vessel"
        suggested = f"book-{name}-{compass.position}-{self.workspace.today.isoformat()}.pdf"
        path = path or self._pdf_path(self.tr("Save the compass error book as PDF"), suggested)
        if path:
            with self._refused():
                self.printing.save_pdf(self._book_pages(), path)

    def new_card_from_book(self, *, confirm: bool = True) -> Card | None:
        """A card with B and C as the book finds them: its provenance shown, stored on Yes."""
        compass_id = self.book_view.compass_id
        if compass_id is None:
            return None
        try:
            card = self.workspace.book_card(compass_id)
        except (CompassError, StoreError) as error:
            self._report(error)
            return None
        compass = self.workspace.compass(compass_id)
        if confirm and not self._confirm_book_card(card):
            return None
        options = self.workspace.options()
        try:
            stored = self.workspace.issue_card(card)
        except (CompassError, StoreError, LookupError) as error:
            self._report(error)
            return None
        self.refresh(NavigatorItem("card", compass.vessel_id or 0, compass.key, stored.key))
        self.statusBar().showMessage(
            self.tr("New card from the book issued on {date} (B {b}, C {c}).").format(
                date=stored.issued.isoformat(),
                b=options.deviation(stored.coefficients.degrees()["B"], 2),
                c=options.deviation(stored.coefficients.degrees()["C"], 2),
            ),
            10000,
        )
        return stored

    def _confirm_book_card(self, card: Card) -> bool:
        options = self.workspace.options()
        degrees = card.coefficients.degrees()
        box = message_box(
            self,
            QMessageBox.Icon.Question,
            self.tr("New card from the book"),
            self.tr("Issue a new card with B {b} and C {c} as the book finds them?").format(
                b=options.deviation(degrees["B"], 2), c=options.deviation(degrees["C"], 2)
            ),
            card.notes,
        )
        box.setObjectName("bookCardQuestion")
        yes = box.addButton(self.tr("&Issue the card"), QMessageBox.ButtonRole.YesRole)
        no = box.addButton(self.tr("&Not now"), QMessageBox.ButtonRole.NoRole)
        box.setDefaultButton(no)  # a card is issued only when asked for in so many words
        box.setEscapeButton(no)
        box.exec()
        issued = box.clickedButton() is yes
        box.deleteLater()
        return issued

    # --- settings and the rest ----------------------------------------------------------------

    def edit_settings(self) -> None:
        dialog = SettingsDialog(self.workspace.settings(), self)
        if dialog.exec():
            by_key = {s.key: s for s in ALL_SETTINGS}
            with self._not_saved():
                for key, value in dialog.values().items():
                    try:
                        self.workspace.set_setting(by_key[key], value)
                    except ValueError as error:
                        self._report(error)
            self._picked(self.selected)
            code = resolve_language(self.workspace.setting(LANGUAGE))
            if code != current_language():
                # after the dialog has gone: the window is built again in the new language
                QTimer.singleShot(0, lambda: switch_language(self, code))

    def _tell_sender(self, context: IssuedCard | None) -> None:
        """The corrected heading is sent through the card shown (only if sending was ever begun)."""
        if "compass_gui.ui.nmea_feed" not in sys.modules:  # never imported at start-up for this
            return
        from compass_gui.ui.nmea_feed import existing_sender

        sender = existing_sender()
        if sender is not None:
            label = (
                format_text(
                    self.tr("card {number} of {date}"),
                    number=context.number,
                    date=context.card.issued.isoformat(),
                )
                if context
                else ""
            )
            sender.set_card(context.model if context else None, label)

    def show_feed_dialog(self) -> None:
        from compass_gui.ui.feed_dialog import show_feed_dialog  # the feed loads when first wanted

        show_feed_dialog(self, self.workspace)

    def manual_section(self) -> str:
        """The manual's section about what is on screen (the converter when it has the cursor)."""
        focus = QApplication.focusWidget()
        if focus is not None and (focus is self.converter or self.converter.isAncestorOf(focus)):
            return "converter"
        tabs = {
            self.card_view: "card",
            self.history_view: "history",
            self.accuracy_view: "accuracy",
            self.book_view: "book",
        }
        shown = tabs.get(self.tabs.currentWidget())
        return MANUAL_SECTIONS.get(shown or "", "overview")

    def show_manual(self) -> None:
        from compass_gui.ui.manual import show_manual  # the manual loads when first wanted

        show_manual(self, self.manual_section())

    def about(self) -> None:
        QMessageBox.about(
            self,
            self.tr("About"),
            self.tr(
                "<b>Compass deviation</b> {version}<br>Exact deviation model, swings on any headings, λ from the deflector, "
                "and E. M. Lushnikov's single-heading update of B and C.<br>Deviation is easterly positive."
            ).format(version=__version__),
        )

    def closeEvent(self, event: QCloseEvent) -> None:  # noqa: N802 - Qt's name
        self.tasks.wait(10000)
        super().closeEvent(event)
