"""The deviation card posted by the compass: one page, black on white, legible when photocopied.

:func:`card_print` turns a card into exactly the texts to be printed (the
tables computed by the core, formatted to the printed precision), so a test
can hold the printed table against the core's; :func:`render_card` lays
them out on a page with the deviation curve.
"""

from __future__ import annotations

import textwrap
from dataclasses import dataclass

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from compass_gui import __version__
from compass_gui.core.angles import format_deviation, format_heading
from compass_gui.core.coefficients import COEFFICIENT_NAMES, ShieldingConstants
from compass_gui.core.i18n import QT_TRANSLATE_NOOP, format_text, translate
from compass_gui.core.i18n import number as format_number
from compass_gui.core.model import table_headings
from compass_gui.core.records import CardConditions, IssuedCard, MagnetSet
from compass_gui.core.settings import RESIDUAL_TOLERANCE_DEG
from compass_gui.report.page import (
    Page,
    decimal_ticks,
    fit_size,
    print_style,
    text_width_mm,
    wrap_mm,
)
from compass_gui.report.writer import signature_texts

__all__ = [
    "BLANK",
    "NOT_ADJUSTED",
    "PROVISIONAL",
    "CardPrint",
    "Standing",
    "card_print",
    "card_standing",
    "condition_lines",
    "render_card",
    "signature_lines",
]

# Every printed text is translated as the page is drawn ("CardReport"); the tables below are
# marked for lupdate and translated where they are printed.
_KIND = {
    "full": QT_TRANSLATE_NOOP("CardReport", "Full compensation"),
    "update": QT_TRANSLATE_NOOP("CardReport", "Single-heading update"),
    "lambda": QT_TRANSLATE_NOOP("CardReport", "λ determined with the deflector"),
    "imported": QT_TRANSLATE_NOOP("CardReport", "Card issued"),
}
_SOURCE = {
    "transit": QT_TRANSLATE_NOOP("CardReport", "leading line"),
    "object": QT_TRANSLATE_NOOP("CardReport", "distant object"),
    "gyro": QT_TRANSLATE_NOOP("CardReport", "gyrocompass"),
    "gnss": QT_TRANSLATE_NOOP("CardReport", "GNSS heading"),
    "direct": QT_TRANSLATE_NOOP("CardReport", "direct"),
    "celestial": QT_TRANSLATE_NOOP("CardReport", "celestial bearing"),
}
BLANK = "_" * 18  # an empty field: a line to fill in by hand, never "None" or "—"
SHORT_BLANK = "_" * 5

# the marks of a card not known to be within tolerance (kept in English: what a Standing says;
# printed with translate("CardReport", mark))
NOT_ADJUSTED = QT_TRANSLATE_NOOP("CardReport", "NOT ADJUSTED")
PROVISIONAL = QT_TRANSLATE_NOOP("CardReport", "PROVISIONAL")


@dataclass(frozen=True)
class Standing:
    """Whether the card may be trusted as it is: its largest residual deviation and its mark.

    ``mark`` is "" for a card within tolerance, :data:`NOT_ADJUSTED` for an
    update that found the compass beyond tolerance and moved nothing, and
    :data:`PROVISIONAL` for a card not established within tolerance (B and C
    restored but not confirmed, a check that contradicts it, or a largest
    residual deviation beyond the limit); in English, as a key: the page
    prints :attr:`mark_text`. ``reason`` and :attr:`statement` are in the
    language installed when the standing was made / read.
    """

    largest_deg: float  # the largest |δ| of the card's model, degrees
    heading_deg: float  # the compass heading where it occurs
    limit_deg: float  # the residual tolerance it is judged against
    mark: str
    reason: str
    # the limit is the card's own, recorded when it was issued; False: the card recorded none
    # (issued before the log kept it, or from a file without it) and the limit in use now stands in
    limit_recorded: bool = True

    @property
    def beyond_limit(self) -> bool:
        return self.largest_deg > self.limit_deg

    @property
    def mark_text(self) -> str:
        """The mark as printed, in the installed language ("" for none)."""
        return translate("CardReport", self.mark) if self.mark else ""

    @property
    def statement(self) -> str:
        """``Largest residual deviation 2.4° (limit 3°) on compass heading 315°: within the limit``.

        A limit the card did not record says so: ``(limit 3° in use now; the card recorded
        none)`` — the log's setting today, or compass-cli's default.
        """
        if not self.limit_recorded:
            template = (
                translate(
                    "CardReport",
                    "Largest residual deviation {largest}° (limit {limit:g}° in use now; the card "
                    "recorded none) on compass heading {heading}: BEYOND THE LIMIT",
                )
                if self.beyond_limit
                else translate(
                    "CardReport",
                    "Largest residual deviation {largest}° (limit {limit:g}° in use now; the card "
                    "recorded none) on compass heading {heading}: within the limit",
                )
            )
        elif self.beyond_limit:
            template = translate(
                "CardReport",
                "Largest residual deviation {largest}° (limit {limit:g}°) on compass heading "
                "{heading}: BEYOND THE LIMIT",
            )
        else:
            template = translate(
                "CardReport",
                "Largest residual deviation {largest}° (limit {limit:g}°) on compass heading "
                "{heading}: within the limit",
            )
        return format_text(
            template,
            largest=_magnitude(self.largest_deg, self.limit_deg),
            limit=self.limit_deg,
            heading=format_heading(self.heading_deg, 0),
        )


def _magnitude(value: float, limit: float) -> str:
    """``value`` to one decimal, or more where one decimal would print a value beyond the limit as the limit."""
    for decimals in (1, 2, 3):
        text = f"{value:.{decimals}f}"
        if (float(text) > limit) == (value > limit):
            return format_number(value, f".{decimals}f")
    return format_number(value, ".4f")


def card_standing(document: IssuedCard) -> Standing:
    """The card's largest residual deviation against the limit, and the mark it must carry.

    The limit is the one the card was issued under (``card.residual_tolerance_deg``); a card
    that recorded none is judged by the one the document brings (the log's setting today), or
    else the setting's default, and its standing says the limit was not recorded.
    """
    card = document.card
    recorded = card.residual_tolerance_deg is not None
    if card.residual_tolerance_deg is not None:
        limit = card.residual_tolerance_deg
    elif document.residual_tolerance_deg is not None:
        limit = document.residual_tolerance_deg
    else:
        limit = RESIDUAL_TOLERANCE_DEG.default
    largest, heading = document.model.max_deviation()
    largest = abs(largest)
    reasons: list[str] = []
    mark = ""
    update = card.update if card.kind == "update" else None
    if update is not None and update.verdict == "not_adjusted":
        mark = NOT_ADJUSTED
        reasons.append(
            format_text(
                translate(
                    "CardReport",
                    "Off by up to {off:.1f}° (tolerance {tolerance:g}°); "
                    "the correctors were not moved.",
                ),
                off=update.off_by_deg,
                tolerance=update.tolerance,
            )
        )
    elif update is not None and update.verdict == "unchecked":
        mark = PROVISIONAL
        reasons.append(
            translate("CardReport", "B and C restored, not yet confirmed by a check observation.")
        )
    elif update is not None and update.verdict == "check_failed":
        mark = PROVISIONAL
        reasons.append(
            translate("CardReport", "The check observation contradicts this card: swing the ship.")
        )
    if largest > limit:
        mark = mark or PROVISIONAL
        reasons.append(
            format_text(
                translate(
                    "CardReport",
                    "Largest residual deviation {largest}° exceeds the limit {limit:g}°.",
                ),
                largest=_magnitude(largest, limit),
                limit=limit,
            )
        )
    if mark and (largest > limit or mark == NOT_ADJUSTED):
        reasons.append(translate("CardReport", "The compass needs adjusting."))
    return Standing(largest, heading, limit, mark, " ".join(reasons), limit_recorded=recorded)


@dataclass(frozen=True)
class CardPrint:
    """Every text the card shows, and what the curve is drawn from."""

    title: str
    vessel: str
    compass: str
    place_date: str
    made: str
    valid: str
    harmonics: dict[str, str]
    exact: dict[str, str]
    lam: str
    constants: str
    correctors: tuple[tuple[str, str], ...]
    by_compass: tuple[tuple[str, str, str], ...]
    by_magnetic: tuple[tuple[str, str, str], ...]
    observer: str
    notes: str
    document: IssuedCard
    # where and how the swing was made, each (label, value or a blank line)
    conditions: tuple[tuple[str, str], ...] = ()
    standing: Standing | None = None
    # the signature lines: (who, their name or a blank line)
    signatures: tuple[tuple[str, str], ...] = ()

    @property
    def mark(self) -> str:
        return self.standing.mark if self.standing else ""

    @property
    def largest(self) -> str:
        return self.standing.statement if self.standing else ""


def _or_blank(text: str, blank: str = BLANK) -> str:
    return text.strip() or blank


def _none() -> str:
    return translate("CardReport", "none recorded")


def vessel_text(name: str, imo: str, call_sign: str) -> str:
    """``MV Name   IMO 1234567   Call sign ABCD`` as the card and the book print it."""
    line = name
    if imo:
        line += "   " + format_text(translate("CardReport", "IMO {imo}"), imo=imo)
    if call_sign:
        line += "   " + format_text(
            translate("CardReport", "Call sign {call_sign}"), call_sign=call_sign
        )
    return line


def _field_text(conditions: CardConditions) -> str:
    """H, and Z or dip, whichever is known (both if both are); blanks for what is not."""
    h = (
        format_number(conditions.field_h_ut, ".1f")
        if conditions.field_h_ut is not None
        else SHORT_BLANK
    )
    parts = [f"H {h} µT"]
    if conditions.field_z_ut is not None:
        parts.append(f"Z {format_number(conditions.field_z_ut, '.1f')} µT")
    if conditions.dip_deg is not None:
        parts.append(format_text(translate("CardReport", "dip {dip:.1f}°"), dip=conditions.dip_deg))
    if len(parts) == 1:
        parts.append(
            format_text(translate("CardReport", "Z {blank} µT or dip {blank}°"), blank=SHORT_BLANK)
        )
    return ", ".join(parts)


# the conditions' labels: the keys of condition_lines, printed with translate("CardReport", label)
POSITION_LABEL = QT_TRANSLATE_NOOP("CardReport", "Position of the swing")
_FIELD_LABEL = QT_TRANSLATE_NOOP("CardReport", "Earth's field there")
_VARIATION_LABEL = QT_TRANSLATE_NOOP("CardReport", "Variation used")
_SOURCE_LABEL = QT_TRANSLATE_NOOP("CardReport", "Deviation found by")
_CIRCUITS_LABEL = QT_TRANSLATE_NOOP("CardReport", "Circuits")
_CHANGEABLE_LABEL = QT_TRANSLATE_NOOP("CardReport", "Changeable errors")
_NOTES_LABEL = QT_TRANSLATE_NOOP("CardReport", "Notes")


def condition_lines(conditions: CardConditions, notes: str = "") -> tuple[tuple[str, str], ...]:
    """The conditions as (label, value) lines, as the card and the report print them.

    The labels are in English (keys); print them with ``translate("CardReport", label)``.
    """
    variation = conditions.variation_deg
    return (
        (POSITION_LABEL, _or_blank(conditions.position)),
        (_FIELD_LABEL, _field_text(conditions)),
        (
            _VARIATION_LABEL,
            format_deviation(variation, 1, style="letter") if variation is not None else BLANK,
        ),
        (_SOURCE_LABEL, _or_blank(_sources_text(conditions.delta_source))),
        (_CIRCUITS_LABEL, _or_blank(conditions.circuits)),  # degaussing, electrical: on or off
        (_CHANGEABLE_LABEL, _or_blank(conditions.remarks)),  # movable gear, cargo, heel
        (_NOTES_LABEL, _or_blank(notes)),
    )


def _sources_text(stored: str) -> str:
    """The card's δ sources ("leading line (transit); gyrocompass", stored in English as the
    survey names them) in the installed language; a source typed otherwise as it is."""
    return "; ".join(translate("Entries", part) for part in stored.split("; ")) if stored else ""


def signature_lines(observer: str) -> tuple[tuple[str, str], ...]:
    """The adjuster's and the master's lines (translated): the adjuster's name filled in if known."""
    return (
        (translate("CardReport", "Compass adjuster"), _or_blank(observer)),
        (translate("CardReport", "Master"), BLANK),
    )


def _deviation(value: float) -> str:
    """The printed deviation: one decimal, with E or W (easterly positive)."""
    return format_deviation(value, 1, style="letter")


def _magnets(magnets: MagnetSet) -> str:
    """``2 × 10 cm, tray 3, red end forward`` (``MagnetSet.describe``); a blank set said so."""
    if magnets.count == 0 and not magnets.position:
        return translate("CardReport", "none recorded")
    return magnets.describe()


def card_print(
    document: IssuedCard,
    *,
    step_deg: int = 10,
    number: int | None = None,
    previous: tuple[int, str] | None = None,
) -> CardPrint:
    """The texts of the printed card; ``previous`` is (number, date) of the card an update restored.

    The number and the previous card default to what the card says.
    """
    card, vessel, compass = document.card, document.vessel, document.compass
    number = number if number is not None else document.number
    previous = previous if previous is not None else document.previous
    model = document.model
    headings = table_headings(step_deg, intercardinals=True)
    by_compass = model.table_by_compass(headings)
    by_magnetic = model.table_by_magnetic(headings)

    vessel_line = vessel_text(vessel.name, vessel.imo, vessel.call_sign)
    compass_line = compass.name
    maker = " ".join(part for part in (compass.maker, compass.model) if part)
    if maker:
        compass_line += f", {maker}"
    if compass.serial:
        compass_line += format_text(
            translate("CardReport", ", S/N {serial}"), serial=compass.serial
        )

    kind = _KIND.get(card.kind)
    made = translate("CardReport", kind) if kind else card.kind
    if card.observer:
        made = format_text(
            translate("CardReport", "{made} by {observer}"), made=made, observer=card.observer
        )
    update = card.update
    if card.kind == "update" and update is not None:
        if previous:
            what = format_text(
                translate("CardReport", "Single-heading update of card {number} of {date}"),
                number=previous[0],
                date=previous[1],
            )
        else:
            what = translate("CardReport", "Single-heading update")
        if card.observer:
            what = format_text(
                translate("CardReport", "{made} by {observer}"), made=what, observer=card.observer
            )
        source = _SOURCE.get(update.source)
        made = format_text(
            translate(
                "CardReport",
                "{made}: on compass heading {heading} deviation {deviation} ({source}), "
                "deflector {force:.1f} (ashore {shore:.1f}); B found {B}, C found {C}. {verdict}",
            ),
            made=what,
            heading=format_heading(update.compass_deg, 1),
            deviation=_deviation(update.deviation_deg),
            source=translate("CardReport", source) if source else update.source,
            force=update.force,
            shore=update.shore_force,
            B=format_deviation(update.found_B_deg, 2),
            C=format_deviation(update.found_C_deg, 2),
            verdict=update.describe(),
        )
    valid = (
        format_text(
            translate("CardReport", "Valid until {date}"), date=card.valid_until.isoformat()
        )
        if card.valid_until
        else translate("CardReport", "Validity: as the adjuster decides")
    )
    if update is not None and card.kind == "update":
        if update.extends_validity:
            valid = format_text(
                translate("CardReport", "{valid} (validity extended by the update)"), valid=valid
            )
        elif update.verdict == "not_adjusted":
            valid = format_text(
                translate(
                    "CardReport",
                    "{valid} — NOT extended: THE COMPASS NEEDS ADJUSTING (off by up to "
                    "{off:.1f}°, tolerance {tolerance:g}°)",
                ),
                valid=valid,
                off=update.off_by_deg,
                tolerance=update.tolerance,
            )
        else:
            valid = format_text(
                translate("CardReport", "{valid} — NOT extended by the update (see above)"),
                valid=valid,
            )

    harmonics = model.harmonics().as_dict()
    exact = card.coefficients.degrees()
    k = ShieldingConstants.from_coefficients(card.coefficients).as_dict()
    correctors = card.correctors
    return CardPrint(
        title=format_text(
            translate("CardReport", "MAGNETIC COMPASS DEVIATION CARD — card {number}"),
            number=number,
        )
        if number
        else translate("CardReport", "MAGNETIC COMPASS DEVIATION CARD"),
        vessel=vessel_line,
        compass=compass_line,
        place_date=format_text(
            translate("CardReport", "Place: {place}     Date: {date}"),
            place=_or_blank(card.place),
            date=card.issued.isoformat(),
        ),
        made=made,
        valid=valid,
        harmonics={n: format_deviation(harmonics[n], 2) for n in COEFFICIENT_NAMES},
        exact={n: format_deviation(exact[n], 2) for n in COEFFICIENT_NAMES},
        lam=format_number(card.lam, ".4f")
        if card.lam is not None
        else translate("CardReport", "not determined"),
        # M, N, U, V serve the simplified update formula, which needs λ too
        constants=format_text(
            "M {M:+.2f}°   N {N:.4f}   U {U:+.2f}°   V {V:.4f}",
            M=k["M"],
            N=k["N"],
            U=k["U"],
            V=k["V"],
        )
        if card.lam is not None
        else translate(
            "CardReport", "Single-heading updates need λ: determine it with the deflector."
        ),
        correctors=(
            (translate("CardReport", "Fore-and-aft magnets (B)"), _magnets(correctors.b_magnets)),
            (translate("CardReport", "Athwartship magnets (C)"), _magnets(correctors.c_magnets)),
            (translate("CardReport", "Spheres (D)"), correctors.spheres or _none()),
            (translate("CardReport", "Flinders bar"), correctors.flinders_bar or _none()),
            (translate("CardReport", "Heeling magnet"), correctors.heeling_magnet or _none()),
        ),
        by_compass=tuple(
            (format_heading(h, 0), _deviation(d), format_heading(m, 1))
            for h, d, m in zip(
                by_compass.heading_deg,
                by_compass.deviation_deg,
                by_compass.magnetic_deg,
                strict=True,
            )
        ),
        by_magnetic=tuple(
            (format_heading(h, 0), _deviation(d), format_heading(c, 1))
            for h, d, c in zip(
                by_magnetic.heading_deg,
                by_magnetic.deviation_deg,
                by_magnetic.compass_deg,
                strict=True,
            )
        ),
        observer=card.observer,
        notes=card.notes,
        document=document,
        conditions=condition_lines(card.conditions, card.notes),
        standing=card_standing(document),
        signatures=signature_lines(card.observer),
    )


TABLE_PT = 9.0  # the deviation tables' text: never smaller (the curve gives way instead)
_COLUMNS_MM = (15.6, 12.8, 15.6)  # heading, deviation, heading: room for the 9 pt bold headers
_BLOCK_GAP_MM = 3.0
_MIN_ROW_MM, _MAX_ROW_MM = 3.8, 4.2  # 9 pt on 3.8–4.2 mm: 1.2–1.3 line spacing
_MIN_CURVE_MM = 20.0  # what the tables leave the curve at least, when they can
_SMALLEST_CURVE_MM = 12.0  # below this the curve is left out: the tables are the card
# mean width of a DejaVu Sans character per point of size, in mm (generous: a line must not overrun)
_CHAR_MM = {"normal": 0.56 * 0.3528, "bold": 0.62 * 0.3528}


def _table_width() -> float:
    return 2 * sum(_COLUMNS_MM) + _BLOCK_GAP_MM


def _table(
    page: Page,
    x: float,
    y: float,
    rows: tuple[tuple[str, str, str], ...],
    header: tuple[str, str, str],
    row_height: float,
) -> float:
    """Rows in two blocks side by side (000–175 and 180–355), each column centred; returns the bottom."""
    half = (len(rows) + 1) // 2
    block = sum(_COLUMNS_MM)
    bottom = y + 1.3 + row_height * half + 0.3
    for part, chunk in enumerate((rows[:half], rows[half:])):
        left = x + part * (block + _BLOCK_GAP_MM)
        centres = [left + sum(_COLUMNS_MM[:i]) + _COLUMNS_MM[i] / 2 for i in range(3)]
        # a head wider than its column (and its overhang, which the English uses) shrinks
        size = min(
            fit_size([text], width + 2.0, TABLE_PT, "bold")
            for text, width in zip(header, _COLUMNS_MM, strict=True)
        )
        for centre, text in zip(centres, header, strict=True):
            page.text(centre, y, text, size=size, ha="center", weight="bold")
        page.line(left, y + 1.3, left + block, y + 1.3, 0.6)
        for index, row in enumerate(chunk):
            baseline = y + 1.3 + row_height * (index + 1) - 1.0
            bold = row[0].rstrip("°").isdigit() and int(row[0].rstrip("°")) % 45 == 0
            for column, (centre, text) in enumerate(zip(centres, row, strict=True)):
                page.text(
                    centre,
                    baseline,
                    text,
                    size=TABLE_PT,
                    ha="center",
                    weight="bold" if bold and column < 2 else "normal",
                )
            if index % 5 == 4 and index != len(chunk) - 1:
                page.line(left, baseline + 1.0, left + block, baseline + 1.0, 0.2)
        page.line(left, bottom, left + block, bottom, 0.6)
    return bottom


def _lines(
    text: str, width_mm: float, size: float, most: int = 0, weight: str = "normal"
) -> list[str]:
    """``text`` wrapped to ``width_mm`` at ``size`` pt (words kept whole); at most ``most`` lines if given.

    A text cut short ends with "… (continued in the compass log)" so that no
    reader takes the rest for absent.
    """
    chars = max(12, int(width_mm / (_CHAR_MM[weight] * size)))
    lines = textwrap.wrap(text, chars, break_long_words=False, break_on_hyphens=False) or [""]
    if any(text_width_mm(line, size, weight) > width_mm + 2.0 for line in lines):
        lines = wrap_mm(text, width_mm, size, weight)  # wide letters (a translation): as measured
    if most and len(lines) > most:
        tail = " " + translate("CardReport", "… (continued in the compass log)")
        rest = " ".join(lines[most - 1 :])
        kept = textwrap.wrap(rest, max(8, chars - len(tail)), break_long_words=False)
        last = (kept[0] if kept else "") + tail
        while kept and text_width_mm(last, size, weight) > width_mm + 2.0:
            words = kept[0].rsplit(" ", 1)
            kept = words[:1] if len(words) > 1 else []
            last = kept[0] + tail if kept else tail.strip()
        lines = [*lines[: most - 1], last]
    return lines


def _statement(page: Page, x: float, y: float, width: float, statement: str) -> float:
    """The largest residual deviation against the limit, bold; returns the last line's baseline.

    On one line at 10 pt, or smaller down to 8 pt; a longer one (a limit not
    recorded with the card, said in full, in a long translation) is wrapped at
    9 pt rather than shrunk out of legibility.
    """
    size = fit_size([statement], width, 10, "bold")
    lines = [statement]
    if size < 8.0:
        lines = _lines(statement, width, 9.0, most=3, weight="bold")
        size = fit_size(lines, width, 9.0, "bold")
    for index, line in enumerate(lines):
        page.text(x, y + 3.8 * index, line, size=size, weight="bold")
    return y + 3.8 * (len(lines) - 1)


def _mark_box(page: Page, x: float, y: float, w: float, standing: Standing) -> float:
    """The framed NOT ADJUSTED / PROVISIONAL mark with its reason; returns its bottom."""
    reason = _lines(standing.reason, w - 5.0, 8.0, most=5, weight="bold")
    h = 14.0 + 3.6 * len(reason)
    page.box(x, y, w, h, width=2.0)
    page.box(x + 1.0, y + 1.0, w - 2.0, h - 2.0, width=0.5)
    mark = standing.mark_text
    page.text(
        x + w / 2,
        y + 10.0,
        mark,
        size=fit_size([mark], w - 5.0, 20, "bold"),
        weight="bold",
        ha="center",
    )
    for index, line in enumerate(reason):
        page.text(x + 2.5, y + 14.8 + 3.6 * index, line, size=8, weight="bold")
    return y + h


class _Flow:
    """Lines placed down the page, narrower beside the mark while it is there."""

    def __init__(self, page: Page, x: float, y: float, width: float) -> None:
        self.page, self.x, self.y, self.width = page, x, y, width
        self.beside_until = 0.0  # the mark's bottom: lines above it are kept clear of it
        self.beside_width = width

    def _width(self, size: float) -> float:
        top = self.y - size * 0.3528  # the line's cap height above its baseline
        return self.beside_width if top < self.beside_until else self.width

    def paragraph(
        self,
        text: str,
        size: float,
        step: float,
        *,
        weight: str = "normal",
        indent: float = 0.0,
        most: int = 3,
    ) -> None:
        """``text`` wrapped line by line to the width at each line (words whole), ``most`` lines at most."""
        words = text.split(" ")  # a run of spaces (between the vessel's name and IMO) stays a run
        lines = 0
        while True:
            chars = max(12, int((self._width(size) - indent) / (_CHAR_MM[weight] * size)))
            line, words = _take(words, chars)
            room = self._width(size) - indent + 2.0
            while " " in line and text_width_mm(line, size, weight) > room:  # wide letters
                line, last = line.rsplit(" ", 1)
                words = [last, *words]
            lines += 1
            if words and lines == most:
                line = _lines(
                    " ".join([line, *words]), self._width(size) - indent, size, 1, weight
                )[0]
                words = []
            self.page.text(self.x + indent, self.y, line.strip(), size=size, weight=weight)
            self.y += step
            if not words:
                return


def _take(words: list[str], chars: int) -> tuple[str, list[str]]:
    """The first line of at most ``chars`` characters (at least one word) and the words left."""
    line = words[0] if words else ""
    count = 1
    while count < len(words) and len(line) + 1 + len(words[count]) <= chars:
        line += " " + words[count]
        count += 1
    return line, words[count:]


def _colon(label: str) -> str:
    return format_text(translate("CardReport", "{label}:"), label=label)


def _label_width(labels: list[str], least: float, most: float) -> float:
    """The label column: ``least`` mm (the English), wider for longer labels up to ``most``."""
    widest = max(text_width_mm(_colon(label), 8.5, "bold") for label in labels) + 1.5
    return min(most, max(least, widest))


def _labelled(
    page: Page, x: float, y: float, label: str, value: str, width: float, label_mm: float
) -> float:
    """``label: value``, the value wrapped beside the label; returns the next baseline."""
    text = _colon(label)
    page.text(x, y, text, size=fit_size([text], label_mm - 1.5, 8.5, "bold"), weight="bold")
    for line in _lines(value, width - label_mm, 8.5, most=3):
        page.text(x + label_mm, y, line, size=8.5)
        y += 3.9
    return y + 0.3


def render_card(printed: CardPrint, paper: str = "A4") -> Figure:
    """The card as one page: who and what, the mark, coefficients, conditions, tables, curve, signatures."""
    with print_style():
        page = Page(paper)
        margin = 12.0
        right = page.width - margin
        standing = printed.standing
        page.text(margin, 16, printed.title, size=14, weight="bold")
        page.line(margin, 18.5, right, 18.5, 1.2)

        # who, what and how long on the left; the mark, if the card carries one, framed on the right
        flow = _Flow(page, margin, 25.0, right - margin)
        if standing and standing.mark:
            width = 72.0
            flow.beside_until = _mark_box(page, right - width, 21.5, width, standing) + 2.0
            flow.beside_width = right - margin - width - 4.0
        vessel, compass = (
            translate("CardReport", "Vessel:"),
            translate("CardReport", "Compass:"),
        )
        indent = max(20.0, max(text_width_mm(t, 9, "bold") for t in (vessel, compass)) + 1.5)
        page.text(margin, flow.y, vessel, size=9, weight="bold")
        flow.paragraph(printed.vessel, 10, 5.0, indent=indent, most=2)
        page.text(margin, flow.y, compass, size=9, weight="bold")
        flow.paragraph(printed.compass, 9.5, 5.0, indent=indent, most=2)
        flow.paragraph(printed.place_date, 9, 5.5, most=2)
        flow.paragraph(printed.made, 8.5, 4.0, most=6)
        flow.y += 0.6
        flow.paragraph(printed.valid, 10, 4.8, weight="bold", most=3)
        y = max(flow.y, flow.beside_until + 4.0) - 3.0

        # coefficients on the left, correctors on the right
        top = y
        column = margin + 88.0
        heading = translate("CardReport", "Coefficients A–E (harmonics of the curve)")
        page.text(
            margin,
            top + 4,
            heading,
            size=fit_size([heading], column - margin - 2.0, 8.5, "bold"),
            weight="bold",
        )
        cells = [margin + 3 + 16.5 * i for i in range(5)]
        for name, x in zip(COEFFICIENT_NAMES, cells, strict=True):
            page.text(x, top + 9.0, name, size=9, weight="bold")
            page.text(x + 4, top + 9.0, printed.harmonics[name], size=9)
        exact_line = format_text(
            translate("CardReport", "exact: {coefficients}"),
            coefficients="  ".join(f"{n} {printed.exact[n]}" for n in COEFFICIENT_NAMES),
        )
        lam_line = format_text(
            translate("CardReport", "Shielding coefficient λ = {lam}"), lam=printed.lam
        )
        left_width = column - margin - 2.0
        page.text(
            margin,
            top + 13.5,
            exact_line,
            size=fit_size([exact_line], left_width, 7.5),
            color="0.25",
        )
        page.text(margin, top + 18.5, lam_line, size=fit_size([lam_line], left_width, 9))
        constants = wrap_mm(printed.constants, left_width, 7.5)[:2]
        for index, line in enumerate(constants):
            page.text(margin, top + 22.5 + 3.2 * index, line, size=7.5, color="0.25")
        page.text(column, top + 4, translate("CardReport", "Correctors"), size=8.5, weight="bold")
        cy = top + 8.5
        names = [_colon(name) for name, _ in printed.correctors]
        label_mm = max(44.0, min(58.0, max(text_width_mm(name, 8, "bold") for name in names) + 1.5))
        for name, (_, value) in zip(names, printed.correctors, strict=True):
            page.text(
                column, cy, name, size=fit_size([name], label_mm - 1.5, 8, "bold"), weight="bold"
            )
            for part in _lines(value, right - column - label_mm, 8, most=3):
                page.text(column + label_mm, cy, part, size=8)
                cy += 3.6
        y = max(top + 25.0 + 3.2 * (len(constants) - 1), cy - 1.5)
        page.line(margin, y, right, y, 0.6)

        # the conditions of the swing: the short ones two a line, the long ones across the page
        y += 4.6
        conditions = dict(printed.conditions)
        layout = (
            (POSITION_LABEL, _VARIATION_LABEL),
            (_FIELD_LABEL, _SOURCE_LABEL),
            (_CIRCUITS_LABEL,),
            (_CHANGEABLE_LABEL,),
            (_NOTES_LABEL,),
        )
        # the label columns: the longest English label ("Position of the swing:", 8.5 pt bold)
        # takes 40 mm, the right-hand one 35 mm; longer translations take more, up to a point
        split = 107.0
        label = _label_width([translate("CardReport", keys[0]) for keys in layout], 40.0, 58.0)
        label_right = _label_width(
            [translate("CardReport", keys[1]) for keys in layout if len(keys) > 1], 35.0, 42.0
        )
        for keys in layout:
            if len(keys) == 1:
                y = _labelled(
                    page,
                    margin,
                    y,
                    translate("CardReport", keys[0]),
                    conditions[keys[0]],
                    right - margin,
                    label,
                )
                continue
            after_left = _labelled(
                page,
                margin,
                y,
                translate("CardReport", keys[0]),
                conditions[keys[0]],
                split - 3,
                label,
            )
            after_right = _labelled(
                page,
                margin + split,
                y,
                translate("CardReport", keys[1]),
                conditions[keys[1]],
                right - margin - split,
                label_right,
            )
            y = max(after_left, after_right)
        y -= 1.8
        page.line(margin, y, right, y, 0.6)

        # the two tables, as tall as the page allows (the curve gives way)
        rows = (max(len(printed.by_compass), 2) + 1) // 2
        footer = page.height - 7.0
        signatures_top = footer - 27.0
        header_y = y + 11.0
        room = signatures_top - 9.0 - _MIN_CURVE_MM - 3.0 - 7.5 - (header_y + 1.6)
        row_height = min(_MAX_ROW_MM, max(_MIN_ROW_MM, room / rows))
        second = right - _table_width()
        first_title = translate("CardReport", "Deviation by COMPASS heading")
        second_title = translate("CardReport", "By MAGNETIC heading (course to steer)")
        title_size = fit_size([first_title, second_title], _table_width() + 2.0, 9.5, "bold")
        page.text(margin, y + 5.5, first_title, size=title_size, weight="bold")
        page.text(second, y + 5.5, second_title, size=title_size, weight="bold")
        compass_head = translate("CardReport", "Compass")
        deviation_head = translate("CardReport", "Dev.")
        magnetic_head = translate("CardReport", "Magnetic")
        bottom = _table(
            page,
            margin,
            header_y,
            printed.by_compass,
            (compass_head, deviation_head, magnetic_head),
            row_height,
        )
        _table(
            page,
            second,
            header_y,
            printed.by_magnetic,
            (magnetic_head, deviation_head, compass_head),
            row_height,
        )
        page.line(page.width / 2, header_y - 4.0, page.width / 2, bottom, 0.8)
        y = bottom + 5.5
        if standing is not None:
            y = _statement(page, margin, y, right - margin, standing.statement)

        # the curve, with the observed points, in what is left above the signatures (none if too little)
        plot_top = y + 4.0
        plot_height = signatures_top - 10.0 - plot_top
        if plot_height >= _SMALLEST_CURVE_MM:
            axes = page.axes(margin + 12, plot_top, page.width - 2 * margin - 14, plot_height)
            _curve(axes, printed)
        else:
            signatures_top = y + 2.0  # no curve: the signatures follow the statement

        _signatures(page, margin, right, signatures_top, printed.signatures)
        legend = format_text(
            translate(
                "CardReport",
                "Deviation E easterly (+), W westerly (−): magnetic = compass + deviation. "
                "Exact deviation model; compass_gui {version}.",
            ),
            version=__version__,
        )
        page.text(margin, footer, legend, size=fit_size([legend], right - margin, 6.5), color="0.3")
        return page.figure


def _signatures(
    page: Page, left: float, right: float, top: float, signatures: tuple[tuple[str, str], ...]
) -> None:
    """Side by side, each with its name, a line to sign on and a line for the date."""
    width = (right - left) / max(1, len(signatures))
    for index, (role, name) in enumerate(signatures):
        x = left + index * width
        for dx, y, text, weight, ha in signature_texts(role, name, width):
            page.text(x + dx, top + y, text, size=9, weight=weight, ha=ha)


def _curve(axes: Axes, printed: CardPrint) -> None:
    model = printed.document.model
    x = np.arange(0.0, 360.5, 1.0)
    deviation, _ = model.deviation_by_compass(x)
    axes.plot(
        x,
        deviation,
        color="black",
        linewidth=1.3,
        label=translate("CardReport", "deviation from the card's coefficients"),
    )
    observed = [o for o in printed.document.observations if o.deviation_deg is not None]
    if observed:
        label = (
            translate("CardReport", "observed before the update")
            if printed.document.card.kind == "update"
            else translate("CardReport", "observed")
        )
        axes.plot(
            [o.compass_deg for o in observed],
            [o.deviation_deg or 0.0 for o in observed],  # all observed: none is None
            "o",
            color="black",
            markersize=3.5,
            markerfacecolor="white",
            label=label,
        )
        axes.legend(loc="upper right", fontsize=6.5, frameon=False)
    axes.axhline(0.0, color="black", linewidth=0.6)
    axes.set_xlim(0, 360)
    axes.set_xticks(range(0, 361, 45))
    axes.set_xticklabels([f"{h % 360:03d}" for h in range(0, 361, 45)], fontsize=7)
    top = max(1.0, float(np.max(np.abs(deviation))) * 1.2)
    if observed:
        top = max(top, max(abs(o.deviation_deg) for o in observed) * 1.15)  # type: ignore[arg-type]
    axes.set_ylim(-top, top)
    axes.tick_params(labelsize=7)
    axes.set_xlabel(translate("CardReport", "Compass heading (°)"), fontsize=7.5)
    axes.set_ylabel(translate("CardReport", "Deviation (°)"), fontsize=7.5)
    decimal_ticks(axes)
    axes.grid(True, linewidth=0.3, color="0.6")
