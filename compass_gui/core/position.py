"""Positions and times as navigators write them.

Positions: latitude then longitude, each with its hemisphere as a letter
(before or after) or as a sign (north and east positive), in degrees,
degrees and decimal minutes, or degrees, minutes and seconds::

    53°25.8'N 014°33.0'E     53 25.8 N, 14 33.0 E     N53°25.8' E014°33'
    53.43 14.55              -33.8688 151.2093        33°52'08"S 151°12'33"E

Times: an ISO date and time in UTC (``2026-12-14T02:05:00Z``, ``2026-12-14
02:05``, seconds optional) or with its zone (``2026-12-14 03:05+01:00``); a
time without a zone is UTC only when the caller says so (a local time needs
its zone: a wrong hour is 15° of the sun's hour angle).

Anything else is refused with an :class:`InputError` that names the field
and shows an example.

>>> parse_position("53°25.8'N 014°33.0'E")
Position(lat_deg=53.43, lon_deg=14.55)
>>> format_position(Position(53.43, 14.55))
"53°25.8'N 014°33.0'E"
"""

from __future__ import annotations

import datetime as dt
import math
import re
from dataclasses import dataclass

from compass_gui.core.angles import EMPTY_MESSAGE, UNREADABLE_MESSAGE, clean_text, parse_magnitude
from compass_gui.core.errors import InputError
from compass_gui.core.i18n import QT_TRANSLATE_NOOP, number

__all__ = [
    "POSITION_EXAMPLE",
    "TIME_EXAMPLE",
    "Position",
    "format_position",
    "format_utc",
    "parse_latitude",
    "parse_longitude",
    "parse_position",
    "parse_utc",
]

POSITION_EXAMPLE = QT_TRANSLATE_NOOP(
    "InputError", "53°25.8'N 014°33.0'E, 53 25.8 N 14 33.0 E or 53.43 14.55"
)
TIME_EXAMPLE = QT_TRANSLATE_NOOP(
    "InputError", "2026-12-14 02:05Z, 2026-12-14T02:05:30Z or 2026-12-14 03:05+01:00"
)
_LATITUDE_EXAMPLE = QT_TRANSLATE_NOOP("InputError", "53°25.8'N, 53 25.8 N or 53.43")
_LONGITUDE_EXAMPLE = QT_TRANSLATE_NOOP("InputError", "014°33.0'E, 14 33.0 E or 14.55")
_EXPECTED_TEXT = QT_TRANSLATE_NOOP("InputError", "expected a text like {example}, got {value!r}")


@dataclass(frozen=True)
class Position:
    """A position on the earth: latitude north +, longitude east +, degrees."""

    lat_deg: float
    lon_deg: float

    def __post_init__(self) -> None:
        if not (math.isfinite(self.lat_deg) and -90.0 <= self.lat_deg <= 90.0):
            raise InputError(
                QT_TRANSLATE_NOOP("InputField", "latitude"),
                QT_TRANSLATE_NOOP("InputError", "{value} is not between 90°S and 90°N"),
                value=self.lat_deg,
            )
        if not (math.isfinite(self.lon_deg) and -180.0 <= self.lon_deg <= 180.0):
            raise InputError(
                QT_TRANSLATE_NOOP("InputField", "longitude"),
                QT_TRANSLATE_NOOP("InputError", "{value} is not between 180°W and 180°E"),
                value=self.lon_deg,
            )

    def __str__(self) -> str:
        return format_position(self)


# one coordinate: an optional hemisphere letter before or after, an optional sign
_COORDINATE = r"[NSEWnsew]?\s*[+-]?\s*\d[\d\s.°'\"]*?(?:\s*[NSEWnsew])?"
_TWO = re.compile(rf"^\s*(?P<a>{_COORDINATE})\s*(?:[,;/]\s*|\s+)(?P<b>{_COORDINATE})\s*$")


def _coordinate(
    text: str, field: str, positive: str, negative: str, limit: float, example: str
) -> float:
    """One latitude or longitude: a magnitude with a hemisphere letter or a sign, not both."""
    cleaned = clean_text(text)
    if not cleaned:
        raise InputError(field, EMPTY_MESSAGE, example=example)
    letter = ""
    body = cleaned
    if body[0].upper() in "NSEW":
        letter, body = body[0].upper(), body[1:].strip()
    elif body[-1].upper() in "NSEW":
        letter, body = body[-1].upper(), body[:-1].strip()
    if letter and letter not in (positive, negative):
        wrong = (
            QT_TRANSLATE_NOOP(
                "InputError", "{text!r}: a latitude is N or S; write it like {example}"
            )
            if positive == "N"
            else QT_TRANSLATE_NOOP(
                "InputError", "{text!r}: a longitude is E or W; write it like {example}"
            )
        )
        raise InputError(field, wrong, text=text, example=example)
    sign = 1.0
    if body[:1] in ("+", "-"):
        if letter:
            raise InputError(
                field,
                QT_TRANSLATE_NOOP(
                    "InputError", "{text!r} has both a sign and {letter}; give one, like {example}"
                ),
                text=text,
                letter=letter,
                example=example,
            )
        sign = -1.0 if body[0] == "-" else 1.0
        body = body[1:].strip()
    magnitude = parse_magnitude(body)
    if magnitude is None:
        raise InputError(field, UNREADABLE_MESSAGE, text=text, example=example)
    value = sign * magnitude * (-1.0 if letter == negative else 1.0)
    if abs(value) > limit:
        raise InputError(
            field,
            QT_TRANSLATE_NOOP(
                "InputError", "{text!r} is beyond {limit:g}°; write it like {example}"
            ),
            text=text,
            limit=limit,
            example=example,
        )
    return value + 0.0


def parse_latitude(
    text: str | float, field: str = QT_TRANSLATE_NOOP("InputField", "latitude")
) -> float:
    """A latitude, north positive: ``53°25.8'N``, ``53 25.8 N``, ``S33.5``, ``-33.5``."""
    if not isinstance(text, str):
        return Position(_number(text, field), 0.0).lat_deg
    return _coordinate(text, field, "N", "S", 90.0, _LATITUDE_EXAMPLE)


def parse_longitude(
    text: str | float, field: str = QT_TRANSLATE_NOOP("InputField", "longitude")
) -> float:
    """A longitude, east positive: ``014°33.0'E``, ``14 33 E``, ``W5.5``, ``-5.5``."""
    if not isinstance(text, str):
        return Position(0.0, _number(text, field)).lon_deg
    return _coordinate(text, field, "E", "W", 180.0, _LONGITUDE_EXAMPLE)


def _number(value: object, field: str) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise InputError(
            field,
            QT_TRANSLATE_NOOP(
                "InputError", "expected a number or a text like {example}, got {value!r}"
            ),
            example=POSITION_EXAMPLE,
            value=value,
        )
    return float(value)


def _split(cleaned: str) -> tuple[str, str] | None:
    """The latitude's and the longitude's text: at a hemisphere letter, a comma, or the space between."""
    letters = [m for m in re.finditer(r"[NSns]", cleaned)]
    if len(letters) == 1:  # "53 25.8 N 14 33 E" or "N53 25.8 E14 33"
        at = letters[0]
        if at.start() == 0 or cleaned[: at.start()].strip() == "":
            east = re.search(r"[EWew]", cleaned)
            if east is None:
                return None
            return cleaned[: east.start()].strip(), cleaned[east.start() :].strip()
        return cleaned[: at.end()].strip(), cleaned[at.end() :].strip(" ,;/")
    match = _TWO.match(cleaned)
    if match is None:
        return None
    return match.group("a").strip(), match.group("b").strip()


def _decimal_commas(text: str) -> str:
    """A comma between two digits as a decimal point, unless the number before it has one already.

    ``53°22,5'N`` is 22.5 minutes, ``53,43 14,55`` two decimal degrees; but in
    ``53.43,14.55`` the comma separates the latitude from the longitude.
    """
    out: list[str] = []
    has_point = False  # the number being read has its decimal point already
    for index, char in enumerate(text):
        if (
            char == ","
            and 0 < index < len(text) - 1
            and text[index - 1].isdigit()
            and text[index + 1].isdigit()
        ):
            out.append(", " if has_point else ".")
            has_point = not has_point
            continue
        if char == ".":
            has_point = True
        elif not char.isdigit():
            has_point = False
        out.append(char)
    return "".join(out)


def parse_position(text: str, field: str = QT_TRANSLATE_NOOP("InputField", "position")) -> Position:
    """A position as navigators write it (see the module's examples); InputError naming the part.

    A comma between two digits is a decimal comma; one elsewhere separates the
    latitude from the longitude:

    >>> parse_position("54°22,5'N, 018°40,0'E")
    Position(lat_deg=54.375, lon_deg=18.666666666666668)
    >>> parse_position("53,43 14,55") == parse_position("53.43,14.55")
    True
    """
    if not isinstance(text, str):
        raise InputError(field, _EXPECTED_TEXT, example=POSITION_EXAMPLE, value=text)
    cleaned = clean_text(_decimal_commas(text))
    if not cleaned:
        raise InputError(field, EMPTY_MESSAGE, example=POSITION_EXAMPLE)
    parts = _split(cleaned)
    if parts is None or not all(parts):
        raise InputError(field, UNREADABLE_MESSAGE, text=text, example=POSITION_EXAMPLE)
    latitude, longitude = parts
    if re.search(r"[EWew]", latitude) and re.search(r"[NSns]", longitude):
        raise InputError(
            field,
            QT_TRANSLATE_NOOP(
                "InputError", "{text!r}: give the latitude first, then the longitude"
            ),
            text=text,
        )
    return Position(
        parse_latitude(latitude, f"{field}: latitude"),
        parse_longitude(longitude, f"{field}: longitude"),
    )


def _dm(value: float, degree_digits: int, minute_decimals: int) -> str:
    minutes = round(abs(value) * 60.0, minute_decimals)
    degrees, minutes = divmod(minutes, 60.0)
    shown = number(minutes, f"0{3 + minute_decimals}.{minute_decimals}f")
    return f"{int(degrees):0{degree_digits}d}°{shown}'"


def format_position(position: Position, minute_decimals: int = 1) -> str:
    """``53°25.8'N 014°33.0'E``: degrees and decimal minutes, as on a chart."""
    lat = _dm(position.lat_deg, 2, minute_decimals) + ("S" if position.lat_deg < 0 else "N")
    lon = _dm(position.lon_deg, 3, minute_decimals) + ("W" if position.lon_deg < 0 else "E")
    return f"{lat} {lon}"


_TIME = re.compile(
    r"^(?P<date>\d{4}-\d{2}-\d{2})[T\s]+(?P<time>\d{1,2}:\d{2}(?::\d{2}(?:\.\d+)?)?)\s*"
    r"(?P<zone>Z|UTC|GMT|[+-]\d{2}:?\d{2})?$",
    re.IGNORECASE,
)


def parse_utc(
    text: str, field: str = QT_TRANSLATE_NOOP("InputField", "time"), *, assume_utc: bool = True
) -> dt.datetime:
    """A time as an aware UTC datetime: ``2026-12-14 02:05Z``, ``…T02:05:30``, ``… 03:05+01:00``.

    Without a zone the time is taken as UTC when ``assume_utc`` (the field
    says UTC), else refused: a local time needs its zone.
    """
    if not isinstance(text, str):
        raise InputError(field, _EXPECTED_TEXT, example=TIME_EXAMPLE, value=text)
    match = _TIME.match(text.strip())
    if match is None:
        raise InputError(field, UNREADABLE_MESSAGE, text=text, example=TIME_EXAMPLE)
    zone = (match.group("zone") or "").upper()
    if not zone and not assume_utc:
        raise InputError(
            field,
            QT_TRANSLATE_NOOP(
                "InputError", "{text!r} has no zone; add Z for UTC or the zone, like {example}"
            ),
            text=text,
            example=TIME_EXAMPLE,
        )
    clock = match.group("time")
    if len(clock.split(":")[0]) == 1:
        clock = "0" + clock
    try:
        naive = dt.datetime.fromisoformat(f"{match.group('date')}T{clock}")
    except ValueError:
        raise InputError(
            field,
            QT_TRANSLATE_NOOP(
                "InputError", "{text!r} is not a real date and time; write it like {example}"
            ),
            text=text,
            example=TIME_EXAMPLE,
        ) from None
    if zone in ("", "Z", "UTC", "GMT"):
        offset = dt.timedelta(0)
    else:
        digits = zone.replace(":", "")
        hours, minutes = int(digits[1:3]), int(digits[3:5])
        if hours > 14 or minutes >= 60:
            raise InputError(
                field,
                QT_TRANSLATE_NOOP(
                    "InputError", "{zone} is not a time zone; write it like {example}"
                ),
                zone=zone,
                example=TIME_EXAMPLE,
            )
        offset = dt.timedelta(hours=hours, minutes=minutes) * (-1 if digits[0] == "-" else 1)
    when = naive.replace(tzinfo=dt.timezone(offset)).astimezone(dt.UTC)
    if not 1900 <= when.year <= 2100:
        raise InputError(
            field, QT_TRANSLATE_NOOP("InputError", "{text!r} is outside 1900–2100"), text=text
        )
    return when


def format_utc(when: dt.datetime) -> str:
    """``2026-12-14 02:05:30Z`` (an aware time in UTC; a naive one is taken as UTC)."""
    if when.tzinfo is not None:
        when = when.astimezone(dt.UTC)
    return when.strftime("%Y-%m-%d %H:%M:%SZ")
