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
from compass_gui.core.model import table_headings
from compass_gui.core.records import IssuedCard, MagnetSet
from compass_gui.report.page import Page, print_style

__all__ = ["CardPrint", "card_print", "render_card"]

_KIND = {
    "full": "Full compensation",
    "update": "Single-heading update",
    "lambda": "λ determined with the deflector",
    "imported": "Card issued",
}
_SOURCE = {
    "transit": "leading line",
    "object": "distant object",
    "gyro": "gyrocompass",
    "gnss": "GNSS heading",
    "direct": "direct",
}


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


def _deviation(value: float) -> str:
    """The printed deviation: one decimal, with E or W (easterly positive)."""
    return format_deviation(value, 1, style="letter")


def _magnets(magnets: MagnetSet) -> str:
    return "none recorded" if magnets.count == 0 and not magnets.position else magnets.describe()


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

    vessel_line = vessel.name
    if vessel.imo:
        vessel_line += f"   IMO {vessel.imo}"
    if vessel.call_sign:
        vessel_line += f"   Call sign {vessel.call_sign}"
    compass_line = f"{compass.position.capitalize()} compass"
    maker = " ".join(part for part in (compass.maker, compass.model) if part)
    if maker:
        compass_line += f", {maker}"
    if compass.serial:
        compass_line += f", S/N {compass.serial}"

    made = _KIND[card.kind]
    if card.observer:
        made += f" by {card.observer}"
    update = card.update
    if card.kind == "update" and update is not None:
        of = f" of card {previous[0]} of {previous[1]}" if previous else ""
        made = (
            f"Single-heading update{of}"
            + (f" by {card.observer}" if card.observer else "")
            + ": on compass heading "
            f"{format_heading(update.compass_deg, 1)} deviation {_deviation(update.deviation_deg)} ({_SOURCE.get(update.source, update.source)}), "
            f"deflector {update.force:.1f} (ashore {update.shore_force:.1f}); B found {format_deviation(update.found_B_deg, 2)}, "
            f"C found {format_deviation(update.found_C_deg, 2)}. {update.describe()}"
        )
    valid = (
        f"Valid until {card.valid_until.isoformat()}"
        if card.valid_until
        else "Validity: as the adjuster decides"
    )
    if update is not None and card.kind == "update":
        if update.extends_validity:
            valid += " (validity extended by the update)"
        elif update.verdict == "not_adjusted":
            valid += (
                f" — NOT extended: THE COMPASS NEEDS ADJUSTING (off by up to "
                f"{update.off_by_deg:.1f}°, tolerance {update.tolerance:g}°)"
            )
        else:
            valid += " — NOT extended by the update (see above)"

    harmonics = model.harmonics().as_dict()
    exact = card.coefficients.degrees()
    k = ShieldingConstants.from_coefficients(card.coefficients).as_dict()
    correctors = card.correctors
    return CardPrint(
        title="MAGNETIC COMPASS DEVIATION CARD" + (f" — card {number}" if number else ""),
        vessel=vessel_line,
        compass=compass_line,
        place_date=f"Place: {card.place or '—'}     Date: {card.issued.isoformat()}",
        made=made,
        valid=valid,
        harmonics={n: format_deviation(harmonics[n], 2) for n in COEFFICIENT_NAMES},
        exact={n: format_deviation(exact[n], 2) for n in COEFFICIENT_NAMES},
        lam=f"{card.lam:.4f}" if card.lam is not None else "not determined",
        # M, N, U, V serve the simplified update formula, which needs λ too
        constants=f"M {k['M']:+.2f}°   N {k['N']:.4f}   U {k['U']:+.2f}°   V {k['V']:.4f}"
        if card.lam is not None
        else "Single-heading updates need λ: determine it with the deflector.",
        correctors=(
            ("Fore-and-aft magnets (B)", _magnets(correctors.b_magnets)),
            ("Athwartship magnets (C)", _magnets(correctors.c_magnets)),
            ("Spheres (D)", correctors.spheres or "none recorded"),
            ("Flinders bar", correctors.flinders_bar or "none recorded"),
            ("Heeling magnet", correctors.heeling_magnet or "none recorded"),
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
    )


def _table(
    page: Page,
    x: float,
    y: float,
    rows: tuple[tuple[str, str, str], ...],
    header: tuple[str, str, str],
    row_height: float,
) -> None:
    """Rows in two blocks side by side (000–175 and 180–355), each column centred."""
    half = (len(rows) + 1) // 2
    widths = (13.0, 15.5, 14.5)
    block = sum(widths)
    for part, chunk in enumerate((rows[:half], rows[half:])):
        left = x + part * (block + 2.0)
        centres = [left + sum(widths[:i]) + widths[i] / 2 for i in range(3)]
        for centre, text in zip(centres, header, strict=True):
            page.text(centre, y, text, size=7, ha="center", weight="bold")
        page.line(left, y + 1.3, left + block, y + 1.3, 0.6)
        for index, row in enumerate(chunk):
            baseline = y + 1.3 + row_height * (index + 1) - 1.1
            bold = row[0].rstrip("°").isdigit() and int(row[0].rstrip("°")) % 45 == 0
            for column, (centre, text) in enumerate(zip(centres, row, strict=True)):
                page.text(
                    centre,
                    baseline,
                    text,
                    size=8,
                    ha="center",
                    weight="bold" if bold and column < 2 else "normal",
                )
            if index % 5 == 4 and index != len(chunk) - 1:
                page.line(left, baseline + 1.1, left + block, baseline + 1.1, 0.2)
        page.line(
            left,
            y + 1.3 + row_height * len(chunk) + 0.3,
            left + block,
            y + 1.3 + row_height * len(chunk) + 0.3,
            0.6,
        )


def render_card(printed: CardPrint, paper: str = "A4") -> Figure:
    """The card as one page."""
    with print_style():
        page = Page(paper)
        margin = 12.0
        right = page.width - margin
        page.text(margin, 17, printed.title, size=14, weight="bold")
        page.line(margin, 19.5, right, 19.5, 1.2)
        page.text(margin, 26, "Vessel:", size=9, weight="bold")
        page.text(margin + 20, 26, printed.vessel, size=10)
        page.text(margin, 31.5, "Compass:", size=9, weight="bold")
        page.text(margin + 20, 31.5, printed.compass, size=9.5)
        page.text(margin, 37, printed.place_date, size=9)
        y = 42.5
        for line in _wrap(printed.made, 118):
            page.text(margin, y, line, size=8.5)
            y += 4.2
        for line in _wrap(printed.valid, 95):
            page.text(margin, y + 0.6, line, size=10, weight="bold")
            y += 4.8
        y += 1.2

        # coefficients on the left, correctors on the right
        top = y
        page.text(
            margin,
            top + 4,
            "Coefficients A–E (approximate: harmonics of the curve)",
            size=8,
            weight="bold",
        )
        cells = [margin + 4 + 17 * i for i in range(5)]
        for name, x in zip(COEFFICIENT_NAMES, cells, strict=True):
            page.text(x, top + 9.5, name, size=9, weight="bold")
            page.text(x + 4, top + 9.5, printed.harmonics[name], size=9)
        page.text(
            margin,
            top + 14.5,
            "exact: " + "  ".join(f"{n} {printed.exact[n]}" for n in COEFFICIENT_NAMES),
            size=7,
            color="0.25",
        )
        page.text(margin, top + 20, f"Shielding coefficient λ = {printed.lam}", size=9)
        page.text(margin, top + 25, printed.constants, size=7.5, color="0.25")
        column = page.width / 2 + 6
        page.text(column, top + 4, "Correctors", size=8, weight="bold")
        cy = top + 9.5
        for name, value in printed.correctors:
            page.text(column, cy, f"{name}:", size=7, weight="bold")
            for part in _wrap(value, 42):
                page.text(column + 38, cy, part, size=7)
                cy += 3.6
            cy += 0.6
        y = max(top + 29, cy + 1)
        page.line(margin, y, right, y, 0.6)

        # the two tables
        rows = max(len(printed.by_compass), 2)
        space = page.height - y - 128.0  # leave room for the curve and the signature
        row_height = min(4.6, max(3.4, space / ((rows + 1) // 2 + 1.5)))
        second = page.width - margin - (2 * 43.0 + 2.0)
        page.text(margin, y + 6, "Deviation by COMPASS heading", size=9, weight="bold")
        page.text(second, y + 6, "By MAGNETIC heading (course to steer)", size=9, weight="bold")
        table_top = y + 11.5
        _table(
            page,
            margin,
            table_top,
            printed.by_compass,
            ("Compass", "Deviation", "Magnetic"),
            row_height,
        )
        _table(
            page,
            second,
            table_top,
            printed.by_magnetic,
            ("Magnetic", "Deviation", "Compass"),
            row_height,
        )
        page.line(
            page.width / 2,
            table_top - 1,
            page.width / 2,
            table_top + 1.3 + row_height * ((rows + 1) // 2) + 0.3,
            0.8,
        )
        y = table_top + 1.3 + row_height * ((rows + 1) // 2) + 6

        # the curve, with the observed points
        plot_height = page.height - y - 40.0
        axes = page.axes(margin + 12, y + 2, page.width - 2 * margin - 14, plot_height)
        _curve(axes, printed)
        y = y + 2 + plot_height + 12

        page.text(
            margin,
            y + 6,
            f"Adjuster / observer: {printed.observer or '______________________'}",
            size=9,
        )
        page.text(page.width / 2 + 10, y + 6, "Signature: ______________________", size=9)
        page.text(
            margin,
            page.height - 8,
            f"Deviation E easterly (+), W westerly (−): magnetic = compass + deviation. Exact deviation model; compass_gui {__version__}.",
            size=6.5,
            color="0.3",
        )
        return page.figure


def _curve(axes: Axes, printed: CardPrint) -> None:
    model = printed.document.model
    x = np.arange(0.0, 360.5, 1.0)
    deviation, _ = model.deviation_by_compass(x)
    axes.plot(
        x, deviation, color="black", linewidth=1.3, label="deviation from the card's coefficients"
    )
    observed = [o for o in printed.document.observations if o.deviation_deg is not None]
    if observed:
        label = (
            "observed before the update" if printed.document.card.kind == "update" else "observed"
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
    axes.set_xlabel("Compass heading (°)", fontsize=7.5)
    axes.set_ylabel("Deviation (°)  E +, W −", fontsize=7.5)
    axes.grid(True, linewidth=0.3, color="0.6")


def _wrap(text: str, width: int) -> list[str]:
    return textwrap.wrap(text, width) or [""]
