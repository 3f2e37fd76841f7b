"""The compass error book: the checks of one compass, entered in a few keystrokes, kept at once.

The entry is the wizards' :class:`~compass_gui.ui.wizards.common.EntryEditor`
(the same δ sources and reductions, the source, variation and gyro error kept
from one check to the next, F5 for the feed's values and the time, Ctrl+M for
the model's variation), with the observer. Enter records the check through
the Workspace; the list shows the book newest first, with the card's
deviation beside each check; a check may be left out of the estimate (it
stays in the book). The verdict says whether the book agrees with the card.

With the heading feed giving both the magnetic compass's heading and the
gyro's, fresh, the book records a check by itself every few minutes while
the ship holds her heading (:class:`compass_gui.survey.auto_checks.AutoChecks`
decides when; this view only feeds it and stores what it makes).
"""

from __future__ import annotations

import contextlib
import datetime as dt
import sys
import time
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING, Any, Literal, cast

from PySide6.QtCore import QCoreApplication, Qt, QTimer, Signal
from PySide6.QtGui import QColor
from PySide6.QtWidgets import (
    QAbstractItemView,
    QCheckBox,
    QGroupBox,
    QHBoxLayout,
    QHeaderView,
    QLabel,
    QLineEdit,
    QPushButton,
    QSizePolicy,
    QTableWidget,
    QTableWidgetItem,
    QVBoxLayout,
    QWidget,
)

from compass_gui.core.angles import parse_heading
from compass_gui.core.errors import CompassError, InputError, error_text
from compass_gui.core.i18n import QT_TRANSLATE_NOOP, format_text, number
from compass_gui.core.position import format_position, format_utc
from compass_gui.core.records import CompassCheck, IssuedCard
from compass_gui.survey.auto_checks import (
    DEFAULT_INTERVAL_S,
    AutoChecks,
    BookAdvice,
    carried_entry,
    check_from_entry,
)
from compass_gui.survey.entries import (
    CARRIED_FIELDS,
    SOURCE_LABELS,
    EntryCheck,
    parse_readings,
    read_entry,
)
from compass_gui.survey.workspace import DisplayOptions, StoreError, Workspace
from compass_gui.ui.palettes import Colours, PaletteManager

if TYPE_CHECKING:
    from compass_gui.core.book import BookVerdict
    from compass_gui.survey.flow import SurveyFlow
    from compass_gui.ui.wizards.common import EntryEditor, FeedLike

__all__ = ["ApplicationFeed", "BookView"]

# two lines each: nine columns beside the entry on a 1280 px screen
COLUMNS = (
    QT_TRANSLATE_NOOP("BookView", "Time\n(UTC)"),
    QT_TRANSLATE_NOOP("BookView", "Position"),
    QT_TRANSLATE_NOOP("BookView", "Compass\n(°)"),
    QT_TRANSLATE_NOOP("BookView", "From"),
    QT_TRANSLATE_NOOP("BookView", "Deviation\n(°, E +)"),
    QT_TRANSLATE_NOOP("BookView", "Card\n(°)"),
    QT_TRANSLATE_NOOP("BookView", "Differ-\nence (°)"),
    QT_TRANSLATE_NOOP("BookView", "Deflec-\ntor"),
    QT_TRANSLATE_NOOP("BookView", "Mark"),
)
# the field a missing shore reading is said of (an error's field is translated where shown)
SHORE_FIELD = QT_TRANSLATE_NOOP("InputField", "deflector ashore")


class ApplicationFeed:
    """The application's heading feed, once the user has turned it on; nothing is loaded for it.

    The window starts without the feed's module (and Qt's network) when the
    feed is off: this asks the shared feed only if it was already made.
    """

    def _feed(self) -> Any:
        if "compass_gui.ui.nmea_feed" not in sys.modules:
            return None
        from compass_gui.ui.nmea_feed import shared_feed

        return shared_feed()

    @property
    def running(self) -> bool:
        feed = self._feed()
        return feed is not None and bool(feed.running)

    def latest_heading(self, kind: Literal["true", "magnetic"]) -> Any:
        feed = self._feed()
        return feed.latest_heading(kind) if feed is not None else None

    def latest_position(self) -> Any:
        feed = self._feed()
        return feed.latest_position() if feed is not None else None


def _fresh(feed: FeedLike | None, kind: Literal["true", "magnetic"]) -> Any:
    if feed is None or not getattr(feed, "running", True):
        return None
    return feed.latest_heading(kind)


class BookView(QWidget):
    """The book of the compass selected: the entry, the checks, the verdict, printing."""

    book_changed = Signal()  # a check recorded, left out or taken in: the card's verdict anew
    update_requested = Signal()  # "Single-heading update…"
    new_card_requested = Signal()  # "New card from the book…"
    print_requested = Signal()
    pdf_requested = Signal()

    def __init__(
        self,
        workspace: Workspace,
        palettes: PaletteManager,
        feed: FeedLike | None = None,
        parent: QWidget | None = None,
    ) -> None:
        super().__init__(parent)
        self.workspace = workspace
        self._palettes = palettes
        self.feed: FeedLike = feed if feed is not None else ApplicationFeed()
        self.compass_id: int | None = None
        self._context: IssuedCard | None = None
        self._options = DisplayOptions()
        self._checks: list[CompassCheck] = []
        self.verdict: BookVerdict | None = None
        self.auto: AutoChecks | None = None
        # clocks: seconds (monotonic, as the feed's fixes) and UTC; a test sets its own
        self.clock: Callable[[], float] = time.monotonic
        self.utc_clock: Callable[[], dt.datetime] = lambda: dt.datetime.now(dt.UTC)

        self.title = QLabel()
        self.title.setObjectName("bookTitle")
        self.verdict_label = QLabel()
        self.verdict_label.setObjectName("verdict")
        self.advice_label = QLabel()
        for text in (self.title, self.verdict_label, self.advice_label):
            text.setTextFormat(Qt.TextFormat.PlainText)
            text.setWordWrap(True)
        self.update_button = QPushButton(self.tr("Single-heading &update…"))
        self.update_button.setToolTip(
            self.tr("Restore B and C with the corrector magnets on one heading (the update wizard)")
        )
        self.new_card_button = QPushButton(self.tr("&New card from the book…"))
        self.new_card_button.setToolTip(
            self.tr("Issue a card with B and C as the book finds them (asks first)")
        )
        self.update_button.clicked.connect(self.update_requested.emit)
        self.new_card_button.clicked.connect(self.new_card_requested.emit)
        self.print_button = QPushButton(self.tr("&Print…"))
        self.pdf_button = QPushButton(self.tr("Save as P&DF…"))
        self.print_button.setToolTip(self.tr("The book's pages in the print preview"))
        self.print_button.clicked.connect(self.print_requested.emit)
        self.pdf_button.clicked.connect(self.pdf_requested.emit)

        # the entry: the wizards' observation editor, with the observer; the editor is built
        # when the book is first shown (the wizards' module brings pyqtgraph: not before the
        # window's first paint)
        self._editor: EntryEditor | None = None
        self.observer = QLineEdit()
        self.observer.setObjectName("observer")
        self.observer.setPlaceholderText(self.tr("who observed (kept)"))
        self.observer.returnPressed.connect(self._record_pressed)
        # the deflector's shore reading, kept from check to check: eq. (6) compares with it
        self.shore = QLineEdit()
        self.shore.setObjectName("shore")
        self.shore.setPlaceholderText(self.tr("ashore, e.g. 44.4 (kept)"))
        self.shore.returnPressed.connect(self._record_pressed)
        self.shore.textEdited.connect(lambda _text: self._entry_changed())
        self.record_button = QPushButton(self.tr("&Record the check (Enter)"))
        self.record_button.setAutoDefault(False)
        self.record_button.clicked.connect(self._record_pressed)
        self.problem = QLabel()
        self.problem.setObjectName("bookProblem")
        self.problem.setWordWrap(True)
        self.problem.setTextFormat(Qt.TextFormat.PlainText)
        entry_box = QGroupBox(self.tr("A check of the compass error"))
        entry_layout = QVBoxLayout(entry_box)
        self._entry_layout = entry_layout
        record_row = QHBoxLayout()
        record_row.addWidget(self.record_button)
        record_row.addStretch(1)
        entry_layout.addLayout(record_row)
        entry_layout.addWidget(self.problem)
        entry_layout.addStretch(1)
        entry_box.setSizePolicy(QSizePolicy.Policy.Preferred, QSizePolicy.Policy.Preferred)
        entry_box.setMaximumWidth(300)  # the list of checks takes the rest

        # the book
        self.table = QTableWidget(0, len(COLUMNS))
        self.table.setObjectName("checks")
        self.table.setHorizontalHeaderLabels(
            [QCoreApplication.translate("BookView", c) for c in COLUMNS]
        )
        self.table.verticalHeader().setVisible(False)
        self.table.setEditTriggers(QAbstractItemView.EditTrigger.NoEditTriggers)
        self.table.setSelectionBehavior(QAbstractItemView.SelectionBehavior.SelectRows)
        self.table.setSelectionMode(QAbstractItemView.SelectionMode.SingleSelection)
        self.table.setAlternatingRowColors(True)
        self.table.horizontalHeader().setSectionResizeMode(QHeaderView.ResizeMode.ResizeToContents)
        self.table.horizontalHeader().setStretchLastSection(True)
        self.table.verticalHeader().setDefaultSectionSize(self.fontMetrics().height() + 6)
        self.table.setMinimumHeight(120)
        self.table.currentCellChanged.connect(lambda *_: self._show_exclude())
        self.exclude_button = QPushButton(self.tr("Leave &out of the estimate"))
        self.exclude_button.setAutoDefault(False)
        self.exclude_button.clicked.connect(self.toggle_excluded)
        self.count = QLabel()
        self.count.setTextFormat(Qt.TextFormat.PlainText)
        self.auto_box = QCheckBox(
            format_text(
                self.tr("Record checks &automatically (every {minutes:g} min on a steady heading)"),
                minutes=DEFAULT_INTERVAL_S / 60.0,
            )
        )
        self.auto_box.setToolTip(
            self.tr(
                "From the feed's magnetic compass heading (HDG/HDM) and the gyro's true heading "
                "(HDT/THS), both fresh, with the variation of the World Magnetic Model at the "
                "feed's position: deviation = true − variation − compass"
            )
        )
        self.auto_box.toggled.connect(self._auto_toggled)
        self.auto_status = QLabel()
        self.auto_status.setObjectName("autoStatus")
        self.auto_status.setTextFormat(Qt.TextFormat.PlainText)
        self.auto_status.setWordWrap(True)
        self.auto_timer = QTimer(self)
        self.auto_timer.setInterval(1000)
        self.auto_timer.timeout.connect(self.sample_feed)
        self.feed_timer = QTimer(self)  # whether the feed gives both headings (the tick box)
        self.feed_timer.setInterval(2000)
        self.feed_timer.timeout.connect(self._show_auto)

        book = QVBoxLayout()
        book.setContentsMargins(0, 0, 0, 0)
        book.addWidget(self.table, 1)
        under = QHBoxLayout()
        under.addWidget(self.count, 1)
        under.addWidget(self.exclude_button)
        book.addLayout(under)
        book.addWidget(self.auto_box)
        book.addWidget(self.auto_status)

        verdict_row = QHBoxLayout()
        verdict_text = QVBoxLayout()
        verdict_text.setSpacing(2)
        verdict_text.addWidget(self.verdict_label)
        verdict_text.addWidget(self.advice_label)
        verdict_row.addLayout(verdict_text, 1)
        for button in (self.update_button, self.new_card_button):
            button.setAutoDefault(False)
            verdict_row.addWidget(button, 0, Qt.AlignmentFlag.AlignTop)
        top = QHBoxLayout()
        top.addWidget(self.title, 1)
        for button in (self.print_button, self.pdf_button):
            button.setAutoDefault(False)
            top.addWidget(button)

        body = QHBoxLayout()
        body.addWidget(entry_box, 0)
        body.addLayout(book, 1)
        layout = QVBoxLayout(self)
        layout.setContentsMargins(6, 6, 6, 6)
        layout.addLayout(top)
        layout.addLayout(verdict_row)
        layout.addLayout(body, 1)
        palettes.changed.connect(self._restyle)
        self.show_compass(None, None, self._options)

    # --- showing the book ------------------------------------------------------------------

    @property
    def editor(self) -> EntryEditor:
        """The observation entry (built now if the book was not shown yet)."""
        if self._editor is None:
            from compass_gui.ui.wizards.common import EntryEditor

            editor = EntryEditor(with_readings=True, feed=self.feed)
            editor.flow = cast("SurveyFlow", BookAdvice(lambda: self._checks, self._utc))
            editor.consume_enter = True
            editor.changed.connect(self._entry_changed)
            editor.submitted.connect(self._record_pressed)
            editor.edits["readings"].setPlaceholderText(self.tr("optional: 41.2 41.5"))
            editor.form.addRow(self.tr("Deflector as&hore:"), self.shore)
            shore_label = editor.form.labelForField(self.shore)
            if isinstance(shore_label, QLabel):
                shore_label.setBuddy(self.shore)
            editor.form.addRow(self.tr("O&bserver:"), self.observer)
            observer_label = editor.form.labelForField(self.observer)
            if isinstance(observer_label, QLabel):
                observer_label.setBuddy(self.observer)
            editor.setEnabled(self.compass_id is not None)
            self._entry_layout.insertWidget(0, editor)
            self._editor = editor
            self._style_labels(self._palettes.colours)
            self._entry_changed()
        return self._editor

    def _utc(self) -> dt.datetime:
        return self.utc_clock().astimezone(dt.UTC).replace(microsecond=0)

    def show_compass(
        self,
        compass_id: int | None,
        context: IssuedCard | None,
        options: DisplayOptions,
        *,
        title: str = "",
    ) -> None:
        """The book of this compass (with the card in force, if any); None: nothing to enter."""
        if compass_id != self.compass_id and self.auto_box.isChecked():
            self.auto_box.setChecked(False)  # the feed's compass is the one it was ticked for
        self.compass_id = compass_id
        self._context = context
        self._options = options
        self.title.setText(title)
        has_compass = compass_id is not None
        for widget in (self._editor, self.observer, self.shore, self.record_button):
            if widget is not None:
                widget.setEnabled(has_compass)
        self.reload()

    def reload(self) -> None:
        """Read the book and its verdict again from the log."""
        compass_id = self.compass_id
        try:
            self._checks = self.workspace.checks(compass_id) if compass_id is not None else []
            self.verdict = (
                self.workspace.book_verdict(compass_id) if compass_id is not None else None
            )
        except (CompassError, StoreError) as error:
            self._checks, self.verdict = [], None
            self.problem.setText(
                format_text(self.tr("The book cannot be read: {reason}"), reason=error_text(error))
            )
        self._show_checks()
        self._show_verdict()
        self._show_auto()
        self._entry_changed()

    def checks(self) -> list[CompassCheck]:
        """The checks shown, newest first."""
        return list(self._checks)

    def _card_deviation(self, compass_deg: float) -> float | None:
        if self._context is None:
            return None
        deviation, _ = self._context.model.deviation_by_compass(compass_deg)
        return float(deviation)

    def _show_checks(self) -> None:
        options = self._options
        current = self.table.currentRow()
        self.table.setRowCount(len(self._checks))
        sources = {
            "direct": self.tr("typed"),
            "transit": self.tr("transit"),
            "object": self.tr("object"),
            "gyro": self.tr("gyro"),
            "gnss": self.tr("GNSS"),
            "celestial": self.tr("celestial"),
        }
        dim = QColor(self._palettes.colours.dim_text)
        for row, check in enumerate(self._checks):
            card = self._card_deviation(check.compass_deg)
            source = sources.get(check.source, SOURCE_LABELS.get(check.source, check.source))
            if check.source == "celestial":
                body = str(check.inputs.get("typed", {}).get("body", ""))
                source = f"{source} ({body})" if body else source
            marks = []
            # short marks (the column is narrow); the tooltip says them in full
            if check.automatic:
                marks.append(self.tr("auto"))
            if check.excluded:
                marks.append(self.tr("out"))
            # the units are in the headings: the cells keep to the numbers
            cells = (
                format_utc(check.observed)[5:-4],  # month, day, to the minute
                format_position(check.position) if check.position is not None else "—",
                options.heading(check.compass_deg).rstrip("°"),
                source,
                options.deviation(check.deviation_deg).replace("°", ""),
                options.deviation(card).replace("°", "") if card is not None else "—",
                options.deviation(check.deviation_deg - card).replace("°", "")
                if card is not None
                else "—",
                number(check.force, ".1f") if check.force is not None else "",
                ", ".join(marks),
            )
            for column, text in enumerate(cells):
                item = QTableWidgetItem(text)
                if column == 0:
                    item.setToolTip(format_utc(check.observed))
                if column == 8 and marks:
                    item.setToolTip(
                        " ".join(
                            t
                            for t, on in (
                                (self.tr("Recorded automatically from the feed."), check.automatic),
                                (self.tr("Left out of the estimate."), check.excluded),
                            )
                            if on
                        )
                    )
                if 2 <= column <= 7:
                    item.setTextAlignment(Qt.AlignmentFlag.AlignCenter)
                if check.excluded:
                    item.setForeground(dim)
                self.table.setItem(row, column, item)
        if self._checks:
            self.table.setCurrentCell(min(max(current, 0), len(self._checks) - 1), 0)
        used = sum(1 for c in self._checks if not c.excluded)
        self.count.setText(
            format_text(
                self.tr("{checks}, {used} in the estimate."),
                checks=self.tr("%n check(s) in the book", "", len(self._checks)),
                used=used,
            )
            if self._checks
            else self.tr("No checks in the book yet.")
        )
        self._show_exclude()

    def _show_exclude(self) -> None:
        check = self.selected_check()
        self.exclude_button.setEnabled(check is not None)
        self.exclude_button.setText(
            self.tr("Take &into the estimate")
            if check is not None and check.excluded
            else self.tr("Leave &out of the estimate")
        )

    def _show_verdict(self) -> None:
        verdict = self.verdict
        off = verdict is not None and verdict.card_is_off
        if self.compass_id is None:
            text = self.tr("Choose a compass in the navigator to see its book.")
        elif verdict is None:
            text = self.tr("No verdict yet: the book needs a card in force and checks since it.")
        else:
            text = ("⚠ " if off else "") + verdict.message
        self.verdict_label.setText(text)
        self.verdict_label.setProperty("warn", off)
        advice = verdict.advice if verdict is not None else ""  # also when there is no estimate
        if advice and advice.rstrip(".").lower() in text.lower():
            advice = ""  # the verdict says it already: once is enough
        self.advice_label.setText(advice)
        self.advice_label.setVisible(bool(advice))
        for button in (self.update_button, self.new_card_button):
            button.setVisible(off)
        has_book = self.compass_id is not None and bool(self._checks)
        for button in (self.print_button, self.pdf_button):
            button.setEnabled(has_book)
        self._style_labels(self._palettes.colours)

    # --- the entry ---------------------------------------------------------------------------

    def _read(self) -> EntryCheck:
        entry = self.editor.entry()
        predicted = None
        if self._context is not None and entry.text("compass"):
            with contextlib.suppress(InputError):  # read_entry says what is wrong with it
                predicted = self._card_deviation(parse_heading(entry.text("compass")))
        return read_entry(entry, predicted_deg=predicted, now_utc=self._utc())

    def _typed(self) -> bool:
        """Something beyond the fields kept from the last check was typed."""
        return any(k not in CARRIED_FIELDS for k in self.editor.entry().texts)

    def _entry_changed(self) -> None:
        if self._editor is None:
            return  # not built yet: nothing typed
        typed = self._typed()
        self.editor.show_check(self._read(), show_problem=typed)
        if typed:
            self.problem.setText("")

    def _record_pressed(self) -> None:
        self.record()

    def record(self) -> CompassCheck | None:
        """Enter: the check into the book (the log) at once; the entry keeps what is carried."""
        if self.compass_id is None:
            return None
        entry = self.editor.entry()
        read = self._read()
        if not read.ok:
            self.editor.show_check(read)
            self.problem.setText(read.problem)
            return None
        try:
            shore = None
            if self.shore.text().strip():
                shore = parse_readings(self.shore.text(), SHORE_FIELD).mean
            elif read.readings is not None:
                raise InputError(
                    SHORE_FIELD,
                    QT_TRANSLATE_NOOP(
                        "InputError",
                        "a deflector reading aboard is compared with one ashore: give it (it is kept)",
                    ),
                )
            check = check_from_entry(
                entry,
                read,
                compass_id=self.compass_id,
                observer=self.observer.text(),
                now_utc=self._utc(),
                shore_force=shore,
            )
            stored = self.workspace.add_check(check)
        except (CompassError, StoreError) as error:  # a full disk: the entry stays as typed
            self.problem.setText(
                format_text(self.tr("Not recorded: {reason}"), reason=error_text(error))
            )
            return None
        self.editor.set_entry(carried_entry(entry))
        self.problem.setText(
            format_text(
                self.tr("Recorded: {deviation} on compass heading {heading}."),
                deviation=self._options.deviation(stored.deviation_deg),
                heading=self._options.heading(stored.compass_deg),
            )
        )
        self.reload()
        self.table.setCurrentCell(0, 0)
        self.editor.first_field().setFocus()
        self.book_changed.emit()
        return stored

    # --- leaving a check out ----------------------------------------------------------------

    def selected_check(self) -> CompassCheck | None:
        row = self.table.currentRow()
        return self._checks[row] if 0 <= row < len(self._checks) else None

    def toggle_excluded(self) -> None:
        """Leave the selected check out of the estimate, or take it in again (it stays in the book)."""
        check = self.selected_check()
        if check is None or check.id is None:
            return
        try:
            self.workspace.set_check_excluded(check.id, not check.excluded)
        except (CompassError, StoreError) as error:
            self.problem.setText(
                format_text(self.tr("Not changed: {reason}"), reason=error_text(error))
            )
            return
        self.reload()
        self.book_changed.emit()

    # --- automatic checks ---------------------------------------------------------------------

    def feed_has_both(self) -> bool:
        """The feed gives the magnetic compass's heading and the gyro's, both fresh."""
        return _fresh(self.feed, "true") is not None and _fresh(self.feed, "magnetic") is not None

    def _show_auto(self) -> None:
        on = self.auto_box.isChecked()
        both = self.feed_has_both()
        self.auto_box.setEnabled(self.compass_id is not None and (on or both))
        if on:
            if not self.feed_timer.isActive():
                self.feed_timer.start()
            return
        if self.isVisible() and not self.feed_timer.isActive():
            self.feed_timer.start()
        self.auto_status.setText(
            ""
            if both
            else self.tr(
                "Automatic checks need the feed's magnetic compass heading (HDG or HDM) and "
                "the gyro's (HDT or THS), both fresh (Tools → Heading feed…)."
            )
        )

    def showEvent(self, event: Any) -> None:  # noqa: N802 - Qt's name
        super().showEvent(event)
        self.editor  # noqa: B018 - built now: the book is on screen
        self._show_auto()
        self.feed_timer.start()  # the tick box follows the feed while the book is in sight

    def hideEvent(self, event: Any) -> None:  # noqa: N802 - Qt's name
        super().hideEvent(event)
        if not self.auto_box.isChecked():
            self.feed_timer.stop()

    def _auto_toggled(self, on: bool) -> None:
        if on and self.compass_id is not None:
            self.auto = AutoChecks(self.compass_id)
            self.auto_timer.start()
            self.auto_status.setText(self.tr("Waiting for a steady heading…"))
        else:
            self.auto = None
            self.auto_timer.stop()
            self.auto_status.setText("")
        self._show_auto()

    def sample_feed(self) -> CompassCheck | None:
        """One look at the feed (every second while ticked); a check stored when one is made."""
        auto = self.auto
        if auto is None:
            return None
        true_fix = _fresh(self.feed, "true")
        magnetic_fix = _fresh(self.feed, "magnetic")
        position_fix = self.feed.latest_position() if getattr(self.feed, "running", True) else None
        check = auto.offer(
            self.clock(),
            self._utc(),
            true_deg=true_fix.heading_deg if true_fix is not None else None,
            compass_deg=magnetic_fix.heading_deg if magnetic_fix is not None else None,
            position=position_fix.position if position_fix is not None else None,
            true_sentence=str(getattr(true_fix, "sentence", "HDT") or "HDT"),
        )
        stored = None
        if check is not None:
            try:
                stored = self.workspace.add_check(check)
            except (CompassError, StoreError) as error:
                auto.status = format_text(
                    self.tr("not recorded: {reason}"), reason=error_text(error)
                )
            else:
                self.reload()
                self.book_changed.emit()
        self.auto_status.setText(auto.status[:1].upper() + auto.status[1:] + ".")
        return stored

    # --- colours ----------------------------------------------------------------------------------

    def _restyle(self, colours: Colours) -> None:
        self._style_labels(colours)
        if self._checks:
            self._show_checks()  # the left-out rows in the palette's dim colour

    def _style_labels(self, colours: Colours) -> None:
        warn = bool(self.verdict_label.property("warn"))
        self.verdict_label.setStyleSheet(
            f"color: {colours.warning if warn else colours.text}; font-weight: bold;"
        )
        self.title.setStyleSheet(f"font-size: 12pt; font-weight: bold; color: {colours.text};")
        self.advice_label.setStyleSheet(f"color: {colours.text};")
        self.problem.setStyleSheet(f"color: {colours.warning};")
        self.auto_status.setStyleSheet(f"color: {colours.dim_text};")
        if self._editor is None:
            return
        self._editor.setStyleSheet(
            f"QLabel#problem {{ color: {colours.warning}; font-weight: bold; }}"
            f"QLabel#warning {{ color: {colours.warning}; }}"
            f"QLabel#formula {{ color: {colours.dim_text}; font-family: monospace; }}"
        )


def book_rows(view: BookView) -> Sequence[Sequence[str]]:
    """The texts of the book's list, row by row (for tests and the screenshot's check)."""
    table = view.table
    return [
        [
            (item.text() if (item := table.item(row, column)) is not None else "")
            for column in range(table.columnCount())
        ]
        for row in range(table.rowCount())
    ]
