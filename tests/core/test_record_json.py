"""Cards and surveys as JSON files: refused with a reason, and read back as they were written."""

from __future__ import annotations

import datetime as dt

import pytest

from compass_gui.core import InputError
from compass_gui.core.coefficients import ExactCoefficients
from compass_gui.core.inputs import old_table_departure, read_model
from compass_gui.core.json_fields import Field
from compass_gui.core.model import DeviationModel
from compass_gui.core.record_json import (
    card_from_document,
    card_to_document,
    survey_from_document,
    survey_to_document,
)
from compass_gui.core.records import (
    Card,
    Compass,
    IssuedCard,
    LogObservation,
    Survey,
    SurveyRecord,
    Vessel,
)
from compass_gui.core.swing import Observation

COEFFICIENTS = {"A": 0.2, "B": 1.5, "C": -2.0, "D": 3.0, "E": 0.1}


CARD = {
    "vessel": {"name": "MV Test"},
    "compass": {},
    "date": "2026-12-13",
    "coefficients": COEFFICIENTS,
}


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"version": 2}, "newer compass_gui; update the program"),
        ({"version": 0}, "not a version"),
        ({"version": "1"}, "version number"),
        ({"date": "1899-12-31"}, "outside 1900–2100"),
        ({"valid_until": "2101-01-01"}, "outside 1900–2100"),
        ({"update": 2.0}, "update: expected an object"),
        ({"correctors": {"b_magnets": 5}}, "correctors.b_magnets: expected an object"),
        ({"correctors": {"b_magnets": {"count": "x"}}}, "correctors.b_magnets.count"),
        ({"number": 1e308}, "number: expected a whole number"),
        ({"harmonics": {**COEFFICIENTS, "B": 9.0}}, "harmonics.B: .* contradicts"),
        ({"table": [{"compass": 90, "deviation": 9}]}, r"table\[0\].deviation: .* contradicts"),
    ],
)
def test_card_documents_refused_with_a_reason(change: dict[str, object], message: str) -> None:
    with pytest.raises(InputError, match=message):
        card_from_document(Field({**CARD, **change}))


def test_exported_card_with_harmonics_and_an_old_table() -> None:
    exact = read_model(Field({"coefficients": COEFFICIENTS}))
    card = card_from_document(Field({**CARD, "harmonics": exact.harmonics().as_dict()}))
    assert card.table == ()
    rows = [{"compass": h, "deviation": 1.0} for h in range(0, 360, 45)]
    rows[2]["deviation"] = 3.0
    old = card_from_document(
        Field({**{k: v for k, v in CARD.items() if k != "coefficients"}, "table": rows})
    )
    assert len(old.table) == 8
    departure = old_table_departure(old.table, DeviationModel(old.card.coefficients))
    assert departure.compass_deg == 90.0 and departure.largest_deg > 0.5
    assert departure.warning and "check it" in departure.warning


def test_a_card_comes_back_from_its_file_as_it_was_written() -> None:
    card = Card(
        None,
        dt.date(2026, 12, 13),
        "full",
        ExactCoefficients.from_degrees(**COEFFICIENTS),
        0.87,
        observer="A. Adjuster",
    )
    issued = IssuedCard(
        Vessel("MV Test", "9074729"),
        Compass(None, serial="7"),
        card,
        (Observation(0.0, -1.0), Observation(90.0, 2.0, 41.0)),
        2,
        (1, "2025-12-13"),
    )
    back = card_from_document(Field(card_to_document(issued)))
    assert back.card.coefficients.as_array() == pytest.approx(card.coefficients.as_array())
    assert (back.vessel, back.compass, back.observations) == (
        issued.vessel,
        issued.compass,
        issued.observations,
    )
    assert (back.number, back.previous, back.card.lam) == (2, (1, "2025-12-13"), 0.87)


def test_a_survey_file_lists_its_main_phase_and_keeps_the_log() -> None:
    started = dt.datetime(2026, 12, 13, 9, 30)
    log = (
        LogObservation(None, "ship", started, 0.0, forces=(40.0, 40.5)),
        LogObservation(None, "shore", started, forces=(44.5,)),
        LogObservation(None, "ship", started, 90.0, forces=(39.0,), withdrawn=True),
    )
    record = SurveyRecord(
        Vessel("MV Test"), Compass(None), Survey(None, "lambda", started, "finished"), log
    )
    document = survey_to_document(record)
    assert document["observations"] == [{"compass": 0.0, "force": 40.25}]
    assert document["shore_force"] == [44.5]
    back = survey_from_document(Field(document))
    assert back.log == log and back.survey.kind == "lambda"
