"""The card and the report carry the conventional fields: conditions, residual, signatures, the mark."""

from __future__ import annotations

import datetime as dt
import math
import re
from dataclasses import replace
from pathlib import Path

import pytest
from matplotlib.figure import Figure

from compass_gui.core import ExactCoefficients, Ship
from compass_gui.core.model import DeviationModel
from compass_gui.core.records import (
    Card,
    CardConditions,
    Compass,
    IssuedCard,
    LogObservation,
    Survey,
    SurveyRecord,
    UpdateRecord,
    Vessel,
)
from compass_gui.core.single import single_heading_update
from compass_gui.report.card import TABLE_PT, Standing, card_print, card_standing, render_card
from compass_gui.report.page import write_pdf
from compass_gui.report.survey import render_report
from tests.report.pdf_tools import pdf_rows

SHIP = Ship.example("compensated")
WITHIN = ExactCoefficients.from_degrees(A=0.2, B=1.0, C=-0.8, D=0.5, E=0.1)  # at most about 1.7°
CONDITIONS = CardConditions(
    position="54°32'N 018°35'E, Gdynia roads",
    field_h_ut=17.2,
    field_z_ut=46.8,
    variation_deg=6.3,
    delta_source="leading line; gyrocompass",
    circuits="degaussing off; radar and wipers on and off, both observed",
    remarks="Cranes stowed fore and aft; no steel cargo; heel 0.5° to port",
)
VESSEL = Vessel("MV Conditions", "9074729")
COMPASS = Compass(1, serial="K-1")


def _document(card: Card, limit: float | None = 3.0) -> IssuedCard:
    """The card as issued under ``limit`` (recorded with it); None: a card that recorded none."""
    if limit is not None:
        card = replace(card, residual_tolerance_deg=limit)
    return IssuedCard(VESSEL, COMPASS, card, (), 2, (1, "2026-01-05"))


def _flat(path: Path, page: int | None = None) -> str:
    """The words as they sit on the page(s), line after line, every run of whitespace one space."""
    text = pdf_rows(path, page)
    return " ".join(text.split())


def _card_text(document: IssuedCard, tmp_path: Path, paper: str = "A4") -> str:
    path = tmp_path / f"card-{paper}.pdf"
    write_pdf([render_card(card_print(document), paper)], path)
    return _flat(path)


def _full(coefficients: ExactCoefficients = WITHIN, **extra: object) -> Card:
    return Card(
        1,
        dt.date(2026, 12, 13),
        "full",
        coefficients,
        0.88,
        observer="J. Kowalski",
        place="Gdynia",
        notes="Residual swing on 8 headings",
        **extra,  # type: ignore[arg-type]
    )


def _update(adjusted: bool, confirmed: bool | None = None) -> Card:
    storm = SHIP.with_correctors(dQ=math.radians(2.8) * SHIP.lam * SHIP.H)
    r = storm.readings_by_compass([10.0])
    result = single_heading_update(
        SHIP.coefficients(), SHIP.lam, 10.0, float(r.deviation_deg[0]), float(r.force[0]),
        r.shore_force,
    )  # fmt: skip
    record = UpdateRecord(
        10.0, float(r.deviation_deg[0]), float(r.force[0]), r.shore_force, result.B_deg,
        result.C_deg, result.delta_B_deg, result.delta_C_deg, adjusted, "transit",
        check_compass_deg=100.0 if confirmed is not None else None,
        check_deviation_deg=0.5 if confirmed is not None else None,
        table_change_deg=result.table_change_deg, tolerance_deg=1.0, check_confirmed=confirmed,
    )  # fmt: skip
    coefficients = WITHIN if adjusted else result.measured
    return Card(1, dt.date(2026, 12, 1), "update", coefficients, SHIP.lam, update=record)


def test_the_card_prints_its_conditions_residual_and_signature_lines(tmp_path: Path) -> None:
    document = _document(_full(conditions=CONDITIONS))
    text = _card_text(document, tmp_path)
    assert "Position of the swing: 54°32'N 018°35'E, Gdynia roads" in text
    assert "H 17.2 µT, Z 46.8 µT" in text and "dip" not in text  # Z known: no blank for the dip
    assert "Variation used: 6.3° E" in text
    assert "Deviation found by: leading line; gyrocompass" in text
    assert "Circuits: degaussing off; radar and wipers on and off, both observed" in text
    assert (
        "Changeable errors: Cranes stowed fore and aft; no steel cargo; heel 0.5° to port" in text
    )
    assert "Notes: Residual swing on 8 headings" in text
    largest, heading = DeviationModel(WITHIN).max_deviation()
    assert f"Largest residual deviation {abs(largest):.1f}° (limit 3°)" in text
    assert f"on compass heading {heading:03.0f}°: within the limit" in text
    for line in (
        "Compass adjuster",
        "Master",
        "Name: J. Kowalski",
        "Signature: ____",
        "Date: ____",
    ):
        assert line in text
    assert text.count("Signature: ") == 2 and text.count("Date: ___") == 2
    assert "NOT ADJUSTED" not in text and "PROVISIONAL" not in text
    assert "None" not in text


def test_empty_fields_are_lines_to_fill_in_by_hand(tmp_path: Path) -> None:
    text = _card_text(_document(Card(1, dt.date(2026, 12, 13), "full", WITHIN)), tmp_path)
    for label in (
        "Place",
        "Position of the swing",
        "Variation used",
        "Deviation found by",
        "Circuits",
        "Changeable errors",
        "Notes",
    ):
        assert re.search(rf"{label}: _{{10,}}", text), label
    assert "H _____ µT, Z _____ µT or dip _____°" in text
    assert "Name: ______" in text  # no adjuster recorded: both names to write in
    assert "None" not in text and "—" not in text.replace("DEVIATION CARD — card", "")


def test_the_dip_is_printed_when_it_is_what_is_known(tmp_path: Path) -> None:
    card = _full(conditions=CardConditions(field_h_ut=17.2, dip_deg=69.8))
    text = _card_text(_document(card), tmp_path)
    assert "H 17.2 µT, dip 69.8°" in text and "Z _" not in text


def test_an_unadjusted_update_is_marked_not_adjusted(tmp_path: Path) -> None:
    document = _document(_update(adjusted=False))
    standing = card_standing(document)
    assert standing.mark == "NOT ADJUSTED"
    text = _card_text(document, tmp_path)
    assert "NOT ADJUSTED" in text and "PROVISIONAL" not in text
    assert "the correctors were not moved" in text
    assert f"Largest residual deviation {standing.largest_deg:.1f}° (limit 3°)" in text


@pytest.mark.parametrize(
    ("card", "limit", "reason"),
    [
        (_update(adjusted=True), 3.0, "not yet confirmed by a check observation"),
        (_update(adjusted=True, confirmed=False), 3.0, "contradicts this card"),
        (_full(SHIP.coefficients()), 3.0, "exceeds the limit 3°"),  # a compensation beyond it
        (_full(), 1.5, "exceeds the limit 1.5°"),  # the card's own limit is the limit
    ],
)
def test_a_card_beyond_tolerance_is_marked_provisional(
    tmp_path: Path, card: Card, limit: float, reason: str
) -> None:
    document = _document(card, limit)
    text = _card_text(document, tmp_path)
    assert "PROVISIONAL" in text and "NOT ADJUSTED" not in text
    assert reason in text
    largest = card_standing(document).largest_deg
    assert f"Largest residual deviation {largest:.1f}° (limit {limit:g}°)" in text


def test_confirmed_update_and_a_card_within_tolerance_carry_no_mark() -> None:
    for card in (_update(adjusted=True, confirmed=True), _full()):
        assert card_standing(_document(card)).mark == ""
    # a card from a file: judged by the setting's default, the registry's 3°
    assert card_standing(_document(_full(SHIP.coefficients()), None)).limit_deg == 3.0


def test_a_value_just_beyond_the_limit_does_not_print_as_the_limit() -> None:
    beyond = Standing(3.04, 315.0, 3.0, "PROVISIONAL", "")
    assert "deviation 3.04° (limit 3°)" in beyond.statement and "BEYOND" in beyond.statement
    within = Standing(2.96, 315.0, 3.0, "", "")
    assert (
        "deviation 3.0° (limit 3°)" in within.statement and "within the limit" in within.statement
    )


def _table_fonts(figure: Figure, printed_rows: set[str]) -> list[float]:
    layer = next(a for a in figure.artists if hasattr(a, "_items"))
    return [item[3].get_size() for item in layer._items if item[2] in printed_rows]


@pytest.mark.parametrize("paper", ["A4", "Letter"])
@pytest.mark.parametrize("step", [10, 15])
def test_the_tables_are_printed_at_nine_points_or_more(paper: str, step: int) -> None:
    printed = card_print(_document(_update(adjusted=False), 3.0), step_deg=step)
    figure = render_card(printed, paper)
    texts = {text for row in (*printed.by_compass, *printed.by_magnetic) for text in row}
    texts |= {"Compass", "Dev.", "Magnetic"}
    sizes = _table_fonts(figure, texts)
    assert len(sizes) >= 2 * 3 * len(printed.by_compass)
    assert min(sizes) >= TABLE_PT >= 9.0


def test_the_card_is_one_page_on_letter_too(tmp_path: Path) -> None:
    document = _document(_update(adjusted=False))
    text = _card_text(document, tmp_path, "Letter")
    assert "NOT ADJUSTED" in text and "Largest residual deviation" in text and "Master" in text


def test_the_report_carries_the_same_fields_and_the_mark(tmp_path: Path) -> None:
    card = _update(adjusted=False)
    card = Card(**{**card.__dict__, "conditions": CONDITIONS})
    started = dt.datetime(2026, 12, 1, 6, 40)
    survey = SurveyRecord(
        VESSEL,
        COMPASS,
        Survey(1, "update", started, "finished", "Gdynia", "Second officer"),
        (LogObservation(1, "update", started, 10.0, 2.4, "transit", forces=(39.6,)),),
    )
    pages = render_report(survey, _document(card))
    path = tmp_path / "report.pdf"
    write_pdf(pages, path)
    body = _flat(path, page=0)  # the report's first page
    assert "NOT ADJUSTED" in body
    assert "Position of the swing: 54°32'N 018°35'E, Gdynia roads" in body
    assert "H 17.2 µT, Z 46.8 µT" in body and "Variation used: 6.3° E" in body
    assert "Circuits: degaussing off" in body and "Changeable errors: Cranes stowed" in body
    largest = card_standing(_document(card)).largest_deg
    assert f"Largest residual deviation {largest:.1f}° (limit 3°)" in body
    assert "Compass adjuster" in body and "Master" in body and body.count("Signature: ") == 2
    assert "None" not in body


def test_a_report_within_tolerance_has_no_mark(tmp_path: Path) -> None:
    started = dt.datetime(2026, 12, 13, 9, 0)
    survey = SurveyRecord(VESSEL, COMPASS, Survey(1, "full", started, "finished"), ())
    path = tmp_path / "report.pdf"
    write_pdf(render_report(survey, _document(_full(conditions=CONDITIONS))), path)
    text = _flat(path)
    assert "within the limit" in text
    assert "NOT ADJUSTED" not in text and "PROVISIONAL" not in text
