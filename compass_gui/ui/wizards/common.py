"""What the three wizards share: the page that asks its flow, the observation editor, the list of readings.

A page never decides anything itself: ``isComplete`` asks the flow what
blocks it (and shows that message), ``validatePage`` lets the flow record
and move on. Everything typed goes to the flow as it is typed.
"""

from __future__ import annotations

import datetime as dt
import json
from collections.abc import Callable, Sequence
from typing import Any, Literal, Protocol

from PySide6.QtCore import QCoreApplication, QEvent, QObject, Qt, QTimer, Signal
from PySide6.QtGui import QGuiApplication, QKeyEvent, QKeySequence, QShortcut, QShowEvent
from PySide6.QtWidgets import (
    QAbstractButton,
    QAbstractItemView,
    QAbstractSpinBox,
    QCheckBox,
    QComboBox,
    QCompleter,
    QFormLayout,
    QGridLayout,
    QGroupBox,
    QHBoxLayout,
    QHeaderView,
    QLabel,
    QLineEdit,
    QMessageBox,
    QPushButton,
    QRadioButton,
    QTableWidget,
    QTableWidgetItem,
    QVBoxLayout,
    QWidget,
    QWizard,
    QWizardPage,
)

from compass_gui.core.angles import GYRO_ERROR_CONVENTION, format_heading
from compass_gui.core.errors import CompassError, InputError, error_text
from compass_gui.core.i18n import QT_TRANSLATE_NOOP, format_text
from compass_gui.core.position import Position, format_position, format_utc
from compass_gui.core.records import LogObservation
from compass_gui.survey.entries import (
    ENTRY_FIELDS,
    FIELD_LABELS,
    SOURCE_FIELDS,
    SOURCE_LABELS,
    EntryCheck,
    ObservationEntry,
    azimuth_notes,
    body_label,
)
from compass_gui.survey.flow import CONDITION_FIELDS, SurveyFlow, VariationAdvice
from compass_gui.survey.workspace import StoreError
from compass_gui.ui.palettes import PaletteManager
from compass_gui.ui.text import escape, message_box

__all__ = [
    "LIST_ROWS",
    "SMALL_SCREEN",
    "ConditionsBox",
    "EntryEditor",
    "EntryListPage",
    "FeedLike",
    "FinishPage",
    "FlowPage",
    "FlowWizard",
    "ObservationList",
    "enter_records",
    "field_here_text",
    "field_name",
    "fresh_position",
    "heading_feed",
    "label",
    "observer_form",
    "result_table",
    "source_name",
]

# the examples in the empty fields, marked here and translated where shown (see ``example``)
EXAMPLES = {
    "compass": QT_TRANSLATE_NOOP("EntryEditor", "063 or 063.5"),
    "deviation": QT_TRANSLATE_NOOP("EntryEditor", "1.5E, -2, 1°30'W"),
    "true_bearing": "123.4",
    "variation": QT_TRANSLATE_NOOP("EntryEditor", "3.5E or -2"),
    "compass_bearing": "121.0",
    "gyro_heading": "090.5",
    "gyro_error": QT_TRANSLATE_NOOP("EntryEditor", "0.4 low, 0.4H, +0.4"),
    "true_heading": "089.8",
    "readings": QT_TRANSLATE_NOOP("EntryEditor", "41.2 41.5 41.3"),
    "position": "53°25.8'N 014°33.0'E",
    "time": QT_TRANSLATE_NOOP("EntryEditor", "now (F5)"),
}


def example(name: str) -> str:
    """The example shown in an empty field, in the user's language."""
    return QCoreApplication.translate("EntryEditor", EXAMPLES[name])


def source_name(source: str) -> str:
    """What a deviation's source is called on screen ("leading line (transit)")."""
    return QCoreApplication.translate("Entries", SOURCE_LABELS.get(source, source))


def field_name(name: str) -> str:
    """What an entry field is called on screen ("compass heading")."""
    return QCoreApplication.translate("Entries", FIELD_LABELS.get(name, name))


# The smallest screen the wizards are made for (a bridge laptop, logical pixels), and the rows
# an observation list shows there at least.
SMALL_SCREEN = (1280, 720)
LIST_ROWS = 8


def result_table(headings: Sequence[str], rows: str) -> str:
    """A results table in rich text: a ruled grid, the headings (units in them) set apart in bold."""
    head = "".join(f"<th align=left>{escape(h)}</th>" for h in headings)
    return f"<table border=1 cellspacing=0 cellpadding=4><tr>{head}</tr>{rows}</table>"


def label(text: str, *, wrap: bool = True, name: str = "", rich: bool = False) -> QLabel:
    """A label: plain text (what users and files supply is shown as typed, never as HTML),
    or ``rich`` for our own markup — then any user text in it must go through ``escape``."""
    widget = QLabel()
    widget.setWordWrap(wrap)
    widget.setTextFormat(Qt.TextFormat.RichText if rich else Qt.TextFormat.PlainText)
    widget.setText(text)
    if name:
        widget.setObjectName(name)
    return widget


class _EnterFilter(QObject):
    """Enter in an entry field records the observation instead of pressing the wizard's Next."""

    def __init__(
        self, parent: QObject, action: Callable[[], None], active: Callable[[], bool] = lambda: True
    ) -> None:
        super().__init__(parent)
        self.action = action
        self.active = active

    def eventFilter(self, watched: QObject, event: QEvent) -> bool:  # noqa: N802 - Qt's name
        if (
            self.active()
            and event.type() == QEvent.Type.KeyPress
            and isinstance(event, QKeyEvent)
            and event.key() in (Qt.Key.Key_Return, Qt.Key.Key_Enter)
        ):
            self.action()
            return True
        return False


def enter_records(edit: QWidget, action: Callable[[], None]) -> None:
    """Make Enter in ``edit`` (a field) call ``action`` (and not go to the next page)."""
    edit.installEventFilter(_EnterFilter(edit, action))


class FeedLike(Protocol):
    """What the entry needs of the heading feed (:class:`compass_gui.ui.nmea_feed.HeadingFeed`)."""

    def latest_heading(self, kind: Literal["true", "magnetic"]) -> Any: ...

    def latest_position(self) -> Any: ...


def heading_feed() -> FeedLike | None:
    """The application's heading feed (tests put a fake one here); None if it cannot be had."""
    try:
        from compass_gui.ui.nmea_feed import shared_feed
    except ImportError:  # pragma: no cover - the feed is optional
        return None
    return shared_feed()


def _feed_on(feed: FeedLike | None) -> bool:
    """Whether the user turned the feed on (Tools → Heading feed…); it is off until then."""
    if feed is None:
        return False
    for name in ("running", "is_running", "active", "is_active", "enabled"):
        value = getattr(feed, name, None)
        if value is not None:
            return bool(value() if callable(value) else value)
    return True


def fresh_position(feed: FeedLike | None) -> Position | None:
    """The feed's position if the feed is on and the position fresh (never a stale one)."""
    if feed is None or not _feed_on(feed):
        return None
    fix = feed.latest_position()
    return fix.position if fix is not None else None


_WHERE = {
    "typed": QT_TRANSLATE_NOOP("FlowPage", "the position typed"),
    "survey": QT_TRANSLATE_NOOP("FlowPage", "the survey's position"),
    "observation": QT_TRANSLATE_NOOP("FlowPage", "the last observation's position"),
    "feed": QT_TRANSLATE_NOOP("FlowPage", "the feed's position"),
}


def field_here_text(flow: SurveyFlow) -> str:
    """``H here 17 565 nT (WMM-2025), at the feed's position``, for the shore pages ('' if unknown)."""
    here = flow.field_here(fresh_position(heading_feed()))
    if here is None:
        return ""
    where = _WHERE.get(here.where)
    text = format_text(
        QCoreApplication.translate(
            "FlowPage", "{h}, at {where}: a sanity check of the shore reading"
        ),
        h=here.describe(),
        where=QCoreApplication.translate("FlowPage", where) if where else here.where,
    )
    return text + "".join(f"\n⚠ {w}" for w in here.warnings)


# the fields the feed fills (F5), and the kind of heading it gives them
FEED_HEADINGS: dict[str, Literal["true", "magnetic"]] = {
    "compass": "magnetic",
    "gyro_heading": "true",
    "true_heading": "true",
}
NO_FRESH_HEADING = QT_TRANSLATE_NOOP("EntryEditor", "no fresh heading from the feed")
# the sign convention beside the gyro error, as compass_gui.core.angles words it (marked here)
_GYRO_CONVENTION = QT_TRANSLATE_NOOP("EntryEditor", "gyro reads low → add")


class _KeyFilter(QObject):
    """F5 in a field takes the feed's value (or the time now) into it; Ctrl+M the model's variation."""

    def __init__(
        self,
        parent: QObject,
        take: Callable[[str], None] | None,
        name: str,
        model: Callable[[], None],
    ) -> None:
        super().__init__(parent)
        self.take, self.name, self.model = take, name, model

    def eventFilter(self, watched: QObject, event: QEvent) -> bool:  # noqa: N802 - Qt's name
        if event.type() != QEvent.Type.KeyPress or not isinstance(event, QKeyEvent):
            return False
        if event.key() == Qt.Key.Key_F5 and self.take is not None:
            self.take(self.name)
            return True
        if event.key() == Qt.Key.Key_M and event.modifiers() & Qt.KeyboardModifier.ControlModifier:
            self.model()
            return True
        return False


class EntryEditor(QWidget):
    """An observation as typed: compass heading, the deviation's source with its fields, deflector readings.

    Where and when (position, time UTC) are optional for every source and needed
    for a celestial bearing. With a flow, the geomagnetic model's variation is
    offered beside the variation field (Ctrl+M puts it in); with the heading feed
    on, its fresh headings and position are shown beside their fields and F5
    takes them (stale ones never).
    """

    changed = Signal()
    submitted = Signal()

    def __init__(
        self,
        *,
        with_compass: bool = True,
        with_readings: bool = False,
        readings_optional: bool = True,
        deviation_optional: bool = False,
        sources: Sequence[str] = ("direct", "transit", "object", "gyro", "gnss", "celestial"),
        flow: SurveyFlow | None = None,
        feed: FeedLike | None = None,
        parent: QWidget | None = None,
    ) -> None:
        super().__init__(parent)
        self.flow = flow
        self.feed = feed if feed is not None else heading_feed()
        self.consume_enter = False
        self.advice: VariationAdvice | None = None
        self._variation_source = ""  # "wmm" while the variation is the model's, untouched
        self._seen_magnetic = False  # the feed has given a magnetic heading (HDG/HDM) once
        self._filter = _EnterFilter(self, self.submitted.emit, lambda: self.consume_enter)
        self.form = QFormLayout(self)
        self.form.setContentsMargins(0, 0, 0, 0)
        self.edits: dict[str, QLineEdit] = {}
        self.rows: dict[str, QWidget] = {}  # each field's row widget (the field, or it with a note)
        self.feed_notes: dict[str, QLabel] = {}  # beside the fields the feed fills
        self.source = QComboBox()
        # as the survey names each source; the celestial one says which bodies it takes
        labels = {"celestial": self.tr("sun, Polaris or a star (celestial bearing)")}
        for key in sources:
            self.source.addItem(labels.get(key) or source_name(key), key)
        self.source.currentIndexChanged.connect(self._source_changed)
        self.body = self._body_box()
        field_labels = {
            "compass": self.tr("Compass &heading:"),
            "deviation": self.tr("&Deviation:"),
            "true_bearing": self.tr("True &bearing (chart):"),
            "variation": self.tr("&Variation:"),
            "compass_bearing": self.tr("Compass bea&ring:"),
            "gyro_heading": self.tr("&Gyro heading:"),
            "gyro_error": self.tr("Gyro &error:"),
            "true_heading": self.tr("&True heading:"),
            "readings": self.tr("Deflector &readings:"),
            "position": self.tr("&Position:"),
            "time": self.tr("Time (&UTC):"),
        }
        names = ["compass"] if with_compass else []
        names += [
            "source",
            "body",
            "deviation",
            "true_bearing",
            "compass_bearing",
            "gyro_heading",
            "gyro_error",
            "true_heading",
            "variation",
        ]
        if with_readings:
            names.append("readings")
        # where and when last: optional for all but a celestial bearing, and out of the way of
        # the Tab from one number to the next
        names += ["position", "time"]
        for name in names:
            if name == "source":
                self.form.addRow(
                    self.tr("Deviation &from:")
                    if not deviation_optional
                    else self.tr("Deviation (if known) &from:"),
                    self.source,
                )
                continue
            if name == "body":
                self.rows["body"] = self.body
                self.form.addRow(self.tr("Bod&y:"), self.body)
                continue
            edit = self._edit(name, readings_optional)
            row: QWidget = edit
            if name == "gyro_error":
                # the sign convention beside the field: a tired officer must not have to recall it
                self.gyro_convention = label(
                    QCoreApplication.translate("EntryEditor", GYRO_ERROR_CONVENTION), wrap=False
                )
                self.gyro_convention.setObjectName("gyroConvention")
                row = _beside(edit, self.gyro_convention)
                edit.setToolTip(
                    self.tr(
                        "gyro error: 0.4 low (or 0.4L, 0.4E, +0.4) is added to the gyro heading; "
                        "0.4 high (0.4H, 0.4W, -0.4) is subtracted"
                    )
                )
            elif name in FEED_HEADINGS:
                note = label("", wrap=False, name="feedNote")
                note.setVisible(False)
                self.feed_notes[name] = note
                row = _beside(edit, note)
            elif name == "variation":
                self.use_model = QPushButton(self.tr("Use the model (Ctrl+M)"))
                self.use_model.setObjectName("useModel")
                self.use_model.setAutoDefault(False)
                self.use_model.setFocusPolicy(Qt.FocusPolicy.NoFocus)  # Ctrl+M is the key
                self.use_model.setVisible(False)
                self.use_model.clicked.connect(self.take_model_variation)
                row = _beside(edit, self.use_model)
            self.rows[name] = row
            self.form.addRow(field_labels[name], row)
            label_widget = self.form.labelForField(row)
            if isinstance(label_widget, QLabel):
                label_widget.setBuddy(edit)
            if name == "variation":
                self.variation_note = label("", name="variationNote")
                self.form.addRow(self.variation_note)
                self.form.setRowVisible(self.variation_note, False)
        self.formula = label("", name="formula")
        self.info = label("", name="info")
        self.message = label("", name="problem")
        self.warning = label("", name="warning")
        for widget in (self.formula, self.info, self.message, self.warning):
            self.form.addRow(widget)
            self.form.setRowVisible(widget, False)  # shown when they have something to say
        # the feed's live values beside their fields: redrawn as they come and as they go stale
        self.feed_timer = QTimer(self)
        self.feed_timer.setInterval(1000)
        self.feed_timer.timeout.connect(self.show_feed)
        if self.feed is not None:
            for signal_name in ("heading", "position", "status"):
                signal = getattr(self.feed, signal_name, None)
                if signal is not None and hasattr(signal, "connect"):
                    # a method of this widget, not a lambda: Qt cuts the connection when the
                    # editor goes, and the application's one feed outlives every wizard
                    signal.connect(self._feed_changed)
            self.feed_timer.start()
        self._source_changed()

    def _edit(self, name: str, readings_optional: bool) -> QLineEdit:
        edit = QLineEdit()
        edit.setObjectName(name)
        edit.setPlaceholderText(example(name))
        tip = field_name(name)
        if name == "readings":
            tip = (
                self.tr("{field} — several may be given, separated by spaces (optional)")
                if readings_optional
                else self.tr("{field} — several may be given, separated by spaces")
            ).format(field=tip)
        elif name == "time":
            tip = self.tr(
                "time of the observation, UTC (14:05, 14:05:30, 2026-12-14 14:05Z); a local time "
                "needs its zone (15:05+01:00). Empty: the time it is recorded. F5: the time now"
            )
        elif name == "position":
            tip = self.tr(
                "where the ship is, as on the chart: 53°25.8'N 014°33.0'E or 53 25.8 N 14 33 E "
                "(optional; a celestial bearing needs it). F5: the feed's position"
            )
        edit.setToolTip(tip)
        edit.textEdited.connect(lambda _text, n=name: self._edited(n))
        edit.installEventFilter(self._filter)
        takes = name in (*FEED_HEADINGS, "position", "time")
        edit.installEventFilter(
            _KeyFilter(edit, self.take if takes else None, name, self.take_model_variation)
        )
        self.edits[name] = edit
        return edit

    def _body_box(self) -> QComboBox:
        """The body observed: Sun, Polaris, the stars by their almanac names; typing finds one."""
        box = QComboBox()
        box.setObjectName("body")
        box.setEditable(True)
        box.setInsertPolicy(QComboBox.InsertPolicy.NoInsert)
        try:
            from compass_gui.core.celestial import BODIES
        except ImportError:  # pragma: no cover - the almanac is part of the application
            bodies: tuple[str, ...] = ("sun", "polaris")
        else:
            bodies = BODIES
        for body in bodies:
            box.addItem(body_label(body), body)
        completer = box.completer()
        if completer is not None:  # "sir" finds Sirius, "aur" Capella's neighbours too
            completer.setFilterMode(Qt.MatchFlag.MatchContains)
            completer.setCompletionMode(QCompleter.CompletionMode.PopupCompletion)
            completer.setCaseSensitivity(Qt.CaseSensitivity.CaseInsensitive)
        box.setToolTip(self.tr("the body whose compass bearing was taken; type to find a star"))
        box.currentIndexChanged.connect(lambda _index: self._edited("body"))
        line = box.lineEdit()
        if line is not None:
            line.textEdited.connect(lambda _text: self._edited("body"))
            line.installEventFilter(self._filter)
            line.installEventFilter(_KeyFilter(line, None, "body", self.take_model_variation))
            line.editingFinished.connect(self._body_finished)
        return box

    def _body_finished(self) -> None:
        """A body typed ("sun", "sirius") is shown as the list names it; the entry is unchanged."""
        index = self.body.findText(self.body.currentText().strip(), Qt.MatchFlag.MatchFixedString)
        if index >= 0 and self.body.currentText() != self.body.itemText(index):
            self.body.blockSignals(True)
            self.body.setCurrentIndex(index)
            self.body.setEditText(self.body.itemText(index))
            self.body.blockSignals(False)

    def _source_changed(self) -> None:
        source = self.current_source()
        visible = set(SOURCE_FIELDS[source]) | set(ENTRY_FIELDS)
        for name, row in self.rows.items():
            if name in ("compass", "readings"):
                continue
            self.form.setRowVisible(row, name in visible)
        self.show_feed()
        self.changed.emit()

    def _edited(self, name: str = "") -> None:
        if name == "variation":
            self._variation_source = ""  # typed over: the officer's value (the chart's)
        self.changed.emit()

    def current_source(self) -> str:
        return str(self.source.currentData())

    def body_text(self) -> str:
        """The body chosen: its almanac name, or the text typed if it names none."""
        text = self.body.currentText().strip()
        index = self.body.findText(text, Qt.MatchFlag.MatchFixedString)
        return str(self.body.itemData(index)) if index >= 0 else text

    def entry(self) -> ObservationEntry:
        texts = {name: edit.text() for name, edit in self.edits.items() if edit.text()}
        if self.current_source() == "celestial" and self.body_text():
            texts["body"] = self.body_text()
        if self._variation_source and texts.get("variation"):
            texts["variation_source"] = self._variation_source
        return ObservationEntry(self.current_source(), texts)

    def set_entry(self, entry: ObservationEntry) -> None:
        self.blockSignals(True)
        index = self.source.findData(entry.source)
        self.source.setCurrentIndex(max(index, 0))
        for name, edit in self.edits.items():
            edit.setText(entry.texts.get(name, ""))
        body = entry.texts.get("body", "")
        found = self.body.findData(body) if body else 0
        if found >= 0:
            self.body.setCurrentIndex(found)
            self.body.setEditText(self.body.itemText(found))
        else:
            self.body.setEditText(body)
        self._variation_source = entry.texts.get("variation_source", "")
        self._source_changed()
        self.blockSignals(False)

    def first_field(self) -> QLineEdit:
        return next(iter(self.edits.values()))

    def fields(self) -> list[QWidget]:
        """The fields shown now, in the order of the form (the source among them)."""
        shown: list[QWidget] = []
        for index in range(self.form.rowCount()):
            item = self.form.itemAt(index, QFormLayout.ItemRole.FieldRole)
            widget = item.widget() if item is not None else None
            if widget is None or not widget.isVisibleTo(self):
                continue
            if widget is self.source or widget is self.body:
                shown.append(widget)
            for edit in self.edits.values():
                if edit is widget or edit.parentWidget() is widget:
                    shown.append(edit)
        return shown

    # --- the feed (F5) and the model (Ctrl+M) -------------------------------------------------

    def _feed_value(self, name: str) -> str | None:
        """What F5 would put into the field now (None: nothing fresh to take)."""
        if name == "time":
            return format_utc(dt.datetime.now(dt.UTC).replace(microsecond=0))
        if not _feed_on(self.feed):
            return None
        assert self.feed is not None
        if name == "position":
            fix = self.feed.latest_position()
            return format_position(fix.position) if fix is not None else None
        fix = self.feed.latest_heading(FEED_HEADINGS[name])
        return f"{fix.heading_deg:05.1f}" if fix is not None else None

    def _feed_changed(self, *_: object) -> None:
        self.show_feed()

    def take(self, name: str) -> None:
        """F5: the feed's fresh value (or the time now) into the field, as if typed; stale: nothing."""
        value = self._feed_value(name)
        if value is None:
            self.show_feed()
            note = self.feed_notes.get(name)
            if note is not None and _feed_on(self.feed):
                note.setText(QCoreApplication.translate("EntryEditor", NO_FRESH_HEADING))
                note.setVisible(True)
            return
        edit = self.edits[name]
        edit.setText(value)
        self.changed.emit()

    def show_feed(self) -> None:
        """The feed's fresh headings beside their fields (or that there is none); hidden when it is off."""
        on = _feed_on(self.feed)
        for name, note in self.feed_notes.items():
            text = ""
            if on and self.feed is not None:
                fix = self.feed.latest_heading(FEED_HEADINGS[name])
                if fix is not None:
                    if name == "compass":
                        self._seen_magnetic = True
                    sentence = str(getattr(fix, "sentence", "") or "")[:6]
                    text = (
                        self.tr("{sentence} {heading} — F5 takes it")
                        .format(sentence=sentence, heading=format_heading(fix.heading_deg))
                        .strip()
                    )
                elif name != "compass" or self._seen_magnetic:
                    text = QCoreApplication.translate("EntryEditor", NO_FRESH_HEADING)
            if note.text() != text:
                note.setText(text)
            note.setVisible(bool(text))
        position = self.edits.get("position")
        if position is not None:
            hint = (
                self.tr("{example} (F5: the feed's)").format(example=EXAMPLES["position"])
                if on
                else EXAMPLES["position"]
            )
            if position.placeholderText() != hint:
                position.setPlaceholderText(hint)

    def feed_position(self) -> Position | None:
        """The feed's fresh position, if the feed is on."""
        return fresh_position(self.feed)

    def take_model_variation(self) -> None:
        """Ctrl+M: the model's variation into the field (typed over, the officer's value wins)."""
        if self.advice is None or not self.form.isRowVisible(self.rows["variation"]):
            return
        self.edits["variation"].setText(self.advice.text)
        self._variation_source = "wmm"
        self.changed.emit()

    def _show_advice(self) -> None:
        """The model's variation beside the variation field, with its warnings."""
        entry = self.entry()
        asks = "variation" in SOURCE_FIELDS.get(entry.source, ())
        advice = None
        if asks and self.flow is not None:
            advice = self.flow.variation_advice(entry, self.feed_position())
        self.advice = advice
        edit = self.edits.get("variation")
        if edit is None:
            return
        note = ""
        if advice is not None:
            if self._variation_source == "wmm" and entry.text("variation"):
                note = self.tr("In the field: {advice}.")
            elif entry.text("variation"):
                note = self.tr("The model: {advice}.")
            else:
                note = self.tr("The model: {advice}. Ctrl+M puts it in.")
            note = note.format(advice=advice.describe())
            note += "".join(f"\n⚠ {w}" for w in advice.warnings)
        placeholder = (
            self.tr("{value} (model) — Ctrl+M").format(value=advice.text)
            if advice is not None
            else example("variation")
        )
        if edit.placeholderText() != placeholder:
            edit.setPlaceholderText(placeholder)
        if self.variation_note.text() != note:
            self.variation_note.setText(note)
        self.form.setRowVisible(self.variation_note, bool(note))
        self.use_model.setVisible(advice is not None)

    def show_check(self, check: EntryCheck, *, show_problem: bool = True) -> None:
        self.formula.setText(
            check.reduction.formula
            if check.reduction and check.reduction.source != "direct"
            else ""
        )
        self.message.setText(check.problem if show_problem else "")
        readings = check.readings
        info = []
        if readings is not None and len(readings.values) > 1:
            info.append(
                format_text(
                    self.tr("Deflector: mean of {n} readings {mean:.2f}, spread {spread:.2f}"),
                    n=len(readings.values),
                    mean=readings.mean,
                    spread=readings.spread or 0.0,
                )
            )
        if check.azimuth is not None:
            notes = azimuth_notes(check.azimuth)
            when = format_utc(check.observed) if check.observed is not None else ""
            if when and not self.edits["time"].text():
                notes = self.tr(
                    "for now, {when} (type the time of the bearing if it was earlier); {notes}"
                ).format(when=when, notes=notes)
            info.append(notes)
        self.info.setText("\n".join(info))
        self.warning.setText(("⚠ " + check.warning) if check.warning else "")
        for widget in (self.formula, self.info, self.message, self.warning):
            self.form.setRowVisible(widget, bool(widget.text()))
        self._show_advice()


def _beside(*widgets: QWidget) -> QWidget:
    """Widgets on one line of a form: the field, stretched, then what goes with it."""
    row = QWidget()
    line = QHBoxLayout(row)
    line.setContentsMargins(0, 0, 0, 0)
    for index, widget in enumerate(widgets):
        line.addWidget(widget, 1 if index == 0 else 0)
    return row


class ObservationList(QTableWidget):
    """The observations of one phase, as entered, newest last; a wrong one can be withdrawn."""

    def __init__(self, columns: Sequence[str], parent: QWidget | None = None) -> None:
        super().__init__(0, len(columns), parent)
        self.setHorizontalHeaderLabels(list(columns))
        self.verticalHeader().setVisible(False)
        self.setEditTriggers(QAbstractItemView.EditTrigger.NoEditTriggers)
        self.setSelectionBehavior(QAbstractItemView.SelectionBehavior.SelectRows)
        self.horizontalHeader().setSectionResizeMode(QHeaderView.ResizeMode.ResizeToContents)
        self.horizontalHeader().setStretchLastSection(True)
        self.horizontalHeader().setDefaultAlignment(
            Qt.AlignmentFlag.AlignLeft | Qt.AlignmentFlag.AlignVCenter
        )
        self.setAlternatingRowColors(True)
        # compact rows, and the height for LIST_ROWS of them: a swing is read down the list
        self.verticalHeader().setDefaultSectionSize(self.fontMetrics().height() + 8)
        self.setMinimumHeight(self.rows_height(LIST_ROWS))
        self.ids: list[int] = []
        self._shown: list[tuple[str, ...]] = []  # the texts of each row, as shown
        self.rows_filled = 0  # rows written since creation (a keystroke should write none)

    def rows_height(self, rows: int) -> int:
        """The height that shows ``rows`` rows below the headings."""
        return (
            rows * self.verticalHeader().defaultSectionSize()
            + self.horizontalHeader().sizeHint().height()
            + 2 * self.frameWidth()
            + 2
        )

    def visible_rows(self) -> int:
        """How many whole rows the list has room for now."""
        return self.viewport().height() // self.verticalHeader().defaultSectionSize()

    def show_rows(
        self, observations: Sequence[LogObservation], row: Callable[[LogObservation], Sequence[str]]
    ) -> None:
        """Show the observations; only rows whose texts changed are written (typing costs nothing)."""
        texts = [tuple(row(observation)) for observation in observations]
        grew = len(texts) > len(self._shown)
        self.setRowCount(len(texts))
        self.ids = [o.key for o in observations]
        for index, cells in enumerate(texts):
            if index < len(self._shown) and self._shown[index] == cells:
                continue
            for column, text in enumerate(cells):
                self.setItem(index, column, QTableWidgetItem(text))
            self.rows_filled += 1
        self._shown = texts
        if grew:
            self.scrollToBottom()  # the newest reading in view

    def selected_id(self) -> int | None:
        row = self.currentRow()
        return self.ids[row] if 0 <= row < len(self.ids) else None


class FlowPage(QWizardPage):
    """A wizard page backed by one page of a flow."""

    def __init__(self, flow: SurveyFlow, page: str, title: str, subtitle: str = "") -> None:
        super().__init__()
        self.flow = flow
        self.page_name = page
        self.setTitle(title)
        if subtitle:
            self.setSubTitle(subtitle)
        self.body = QVBoxLayout(self)
        self.problem = label("", name="pageProblem")

    def finish_layout(self) -> None:
        self.body.addWidget(self.problem)
        self.body.addStretch(1)

    def refresh(self) -> None:
        """Redraw from the flow (after anything changed)."""
        problem = self.flow.problem(self.page_name)
        if self.flow.unsaved:
            not_saved = self.tr(
                "⚠ Not saved: {reason}. What you typed stays here and is saved as soon as the log can be written."
            ).format(reason=self.flow.unsaved)
            problem = f"{not_saved}\n{problem}" if problem else not_saved
        self.problem.setText(problem)
        self.completeChanged.emit()

    def initializePage(self) -> None:  # noqa: N802 - Qt's name
        self.flow.go_to(self.page_name)
        self.refresh()
        QTimer.singleShot(0, self.focus_first)

    def input_fields(self) -> list[QWidget]:
        """The page's fields shown now and open to typing, in tab order."""
        kinds = (QLineEdit, QAbstractSpinBox, QComboBox, QCheckBox, QRadioButton)
        fields: list[QWidget] = []
        widget = self.nextInFocusChain()
        # the wrappers are held, so that no id is reused by another while the chain is walked
        held: list[QWidget] = []
        seen: set[int] = set()
        while widget is not None and id(widget) not in seen and widget is not self:
            held.append(widget)
            seen.add(id(widget))
            if (
                isinstance(widget, kinds)
                and self.isAncestorOf(widget)
                and widget.isVisibleTo(self)
                and widget.isEnabled()
                and widget.focusPolicy() & Qt.FocusPolicy.TabFocus
                # not the line edit inside a spin box or an editable combo box: the box is the field
                and not isinstance(widget.parentWidget(), QAbstractSpinBox | QComboBox)
            ):
                fields.append(widget)
            widget = widget.nextInFocusChain()
        return fields

    def first_field(self) -> QWidget | None:
        """Where the cursor goes when the page opens: its first field, passing over text already typed."""
        fields = self.input_fields()
        open_fields = [f for f in fields if not (isinstance(f, QLineEdit) and f.text())]
        candidates = open_fields or fields
        return candidates[0] if candidates else None

    def focus_first(self) -> None:
        """Put the cursor in the page's first field, for the keyboard user (else on Next)."""
        target = self.first_field()
        if target is not None:
            target.setFocus(Qt.FocusReason.TabFocusReason)
            return
        wizard = self.wizard()
        if wizard is not None:
            for which in (QWizard.WizardButton.NextButton, QWizard.WizardButton.FinishButton):
                button = wizard.button(which)
                if button.isVisible() and button.isEnabled():
                    button.setFocus(Qt.FocusReason.TabFocusReason)
                    return

    def isComplete(self) -> bool:  # noqa: N802 - Qt's name
        return not self.flow.problem(self.page_name)

    def validatePage(self) -> bool:  # noqa: N802 - Qt's name
        try:
            self.flow.leave(self.page_name)
        except InputError as error:
            self.problem.setText(error.translated_message())
            return False
        except (CompassError, StoreError) as error:  # a reading that fits no compass, a full disk
            self.problem.setText(error_text(error))
            return False
        return True

    def nextId(self) -> int:  # noqa: N802 - Qt's name
        """The flow's next page on its way (-1 on the last: Finish)."""
        following = self.flow.next_page(self.page_name)
        return -1 if following == self.page_name else self.flow.PAGES.index(following)


class ConditionsBox(QGroupBox):
    """The card's conditions (where the swing was made, the field there, circuits, changeable errors), kept as typed."""

    def __init__(self, page: FlowPage) -> None:
        super().__init__()
        self.setTitle(self.tr("Conditions printed on the card"))
        flow = page.flow
        titles = {
            "position": self.tr("&Position:"),
            "field_h": self.tr("&H (µT):"),
            "field_z": self.tr("&Z (µT):"),
            "dip": self.tr("or d&ip (°):"),
            "circuits": self.tr("&Circuits:"),
            "remarks": self.tr("Re&marks:"),
        }
        hints = {
            "position": self.tr("where the swing was made, e.g. 54°22'N 018°40'E, Gdańsk Bay"),
            "field_h": self.tr("e.g. 18.5"),
            "field_z": self.tr("e.g. 47.2"),
            "dip": self.tr("e.g. 68.5"),
            "circuits": self.tr("degaussing and electrical circuits, e.g. degaussing off"),
            "remarks": self.tr("changeable errors: movable gear, cargo, heel"),
        }
        tips = {
            "field_h": self.tr("horizontal intensity of the earth's field there, microtesla"),
            "field_z": self.tr("vertical intensity there, microtesla, positive downwards"),
            "dip": self.tr("magnetic dip there, degrees, positive downwards (instead of Z)"),
        }
        self.edits: dict[str, QLineEdit] = {}
        grid = QGridLayout(self)
        for name in CONDITION_FIELDS:
            edit = QLineEdit(flow.field(name))
            edit.setObjectName(name)
            edit.setPlaceholderText(hints[name])
            if name in tips:
                edit.setToolTip(tips[name])
            edit.textEdited.connect(lambda text, n=name: (flow.set_field(n, text), page.refresh()))
            self.edits[name] = edit
        # H, Z and dip on one line: three short numbers, and room kept for the summary
        placed = {"position": (0, 0, 5), "field_h": (1, 0, 1), "field_z": (1, 2, 1),
                  "dip": (1, 4, 1), "circuits": (2, 0, 5), "remarks": (3, 0, 5)}  # fmt: skip
        for name, (row, column, span) in placed.items():
            title = QLabel(titles[name])
            title.setBuddy(self.edits[name])
            grid.addWidget(title, row, column)
            grid.addWidget(self.edits[name], row, column + 1, 1, span)


class FinishPage(FlowPage):
    """The last page: what the new card will say, its conditions and notes; Finish issues it."""

    def __init__(self, flow: SurveyFlow, title: str, subtitle: str) -> None:
        super().__init__(flow, "finish", title, subtitle)
        self.summary = label("", name="result", rich=True)
        self.conditions = ConditionsBox(self)
        self.notes = QLineEdit(flow.field("notes"))
        self.notes.setObjectName("notes")
        self.notes.setPlaceholderText(self.tr("anything worth keeping (weather, draught, cargo)"))
        self.notes.textEdited.connect(lambda text: flow.set_field("notes", text))
        form = QFormLayout()
        form.addRow(self.tr("&Notes:"), self.notes)
        self.body.addWidget(self.summary)
        self.body.addWidget(self.conditions)
        self.body.addLayout(form)
        self.finish_layout()

    def summary_text(self) -> str:
        """What the new card will say (a subclass may add to it)."""
        card = self.flow.new_card()
        valid = (
            self.tr("Valid until <b>{date}</b>.").format(date=card.valid_until.isoformat())
            if card.valid_until
            else ""
        )
        return "<br>".join(part for part in (valid, escape(card.notes)) if part)

    def initializePage(self) -> None:  # noqa: N802 - Qt's name
        try:
            self.summary.setText(self.summary_text())
        except CompassError as error:
            self.summary.setText(escape(error_text(error)))
        super().initializePage()


def observer_form(page: FlowPage, *, who: str, place_hint: str = "") -> tuple[QLineEdit, QLineEdit]:
    """The observer's (or adjuster's) name and the place, kept in the flow as typed."""
    flow = page.flow
    form = QFormLayout()
    observer = QLineEdit(flow.field("observer"))
    place = QLineEdit(flow.field("place"))
    if place_hint:
        place.setPlaceholderText(place_hint)
    form.addRow(who, observer)
    form.addRow(QCoreApplication.translate("FlowPage", "&Place:"), place)
    page.body.addLayout(form)
    observer.textEdited.connect(lambda text: (flow.set_field("observer", text), page.refresh()))
    place.textEdited.connect(lambda text: flow.set_field("place", text))
    return observer, place


class EntryListPage(FlowPage):
    """Observations typed one after another: Add (or Enter) records each at once; a wrong one is withdrawn."""

    def __init__(
        self,
        flow: SurveyFlow,
        page: str,
        title: str,
        subtitle: str,
        *,
        prefix: str,
        phase: str,
        editor: EntryEditor,
        add: Callable[[], object],
        check: Callable[[], EntryCheck],
        typed: Callable[[], bool],
        columns: Sequence[str],
        row: Callable[[LogObservation], Sequence[str]],
        count: Callable[[], str],
    ) -> None:
        super().__init__(flow, page, title, subtitle)
        self.prefix, self.phase = prefix, phase
        self._add, self._check, self._typed, self._row, self._count = add, check, typed, row, count
        self.editor = editor
        if editor.flow is None:
            editor.flow = flow  # the model's variation where this survey is
        editor.consume_enter = True
        editor.set_entry(flow.entry(prefix))
        editor.changed.connect(self._changed)
        editor.submitted.connect(self.add)
        self.add_button = QPushButton(self.tr("&Add this heading"))
        self.withdraw_button = QPushButton(self.tr("&Withdraw the selected reading"))
        for button in (self.add_button, self.withdraw_button):
            button.setAutoDefault(False)
        self.add_button.clicked.connect(self.add)
        self.withdraw_button.clicked.connect(self.withdraw)
        self.count = label("")
        self.list = ObservationList(columns)
        # the entry on the left, the readings so far on the right with the page's full height:
        # a small, wide screen shows a whole swing that way
        left = QVBoxLayout()
        left.addWidget(editor)
        buttons = QHBoxLayout()
        buttons.addWidget(self.add_button)
        buttons.addStretch(1)
        left.addLayout(buttons)
        left.addWidget(self.count)
        left.addWidget(self.problem)
        left.addStretch(1)
        right = QVBoxLayout()
        right.addWidget(self.list, 1)
        withdraw = QHBoxLayout()
        withdraw.addStretch(1)
        withdraw.addWidget(self.withdraw_button)
        right.addLayout(withdraw)
        columns_layout = QHBoxLayout()
        columns_layout.addLayout(left, 2)
        columns_layout.addLayout(right, 3)
        self.body.addLayout(columns_layout, 1)

    def initializePage(self) -> None:  # noqa: N802 - Qt's name
        # what the last observation carries (source, variation, gyro error), typed on another page
        self.editor.set_entry(self.flow.entry(self.prefix))
        super().initializePage()

    def _changed(self) -> None:
        self.flow.set_entry(self.prefix, self.editor.entry())
        self.refresh()

    def add(self) -> None:
        try:
            self._add()
        except InputError as error:
            self.problem.setText(error.translated_message())
            return
        except (CompassError, StoreError) as error:  # a full disk: the entry stays as typed
            self.problem.setText(self.tr("Not recorded: {reason}").format(reason=error_text(error)))
            return
        self.editor.set_entry(self.flow.entry(self.prefix))
        self.editor.first_field().setFocus()
        self.refresh()

    def withdraw(self) -> None:
        selected = self.list.selected_id()
        if selected is not None:
            try:
                self.flow.withdraw(selected)
            except StoreError as error:
                self.problem.setText(
                    self.tr("Not withdrawn: {reason}").format(reason=error_text(error))
                )
                return
            self.refresh()

    def refresh(self) -> None:
        self.editor.show_check(self._check(), show_problem=self._typed())
        self.list.show_rows(self.flow.observations(self.phase), self._row)
        self.count.setText(self._count())
        super().refresh()


class FlowWizard(QWizard):
    """A QWizard whose pages follow a flow; it remembers where the user is.

    Next and Back both go the flow's way: Next through the pages' ``nextId``,
    Back through :meth:`back` — the flow's ``back()`` — and not QWizard's
    history, which a resumed wizard does not have (it opens on the saved page).
    QWizard's own Back button is therefore replaced by :attr:`back_button`.
    """

    card_made = Signal(object)  # the new Card

    def __init__(
        self, flow: SurveyFlow, palettes: PaletteManager, title: str, parent: QWidget | None = None
    ) -> None:
        super().__init__(parent)
        self.flow = flow
        self.palettes = palettes
        self.setWindowTitle(title)
        self.setWizardStyle(QWizard.WizardStyle.ClassicStyle)
        self.setOption(QWizard.WizardOption.NoBackButtonOnStartPage, True)
        self.setOption(QWizard.WizardOption.HaveFinishButtonOnEarlyPages, False)
        self.resize(*self._opening_size())
        palettes.changed.connect(self._restyle)
        # F1: the manual at this page's section (whatever has the keyboard on the page)
        self.help_shortcut = QShortcut(QKeySequence(Qt.Key.Key_F1), self)
        self.help_shortcut.setContext(Qt.ShortcutContext.WindowShortcut)
        self.help_shortcut.activated.connect(self.show_help)
        self._shown_state = ""  # the flow's typed state when the page was shown (see typed_since)
        self.setOption(QWizard.WizardOption.HaveCustomButton1, True)
        self.setButtonText(
            QWizard.WizardButton.CustomButton1, self.buttonText(QWizard.WizardButton.BackButton)
        )
        self.setButtonLayout(
            [
                QWizard.WizardButton.Stretch,
                QWizard.WizardButton.CustomButton1,
                QWizard.WizardButton.NextButton,
                QWizard.WizardButton.FinishButton,
                QWizard.WizardButton.CancelButton,
            ]
        )
        back = self.back_button
        if isinstance(back, QPushButton):
            back.setAutoDefault(False)  # Enter never goes back
        self.back_button.clicked.connect(self.back)
        # every page shown moves the flow too, so that a resumed wizard opens where the user was
        self.currentIdChanged.connect(self._shown)

    @property
    def back_button(self) -> QAbstractButton:
        """Back, as the flow goes back (see the class)."""
        return self.button(QWizard.WizardButton.CustomButton1)

    def _opening_size(self) -> tuple[int, int]:
        """Wide and low, for a laptop on the bridge: never beyond SMALL_SCREEN nor the screen's free area."""
        width, height = 1180, 680
        screen = QGuiApplication.primaryScreen()
        if screen is not None:
            free = screen.availableGeometry()
            width, height = min(width, free.width()), min(height, free.height())
        return min(width, SMALL_SCREEN[0]), min(height, SMALL_SCREEN[1])

    def _typed_state(self) -> str:
        """What the flow keeps of what was typed, as one text (the page it is on left out)."""
        state = {k: v for k, v in self.flow.state.items() if k != "page"}
        return json.dumps(state, sort_keys=True, default=str)

    def typed_something(self) -> bool:
        """A field was changed since the page was shown, or an observation is in the log."""
        if self._typed_state() != self._shown_state:
            return True
        try:
            return bool(self.flow.log.observations(self.flow.survey.key, include_withdrawn=True))
        except StoreError:
            return True  # cannot tell: ask

    def keyPressEvent(self, event: QKeyEvent) -> None:  # noqa: N802 - Qt's name
        if event.key() == Qt.Key.Key_Escape and not event.modifiers():
            event.accept()
            self.close_asking()
            return
        super().keyPressEvent(event)

    def close_asking(self) -> bool:
        """Escape: close at once if nothing was typed, else ask first. True if the wizard closed."""
        if self.typed_something():
            box = message_box(
                self,
                QMessageBox.Icon.Question,
                self.tr("Close the wizard?"),
                self.tr("Close the wizard?"),
                self.tr(
                    "What you entered is kept: every field and every reading is already in the log, "
                    "and the survey can be resumed where you are (open the same procedure again and "
                    "choose Resume)."
                ),
            )
            close = box.addButton(self.tr("&Close the wizard"), QMessageBox.ButtonRole.AcceptRole)
            stay = box.addButton(self.tr("&Keep working"), QMessageBox.ButtonRole.RejectRole)
            box.setDefaultButton(stay)  # Enter pressed once too often keeps the officer here
            box.setEscapeButton(stay)
            box.exec()
            closing = box.clickedButton() is close
            box.deleteLater()
            if not closing:
                return False
        self.reject()
        return True

    def show_help(self) -> None:
        """F1: the manual, at the section of the page shown."""
        from compass_gui.ui.manual import help_section, show_manual  # loaded when first wanted

        index = self.currentId()
        page = self.flow.PAGES[index] if index >= 0 else self.flow.page
        show_manual(self, help_section(self.flow.KIND, page))

    def _shown(self, index: int) -> None:
        if index < 0:
            return
        page = self.flow.PAGES[index]
        self.flow.go_to(page)
        self._shown_state = self._typed_state()
        has_previous = self.flow.previous_page(page) is not None
        self.back_button.setVisible(has_previous)
        self.back_button.setEnabled(has_previous)

    def back(self) -> None:
        """Go to the flow's previous page (skipping what is not on the way now)."""
        if self.currentId() < 0:
            return
        current = self.flow.PAGES[self.currentId()]
        if self.flow.previous_page(current) is None:
            return
        self.flow.go_to(current)
        previous = self.flow.back()
        self.setStartId(self.flow.PAGES.index(previous))
        self.restart()  # the previous page, initialised afresh from the flow

    def showEvent(self, event: QShowEvent) -> None:  # noqa: N802 - Qt's name
        super().showEvent(event)
        self.activateWindow()  # the keyboard goes to the wizard

    def add_pages(self, pages: Sequence[FlowPage]) -> None:
        for index, page in enumerate(pages):
            assert page.page_name == self.flow.PAGES[index]
            self.setPage(index, page)
        self.setStartId(self.flow.PAGES.index(self.flow.page))
        self._restyle(self.palettes.colours)

    def _restyle(self, colours: object) -> None:
        c = self.palettes.colours
        self.setStyleSheet(
            f"QLabel#problem, QLabel#pageProblem {{ color: {c.warning}; font-weight: bold; }}"
            f"QLabel#warning {{ color: {c.warning}; }}"
            f"QLabel#formula {{ color: {c.dim_text}; font-family: monospace; }}"
            f"QLabel#result {{ font-size: 12pt; }}"
        )

    def accept(self) -> None:
        try:
            card = self.flow.finish()
        except (CompassError, StoreError) as error:
            page = self.currentPage()
            if isinstance(page, FlowPage):
                page.problem.setText(error_text(error))
            return
        self.card_made.emit(card)
        super().accept()
