"""The decimal comma: what the formatters write in a language with one, the parsers read back.

The GUI installs ',' for Russian and Polish; compass-cli never installs one,
so it writes '.'. Either way a number typed with a comma reads as one typed
with a point, and a comma between two coordinates still separates them.
"""

from __future__ import annotations

from collections.abc import Iterator

import pytest
from hypothesis import given
from hypothesis import strategies as st

from compass_gui.core import i18n
from compass_gui.core.angles import (
    format_deviation,
    format_gyro_error,
    format_heading,
    parse_deviation,
    parse_gyro_error,
    parse_heading,
    parse_signed_angle,
)
from compass_gui.core.errors import InputError, error_text
from compass_gui.core.position import Position, format_position, parse_position


@pytest.fixture
def comma() -> Iterator[None]:
    """The decimal comma installed for the test; the point again afterwards, whatever happens."""
    i18n.install(None, ",")
    try:
        yield
    finally:
        i18n.install(None, ".")


class with_comma:  # noqa: N801 - used as a function: ``with with_comma():``
    """The decimal comma inside a hypothesis test (a function-scoped fixture is not reset per example)."""

    def __enter__(self) -> None:
        i18n.install(None, ",")

    def __exit__(self, *exc: object) -> None:
        i18n.install(None, ".")


headings = st.floats(0.0, 360.0, exclude_max=True, allow_nan=False)
deviations = st.floats(-90.0, 90.0, allow_nan=False)
gyro_errors = st.floats(-9.9, 9.9, allow_nan=False)
decimals = st.integers(0, 3)


def test_the_formatters_write_the_comma_installed(comma: None) -> None:
    assert format_heading(45.5) == "045,5°"
    assert format_heading(45.5, dm=True) == "045°30′"
    assert format_deviation(1.5) == "+1,5°"
    assert format_deviation(-1.5, style="letter") == "1,5° W"
    assert format_deviation(-1.5, style="dm") == "1°30′ W"
    assert format_deviation(0.01) == "0,0°"
    assert format_gyro_error(0.4) == "0,4° low"
    assert format_gyro_error(-1.25, 2) == "1,25° high"
    assert format_position(Position(54.375, 18.6666667)) == "54°22,5'N 018°40,0'E"


def test_without_a_language_the_point_stays() -> None:
    assert format_heading(45.5) == "045.5°"
    assert format_deviation(-1.5, style="letter") == "1.5° W"
    assert format_position(Position(53.43, 14.55)) == "53°25.8'N 014°33.0'E"


@given(headings, decimals)
def test_a_heading_written_with_a_comma_reads_back(heading: float, places: int) -> None:
    with with_comma():
        text = format_heading(heading, places)
    assert parse_heading(text) == pytest.approx(round(heading, places) % 360.0, abs=1e-9)


@given(headings)
def test_a_heading_in_degrees_and_minutes_reads_back(heading: float) -> None:
    with with_comma():
        text = format_heading(heading, dm=True)
    assert abs(((parse_heading(text) - heading + 180.0) % 360.0) - 180.0) <= 0.5 / 60 + 1e-9


@given(deviations, decimals, st.sampled_from(["sign", "letter"]))
def test_a_deviation_written_with_a_comma_reads_back(value: float, places: int, style: str) -> None:
    with with_comma():
        text = format_deviation(value, places, style=style)  # type: ignore[arg-type]
    assert parse_deviation(text) == pytest.approx(round(value, places), abs=1e-9)
    assert parse_signed_angle(text) == pytest.approx(round(value, places), abs=1e-9)


@given(deviations)
def test_a_deviation_in_degrees_and_minutes_reads_back(value: float) -> None:
    with with_comma():
        text = format_deviation(value, style="dm")
    assert parse_deviation(text) == pytest.approx(value, abs=0.5 / 60 + 1e-9)


@given(gyro_errors, st.integers(1, 2))
def test_a_gyro_error_written_with_a_comma_reads_back(value: float, places: int) -> None:
    with with_comma():
        text = format_gyro_error(value, places)
    assert parse_gyro_error(text) == pytest.approx(round(value, places), abs=1e-9)


@given(
    st.floats(-90.0, 90.0, allow_nan=False),
    st.floats(-180.0, 180.0, allow_nan=False),
    st.integers(0, 3),
)
def test_a_position_written_with_a_comma_reads_back(lat: float, lon: float, places: int) -> None:
    position = Position(lat, lon)
    with with_comma():
        text = format_position(position, places)
    with_point = format_position(position, places)
    assert text.replace(",", ".") == with_point
    read = parse_position(text)
    assert read == parse_position(with_point)
    tolerance = 0.5 / 60 / 10**places + 1e-9
    assert read.lat_deg == pytest.approx(lat, abs=tolerance)
    assert read.lon_deg == pytest.approx(lon, abs=tolerance)


@given(st.floats(0.0, 359.9, allow_nan=False).map(lambda x: round(x, 1)))
def test_a_heading_typed_with_a_comma_reads_like_one_with_a_point(value: float) -> None:
    point = f"{value:05.1f}"
    assert parse_heading(point.replace(".", ",")) == parse_heading(point)


@given(
    st.floats(0.0, 89.9, allow_nan=False).map(lambda x: round(x, 2)),
    st.sampled_from(["{}", "-{}", "+{}", "{}E", "{} W", "E {}", "{}°W"]),
)
def test_a_deviation_typed_with_a_comma_reads_like_one_with_a_point(
    value: float, shape: str
) -> None:
    point = shape.format(f"{value:.2f}")
    assert parse_signed_angle(point.replace(".", ",")) == parse_signed_angle(point)


@given(
    st.floats(0.0, 9.9, allow_nan=False).map(lambda x: round(x, 1)),
    st.sampled_from(["{} low", "{}L", "{} high", "{}H", "+{}", "-{}", "{}E", "{}W"]),
)
def test_a_gyro_error_typed_with_a_comma_reads_like_one_with_a_point(
    value: float, shape: str
) -> None:
    point = shape.format(f"{value:.1f}")
    assert parse_gyro_error(point.replace(".", ",")) == parse_gyro_error(point)


@pytest.mark.parametrize(
    ("comma_text", "point_text"),
    [
        ("045,5", "045.5"),
        ("1,5° W", "1.5° W"),
        ("1°30,5'W", "1°30.5'W"),
    ],
)
def test_examples_of_the_decimal_comma(comma_text: str, point_text: str) -> None:
    assert parse_signed_angle(comma_text) == parse_signed_angle(point_text)


def test_a_gyro_error_with_a_comma() -> None:
    assert parse_gyro_error("0,4 low") == 0.4
    assert parse_gyro_error("0,4 high") == -0.4


@pytest.mark.parametrize(
    ("text", "lat", "lon"),
    [
        ("54°22,5′N 018°40,0′E", 54.375, 18 + 40 / 60),
        ("54°22,5'N, 018°40,0'E", 54.375, 18 + 40 / 60),
        ("54°22'N, 018°40'E", 54 + 22 / 60, 18 + 40 / 60),  # the comma between them
        ("54 22,5 N 18 40 E", 54.375, 18 + 40 / 60),
        ("53,43 14,55", 53.43, 14.55),
        ("53,43; 14,55", 53.43, 14.55),
        ("-33,8688, 151,2093", -33.8688, 151.2093),
        ("53.43,14.55", 53.43, 14.55),  # a point already: the comma separates
        ("53.43, 14.55", 53.43, 14.55),
        ("N53°25,8' E014°33'", 53.43, 14.55),
    ],
)
def test_a_position_with_decimal_commas(text: str, lat: float, lon: float) -> None:
    read = parse_position(text)
    assert read.lat_deg == pytest.approx(lat, abs=1e-9)
    assert read.lon_deg == pytest.approx(lon, abs=1e-9)


def test_an_error_stays_english_with_a_point_and_is_shown_with_the_comma(comma: None) -> None:
    with pytest.raises(InputError) as caught:
        parse_deviation("95,5")
    assert str(caught.value) == "deviation: 95.5° is beyond ±90°; check the reading"
    assert error_text(caught.value) == "deviation: 95,5° is beyond ±90°; check the reading"
