"""Entry parsing: every format people write, and a clear refusal of the rest."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from compass_gui.core import (
    InputError,
    format_deviation,
    format_heading,
    parse_deviation,
    parse_heading,
)
from compass_gui.core.angles import wrap180, wrap360


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("3.5", 3.5),
        ("-1.2", -1.2),
        ("+2", 2.0),
        ("3,5", 3.5),
        ("3.5E", 3.5),
        ("3.5e", 3.5),
        ("1.2 W", -1.2),
        ("E 3.5", 3.5),
        ("W1.2", -1.2),
        ("1°30'W", -1.5),
        ("1 30 W", -1.5),
        ("+2°15′", 2.25),
        ("2°15’", 2.25),
        ("−0.5", -0.5),  # typographic minus
        ("1°30'36\"E", 1.51),
        ("0°45′ east", 0.75),
        ("  0.0 ", 0.0),
        ("-0", 0.0),
        (".5", 0.5),
        (2, 2.0),
        (-1.25, -1.25),
    ],
)
def test_deviation_formats(text: str | float, expected: float) -> None:
    assert parse_deviation(text) == pytest.approx(expected, abs=1e-12)


@pytest.mark.parametrize(
    "text",
    [
        "",
        "   ",
        "abc",
        "3.5X",
        "3..5",
        "1.5 30",
        "1°60'",
        "1 30 70",
        "-3.5W",
        "+1E",
        "3.5EW",
        "°",
        "1'30°",
        "91",
        "nan",
        "inf",
    ],
)
def test_deviation_refusals_name_the_field_and_show_an_example(text: str) -> None:
    with pytest.raises(InputError) as caught:
        parse_deviation(text, "Deviation on 045°")
    message = str(caught.value)
    assert message.startswith("Deviation on 045°: ")
    assert caught.value.field == "Deviation on 045°"


def test_deviation_refusal_shows_an_example() -> None:
    with pytest.raises(InputError, match=r"like 3\.5, -1\.2, 3\.5E"):
        parse_deviation("3.5X")


def test_deviation_sign_and_letter_together_is_refused_with_a_reason() -> None:
    with pytest.raises(InputError, match="both a sign and E/W"):
        parse_deviation("-3.5W")


@pytest.mark.parametrize("value", [float("nan"), float("inf"), True, None, "1e5"])
def test_deviation_non_numbers(value: object) -> None:
    with pytest.raises(InputError):
        parse_deviation(value)  # type: ignore[arg-type]


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("045", 45.0),
        ("45", 45.0),
        ("045.5", 45.5),
        ("045°30'", 45.5),
        ("360", 0.0),
        ("0", 0.0),
        ("359.9", 359.9),
        (270, 270.0),
        ("12,5", 12.5),
    ],
)
def test_heading_formats(text: str | float, expected: float) -> None:
    assert parse_heading(text) == pytest.approx(expected)


@pytest.mark.parametrize("text", ["400", "-5", "45E", "N45E", "", "360.5", 361, -0.1, "x"])
def test_heading_refusals(text: str | float) -> None:
    with pytest.raises(InputError, match=r"^Compass heading: .*045"):
        parse_heading(text, "Compass heading")


def test_formatting() -> None:
    assert format_heading(5) == "005.0°"
    assert format_heading(359.96) == "000.0°"
    assert format_heading(45, 0) == "045°"
    assert format_heading(45.5, dm=True) == "045°30′"
    assert format_deviation(1.54) == "+1.5°"
    assert format_deviation(-1.5, style="letter") == "1.5° W"
    assert format_deviation(-1.5, style="dm") == "1°30′ W"
    assert format_deviation(0.02) == "0.0°"
    assert format_deviation(0.0, style="dm") == "0°00′"


@given(st.floats(-90.0, 90.0).map(lambda x: round(x, 2)))
def test_formatted_deviations_parse_back(value: float) -> None:
    for style in ("sign", "letter"):
        assert parse_deviation(format_deviation(value, 2, style=style)) == pytest.approx(
            value, abs=1e-9
        )  # type: ignore[arg-type]
    # degrees and minutes round to the minute
    assert parse_deviation(format_deviation(value, style="dm")) == pytest.approx(
        value, abs=1 / 120 + 1e-9
    )


@given(st.floats(-1e6, 1e6))
def test_wraps(value: float) -> None:
    assert 0.0 <= wrap360(value) < 360.0
    assert -180.0 < wrap180(value) <= 180.0
