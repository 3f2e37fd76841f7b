"""Printing from the window: PDF off the GUI thread, and the print preview's pages on a real (PDF) printer."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest
from PySide6.QtPrintSupport import QPrinter, QPrintPreviewDialog
from pytestqt.qtbot import QtBot

from compass_gui.ui.main_window import MainWindow
from compass_gui.ui.printing import make_printer

pytestmark = pytest.mark.skipif(
    shutil.which("pdftotext") is None, reason="needs pdftotext (poppler-utils)"
)


def _text(path: Path) -> str:
    return subprocess.run(
        ["pdftotext", "-layout", str(path), "-"], capture_output=True, text=True, check=True
    ).stdout


def _first_card(window: MainWindow) -> None:
    cards = [data for _, data in window.navigator.items() if data.kind == "card"]
    window.navigator.setCurrentItem(window.navigator.find(cards[-1]))


def test_save_card_and_report_as_pdf(window: MainWindow, qtbot: QtBot, tmp_path: Path) -> None:
    _first_card(window)
    folder = tmp_path / "out"
    folder.mkdir()
    card_path = folder / "card.pdf"
    with qtbot.waitSignal(window.printing.done, timeout=60000):
        window.save_card_pdf(str(card_path))
        assert window.busy.isVisible()  # rendering runs in the background with progress shown
    text = _text(card_path)
    assert (
        "Demonstration vessel" in text
        and "DEMO-0001" in text
        and "MAGNETIC COMPASS DEVIATION CARD" in text
    )
    report_path = folder / "report.pdf"
    with qtbot.waitSignal(window.printing.done, timeout=60000):
        window.save_report_pdf(str(report_path))
    assert "Compass survey report" in _text(report_path)
    assert sorted(p.name for p in folder.iterdir()) == [
        "card.pdf",
        "report.pdf",
    ]  # no temporary files left


def test_print_preview_paints_the_card_on_a_printer(
    window: MainWindow, qtbot: QtBot, tmp_path: Path
) -> None:
    _first_card(window)
    dialogs: list[QPrintPreviewDialog] = []
    with qtbot.waitSignal(
        window.tasks.busy_changed, timeout=60000, check_params_cb=lambda busy, _: not busy
    ):
        window.printing.preview(window._card_pages(), on_ready=dialogs.append)
    (dialog,) = dialogs
    printer = make_printer("A4")
    assert printer.copyCount() == 1 and printer.fullPage()
    printer.setOutputFormat(QPrinter.OutputFormat.PdfFormat)
    output = tmp_path / "printed.pdf"
    printer.setOutputFileName(str(output))
    dialog.paintRequested.emit(printer)  # what the preview and the Print button do
    text = _text(output)
    assert "Demonstration vessel" in text and "Signature" in text
    dialog.deleteLater()


def test_error_plot_from_the_accuracy_view(
    window: MainWindow, qtbot: QtBot, tmp_path: Path
) -> None:
    window.tabs.setCurrentWidget(window.accuracy_view)
    window.accuracy_view.trials.setValue(20000)
    with qtbot.waitSignal(
        window.tasks.busy_changed, timeout=60000, check_params_cb=lambda busy, _: not busy
    ):
        window.accuracy_view.run_monte_carlo()
    path = tmp_path / "errors.pdf"
    with qtbot.waitSignal(window.printing.done, timeout=60000):
        window.save_errors_pdf(str(path))
    text = _text(path)
    assert (
        "Accuracy of a single-heading update" in text
        and "Demonstration vessel" in text
        and "Monte Carlo" in text
    )
