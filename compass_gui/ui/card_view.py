"""The card view: one deviation card as the compass adjuster issued it.

Coefficients (exact, in degrees, and the harmonics an old card would print),
λ and M, N, U, V, the corrector positions, how and when the card was made and
until when it is valid, the deviation table both ways, and the curve.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, cast

from PySide6.QtCore import QCoreApplication, QEvent, QSize, Qt, Signal
from PySide6.QtWidgets import (
    QAbstractItemView,
    QComboBox,
    QFormLayout,
    QFrame,
    QGridLayout,
    QGroupBox,
    QHBoxLayout,
    QHeaderView,
    QLabel,
    QPushButton,
    QScrollArea,
    QSizePolicy,
    QTableWidget,
    QTableWidgetItem,
    QVBoxLayout,
    QWidget,
)

from compass_gui.core.coefficients import COEFFICIENT_NAMES, ShieldingConstants
from compass_gui.core.i18n import format_text, number
from compass_gui.core.model import DeviationTable, table_headings
from compass_gui.core.records import IssuedCard, MagnetSet
from compass_gui.survey.workspace import DisplayOptions, UnfinishedRow
from compass_gui.ui.lazy_plot import LazyPlot
from compass_gui.ui.palettes import Colours, PaletteManager

if TYPE_CHECKING:
    from compass_gui.core.book import BookVerdict
    from compass_gui.core.records import CompassCheck
    from compass_gui.ui.plots import DeviationPlot

__all__ = ["CardView", "DeviationTableWidget", "compact_rows"]


def compact_rows(table: QTableWidget) -> None:
    """Rows one line of text high (the style's default is twice that): more of the table in sight."""
    rows = table.fontMetrics().height() + 6
    table.verticalHeader().setMinimumSectionSize(rows)
    table.verticalHeader().setDefaultSectionSize(rows)
    table.verticalHeader().setSectionResizeMode(QHeaderView.ResizeMode.Fixed)


def header_width(table: QTableWidget) -> int:
    """The width that shows every column heading whole (with the vertical scroll bar)."""
    header = table.horizontalHeader()
    columns = sum(header.sectionSizeFromContents(i).width() for i in range(table.columnCount()))
    vertical = table.verticalHeader()
    side = vertical.sizeHint().width() if vertical.isVisible() else 0
    scroll_bar = table.verticalScrollBar().sizeHint().width()
    return columns + side + scroll_bar + 2 * table.frameWidth()


class _WholeTable(QTableWidget):
    """A small table that is always shown whole: exactly as high as its rows, never scrolled."""

    def __init__(
        self, rows: int, columns: int, *, sample: str = "", parent: QWidget | None = None
    ) -> None:
        super().__init__(rows, columns, parent)
        self._sample = sample  # the widest value a cell shows
        self.setVerticalScrollBarPolicy(Qt.ScrollBarPolicy.ScrollBarAlwaysOff)
        self.setHorizontalScrollBarPolicy(Qt.ScrollBarPolicy.ScrollBarAlwaysOff)
        self.setSizePolicy(QSizePolicy.Policy.Expanding, QSizePolicy.Policy.Fixed)
        compact_rows(self)

    def _whole(self) -> QSize:
        header = self.horizontalHeader()
        cell = self.fontMetrics().horizontalAdvance(self._sample) + 12
        columns = sum(
            max(cell, header.sectionSizeFromContents(i).width()) for i in range(self.columnCount())
        )
        width = columns + self.verticalHeader().sizeHint().width() + 2 * self.frameWidth()
        height = header.sizeHint().height() + self.verticalHeader().length() + 2 * self.frameWidth()
        return QSize(width, height)

    def sizeHint(self) -> QSize:  # noqa: N802 - Qt's name
        return self._whole()

    def minimumSizeHint(self) -> QSize:  # noqa: N802 - Qt's name
        return self._whole()

    def changeEvent(self, event: QEvent) -> None:  # noqa: N802 - Qt's name
        super().changeEvent(event)
        if event.type() in (QEvent.Type.FontChange, QEvent.Type.StyleChange):
            compact_rows(self)
            self.updateGeometry()


def _deviation_plot(palettes: PaletteManager) -> QWidget:
    from compass_gui.ui.plots import DeviationPlot  # pyqtgraph: after the first paint

    return DeviationPlot(palettes)


class DeviationTableWidget(QTableWidget):
    """A deviation table: entering heading, deviation, resulting heading."""

    def __init__(self, first: str, second: str, parent: QWidget | None = None) -> None:
        super().__init__(0, 3, parent)
        # two lines each: the headings stay whole in a narrow column, the unit under the name
        self.setHorizontalHeaderLabels(
            [f"{first}\n(°)", self.tr("Deviation\n(°, east +)"), f"{second}\n(°)"]
        )
        self.verticalHeader().setVisible(False)
        self.setEditTriggers(QAbstractItemView.EditTrigger.NoEditTriggers)
        self.setSelectionBehavior(QAbstractItemView.SelectionBehavior.SelectRows)
        self.setAlternatingRowColors(True)
        self.horizontalHeader().setSectionResizeMode(QHeaderView.ResizeMode.Stretch)
        compact_rows(self)
        self.setMinimumWidth(header_width(self))
        self.setMinimumHeight(self.horizontalHeader().sizeHint().height() + 4 * 22)

    def changeEvent(self, event: QEvent) -> None:  # noqa: N802 - Qt's name
        super().changeEvent(event)
        if event.type() in (QEvent.Type.FontChange, QEvent.Type.StyleChange):
            compact_rows(self)
            self.setMinimumWidth(header_width(self))

    def show_table(self, table: DeviationTable, options: DisplayOptions) -> None:
        self.setRowCount(len(table))
        for row in range(len(table)):
            cells = (
                options.heading(
                    float(table.heading_deg[row]),
                    0 if float(table.heading_deg[row]).is_integer() else 1,
                ),
                options.deviation(float(table.deviation_deg[row])),
                options.heading(float(table.result_deg[row])),
            )
            for column, text in enumerate(cells):
                item = QTableWidgetItem(text)
                item.setTextAlignment(Qt.AlignmentFlag.AlignCenter)
                if column == 0 and float(table.heading_deg[row]) % 45 == 0:
                    font = item.font()
                    font.setBold(True)
                    item.setFont(font)
                self.setItem(row, column, item)

    def column_texts(self, column: int) -> list[str]:
        items = (self.item(row, column) for row in range(self.rowCount()))
        return [item.text() if item is not None else "" for item in items]


def unfinished_kind(kind: str) -> str:
    """What a survey of this kind is called on screen ("single-heading update"…)."""
    names = {
        "full": QCoreApplication.translate("CardView", "full compensation"),
        "update": QCoreApplication.translate("CardView", "single-heading update"),
        "lambda": QCoreApplication.translate("CardView", "λ from the deflector"),
    }
    return names.get(kind, kind)


class CardView(QWidget):
    """Shows a :class:`IssuedCard`; emits :attr:`step_changed` when the user picks a table step."""

    step_changed = Signal(int)
    resume_requested = Signal(object)  # the UnfinishedRow whose Resume button was pressed

    def __init__(self, palettes: PaletteManager, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self._palettes = palettes
        self._context: IssuedCard | None = None
        self._options = DisplayOptions()

        self.title = QLabel()
        self.title.setObjectName("cardTitle")
        self.title.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        self.subtitle = QLabel()
        self.subtitle.setWordWrap(True)
        self.validity = QLabel()
        self.validity.setObjectName("validity")
        self.validity.setWordWrap(True)
        # the compass error book's verdict on the card in force (hidden for an older card)
        self.book_verdict = QLabel()
        self.book_verdict.setObjectName("bookVerdict")
        self.book_verdict.setWordWrap(True)
        self.book_verdict.hide()
        self.empty = QLabel(
            self.tr("No card yet for this compass. Start a full compensation, or import a card.")
        )
        self.empty.setAlignment(Qt.AlignmentFlag.AlignCenter)
        self.empty.setWordWrap(True)
        # names, places and notes come from people and files: shown as typed, never as markup
        for plain in (self.title, self.subtitle, self.validity, self.book_verdict, self.empty):
            plain.setTextFormat(Qt.TextFormat.PlainText)

        # the coefficients across, as a card prints them: two rows instead of five
        self.coefficients = _WholeTable(2, len(COEFFICIENT_NAMES), sample="+10.00°")
        self.coefficients.setHorizontalHeaderLabels(list(COEFFICIENT_NAMES))
        self.coefficients.setVerticalHeaderLabels([self.tr("Exact (°)"), self.tr("Harmonics (°)")])
        self.coefficients.setEditTriggers(QAbstractItemView.EditTrigger.NoEditTriggers)
        self.coefficients.horizontalHeader().setSectionResizeMode(QHeaderView.ResizeMode.Stretch)
        self.coefficients.setToolTip(
            self.tr(
                "Exact coefficients of the deviation model, in degrees, and the harmonics of the curve that old cards print"
            )
        )
        self.lam = QLabel()
        self.lam.setWordWrap(True)
        self.constants = QLabel()
        self.constants.setWordWrap(True)
        self.constants.setToolTip(
            self.tr("Constants M, N, U, V of the simplified single-heading formula")
        )
        coefficient_box = QGroupBox(self.tr("Coefficients"))
        box = QVBoxLayout(coefficient_box)
        box.addWidget(self.coefficients)
        form = QFormLayout()
        form.addRow(self.tr("Shielding factor λ:"), self.lam)
        form.addRow(self.tr("Simplified formula:"), self.constants)
        box.addLayout(form)

        corrector_box = QGroupBox(self.tr("Correctors"))
        self.corrector_form = QFormLayout(corrector_box)
        self.corrector_labels: dict[str, QLabel] = {}
        for key, label in (
            ("b", self.tr("Fore-and-aft magnets (B):")),
            ("c", self.tr("Athwartship magnets (C):")),
            ("spheres", self.tr("Spheres (D):")),
            ("flinders", self.tr("Flinders bar:")),
            ("heeling", self.tr("Heeling magnet:")),
        ):
            value = QLabel()
            value.setWordWrap(True)
            value.setTextFormat(Qt.TextFormat.PlainText)
            self.corrector_labels[key] = value
            self.corrector_form.addRow(label, value)

        self.update_box = QGroupBox(self.tr("Single-heading update"))
        self.update_text = QLabel()  # what was observed and found
        self.update_verdict = QLabel()  # what it means for the card
        update_layout = QVBoxLayout(self.update_box)
        for text in (self.update_text, self.update_verdict):
            text.setWordWrap(True)
            text.setTextFormat(Qt.TextFormat.PlainText)
            update_layout.addWidget(text)

        left = QWidget()
        left_layout = QVBoxLayout(left)
        left_layout.setContentsMargins(0, 0, 0, 0)
        for widget in (coefficient_box, self.update_box, corrector_box):
            for group_form in widget.findChildren(QFormLayout):
                group_form.setRowWrapPolicy(QFormLayout.RowWrapPolicy.WrapLongRows)
            left_layout.addWidget(widget)
        left_layout.addStretch(1)
        # a column of text beside the tables; on a screen too low for all of it, it scrolls
        # (by itself: the tables and the curve keep their place and the text never overlaps)
        self.side = QScrollArea()
        self.side.setWidget(left)
        self.side.setWidgetResizable(True)
        self.side.setFrameShape(QFrame.Shape.NoFrame)
        self.side.setHorizontalScrollBarPolicy(Qt.ScrollBarPolicy.ScrollBarAlwaysOff)
        self.side.setMinimumWidth(
            max(330, self.coefficients.minimumSizeHint().width() + 24)
            + self.side.verticalScrollBar().sizeHint().width()
        )
        self.side.setMaximumWidth(540)  # wider, the lines of text get too long to read

        self.plot_slot = LazyPlot(lambda: _deviation_plot(palettes), palettes, minimum_height=150)
        self.by_compass = DeviationTableWidget(self.tr("Compass"), self.tr("Magnetic"))
        self.by_magnetic = DeviationTableWidget(self.tr("Magnetic"), self.tr("Compass"))
        self.step = QComboBox()
        self.step.addItem(self.tr("every 10° with 045, 135, …"), 10)
        self.step.addItem(self.tr("every 15°"), 15)
        self.step.currentIndexChanged.connect(self._step_picked)
        tables = QWidget()
        grid = QGridLayout(tables)
        grid.setContentsMargins(0, 0, 0, 0)
        grid.setVerticalSpacing(2)
        captions = (
            self.tr("<b>By compass heading</b> — residual deviation"),
            self.tr("<b>By magnetic heading</b> — for the course to steer"),
        )
        for column, caption in enumerate(captions):
            caption_label = QLabel(caption)
            caption_label.setWordWrap(True)
            grid.addWidget(caption_label, 0, column)
        grid.addWidget(self.by_compass, 1, 0)
        grid.addWidget(self.by_magnetic, 1, 1)
        grid.setRowStretch(1, 1)
        step_row = QHBoxLayout()
        step_label = QLabel(self.tr("&Table step:"))
        step_label.setBuddy(self.step)
        step_row.addWidget(step_label)
        step_row.addWidget(self.step)
        step_row.addStretch(1)
        grid.addLayout(step_row, 2, 0, 1, 2)

        right = QWidget()
        right_layout = QVBoxLayout(right)
        right_layout.setContentsMargins(0, 0, 0, 0)
        # the tables take the height: they are what is read on the bridge
        right_layout.addWidget(self.plot_slot, 2)
        right_layout.addWidget(tables, 3)

        body = QWidget()
        body_layout = QHBoxLayout(body)
        body_layout.setContentsMargins(0, 0, 0, 0)
        body_layout.addWidget(self.side, 1)
        body_layout.addWidget(right, 1)
        self.body = body

        # surveys left unfinished on the compass in view, each with its Resume button
        self.unfinished = QWidget()
        self.unfinished_layout = QVBoxLayout(self.unfinished)
        self.unfinished_layout.setContentsMargins(0, 0, 0, 0)
        self.unfinished_layout.setSpacing(2)
        self.unfinished_rows: list[tuple[QLabel, QPushButton]] = []
        self.unfinished.hide()

        header = QFrame()
        header_layout = QVBoxLayout(header)
        header_layout.setContentsMargins(0, 0, 0, 4)
        header_layout.setSpacing(2)
        header_layout.addWidget(self.title)
        header_layout.addWidget(self.subtitle)
        header_layout.addWidget(self.validity)
        header_layout.addWidget(self.book_verdict)
        header_layout.addWidget(self.unfinished)

        layout = QVBoxLayout(self)
        layout.setContentsMargins(6, 6, 6, 6)
        layout.addWidget(header)
        layout.addWidget(body, 1)
        layout.addWidget(self.empty, 1)
        palettes.changed.connect(self._restyle)
        self._restyle(palettes.colours)
        self.show_context(None, self._options)

    def plot_widget(self) -> DeviationPlot:
        """The curve, built now if the window has not been painted yet (it is built after that)."""
        return cast("DeviationPlot", self.plot_slot.widget())

    @property
    def plot(self) -> DeviationPlot:
        """The curve (built now if it was not yet): :meth:`plot_widget`."""
        return self.plot_widget()

    # --- showing a card ------------------------------------------------------------------

    def show_context(
        self, context: IssuedCard | None, options: DisplayOptions, *, heading: str = ""
    ) -> None:
        self._context = context
        self._options = options
        index = self.step.findData(options.table_step_deg)
        self.step.blockSignals(True)
        self.step.setCurrentIndex(max(index, 0))
        self.step.blockSignals(False)
        self.body.setVisible(context is not None)
        self.empty.setVisible(context is None)
        # the card's own limit, recorded when it was issued (the setting only for one without)
        limit = (
            context.residual_tolerance_deg
            if context is not None and context.residual_tolerance_deg is not None
            else options.residual_tolerance_deg
        )
        self.plot_slot.call("show_card", context, limit)
        if context is None:
            self.title.setText(heading)
            self.subtitle.setText("")
            self.validity.setText("")
            return
        card = context.card
        self.title.setText(f"{context.vessel.name} — {context.compass.label}")
        self.subtitle.setText(self._how_made(context))
        self._show_validity(context, options)
        model = context.model
        exact = card.coefficients.degrees()
        harmonics = model.harmonics().as_dict()
        for column, name in enumerate(COEFFICIENT_NAMES):
            for row, value in enumerate((exact[name], harmonics[name])):
                item = QTableWidgetItem(options.deviation(value, 2))
                item.setTextAlignment(Qt.AlignmentFlag.AlignCenter)
                self.coefficients.setItem(row, column, item)
        self.lam.setText(
            number(card.lam, ".4f")
            if card.lam is not None
            else self.tr("not determined (needed for single-heading updates)")
        )
        k = ShieldingConstants.from_coefficients(card.coefficients).as_dict()
        self.constants.setText(
            format_text(
                self.tr("M {m:+.2f}°, N {n:.4f}, U {u:+.2f}°, V {v:.4f}"),
                m=k["M"],
                n=k["N"],
                u=k["U"],
                v=k["V"],
            )
        )  # the constants' own letters: the manual says what they are
        self._show_correctors(context)
        self._show_update(context, options)
        headings = table_headings(options.table_step_deg, intercardinals=True)
        self.by_compass.show_table(model.table_by_compass(headings), options)
        self.by_magnetic.show_table(model.table_by_magnetic(headings), options)

    def show_book(self, verdict: BookVerdict | None, checks: Sequence[CompassCheck]) -> None:
        """The book's verdict on the card in force, and its checks as points on the curve."""
        text = ""
        if verdict is not None and self._context is not None:
            text = self.tr("Compass error book: {message}").format(message=verdict.message)
            if verdict.card_is_off:
                text = "⚠ " + text
        self.book_verdict.setText(text)
        self.book_verdict.setVisible(bool(text))
        self.book_verdict.setProperty("warn", verdict is not None and verdict.card_is_off)
        self.plot_slot.call("show_checks", tuple(checks) if self._context is not None else ())
        self._restyle(self._palettes.colours)

    def show_unfinished(self, surveys: tuple[UnfinishedRow, ...]) -> None:
        """A line with a Resume button for each survey left unfinished on the compass in view."""
        for label, button in self.unfinished_rows:
            label.deleteLater()
            button.deleteLater()
        self.unfinished_rows = []
        while (item := self.unfinished_layout.takeAt(0)) is not None:
            if (row_layout := item.layout()) is not None:
                row_layout.deleteLater()
        for survey in surveys:
            row = QHBoxLayout()
            label = QLabel(
                self.tr("Unfinished: {what} of {started}, not yet a card.").format(
                    what=unfinished_kind(survey.kind),
                    started=survey.started.strftime("%Y-%m-%d %H:%M"),
                )
            )
            label.setObjectName("unfinished")
            label.setTextFormat(Qt.TextFormat.PlainText)
            label.setWordWrap(True)
            button = QPushButton(
                self.tr("&Resume") if not self.unfinished_rows else self.tr("Resume")
            )
            button.setToolTip(self.tr("Go on with this survey where it was left"))
            button.clicked.connect(lambda _=False, s=survey: self.resume_requested.emit(s))
            row.addWidget(label, 1)
            row.addWidget(button)
            self.unfinished_layout.addLayout(row)
            self.unfinished_rows.append((label, button))
        self.unfinished.setVisible(bool(surveys))
        self._restyle(self._palettes.colours)

    def _how_made(self, context: IssuedCard) -> str:
        card = context.card
        kind = {
            "full": self.tr("Full compensation"),
            "update": self.tr("Single-heading update"),
            "lambda": self.tr("λ determined with the deflector"),
            "imported": self.tr("Imported card"),
        }[card.kind]
        parts = [format_text(self.tr("Card {number}: {kind}"), number=context.number, kind=kind)]
        if card.kind == "update" and context.previous is not None:
            parts.append(
                format_text(
                    self.tr("of card {number} of {date}"),
                    number=context.previous[0],
                    date=context.previous[1],
                )
            )
        parts.append(self.tr("issued {date}").format(date=card.issued.isoformat()))
        if card.observer:
            parts.append(self.tr("by {name}").format(name=card.observer))
        if card.place:
            parts.append(self.tr("at {place}").format(place=card.place))
        if context.vessel.demo:
            parts.append(self.tr("(demonstration data)"))
        return " · ".join(parts)

    def _show_validity(self, context: IssuedCard, options: DisplayOptions) -> None:
        card = context.card
        texts = []
        warn = False
        if not context.is_current:
            texts.append(self.tr("Superseded by a newer card; kept for the record."))
        else:
            if card.valid_until is not None:
                left = (card.valid_until - options.today).days
                if left < 0:
                    texts.append(
                        self.tr("Valid until {date}: expired %n day(s) ago.", "", -left).format(
                            date=card.valid_until.isoformat()
                        )
                    )
                    warn = True
                else:
                    texts.append(
                        self.tr("Valid until {date} (%n day(s) left).", "", left).format(
                            date=card.valid_until.isoformat()
                        )
                    )
            age = card.age_days(options.today)
            if age > options.card_age_limit_days:
                texts.append(
                    self.tr("The card is %n day(s) old (limit {limit}).", "", age).format(
                        limit=options.card_age_limit_days
                    )
                )
                warn = True
            if card.update is not None and not card.update.extends_validity:
                texts.append(
                    self.tr("The update did not extend the validity: see below.")
                    if card.update.verdict != "not_adjusted"
                    else self.tr(
                        "The compass needs adjusting: the update found the card off by up to {off} (tolerance {tol}); the validity is not extended."
                    ).format(
                        off=options.deviation(card.update.off_by_deg).lstrip("+"),
                        tol=number(card.update.tolerance, "g") + "°",
                    )
                )
                warn = True
        if card.lam is None:
            texts.append(
                self.tr(
                    "No λ on this card: a single-heading update needs it. Determine it with the deflector (Compass → λ from the deflector)."
                )
            )
        if card.notes and card.kind != "update":
            texts.append(card.notes)
        self.validity.setText(" ".join(texts))
        self.validity.setProperty("warn", warn)
        self._restyle(self._palettes.colours)

    def _show_correctors(self, context: IssuedCard) -> None:
        correctors = context.card.correctors

        def magnets(magnet_set: MagnetSet) -> str:
            if magnet_set.count == 0 and not magnet_set.position:
                return self.tr("none recorded")
            return magnet_set.describe()

        values = {
            "b": magnets(correctors.b_magnets),
            "c": magnets(correctors.c_magnets),
            "spheres": correctors.spheres or self.tr("none recorded"),
            "flinders": correctors.flinders_bar or self.tr("none recorded"),
            "heeling": correctors.heeling_magnet or self.tr("none recorded"),
        }
        for key, text in values.items():
            self.corrector_labels[key].setText(text)

    def _show_update(self, context: IssuedCard, options: DisplayOptions) -> None:
        update = context.card.update
        self.update_box.setVisible(update is not None)
        if update is None:
            return
        off = options.deviation(update.off_by_deg).lstrip("+")
        tolerance = number(update.tolerance, "g") + "°"
        verdicts = {
            "within": self.tr(
                "Within tolerance: the card was off by at most {off} (tolerance {tol}); no adjustment. The card's validity is extended."
            ),
            "restored": self.tr(
                "B and C were restored with the corrector magnets and a check observation confirms the card; its validity is extended."
            ),
            "unchecked": self.tr(
                "B and C were restored with the corrector magnets, but no check observation confirms it: the validity is NOT extended. Confirm with a check observation on another heading."
            ),
            "not_adjusted": self.tr(
                "⚠ The compass needs adjusting: the card in force was off by up to {off} (tolerance {tol}). The correctors were not moved; this table has B and C as found. The validity is NOT extended."
            ),
            "check_failed": self.tr(
                "⚠ The check observation does not confirm the card: swing the ship. The validity is NOT extended."
            ),
        }
        lines = [
            format_text(
                self.tr(
                    "On compass heading {heading}: deviation {deviation}; deflector reading {force:.1f} aboard, {shore:.1f} ashore."
                ),
                heading=options.heading(update.compass_deg, 0),
                deviation=options.deviation(update.deviation_deg),
                force=update.force,
                shore=update.shore_force,
            ),
            self.tr(
                "B and C as found: B {b}, C {c}; change needed to restore the card: ΔB {db}, ΔC {dc}."
            ).format(
                b=options.deviation(update.found_B_deg, 2),
                c=options.deviation(update.found_C_deg, 2),
                db=options.deviation(update.delta_B_deg, 2),
                dc=options.deviation(update.delta_C_deg, 2),
            ),
        ]
        self.update_text.setText("\n".join(lines))
        self.update_verdict.setText(verdicts[update.verdict].format(off=off, tol=tolerance))
        self.update_verdict.setProperty("warn", not update.extends_validity)
        self._restyle(self._palettes.colours)

    def _step_picked(self) -> None:
        self.step_changed.emit(int(self.step.currentData()))

    def _restyle(self, colours: Colours) -> None:
        update_warn = bool(self.update_verdict.property("warn"))
        self.update_verdict.setStyleSheet(
            f"color: {colours.warning}; font-weight: bold;" if update_warn else ""
        )
        warn = bool(self.validity.property("warn"))
        self.validity.setStyleSheet(
            f"color: {colours.warning if warn else colours.dim_text};"
            + (" font-weight: bold;" if warn else "")
        )
        book_warn = bool(self.book_verdict.property("warn"))
        self.book_verdict.setStyleSheet(
            f"color: {colours.warning}; font-weight: bold;"
            if book_warn
            else f"color: {colours.text};"
        )
        self.title.setStyleSheet(f"font-size: 15pt; font-weight: bold; color: {colours.text};")
        self.subtitle.setStyleSheet(f"color: {colours.text};")
        self.empty.setStyleSheet(f"color: {colours.dim_text}; font-size: 12pt;")
        for label, _ in self.unfinished_rows:
            label.setStyleSheet(f"color: {colours.warning};")
