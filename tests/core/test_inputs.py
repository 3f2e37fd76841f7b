"""The CLI's input readers: every bad value is reported at its path."""

from __future__ import annotations

import pytest

from compass_gui.core import InputError
from compass_gui.core.inputs import (
    read_instrument_errors,
    read_lambda,
    read_model,
    read_observations,
    read_shore,
)
from compass_gui.core.json_fields import Field

COEFFICIENTS = {"A": 0.2, "B": 1.5, "C": -2.0, "D": 3.0, "E": 0.1}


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


def test_decimal_commas_in_lists_and_lambda_range() -> None:
    assert read_shore(Field(["44,8", 45], "shore_force")).mean == pytest.approx(44.9)
    assert read_lambda(Field(1.999, "lambda")) == 1.999
    for value in (0, -1, 2, 2.5, "nan", 1e308):
        with pytest.raises(InputError, match="^lambda: "):
            read_lambda(Field(value, "lambda"))
