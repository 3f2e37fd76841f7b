"""User text shown as text: names, notes, places and file names are never rendered as HTML.

A QLabel or QMessageBox in its default ``AutoText`` format renders ``<b>…</b>``
or ``<img src=…>`` in a vessel's name as rich text. Labels that show what a
user or a file supplied are ``PlainText``; where a label deliberately mixes our
markup with user text, the user's part goes through :func:`escape`.
"""

from __future__ import annotations

import html

from PySide6.QtCore import Qt
from PySide6.QtWidgets import QLabel, QMessageBox, QWidget

__all__ = ["escape", "message_box", "plain_message", "plain_tooltip"]

PLAIN = Qt.TextFormat.PlainText


def escape(text: object) -> str:
    """User text for a rich-text label: every ``<``, ``>``, ``&`` and quote shown as typed."""
    return html.escape(str(text), quote=True)


def plain_tooltip(text: str) -> str:
    """A tooltip that shows ``text`` as typed (Qt renders a tooltip that looks like HTML as HTML)."""
    if not text:
        return ""
    return "<p style='white-space:pre'>" + escape(text).replace("\n", "<br>") + "</p>"


def message_box(
    parent: QWidget | None,
    icon: QMessageBox.Icon,
    title: str,
    text: str,
    informative: str = "",
) -> QMessageBox:
    """A message box whose text (and informative text) is plain text; not shown yet."""
    box = QMessageBox(parent)
    box.setIcon(icon)
    box.setWindowTitle(title)
    box.setTextFormat(PLAIN)
    box.setText(text)
    if informative:
        box.setInformativeText(informative)
        for label in box.findChildren(QLabel, "qt_msgbox_informativelabel"):
            label.setTextFormat(PLAIN)
    return box


def plain_message(
    parent: QWidget | None,
    icon: QMessageBox.Icon,
    title: str,
    text: str,
    informative: str = "",
) -> QMessageBox.StandardButton:
    """What ``QMessageBox.warning(parent, title, text)`` does, with ``text`` shown as typed."""
    box = message_box(parent, icon, title, text, informative)
    box.setStandardButtons(QMessageBox.StandardButton.Ok)
    box.exec()
    clicked = box.clickedButton()
    result = (
        box.standardButton(clicked) if clicked is not None else QMessageBox.StandardButton.NoButton
    )
    box.deleteLater()
    return result
