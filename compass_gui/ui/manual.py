"""The manual inside the application: one window, opened at a section, with a find field.

The text is ``compass_gui/resources/manual/manual.html`` (English) and
``manual.<code>.html`` for every other language, with the same sections,
shipped inside the package (so an installed wheel has them too) and read with
importlib.resources; the manual is in the language installed.
It sets no colours of its own: the palette in use (day, dusk, night) colours
it, and the page is set again when the palette changes, because QTextBrowser
fixes the colour of links when the HTML is read.
"""

from __future__ import annotations

from importlib import resources

import shiboken6
from PySide6.QtCore import QEvent, QObject, QPointF, QSize, Qt, QUrl
from PySide6.QtGui import (
    QGuiApplication,
    QKeyEvent,
    QKeySequence,
    QPalette,
    QTextCursor,
    QTextDocument,
)
from PySide6.QtWidgets import (
    QDialog,
    QHBoxLayout,
    QLabel,
    QLineEdit,
    QPushButton,
    QSplitter,
    QTextBrowser,
    QTreeWidget,
    QTreeWidgetItem,
    QVBoxLayout,
    QWidget,
)

from compass_gui.ui.language import current_language

__all__ = [
    "SECTIONS",
    "ManualWindow",
    "help_section",
    "manual_html",
    "open_section",
    "reload_manual",
    "show_manual",
]

# The anchors other parts of the program open, in the order of the text.
SECTIONS: tuple[str, ...] = (
    "overview",
    "conventions",
    "card",
    "log",
    "converter",
    "palettes",
    "printing",
    "at-sea",
    "feed",
    "book",
    "full",
    "full-start",
    "full-checklist",
    "full-airy",
    "full-shore",
    "full-swing",
    "full-fit",
    "full-correctors",
    "full-finish",
    "lambda",
    "lambda-start",
    "lambda-shore",
    "lambda-ship",
    "lambda-result",
    "lambda-finish",
    "update",
    "update-start",
    "update-shore",
    "update-observation",
    "update-result",
    "update-adjust",
    "update-check",
    "update-finish",
    "equations",
    "glossary",
)

_MANUAL = ("resources", "manual")

_window: ManualWindow | None = None


def manual_html(language: str | None = None) -> str:
    """The manual's HTML in ``language`` (default: the one installed; English if there is none)."""
    code = language or current_language()
    folder = resources.files("compass_gui").joinpath(*_MANUAL)
    translated = folder.joinpath(f"manual.{code}.html")
    if code != "en" and translated.is_file():
        return translated.read_text(encoding="utf-8")
    return folder.joinpath("manual.html").read_text(encoding="utf-8")


def help_section(kind: str, page: str) -> str:
    """The section for a wizard's page: ``kind-page`` if the manual has it, else ``kind``, else the overview."""
    for section in (f"{kind}-{page}", kind):
        if section in SECTIONS:
            return section
    return "overview"


class _FindKeys(QObject):
    """Enter in the find field finds the next match (Shift+Enter the previous), not the dialog's default."""

    def __init__(self, window: ManualWindow) -> None:
        super().__init__(window)
        self.manual = window

    def eventFilter(self, watched: QObject, event: QEvent) -> bool:  # noqa: N802 - Qt's name
        if (
            event.type() == QEvent.Type.KeyPress
            and isinstance(event, QKeyEvent)
            and event.key() in (Qt.Key.Key_Return, Qt.Key.Key_Enter)
        ):
            backward = bool(event.modifiers() & Qt.KeyboardModifier.ShiftModifier)
            self.manual.find_next(backward=backward)
            return True
        return False


class ManualWindow(QDialog):
    """The manual: contents on the left, the text on the right, a find field above.

    Not modal, and a top-level window of its own (see :func:`show_manual`).
    Escape closes it (QDialog's own key); closed, it is only hidden, so it
    opens again where it was.
    """

    def __init__(self) -> None:
        super().__init__(None, Qt.WindowType.Window)
        self.setModal(False)
        # closing the main window must end the program even while the manual is open
        self.setAttribute(Qt.WidgetAttribute.WA_QuitOnClose, False)
        self.resize(900, 700)

        self.find_field = QLineEdit()
        self.find_field.setObjectName("manualFind")
        self.find_field.setClearButtonEnabled(True)
        self.find_field.installEventFilter(_FindKeys(self))
        self.find_field.textEdited.connect(self._find_typed)
        find_label = self.find_label = QLabel()
        find_label.setBuddy(self.find_field)
        self.previous_button = QPushButton()
        self.next_button = QPushButton()
        for button in (self.previous_button, self.next_button):
            button.setAutoDefault(False)  # Enter belongs to the find field
        self.previous_button.clicked.connect(lambda: self.find_next(backward=True))
        self.next_button.clicked.connect(lambda: self.find_next())
        self.find_status = QLabel("")
        self.find_status.setMinimumWidth(90)
        find_row = QHBoxLayout()
        find_row.addWidget(find_label)
        find_row.addWidget(self.find_field, 1)
        find_row.addWidget(self.previous_button)
        find_row.addWidget(self.next_button)
        find_row.addWidget(self.find_status)

        self.browser = QTextBrowser()
        self.browser.setObjectName("manualText")
        # links are ours to follow: only the manual's own anchors, never a file or the network
        self.browser.setOpenLinks(False)
        self.browser.setOpenExternalLinks(False)
        self.browser.anchorClicked.connect(self._link)
        self.browser.document().setDocumentMargin(12)
        self.browser.zoomIn(1)  # a little larger than the forms: read on a moving bridge, at night

        self.contents = QTreeWidget()
        self.contents.setObjectName("manualContents")
        self.contents.setHeaderHidden(True)
        self.contents.setRootIsDecorated(False)
        self.contents.setIndentation(14)
        self.contents.itemActivated.connect(self._contents_picked)
        self.contents.itemClicked.connect(self._contents_picked)

        splitter = QSplitter(Qt.Orientation.Horizontal)
        splitter.addWidget(self.contents)
        splitter.addWidget(self.browser)
        splitter.setStretchFactor(1, 1)
        splitter.setSizes([230, 670])
        layout = QVBoxLayout(self)
        layout.setContentsMargins(8, 8, 8, 8)
        layout.addLayout(find_row)
        layout.addWidget(splitter, 1)

        self.language = ""
        self.section = SECTIONS[0]
        self._html = ""
        self._rendered_for: tuple[str, str] | None = None
        self.set_language(current_language())

    def set_language(self, code: str) -> None:
        """Show the manual, and this window's own words, in ``code`` (the language installed)."""
        self.language = code
        self.setWindowTitle(self.tr("Manual — Compass deviation"))
        self.find_field.setPlaceholderText(
            self.tr("Find in the manual — Enter or F3: next, Shift+Enter: previous")
        )
        self.find_label.setText(self.tr("&Find:"))
        self.previous_button.setText(self.tr("&Previous"))
        self.next_button.setText(self.tr("&Next"))
        self.find_status.setText("")
        self._html = manual_html(code)
        self._rendered_for = None  # the text is set again even in the same palette
        self._render()
        self._fill_contents()

    # --- the text --------------------------------------------------------------------------

    def _render(self) -> None:
        """Set the text with the palette in use (links and table rules take their colours now)."""
        # the application's palette: the HTML importer reads its link colour, and when the palette
        # changes this window hears of it before its own palette follows
        palette = QGuiApplication.palette()
        colours = (
            palette.color(QPalette.ColorRole.Link).name(),
            palette.color(
                QPalette.ColorRole.Mid
            ).name(),  # table rules: never a bright line at night
        )
        if colours == self._rendered_for:
            return
        scrolled = self.browser.verticalScrollBar().value()
        document = self.browser.document()
        document.setDefaultStyleSheet(f"table {{ border-color: {colours[1]}; }}")
        # QTextBrowser takes link colours from the application palette when the HTML is read
        self.browser.setHtml(self._html)
        self._rendered_for = colours
        self.browser.verticalScrollBar().setValue(scrolled)

    def changeEvent(self, event: QEvent) -> None:  # noqa: N802 - Qt's name
        super().changeEvent(event)
        if event.type() in (QEvent.Type.PaletteChange, QEvent.Type.ApplicationPaletteChange):
            self._render()

    def anchors(self) -> dict[str, int]:
        """Every anchor of the text as Qt read it, with its position in the document."""
        found: dict[str, int] = {}
        block = self.browser.document().begin()
        while block.isValid():
            fragments = block.begin()
            while not fragments.atEnd():
                fragment = fragments.fragment()
                for name in fragment.charFormat().anchorNames():
                    found.setdefault(name, fragment.position())
                fragments += 1
            block = block.next()
        return found

    def _fill_contents(self) -> None:
        """The contents from the headings that carry a section's anchor (h1/h2 at the top, h3 under them)."""
        self.contents.clear()
        anchors = self.anchors()
        document = self.browser.document()
        parent: QTreeWidgetItem | None = None
        metrics = self.contents.fontMetrics()
        row_height = metrics.height() + 6  # rows apart enough to hit on a rolling ship
        for section in SECTIONS:
            if section not in anchors:
                continue
            block = document.findBlock(anchors[section])
            title = block.text().strip() or section
            level = block.blockFormat().headingLevel()
            item = QTreeWidgetItem([title])
            item.setData(0, Qt.ItemDataRole.UserRole, section)
            if level >= 3 and parent is not None:
                # "Single-heading update: The observation" reads as "The observation" under its procedure
                item.setText(0, title.partition(": ")[2] or title)
                parent.addChild(item)
            else:
                self.contents.addTopLevelItem(item)
                parent = item
            # a size hint is taken whole, width too: the text's, with room for the indent
            item.setSizeHint(0, QSize(metrics.horizontalAdvance(item.text(0)) + 24, row_height))
        self.contents.expandAll()

    def show_section(self, section: str | None) -> str:
        """Scroll so that the section's heading is at the top; an unknown section shows the overview."""
        anchors = self.anchors()
        if section not in anchors:
            section = "overview"
        if section == SECTIONS[0]:
            self.browser.verticalScrollBar().setValue(0)
        else:
            self.browser.scrollToAnchor(section)
        # the next find starts from here, and the contents show where the reader is
        cursor = QTextCursor(self.browser.document())
        cursor.setPosition(anchors.get(section, 0))
        self.browser.setTextCursor(cursor)
        self._select_in_contents(section)
        self.section = section
        return section

    def _select_in_contents(self, section: str) -> None:
        for item in self.contents.findItems(
            "*", Qt.MatchFlag.MatchWildcard | Qt.MatchFlag.MatchRecursive
        ):
            if item.data(0, Qt.ItemDataRole.UserRole) == section:
                self.contents.setCurrentItem(item)
                return

    def _contents_picked(self, item: QTreeWidgetItem) -> None:
        self.show_section(str(item.data(0, Qt.ItemDataRole.UserRole)))

    def _link(self, url: QUrl) -> None:
        """A link of the text: the manual's own anchors only (there are no others)."""
        if not url.scheme() and url.hasFragment():
            self.show_section(url.fragment())

    def top_position(self) -> int:
        """The position in the document of the first line in view."""
        document = self.browser.document()
        margin = document.documentMargin()
        # below the document's margin, or the hit falls outside the text and lands at its end
        y = max(self.browser.verticalScrollBar().value(), margin) + 1
        return document.documentLayout().hitTest(
            QPointF(margin + 1, y), Qt.HitTestAccuracy.FuzzyHit
        )

    # --- finding -----------------------------------------------------------------------------

    def find_next(self, *, backward: bool = False) -> bool:
        """Select the next (or previous) match of the find field's text, going round at the end."""
        text = self.find_field.text()
        if not text:
            self.find_status.setText("")
            return False
        flags = QTextDocument.FindFlag.FindBackward if backward else QTextDocument.FindFlag(0)
        found = self.browser.find(text, flags)
        if not found:
            cursor = self.browser.textCursor()
            cursor.movePosition(
                QTextCursor.MoveOperation.End if backward else QTextCursor.MoveOperation.Start
            )
            self.browser.setTextCursor(cursor)
            found = self.browser.find(text, flags)
        self.find_status.setText("" if found else self.tr("not found"))
        return found

    def _find_typed(self, text: str) -> None:
        """Find as one types: from the start of the current match, so that it grows in place."""
        cursor = self.browser.textCursor()
        cursor.setPosition(cursor.selectionStart())
        self.browser.setTextCursor(cursor)
        if text:
            self.find_next()
        else:
            self.find_status.setText("")

    def event(self, event: QEvent) -> bool:
        """F1 here means nothing more: the main window's F1 (for the whole application) must not
        take the reader away from where they are in the manual."""
        if (
            event.type() == QEvent.Type.ShortcutOverride
            and isinstance(event, QKeyEvent)
            and event.key() == Qt.Key.Key_F1
        ):
            event.accept()
            return True
        return super().event(event)

    def keyPressEvent(self, event: QKeyEvent) -> None:  # noqa: N802 - Qt's name
        """F3 / Shift+F3 find, Ctrl+F goes to the find field, Ctrl++ / Ctrl+− zoom; Escape closes (QDialog)."""
        if event.key() == Qt.Key.Key_F3:
            self.find_next(backward=bool(event.modifiers() & Qt.KeyboardModifier.ShiftModifier))
        elif event.matches(QKeySequence.StandardKey.Find):
            self.find_field.setFocus(Qt.FocusReason.ShortcutFocusReason)
            self.find_field.selectAll()
        elif event.matches(QKeySequence.StandardKey.ZoomIn) or (
            event.key() == Qt.Key.Key_Equal
            and event.modifiers() & Qt.KeyboardModifier.ControlModifier
        ):
            self.browser.zoomIn(1)
        elif event.matches(QKeySequence.StandardKey.ZoomOut):
            self.browser.zoomOut(1)
        else:
            super().keyPressEvent(event)


def open_section() -> str | None:
    """The section the manual shows if its window is open, else None."""
    window = _window
    if window is None or not shiboken6.isValid(window) or not window.isVisible():
        return None
    return window.section


def reload_manual(section: str | None) -> ManualWindow | None:
    """After a language switch: the open manual in the new language, at ``section``."""
    window = _window
    if window is None or not shiboken6.isValid(window):
        return None
    return show_manual(None, section)


def show_manual(parent: QWidget | None, section: str | None = None) -> ManualWindow:
    """Show the manual at ``section`` (the overview if it is unknown or None); one window per application.

    The window is reused and raised. It is a top-level window with no Qt
    parent on purpose: the wizards are window-modal over the main window, and
    a child of the main window would be blocked behind them. ``parent`` only
    places the window the first time it is shown.
    """
    global _window
    window = _window
    if window is not None and shiboken6.isValid(window) and window.language != current_language():
        window.set_language(current_language())  # the same window, in the language now
    if window is None or not shiboken6.isValid(window):
        window = _window = ManualWindow()
        if parent is not None:
            centre = parent.window().frameGeometry().center()
            window.move(centre - window.rect().center())
    window.show_section(section)
    window.show()
    if QGuiApplication.platformName() != "offscreen":
        # offscreen has no stacking and says so with a warning, which the tests (ours and the
        # callers') count as a failure
        window.raise_()
    window.activateWindow()
    # shown, the browser knows its size: scroll again so that the heading is really at the top
    window.show_section(section)
    return window
