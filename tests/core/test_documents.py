"""Reading JSON documents: every bad value is reported at its path."""

from __future__ import annotations

import pytest

from compass_gui.core import InputError
from compass_gui.core.documents import (
    Field,
    loads,
    read_instrument_errors,
    read_model,
    read_observations,
    read_shore,
)
from compass_gui.core.model import DeviationModel

COEFFICIENTS = {"A": 0.2, "B": 1.5, "C": -2.0, "D": 3.0, "E": 0.1}


def test_loads_refuses_nan_and_reports_syntax_errors_with_place() -> None:
    with pytest.raises(InputError, match="NaN is not a number"):
        loads('{"a": NaN}')
    with pytest.raises(InputError, match="line 2, column 1"):
        loads('{"a": 1,\n}')
    with pytest.raises(InputError, match="not text"):
        loads(b"\xff\xfe\x00")
    assert loads(b'\xef\xbb\xbf{"a": 1}') == {"a": 1}  # a BOM from Windows editors


def test_paths_in_messages() -> None:
    doc = Field(
        {"observations": [{"compass": 10, "deviation": 1}, {"compass": 400, "deviation": 1}]}
    )
    with pytest.raises(InputError, match=r"^observations\[1\]\.compass: 400° is outside 0–360"):
        read_observations(doc["observations"], deviation=True, force=False)
    doc = Field({"observations": [{"compass": "abc", "deviation": 1}]})
    with pytest.raises(InputError, match=r"^observations\[0\]\.compass: cannot read 'abc'"):
        read_observations(doc["observations"], deviation=True, force=False)
    doc = Field({"observations": [{"compass": 10}]})
    with pytest.raises(InputError, match=r"^observations\[0\]\.deviation: is missing"):
        read_observations(doc["observations"], deviation=True, force=False)
    doc = Field({"observations": [{"compass": 10, "deviation": "1.5E", "force": 0}]})
    with pytest.raises(InputError, match=r"^observations\[0\]\.force: must be positive"):
        read_observations(doc["observations"], deviation=True, force=False)


def test_strings_in_any_accepted_format() -> None:
    doc = Field({"observations": [{"compass": "045", "deviation": "1°30'W", "force": "41,5"}]})
    (obs,) = read_observations(doc["observations"], deviation=True, force=True)
    assert (obs.compass_deg, obs.deviation_deg, obs.force) == (45.0, -1.5, 41.5)


@pytest.mark.parametrize(
    ("value", "message"),
    [
        (True, "truth value"),
        (None, "is missing"),
        ([1], "a list"),
        ("x", "expected a number"),
    ],
)
def test_coefficient_values(value: object, message: str) -> None:
    doc = Field({"coefficients": {**COEFFICIENTS, "B": value}})
    with pytest.raises(InputError, match=message):
        read_model(doc)


def test_model_from_three_card_forms() -> None:
    exact = read_model(Field({"coefficients": COEFFICIENTS}))
    old = read_model(Field({"harmonics": exact.harmonics().as_dict()}))
    assert old.coefficients.as_array() == pytest.approx(exact.coefficients.as_array(), abs=1e-12)
    table = exact.table_by_compass([float(h) for h in range(0, 360, 15)])
    rows = [
        {"compass": float(c), "deviation": float(d)}
        for c, d in zip(table.heading_deg, table.deviation_deg, strict=True)
    ]
    from_table = read_model(Field({"table": rows}))
    assert from_table.coefficients.as_array() == pytest.approx(
        exact.coefficients.as_array(), abs=1e-12
    )
    with pytest.raises(InputError, match='needs "coefficients"'):
        read_model(Field({}))
    with pytest.raises(InputError, match="no compass could settle"):
        read_model(Field({"coefficients": {**COEFFICIENTS, "B": 70}}))


def test_shore_and_sigma() -> None:
    assert read_shore(Field([40, 42], "shore_force")).mean == 41.0
    with pytest.raises(InputError, match="shore_force"):
        read_shore(Field(-1, "shore_force"))
    errors = read_instrument_errors(Field({"deviation": 0.3}))
    assert errors.deviation_deg == 0.3 and errors.force_rel == 0.01
    with pytest.raises(InputError, match="write 1 % as 0.01"):
        read_instrument_errors(Field({"force": 1}, "sigma"))


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ('{"a": 1e400}', "a: the number is too large"),
        ('{"a": [1, ' + "9" * 400 + "]}", r"a\[1\]: a number of 400 digits"),
        ('{"a": ' + "1" * 5000 + "}", "a: a number of 5000 digits"),
        ('{"c": {"A": 1, "A": 2}}', "duplicate key 'A' in c"),
    ],
)
def test_loads_refuses_overflow_and_duplicate_keys(text: str, message: str) -> None:
    with pytest.raises(InputError, match=message):
        loads(text)


def test_decimal_commas_in_lists_and_lambda_range() -> None:
    assert read_shore(Field(["44,8", 45], "shore_force")).mean == pytest.approx(44.9)
    from compass_gui.core.documents import read_lambda

    assert read_lambda(Field(1.999, "lambda")) == 1.999
    for value in (0, -1, 2, 2.5, "nan", 1e308):
        with pytest.raises(InputError, match="^lambda: "):
            read_lambda(Field(value, "lambda"))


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
    from compass_gui.core.documents import card_from_document

    with pytest.raises(InputError, match=message):
        card_from_document(Field({**CARD, **change}))


def test_exported_card_with_harmonics_and_an_old_table() -> None:
    from compass_gui.core.documents import card_from_document, old_table_departure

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
