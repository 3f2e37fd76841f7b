"""The compass error book printed: every check of a compass on landscape pages, as the bridge keeps it.

The columns are those of a ship's compass error book (deviation book):
when (UTC) and where, the course by this compass, what was observed — the
body or object and its bearing, or the gyro's or satellite compass's
heading — as true, magnetic and compass, the variation, the compass error
and the deviation found, with the card's deviation on that heading and the
difference, and who observed it. Automatic checks (from the heading feed)
are marked AUTO; excluded ones are struck through and marked EXCLUDED, never
left off: the book is printed whole. The rows run oldest first, as a book is
written; the header names the vessel, the compass, the card in force and,
if given, the book's verdict on it.

Eleven numeric columns do not fit a portrait A4 at 8 pt, so the pages are
landscape, whatever the paper.
"""

from __future__ import annotations

import datetime as dt
import math
import textwrap
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from matplotlib.figure import Figure

from compass_gui import __version__
from compass_gui.core.angles import format_deviation, format_heading
from compass_gui.core.coefficients import COEFFICIENT_NAMES
from compass_gui.core.i18n import QT_TRANSLATE_NOOP, format_text, translate
from compass_gui.core.i18n import number as format_number
from compass_gui.core.model import DeviationModel
from compass_gui.core.position import format_position
from compass_gui.core.records import Card, Compass, CompassCheck, Vessel
from compass_gui.report.card import vessel_text
from compass_gui.report.page import (
    MM_PER_INCH,
    PAPER_MM,
    Page,
    fit_size,
    print_style,
    text_width_mm,
)

if TYPE_CHECKING:
    from compass_gui.core.book import BookVerdict

__all__ = ["BOOK_PT", "EXCLUDED", "AUTOMATIC", "BookRow", "book_rows", "render_book"]

BOOK_PT = 8.0  # the smallest text on the pages: the table, the legend, the page numbers
# the marks, in English; printed with translate("BookReport", mark)
EXCLUDED = QT_TRANSLATE_NOOP("BookReport", "EXCLUDED")
AUTOMATIC = QT_TRANSLATE_NOOP("BookReport", "AUTO")
_MARGIN = 12.0
_LINE_MM = 3.6  # 8 pt on 3.6 mm: 1.27 line spacing
_ROW_PAD_MM = 1.4
# mean width of a DejaVu Sans character per point of size, in mm; digits and "°" are wider
# than the mean (0.64 em), so the numeric columns are sized for them
_CHAR_MM = 0.56 * 0.3528
_DIGIT_MM = 0.64 * 0.3528

_SOURCE_LABEL = {
    "transit": QT_TRANSLATE_NOOP("BookReport", "leading line"),
    "object": QT_TRANSLATE_NOOP("BookReport", "distant object"),
    "gyro": QT_TRANSLATE_NOOP("BookReport", "gyrocompass"),
    "gnss": QT_TRANSLATE_NOOP("BookReport", "GNSS heading"),
    "direct": QT_TRANSLATE_NOOP("BookReport", "deviation typed"),
    "celestial": QT_TRANSLATE_NOOP("BookReport", "celestial"),
}


@dataclass(frozen=True)
class _Column:
    title: str  # the header, marked for translation: one line, or two parted by a newline
    width: float  # mm
    align: str = "left"

    def lines(self) -> list[str]:
        """The header's lines in the installed language."""
        return translate("BookReport", self.title).split("\n")


# No., date/UTC, position, course, observed, true, magnetic, compass, variation, error,
# deviation, card, difference, observer, remarks: 273 mm, the width of a landscape A4
_COLUMNS = (
    _Column(QT_TRANSLATE_NOOP("BookReport", "No."), 10.0),
    _Column(QT_TRANSLATE_NOOP("BookReport", "Date\nUTC"), 19.0),
    _Column(QT_TRANSLATE_NOOP("BookReport", "Position"), 20.0),
    _Column(QT_TRANSLATE_NOOP("BookReport", "Course\ncompass"), 15.0, "right"),
    _Column(QT_TRANSLATE_NOOP("BookReport", "Observed\n(bearing of)"), 27.0),
    _Column(QT_TRANSLATE_NOOP("BookReport", "True"), 15.0, "right"),
    _Column(QT_TRANSLATE_NOOP("BookReport", "Magnetic"), 17.5, "right"),
    _Column(QT_TRANSLATE_NOOP("BookReport", "Compass"), 16.5, "right"),
    _Column(QT_TRANSLATE_NOOP("BookReport", "Varia-\ntion"), 13.5, "right"),
    _Column(QT_TRANSLATE_NOOP("BookReport", "Compass\nerror"), 17.0, "right"),
    _Column(QT_TRANSLATE_NOOP("BookReport", "Devia-\ntion"), 13.5, "right"),
    _Column(QT_TRANSLATE_NOOP("BookReport", "Card\ndev."), 13.5, "right"),
    _Column(QT_TRANSLATE_NOOP("BookReport", "Differ-\nence"), 14.0, "right"),
    _Column(QT_TRANSLATE_NOOP("BookReport", "Observer"), 22.0),
    _Column(QT_TRANSLATE_NOOP("BookReport", "Remarks"), 0.0),  # what the others leave
)


@dataclass(frozen=True)
class BookRow:
    """One check as the book prints it: each cell's lines, and its marks."""

    check: CompassCheck
    cells: tuple[tuple[str, ...], ...]  # one tuple of lines per column
    excluded: bool
    automatic: bool

    @property
    def lines(self) -> int:
        return max(len(cell) for cell in self.cells)


def _number(value: Any) -> float | None:
    if isinstance(value, bool) or not isinstance(value, int | float):
        return None
    number = float(value)
    return number if math.isfinite(number) else None


def _values(inputs: dict[str, Any]) -> dict[str, float]:
    """The numbers of a check's inputs: its own, and its reduction's (which win)."""
    values: dict[str, float] = {}
    reduction = inputs.get("reduction")
    for part in (inputs, reduction if isinstance(reduction, dict) else {}):
        for key, value in part.items():
            number = _number(value)
            if number is not None:
                values[str(key)] = number
    return values


def _body(inputs: dict[str, Any]) -> str:
    """The body observed ("Sun", "Sirius"), from what was typed, if it says."""
    typed = inputs.get("typed")
    texts = typed.get("texts", typed) if isinstance(typed, dict) else {}
    name = texts.get("body") if isinstance(texts, dict) else None
    if not isinstance(name, str) or not name.strip():
        name = inputs.get("body") if isinstance(inputs.get("body"), str) else ""
    name = str(name).strip()
    return name[:1].upper() + name[1:]


def _wrap180(value: float) -> float:
    return (value + 180.0) % 360.0 - 180.0


def _observed(
    check: CompassCheck, values: dict[str, float]
) -> tuple[list[str], float | None, float | None]:
    """What was observed (lines), its true and its compass direction (a bearing or the heading)."""
    source = check.source
    if source in ("celestial", "transit", "object"):
        true = values.get("azimuth", values.get("true_bearing"))
        compass = values.get("compass_bearing")
        if source == "celestial":
            lines = [_body(check.inputs) or translate("BookReport", "celestial body")]
            if "altitude" in values:
                lines.append(
                    format_text(
                        translate("BookReport", "alt. {altitude:.1f}°"), altitude=values["altitude"]
                    )
                )
        else:
            lines = [translate("BookReport", _SOURCE_LABEL[source])]
        return lines, true, compass
    if source == "gyro":
        gyro, error = values.get("gyro_heading"), values.get("gyro_error")
        if gyro is not None:
            lines = [
                format_text(
                    translate("BookReport", "gyro {heading}"), heading=format_heading(gyro, 1)
                )
            ]
            if error is not None:
                lines.append(
                    format_text(
                        translate("BookReport", "error {error}"), error=format_deviation(error, 1)
                    )
                )
            return lines, gyro + (error or 0.0), check.compass_deg
        return (
            [translate("BookReport", "gyro heading")],
            values.get("true_heading"),
            check.compass_deg,
        )
    if source == "gnss":
        return (
            [translate("BookReport", "GNSS heading")],
            values.get("true_heading"),
            check.compass_deg,
        )
    return [translate("BookReport", _SOURCE_LABEL["direct"])], None, None


def _split_position(check: CompassCheck) -> tuple[str, ...]:
    if check.position is None:
        return ("",)
    latitude, longitude = format_position(check.position).split(" ")
    return latitude, longitude


def _when(check: CompassCheck) -> tuple[str, str]:
    utc = check.observed.astimezone(dt.UTC)
    clock = utc.strftime("%H:%M:%S") if utc.second or utc.microsecond else utc.strftime("%H:%M")
    return utc.date().isoformat(), f"{clock}Z"


def _wrap(text: str, width_mm: float) -> list[str]:
    chars = max(6, int((width_mm - 1.6) / (_CHAR_MM * BOOK_PT)))
    return textwrap.wrap(text, chars, break_long_words=True) or [""]


def _fitted(lines: Sequence[str], width_mm: float) -> list[str]:
    """Each line as it is if it fits the column as measured, else wrapped (a longer translation)."""
    fitted: list[str] = []
    for line in lines:
        fits = text_width_mm(line, BOOK_PT) <= width_mm - 1.0
        fitted += [line] if fits else _wrap(line, width_mm)
    return fitted


def book_rows(
    checks: Sequence[CompassCheck], card: Card | None = None, remarks_mm: float = 60.0
) -> list[BookRow]:
    """The rows the book prints for ``checks``, oldest first (the texts a test holds against the check)."""
    model = DeviationModel(card.coefficients) if card is not None else None
    rows: list[BookRow] = []
    for check in sorted(checks, key=lambda c: (c.observed, c.id or 0)):
        values = _values(check.inputs)
        observed, true, compass = _observed(check, values)
        variation = values.get("variation")
        magnetic = (
            _wrap180(true - variation) % 360.0
            if true is not None and variation is not None
            else None
        )
        if true is not None and compass is not None:
            error: float | None = _wrap180(true - compass)
        elif variation is not None:  # compass error = variation + deviation
            error = variation + check.deviation_deg
        else:
            error = None
        card_deg = (
            float(model.deviation_by_compass(check.compass_deg)[0]) if model is not None else None
        )
        remarks = []
        excluded, automatic = translate("BookReport", EXCLUDED), translate("BookReport", AUTOMATIC)
        if check.excluded:
            remarks.append(excluded)
        if check.forces:
            if check.shore_force is not None:
                force = format_text(
                    translate("BookReport", "deflector {force:.1f} (ashore {shore:.1f})"),
                    force=check.force,
                    shore=check.shore_force,
                )
            else:
                force = format_text(
                    translate("BookReport", "deflector {force:.1f}"), force=check.force
                )
            remarks.append(force)
        if check.note:
            remarks.append(check.note)
        remark_lines = _wrap("; ".join(remarks), remarks_mm) if remarks else [""]
        if check.excluded:
            # the mark on a line of its own, where the eye finds it
            rest = "; ".join(remarks[1:])
            remark_lines = [excluded, *(_wrap(rest, remarks_mm) if rest else [])]
        cells = (
            (
                str(check.id) if check.id is not None else "",
                *((automatic,) if check.automatic else ()),
            ),
            _when(check),
            _split_position(check),
            (format_heading(check.compass_deg, 1),),
            tuple(_fitted(observed, _COLUMNS[4].width)),
            (format_heading(true, 1) if true is not None else "",),
            (format_heading(magnetic, 1) if magnetic is not None else "",),
            (format_heading(compass, 1) if compass is not None else "",),
            (format_deviation(variation, 1) if variation is not None else "",),
            (format_deviation(error, 1) if error is not None else "",),
            (format_deviation(check.deviation_deg, 1),),
            (format_deviation(card_deg, 1) if card_deg is not None else "",),
            (format_deviation(check.deviation_deg - card_deg, 1) if card_deg is not None else "",),
            tuple(_wrap(check.observer, _COLUMNS[13].width)) if check.observer else ("",),
            tuple(remark_lines),
        )
        rows.append(BookRow(check, cells, check.excluded, check.automatic))
    return rows


def _landscape(paper: str) -> Page:
    """A page of ``paper`` turned on its side (Page lays out portrait sheets)."""
    page = Page(paper)
    page.width, page.height = PAPER_MM[paper][1], PAPER_MM[paper][0]
    page.figure.set_size_inches(page.width / MM_PER_INCH, page.height / MM_PER_INCH)
    return page


_CARD_KIND = {
    "full": QT_TRANSLATE_NOOP("BookReport", "full"),
    "update": QT_TRANSLATE_NOOP("BookReport", "update"),
    "lambda": QT_TRANSLATE_NOOP("BookReport", "lambda"),
    "imported": QT_TRANSLATE_NOOP("BookReport", "imported"),
}


def _card_line(card: Card | None, card_number: int | None) -> str:
    if card is None:
        return translate(
            "BookReport",
            "Card in force: none — the checks are printed without the card's deviation.",
        )
    exact = card.coefficients.degrees()
    coefficients = "  ".join(f"{n} {format_deviation(exact[n], 2)}" for n in COEFFICIENT_NAMES)
    lam = f", λ {format_number(card.lam, '.3f')}" if card.lam is not None else ""
    kind = _CARD_KIND.get(card.kind)
    values = {
        "number": card_number,
        "date": card.issued.isoformat(),
        "kind": translate("BookReport", kind) if kind else card.kind,
    }
    if card_number:
        text = translate("BookReport", "Card in force: card {number} of {date} ({kind})")
    else:
        text = translate("BookReport", "Card in force: card of {date} ({kind})")
    line = format_text(text, **values)
    if card.valid_until:
        line += format_text(
            translate("BookReport", ", valid until {date}"), date=card.valid_until.isoformat()
        )
    return f"{line}:  {coefficients}{lam}"


def _verdict_lines(verdict: BookVerdict) -> list[tuple[str, str]]:
    """(text, weight) lines of the book's verdict on the card: its sentence, the numbers, the advice."""
    lines: list[tuple[str, str]] = [(verdict.message, "bold" if verdict.card_is_off else "normal")]
    e = verdict.estimate
    if e is not None:
        lines.append(
            (
                format_text(
                    translate(
                        "BookReport",
                        "From %n check(s): B {B} ± {std_B:.2f}°, C {C} ± {std_C:.2f}° "
                        "(correlation {corr:+.2f}); since the card ΔB {dB}, ΔC {dC}; "
                        "its table off by up to {change:.1f}° (tolerance {tolerance:g}°).",
                        None,
                        e.used,
                    ),
                    B=format_deviation(e.B_deg, 2),
                    std_B=e.std_B_deg,
                    C=format_deviation(e.C_deg, 2),
                    std_C=e.std_C_deg,
                    corr=e.corr_BC,
                    dB=format_deviation(e.delta_B_deg, 2),
                    dC=format_deviation(e.delta_C_deg, 2),
                    change=e.table_change_deg,
                    tolerance=e.tolerance_deg,
                ),
                "normal",
            )
        )
    if verdict.advice and verdict.advice not in verdict.message:
        lines.append((verdict.advice, "normal"))
    return lines


class _Sheets:
    """The book's pages: a header on each, the table's header repeated, rows placed down the page."""

    def __init__(self, paper: str, title: str, header: Sequence[tuple[str, str, float]]) -> None:
        self.paper = paper
        self.title = title
        self.header = header  # the first page's: (text, weight, size)
        self.pages: list[Page] = []
        self.y = 0.0
        self.widths: list[float] = []

    @property
    def page(self) -> Page:
        return self.pages[-1]

    @property
    def bottom(self) -> float:
        return self.page.height - _MARGIN - 9.0  # the legend and the page number below

    def new_page(self) -> None:
        page = _landscape(self.paper)
        self.pages.append(page)
        right = page.width - _MARGIN
        if not self.widths:
            fixed = sum(c.width for c in _COLUMNS)
            self.widths = [c.width or (right - _MARGIN - fixed) for c in _COLUMNS]
        if len(self.pages) == 1:
            page.text(
                _MARGIN,
                _MARGIN + 3.0,
                translate("BookReport", "COMPASS ERROR BOOK"),
                size=14,
                weight="bold",
            )
            page.line(_MARGIN, _MARGIN + 5.0, right, _MARGIN + 5.0, 1.2)
            y = _MARGIN + 10.0
            for text, weight, size in self.header:
                for line in _wrap_at(text, right - _MARGIN, size, weight):
                    page.text(_MARGIN, y, line, size=size, weight=weight)
                    y += size * 0.3528 * 1.45
            self.y = y + 1.0
        else:
            page.text(_MARGIN, _MARGIN + 1.0, self.title, size=BOOK_PT, color="0.3")
            page.line(_MARGIN, _MARGIN + 2.5, right, _MARGIN + 2.5, 0.4)
            self.y = _MARGIN + 5.0
        self._table_header()

    def _table_header(self) -> None:
        page, x = self.page, _MARGIN
        top = self.y + 3.2
        for column, width in zip(_COLUMNS, self.widths, strict=True):
            lines = column.lines()
            size = fit_size(lines, width - 1.0, BOOK_PT, "bold")  # a longer head shrinks to fit
            for index, line in enumerate(lines):
                page.text(
                    _anchor(x, width, column.align),
                    top + index * _LINE_MM,
                    line,
                    size=size,
                    weight="bold",
                    ha=column.align,
                )
            x += width
        self.y = top + _LINE_MM + 1.4
        page.line(_MARGIN, self.y, _MARGIN + sum(self.widths), self.y, 0.7)

    def row(self, row: BookRow) -> None:
        height = row.lines * _LINE_MM + _ROW_PAD_MM
        if self.y + height > self.bottom:
            self.new_page()
        page = self.page
        colour = "0.4" if row.excluded else "black"
        marks = (translate("BookReport", EXCLUDED), translate("BookReport", AUTOMATIC))
        x = _MARGIN
        first = self.y + _LINE_MM
        for index, (column, width, cell) in enumerate(
            zip(_COLUMNS, self.widths, row.cells, strict=True)
        ):
            for number, line in enumerate(cell):
                mark = line in marks and index in (0, len(_COLUMNS) - 1)
                page.text(
                    _anchor(x, width, column.align),
                    first + number * _LINE_MM,
                    line,
                    size=BOOK_PT,
                    weight="bold" if mark else "normal",
                    ha=column.align,
                    color="black" if mark else colour,
                )
            x += width
        if row.excluded:
            # struck through from the time to the observer, still legible under the line
            strike = first - 1.1
            page.line(
                _MARGIN + self.widths[0], strike, x - self.widths[-1], strike, 0.6, color="0.2"
            )
        self.y += height
        page.line(_MARGIN, self.y, _MARGIN + sum(self.widths), self.y, 0.2, color="0.55")

    def finish(self, legend: str) -> list[Figure]:
        total = len(self.pages)
        for number, page in enumerate(self.pages, start=1):
            foot = page.height - _MARGIN + 1.0
            for index, line in enumerate(
                _wrap_at(legend, page.width - 2 * _MARGIN - 30.0, BOOK_PT)
            ):
                page.text(_MARGIN, foot - 4.2 + index * 3.4, line, size=BOOK_PT, color="0.3")
            page.text(
                page.width - _MARGIN,
                foot,
                format_text(
                    translate("BookReport", "page {number} of {total}"), number=number, total=total
                ),
                size=BOOK_PT,
                ha="right",
                color="0.3",
            )
        return [page.figure for page in self.pages]


def _anchor(x: float, width: float, align: str) -> float:
    return {"left": x + 0.8, "right": x + width - 1.2, "center": x + width / 2}[align]


def _wrap_at(text: str, width_mm: float, size: float, weight: str = "normal") -> list[str]:
    factor = 1.1 if weight == "bold" else 1.0  # bold is wider
    chars = max(20, int(width_mm / (_CHAR_MM * factor * size)))
    return textwrap.wrap(text, chars, break_long_words=False) or [""]


def render_book(
    vessel: Vessel,
    compass: Compass,
    checks: Sequence[CompassCheck],
    card: Card | None = None,
    paper: str = "A4",
    *,
    verdict: BookVerdict | None = None,
    card_number: int | None = None,
    unreadable: int = 0,
) -> list[Figure]:
    """The compass error book's pages (landscape ``paper``): every check, oldest first.

    ``card`` is the card in force (its deviation is printed beside each
    check's); ``verdict`` the book's judgement of it, printed in the header;
    ``card_number`` its place among the compass's cards; ``unreadable`` how
    many checks the log holds that it could not read (said, so that no reader
    takes the book for whole when it is not).
    """
    if paper not in PAPER_MM:
        raise ValueError(f"paper must be one of {', '.join(PAPER_MM)}, not {paper!r}")
    with print_style():
        vessel_line = vessel_text(vessel.name, vessel.imo, vessel.call_sign)
        maker = " ".join(part for part in (compass.maker, compass.model) if part)
        label = compass.label
        compass_line = label + (f" ({maker})" if maker else "")
        times = sorted(c.observed for c in checks)
        span = (
            format_text(
                translate("BookReport", "%n check(s) of {first} to {last}", None, len(checks))
                + " "
                + translate(
                    "BookReport",
                    "({excluded} excluded, {automatic} automatic)",
                ),
                first=times[0].date().isoformat(),
                last=times[-1].date().isoformat(),
                excluded=sum(c.excluded for c in checks),
                automatic=sum(c.automatic for c in checks),
            )
            if times
            else translate("BookReport", "No checks recorded.")
        )
        header: list[tuple[str, str, float]] = [
            (
                format_text(translate("BookReport", "Vessel: {vessel}"), vessel=vessel_line),
                "bold",
                10.0,
            ),
            (
                format_text(
                    translate("BookReport", "Compass: {compass}.   {span}"),
                    compass=compass_line,
                    span=span,
                ),
                "normal",
                9.0,
            ),
            (_card_line(card, card_number), "normal", 9.0),
        ]
        if unreadable:
            header.append(
                (
                    translate(
                        "BookReport",
                        "%n check(s) in the compass log cannot be read and are not printed here "
                        "(kept in the log untouched).",
                        None,
                        unreadable,
                    ),
                    "bold",
                    9.0,
                )
            )
        if verdict is not None:
            header += [
                (
                    format_text(translate("BookReport", "Verdict: {verdict}"), verdict=text)
                    if i == 0
                    else text,
                    weight,
                    9.0,
                )
                for i, (text, weight) in enumerate(_verdict_lines(verdict))
            ]
        title = format_text(
            translate("BookReport", "Compass error book — {vessel} — {compass}"),
            vessel=vessel.name,
            compass=label,
        )
        sheets = _Sheets(paper, title, header)
        sheets.new_page()
        for row in book_rows(checks, card, sheets.widths[-1]):
            sheets.row(row)
        if not checks:
            sheets.page.text(
                _MARGIN,
                sheets.y + 6.0,
                translate("BookReport", "No checks of the compass error recorded yet."),
                size=9,
            )
        legend = format_text(
            translate(
                "BookReport",
                "Compass error = true − compass; deviation = magnetic − compass (E +, W −); "
                "variation E +. True, magnetic and compass: the bearing observed (body, leading "
                "line, object) or the heading (gyro, GNSS). Card dev.: the card in force at the "
                "compass course; difference = deviation − card. {auto}: recorded from the heading "
                "feed. {excluded} (struck through): kept in the book, left out of the estimate. "
                "compass_gui {version}.",
            ),
            auto=translate("BookReport", AUTOMATIC),
            excluded=translate("BookReport", EXCLUDED),
            version=__version__,
        )
        return sheets.finish(legend)
