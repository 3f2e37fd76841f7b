"""The adjuster's survey report: every observation as entered, the fits, the corrector steps, the card.

On as many pages as it needs. The numbers are computed again by the core
from the observations, so the report shows what the log holds, not what a
window happened to display.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from matplotlib.figure import Figure

from compass_gui.core.angles import format_deviation, format_heading
from compass_gui.core.coefficients import COEFFICIENT_NAMES, ShieldingConstants
from compass_gui.core.errors import CompassError, error_text
from compass_gui.core.i18n import (
    QT_TRANSLATE_NOOP,
    decimal_separator,
    format_text,
    number,
    translate,
)
from compass_gui.core.position import format_position, format_utc
from compass_gui.core.procedures import AIRY_SEQUENCE, CHECKLIST, checklist_text
from compass_gui.core.records import (
    CardConditions,
    IssuedCard,
    LogObservation,
    SurveyRecord,
    main_observations,
    red_end_text,
    shore_values,
)
from compass_gui.core.shielding import LAMBDA_REQUIRED_REL, fit_lambda
from compass_gui.core.swing import fit_swing
from compass_gui.report.card import (
    POSITION_LABEL,
    card_print,
    card_standing,
    condition_lines,
    render_card,
    signature_lines,
)
from compass_gui.report.figures import residual_axes
from compass_gui.report.page import print_style
from compass_gui.report.writer import ReportWriter

__all__ = ["render_report"]

# Every printed text is translated as the report is drawn ("SurveyReport"); these tables are
# marked for lupdate and translated where they are printed.
_KIND = {
    "full": QT_TRANSLATE_NOOP("SurveyReport", "full compensation"),
    "lambda": QT_TRANSLATE_NOOP("SurveyReport", "λ from the deflector"),
    "update": QT_TRANSLATE_NOOP("SurveyReport", "single-heading update of B and C"),
}
_PHASE = {
    "airy": QT_TRANSLATE_NOOP("SurveyReport", "Airy"),
    "residual": QT_TRANSLATE_NOOP("SurveyReport", "swing"),
    "shore": QT_TRANSLATE_NOOP("SurveyReport", "shore"),
    "ship": QT_TRANSLATE_NOOP("SurveyReport", "aboard"),
    "update": QT_TRANSLATE_NOOP("SurveyReport", "update"),
    "check": QT_TRANSLATE_NOOP("SurveyReport", "check"),
}
_SOURCE = {  # where the deviation came from, as the log names it
    "transit": QT_TRANSLATE_NOOP("SurveyReport", "transit"),
    "object": QT_TRANSLATE_NOOP("SurveyReport", "object"),
    "gyro": QT_TRANSLATE_NOOP("SurveyReport", "gyro"),
    "gnss": QT_TRANSLATE_NOOP("SurveyReport", "gnss"),
    "direct": QT_TRANSLATE_NOOP("SurveyReport", "direct"),
    "celestial": QT_TRANSLATE_NOOP("SurveyReport", "celestial"),
}
_STATUS = {
    "open": QT_TRANSLATE_NOOP("SurveyReport", "open"),
    "finished": QT_TRANSLATE_NOOP("SurveyReport", "finished"),
    "abandoned": QT_TRANSLATE_NOOP("SurveyReport", "abandoned"),
}


def _word(table: dict[str, str], key: str) -> str:
    """``key``'s word from ``table``, translated; an unknown key as it is."""
    known = table.get(key)
    return translate("SurveyReport", known) if known else key


# The observations' table: without positions or times as it always was; with them, one more
# column holding the UTC time over the position (each on a line of its own: the column is
# wide enough for one, too narrow for both) and the room taken from the reduction and the note.
_COLUMNS = [
    QT_TRANSLATE_NOOP("SurveyReport", "Time"),
    QT_TRANSLATE_NOOP("SurveyReport", "Phase"),
    QT_TRANSLATE_NOOP("SurveyReport", "Compass"),
    QT_TRANSLATE_NOOP("SurveyReport", "Deviation"),
    QT_TRANSLATE_NOOP("SurveyReport", "From"),
    QT_TRANSLATE_NOOP("SurveyReport", "Reduction"),
    QT_TRANSLATE_NOOP("SurveyReport", "Deflector"),
    QT_TRANSLATE_NOOP("SurveyReport", "Note"),
]
_WIDTHS = [16, 12, 15, 15, 13, 50, 22, 37]
_ALIGN = ["left", "left", "right", "right", "left", "left", "left", "left"]
_WIDTHS_WHERE = [16, 11, 13.5, 14, 11.5, 37, 17, 30, 30]  # 30 mm: 20 characters, not 41
_TABLE_SIZE = 6.8


def _where_and_when(o: LogObservation) -> str:
    """``2026-12-14 02:05:30Z 54°32.1'N 018°35.0'E``: the cell wraps it into its two parts."""
    parts = []
    if o.observed is not None:
        parts.append(format_utc(o.observed))
    if o.position is not None:
        parts.append(format_position(o.position))
    return " ".join(parts)


def _where_heading(log: Sequence[LogObservation]) -> str:
    """The extra column's heading: what it holds ('' when no observation has either)."""
    times = any(o.observed is not None for o in log)
    positions = any(o.position is not None for o in log)
    if times and positions:
        return translate("SurveyReport", "UTC, position")
    if times:
        return "UTC"
    if positions:
        return translate("SurveyReport", "Position")
    return ""


def _observation_row(o: LogObservation) -> list[str]:
    formula = (
        str(o.inputs.get("reduction", {}).get("formula", ""))
        if isinstance(o.inputs.get("reduction"), dict)
        else ""
    )
    note = o.note
    if o.withdrawn:
        note = (translate("SurveyReport", "WITHDRAWN") + " " + note).strip()
    return [
        o.entered.strftime("%m-%d %H:%M"),
        _word(_PHASE, o.phase),
        format_heading(o.compass_deg, 1) if o.compass_deg is not None else "",
        format_deviation(o.deviation_deg, 2) if o.deviation_deg is not None else "",
        _word(_SOURCE, o.source) if o.deviation_deg is not None else "",
        _decimal(formula.replace("δ = ", "")),
        " ".join(number(v, "g") for v in o.forces),
        note,
    ]


_DECIMAL_POINT = re.compile(r"(?<=\d)\.(?=\d)")


def _decimal(formula: str) -> str:
    """A reduction's formula as the log wrote it (``12.0° − 6.2°``), with the language's separator."""
    return _DECIMAL_POINT.sub(",", formula) if decimal_separator() == "," else formula


def render_report(
    survey: SurveyRecord,
    card: IssuedCard | None = None,
    *,
    card_number: int | None = None,
    previous: tuple[int, str] | None = None,
    paper: str = "A4",
    step_deg: int = 10,
) -> list[Figure]:
    """The report's pages; the resulting card (if any) is the last page."""
    s = survey.survey
    with print_style():
        label = survey.compass.label
        writer = ReportWriter(
            paper,
            header=format_text(
                translate("SurveyReport", "{vessel} — {compass} — survey of {date}"),
                vessel=survey.vessel.name,
                compass=label,
                date=s.started.date().isoformat(),
            ),
        )
        writer.heading(
            format_text(
                translate("SurveyReport", "Compass survey report: {kind}"),
                kind=_word(_KIND, s.kind),
            ),
            15,
        )
        vessel = survey.vessel
        maker = (
            f" ({survey.compass.maker} {survey.compass.model})".replace(" )", ")")
            if survey.compass.maker or survey.compass.model
            else ""
        )
        writer.paragraph(
            format_text(translate("SurveyReport", "Vessel {name}"), name=vessel.name)
            + (
                format_text(translate("SurveyReport", ", IMO {imo}"), imo=vessel.imo)
                if vessel.imo
                else ""
            )
            + (
                format_text(
                    translate("SurveyReport", ", call sign {call_sign}"), call_sign=vessel.call_sign
                )
                if vessel.call_sign
                else ""
            )
            + f". {label}{maker}."
        )
        started = s.started.isoformat(sep=" ", timespec="minutes")
        values = {
            "started": started,
            "status": _word(_STATUS, s.status),
            "place": s.place or "—",
            "observer": s.observer or "—",
        }
        if s.finished:
            text = translate(
                "SurveyReport",
                "Started {started}, finished {finished}; status {status}. Place: {place}. "
                "Observer: {observer}.",
            )
            values["finished"] = s.finished.isoformat(sep=" ", timespec="minutes")
        else:
            text = translate(
                "SurveyReport",
                "Started {started}; status {status}. Place: {place}. Observer: {observer}.",
            )
        writer.paragraph(format_text(text, **values))

        standing = card_standing(card) if card is not None else None
        if standing is not None and standing.mark:
            writer.mark(standing.mark_text, standing.reason)
        _conditions(writer, card, survey.log)

        log = list(survey.log)
        if s.kind == "full":
            _preparation(writer, s.state)
            _airy(writer, s.state, log)
        writer.heading(translate("SurveyReport", "Observations as entered"))
        where = _where_heading(log)
        times = any(o.observed is not None for o in log)
        writer.paragraph(
            translate(
                "SurveyReport",
                "Every observation in the order it was entered, with the source of the deviation "
                "and its reduction; withdrawn ones are kept and marked.",
            )
            + (
                " "
                + translate(
                    "SurveyReport",
                    "Entered: the time it was written into the log; UTC: the time it was observed.",
                )
                if times
                else ""
            ),
            size=8,
        )
        rows = [_observation_row(o) for o in log]
        columns = [translate("SurveyReport", text) for text in _COLUMNS]
        if where:
            writer.table(
                [
                    translate("SurveyReport", "Entered") if times else columns[0],
                    *columns[1:-1],
                    where,
                    columns[-1],
                ],
                [
                    [*row[:-1], _where_and_when(o), row[-1]]
                    for row, o in zip(rows, log, strict=True)
                ],
                _WIDTHS_WHERE,
                size=_TABLE_SIZE,
                align=[*_ALIGN[:-1], "left", "left"],
            )
        else:
            writer.table(columns, rows, _WIDTHS, size=_TABLE_SIZE, align=_ALIGN)
        if s.kind == "full":
            _swing_fit(writer, log)
        elif s.kind == "lambda":
            _lambda(writer, log, card)
        else:
            _update(writer, card)
        if standing is not None:
            writer.heading(translate("SurveyReport", "Residual deviation of the card"))
            writer.paragraph(standing.statement + ".", size=10, weight="bold")
        extra = []
        if card is not None:
            writer.heading(translate("SurveyReport", "The card issued"))
            issued = card.card.issued.isoformat()
            writer.paragraph(
                format_text(
                    translate("SurveyReport", "Card {number} of {date}: on the next page."),
                    number=card_number,
                    date=issued,
                )
                if card_number
                else format_text(
                    translate("SurveyReport", "Card of {date}: on the next page."), date=issued
                )
            )
        writer.heading(translate("SurveyReport", "Signatures"))
        writer.signatures(signature_lines(card.card.observer if card else s.observer))
        if card is not None:
            extra.append(
                render_card(
                    card_print(card, step_deg=step_deg, number=card_number, previous=previous),
                    paper,
                )
            )
        return writer.finish(extra)


def _conditions(
    writer: ReportWriter, card: IssuedCard | None, log: Sequence[LogObservation]
) -> None:
    """Where and how the swing was made, as the card prints it (blank lines to fill in without a card).

    The position of the swing is the card's, as the adjuster wrote it, and the
    first observation's position as measured beside it: the two are printed
    together, never one in place of the other.
    """
    writer.heading(translate("SurveyReport", "Conditions of the swing"))
    conditions = card.card.conditions if card is not None else CardConditions()
    notes = card.card.notes if card is not None else ""
    lines = list(condition_lines(conditions, notes))
    observed = _first_position(log)
    if observed:
        lines = [
            (label, f"{value}; {observed}" if conditions.position else observed)
            if label == POSITION_LABEL
            else (label, value)
            for label, value in lines
        ]
    writer.fields([(translate("CardReport", label), value) for label, value in lines])


def _first_position(log: Sequence[LogObservation]) -> str:
    """``54°32.1'N 018°35.0'E (first observation, 2026-12-14 02:05:30Z)``, or '' when none has a position."""
    first = next((o for o in log if o.position is not None), None)
    if first is None or first.position is None:
        return ""
    where = format_position(first.position)
    if first.observed is None:
        return format_text(
            translate("SurveyReport", "{position} (first observation)"), position=where
        )
    return format_text(
        translate("SurveyReport", "{position} (first observation, {time})"),
        position=where,
        time=format_utc(first.observed),
    )


def _preparation(writer: ReportWriter, state: dict[str, object]) -> None:
    ticked = state.get("checklist") or {}
    if not isinstance(ticked, dict) or not ticked:
        return
    writer.heading(translate("SurveyReport", "Preparation"))
    for key, _ in CHECKLIST:
        writer.paragraph(("☑ " if ticked.get(key) else "☐ ") + checklist_text(key), size=8.5)


def _airy(writer: ReportWriter, state: dict[str, object], log: Sequence[LogObservation]) -> None:
    steps = state.get("airy") or []
    if not isinstance(steps, list) or not steps:
        if state.get("airy_skipped"):
            writer.heading(translate("SurveyReport", "Airy's sequence"))
            writer.paragraph(
                translate("SurveyReport", "Skipped: the correctors were left as they were.")
            )
        return
    writer.heading(translate("SurveyReport", "Airy's sequence"))
    rows = []
    for record in steps:
        step = AIRY_SEQUENCE[int(record["step"])]
        heading, coefficient, part = (
            f"{step.magnetic_deg:03.0f}° {step.name}",
            step.coefficient,
            translate("SurveyReport", "all")
            if step.fraction == 1.0
            else translate("SurveyReport", "half"),
        )
        positions = record.get("positions") or {}
        position = ""
        for value in positions.values():
            if isinstance(value, dict):
                position = ", ".join(
                    str(v)
                    for v in (
                        value.get("count"),
                        value.get("size"),
                        value.get("position"),
                        red_end_text(str(value.get("red_end"))) if value.get("red_end") else "",
                    )
                    if v
                )
            else:
                position = str(value)
        if record.get("adjusted") is False:
            moved = translate("SurveyReport", "not moved")
        elif record.get("confirmed"):
            moved = translate("SurveyReport", "set")
        else:
            moved = translate("SurveyReport", "under way")
        rows.append(
            [
                heading,
                format_heading(float(record["compass"]), 1),
                format_deviation(float(record["deviation"]), 2),
                coefficient,
                part,
                moved,
                position,
            ]
        )
    writer.table(
        [
            translate("SurveyReport", "Magnetic"),
            translate("SurveyReport", "Compass"),
            translate("SurveyReport", "Deviation"),
            translate("SurveyReport", "Corrects"),
            translate("SurveyReport", "Removes"),
            translate("SurveyReport", "Corrector"),
            translate("SurveyReport", "Position after the step"),
        ],
        rows,
        [20, 20, 20, 16, 16, 20, 68],
        size=7.5,
    )


def _swing_fit(writer: ReportWriter, log: Sequence[LogObservation]) -> None:
    observations = main_observations(log, "full", need_deviation=True)
    shore = shore_values(log)
    writer.heading(translate("SurveyReport", "Fit of the residual swing"))
    if not observations:
        writer.paragraph(translate("SurveyReport", "No residual swing was observed."))
        return
    try:
        with_force = bool(shore) and any(o.force for o in observations)
        fit = fit_swing(observations, sum(shore) / len(shore) if with_force else None)
    except CompassError as error:
        writer.paragraph(
            format_text(
                translate("SurveyReport", "The swing cannot be fitted: {error}."),
                error=error_text(error),
            )
        )
        return
    exact = fit.coefficients.degrees()
    harmonics = fit.harmonics.as_dict()
    classical = fit.classical.as_dict() if fit.classical else None
    rows = [
        [
            n,
            format_deviation(exact[n], 2),
            f"± {number(fit.std_deg[n], '.2f')}°" if fit.std_deg else "—",
            format_deviation(harmonics[n], 2),
            format_deviation(classical[n], 2) if classical else "—",
        ]
        for n in COEFFICIENT_NAMES
    ]
    writer.table(
        [
            "",
            translate("SurveyReport", "Exact"),
            translate("SurveyReport", "Std. error"),
            translate("SurveyReport", "Harmonics"),
            translate("SurveyReport", "Classical (8 headings)"),
        ],
        rows,
        [10, 25, 25, 25, 40],
        size=8.5,
        align=["left", "right", "right", "right", "right"],
    )
    if fit.lam is not None:
        k = ShieldingConstants.from_coefficients(fit.coefficients).as_dict()
        std = f" ± {number(fit.lambda_std, '.4f')}" if fit.lambda_std is not None else ""
        writer.paragraph(
            format_text(
                translate(
                    "SurveyReport",
                    "λ = {lam:.4f}{std} from the deflector (shore {shore:.2f}); "
                    "M {M:+.2f}°, N {N:.4f}, U {U:+.2f}°, V {V:.4f}.",
                ),
                lam=fit.lam,
                std=std,
                shore=sum(shore) / len(shore),
                M=k["M"],
                N=k["N"],
                U=k["U"],
                V=k["V"],
            )
        )
    if fit.sigma_deg is not None:
        writer.paragraph(
            format_text(
                translate(
                    "SurveyReport",
                    "σ of one deviation {sigma:.2f}° (%n degrees of freedom).",
                    None,
                    fit.dof,
                ),
                sigma=fit.sigma_deg,
            )
        )
    for warning in fit.warnings:
        writer.paragraph(f"⚠ {warning}", size=8.5)
    writer.table(
        [
            translate("SurveyReport", "Compass"),
            translate("SurveyReport", "Observed"),
            translate("SurveyReport", "Fitted"),
            translate("SurveyReport", "Residual"),
            translate("SurveyReport", "Standardised"),
            "",
        ],
        [
            [
                format_heading(r.compass_deg, 1),
                format_deviation(r.observed_deg, 2),
                format_deviation(r.fitted_deg, 2),
                format_deviation(r.residual_deg, 2),
                number(r.standardised, "+.1f"),
                translate("SurveyReport", "SUSPECT") if r.suspect else "",
            ]
            for r in fit.residuals
        ],
        [22, 22, 22, 22, 24, 20],
        size=7.5,
        align=["right", "right", "right", "right", "right", "left"],
    )
    writer.figure(55, lambda axes: residual_axes(axes, fit))


def _lambda(writer: ReportWriter, log: Sequence[LogObservation], card: IssuedCard | None) -> None:
    writer.heading("λ")
    observations = main_observations(log, "lambda", need_force=True)
    shore = shore_values(log)
    if not observations or not shore:
        writer.paragraph(translate("SurveyReport", "Not enough readings for λ."))
        return
    try:
        fit = fit_lambda(observations, shore, card.card.coefficients if card else None)
    except CompassError as error:
        writer.paragraph(
            format_text(
                translate("SurveyReport", "λ cannot be computed: {error}."), error=error_text(error)
            )
        )
        return
    std = (
        format_text(
            " ± {std:.4f} ({percent:.2f} %)", std=fit.lambda_std, percent=100 * fit.relative_std
        )
        if fit.lambda_std is not None and fit.relative_std is not None
        else ""
    )
    writer.paragraph(
        format_text(
            translate(
                "SurveyReport",
                "λ exact (eq. 4) = {lam:.4f}{std}; by the seed's mean ΣH_k/(nH) = {mean:.4f} "
                "({error:+.2f} %).",
            ),
            lam=fit.lam,
            std=std,
            mean=fit.lambda_mean,
            error=100 * fit.mean_error_rel,
        )
    )
    needs = 100 * LAMBDA_REQUIRED_REL
    writer.paragraph(
        format_text(
            translate(
                "SurveyReport",
                "Known well enough for single-heading updates (needs {needs:.1f} %).",
            )
            if fit.adequate
            else translate(
                "SurveyReport",
                "NOT known well enough for single-heading updates (needs {needs:.1f} %).",
            ),
            needs=needs,
        )
    )
    for warning in fit.warnings:
        writer.paragraph(f"⚠ {warning}", size=8.5)


def _update(writer: ReportWriter, card: IssuedCard | None) -> None:
    writer.heading(translate("SurveyReport", "B and C on one heading"))
    update = card.card.update if card else None
    if update is None:
        writer.paragraph(translate("SurveyReport", "The update was not finished."))
        return
    writer.table(
        ["", translate("SurveyReport", "Found now"), translate("SurveyReport", "Δ = card − now")],
        [
            ["B", format_deviation(update.found_B_deg, 2), format_deviation(update.delta_B_deg, 2)],
            ["C", format_deviation(update.found_C_deg, 2), format_deviation(update.delta_C_deg, 2)],
        ],
        [12, 30, 35],
        size=9,
        align=["left", "right", "right"],
    )
    writer.paragraph(card.card.notes if card else "")
