"""Helpers for driving the real widgets, modal dialogs included."""

from __future__ import annotations

from collections.abc import Callable

from PySide6.QtCore import QTimer
from PySide6.QtWidgets import QApplication, QMessageBox, QWidget


def when_modal(handler: Callable[[QWidget], None], *, timeout_ms: int = 5000) -> list[QWidget]:
    """Run ``handler`` on the next modal dialog as soon as it is shown; return what was seen."""
    seen: list[QWidget] = []
    waited = [0]

    def look() -> None:
        widget = QApplication.activeModalWidget()
        if widget is None or not widget.isVisible():
            waited[0] += 20
            if waited[0] < timeout_ms:
                QTimer.singleShot(20, look)
            return
        seen.append(widget)
        handler(widget)

    QTimer.singleShot(0, look)
    return seen


def read_next_message() -> list[str]:
    """The text of the next modal message box, which is then closed (the list fills when it shows)."""
    texts: list[str] = []

    def read(box: QWidget) -> None:
        assert isinstance(box, QMessageBox), box
        texts.append(box.text())
        box.accept()

    when_modal(read)
    return texts
