"""Printing and PDF from the window: the card, the survey report, the error plot.

The pages are drawn by :mod:`compass_gui.report` (matplotlib, imported only
now) off the GUI thread; the window only asks, shows progress, and paints the
finished pages (SVG, vector) on a printer or in the print preview. The
card and the survey are read from the log (and the card checked) on the GUI
thread, which owns it, and handed over as frozen values: no JSON on the way.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from PySide6.QtCore import QByteArray, QCoreApplication, QObject, QRectF, QTimer, Signal
from PySide6.QtGui import QPageLayout, QPageSize, QPainter
from PySide6.QtPrintSupport import QPrinter, QPrintPreviewDialog
from PySide6.QtSvg import QSvgRenderer
from PySide6.QtWidgets import QWidget

from compass_gui.core.accuracy import InstrumentErrors, UpdateErrors
from compass_gui.core.coefficients import ExactCoefficients
from compass_gui.core.records import IssuedCard, SurveyRecord
from compass_gui.ui.tasks import TaskRunner

__all__ = ["Printing", "make_printer", "paint_pages"]

Pages = Callable[[], Sequence[Any]]  # builds matplotlib figures (in the worker thread)


def make_printer(paper: str) -> QPrinter:
    """A printer for our pages: paper and orientation set, the page is ours to the edge, one copy."""
    printer = QPrinter(QPrinter.PrinterMode.HighResolution)
    size = QPageSize(QPageSize.PageSizeId.Letter if paper == "Letter" else QPageSize.PageSizeId.A4)
    printer.setPageSize(size)
    printer.setPageOrientation(QPageLayout.Orientation.Portrait)
    printer.setFullPage(True)  # the pages carry their own margins
    printer.setCopyCount(1)
    return printer


def paint_pages(printer: QPrinter, pages: Sequence[bytes]) -> None:
    """Paint SVG pages on a printer (or the preview's printer), one sheet each."""
    painter = QPainter()
    if not painter.begin(printer):
        raise OSError(QCoreApplication.translate("Printing", "the printer could not be opened"))
    try:
        for index, svg in enumerate(pages):
            if index:
                printer.newPage()
            target = QRectF(printer.pageLayout().fullRectPixels(printer.resolution()))
            QSvgRenderer(QByteArray(svg)).render(painter, target)
    finally:
        painter.end()


def _forget_later(previews: dict[QPrintPreviewDialog, QPrinter], printer: QPrinter) -> None:
    """A preview is gone: let its printer go, once the widgets that painted on it are gone too.

    Plain Python only: this runs from ``destroyed``, perhaps while the window (and the
    :class:`Printing` that kept the printer) is being torn down.
    """

    def forget() -> None:
        for dialog, kept in list(previews.items()):
            if kept is printer:
                del previews[dialog]

    QTimer.singleShot(0, forget)


class Printing(QObject):
    """What the File menu and the accuracy view ask for."""

    done = Signal(str)  # a message for the status bar
    failed = Signal(str)

    def __init__(self, tasks: TaskRunner, paper: Callable[[], str], parent: QWidget) -> None:
        super().__init__(parent)
        self._tasks = tasks
        self._paper = paper
        self._parent = parent
        self._previews: dict[QPrintPreviewDialog, QPrinter] = {}  # open previews and their printers

    # --- what to print ------------------------------------------------------------------

    def card_pages(self, card: IssuedCard, step: int) -> Pages:
        paper = self._paper()

        def pages() -> list[Any]:
            from compass_gui.report.card import card_print, render_card

            return [render_card(card_print(card, step_deg=step), paper)]

        return pages

    def report_pages(self, survey: SurveyRecord, card: IssuedCard | None, step: int) -> Pages:
        paper = self._paper()

        def pages() -> list[Any]:
            from compass_gui.report.survey import render_report

            return render_report(survey, card, paper=paper, step_deg=step)

        return pages

    def error_pages(
        self,
        errors: InstrumentErrors,
        coefficients: ExactCoefficients | None,
        simulated: UpdateErrors | None,
        title: str,
    ) -> Pages:
        paper = self._paper()

        def pages() -> list[Any]:
            from compass_gui.report.figures import error_figure

            return [error_figure(errors, coefficients, simulated, title=title, paper=paper)]

        return pages

    # --- PDF and printer ------------------------------------------------------------------

    def save_pdf(
        self, pages: Pages, path: str | Path, *, on_done: Callable[[], None] | None = None
    ) -> None:
        """Render and write the PDF off the GUI thread (atomically)."""
        target = Path(path)

        def work(progress: Callable[[float], None]) -> str:
            from compass_gui.report.page import write_pdf

            figures = pages()
            progress(0.5)
            write_pdf(figures, target)
            return str(target)

        def finished(written: str) -> None:
            self.done.emit(self.tr("Saved {path}").format(path=written))
            if on_done:
                on_done()

        self._tasks.run(self.tr("Making the PDF…"), work, finished, self.failed.emit)

    def preview(
        self, pages: Pages, *, on_ready: Callable[[QPrintPreviewDialog], None] | None = None
    ) -> None:
        """Render off the GUI thread, then open the print preview (print from there)."""

        def work(progress: Callable[[float], None]) -> list[bytes]:
            from compass_gui.report.page import figures_to_svg

            figures = pages()
            progress(0.5)
            return figures_to_svg(figures)

        def ready(svgs: list[bytes]) -> None:
            # The dialog does not own its printer, and PySide frees a QPrinter nobody references:
            # keep it here for as long as the dialog exists (the preview paints on it).
            printer = make_printer(self._paper())
            dialog = QPrintPreviewDialog(printer, self._parent)
            previews = self._previews
            previews[dialog] = printer
            dialog.destroyed.connect(lambda *_: _forget_later(previews, printer))
            dialog.finished.connect(dialog.deleteLater)
            dialog.setWindowTitle(self.tr("Print preview"))
            dialog.paintRequested.connect(lambda target: paint_pages(target, svgs))
            dialog.resize(900, 1000)
            if on_ready:
                on_ready(dialog)
            else:
                dialog.exec()

        self._tasks.run(self.tr("Preparing the pages…"), work, ready, self.failed.emit)
