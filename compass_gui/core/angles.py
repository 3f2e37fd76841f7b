"""Reading and writing the angles people enter: headings, deviations, variation.

Conventions (DOMAIN.md): headings clockwise from north, 0 ≤ h < 360;
deviation and variation easterly positive.

Accepted entry formats, as seamen write them::

    3.5   -1.2   +2   3,5   3.5E   1.2 W   E 3.5   1°30'W   1 30 W
    +2°15′   1°30'15"   045   45   045.5   045°30'

and gyro errors as navigators write them (true = gyro + error)::

    0.4 low   0.4L   0.4E   +0.4   (add)      0.4 high   0.4H   0.4W   -0.4   (subtract)

Anything else is refused with an :class:`InputError` that names the field and
shows an example of what is accepted.

>>> parse_deviation("1°30'W")
-1.5
>>> parse_heading("045")
45.0
>>> format_deviation(-1.5, style="letter")
'1.5° W'
"""

from __future__ import annotations

import math
import re
from typing import Literal

import numpy as np

from compass_gui.core.errors import InputError
from compass_gui.core.i18n import QT_TRANSLATE_NOOP, number

__all__ = [
    "DEVIATION_EXAMPLE",
    "EMPTY_MESSAGE",
    "GYRO_ERROR_CONVENTION",
    "GYRO_ERROR_EXAMPLE",
    "GYRO_ERROR_LIMIT_DEG",
    "HEADING_EXAMPLE",
    "UNREADABLE_MESSAGE",
    "angle_difference",
    "clean_text",
    "format_deviation",
    "format_gyro_error",
    "format_heading",
    "heading_value",
    "parse_deviation",
    "parse_gyro_error",
    "parse_heading",
    "parse_magnitude",
    "parse_signed_angle",
    "wrap180",
    "wrap360",
    "wrap360_array",
]

HEADING_EXAMPLE = QT_TRANSLATE_NOOP("InputError", "045, 45, 045.5 or 045°30'")
DEVIATION_EXAMPLE = QT_TRANSLATE_NOOP("InputError", "3.5, -1.2, 3.5E, 1.2 W or 1°30'W")
GYRO_ERROR_EXAMPLE = QT_TRANSLATE_NOOP(
    "InputError", "0.4 low, 0.4L, 0.4 high, 0.4H, +0.4, -0.4, 0.4E or 0.4W"
)
# The one statement of the gyro error's sign: the error is what is added to the gyro's reading.
GYRO_ERROR_CONVENTION = "gyro reads low → add"  # true = gyro + error
# A gyro further off than this is not settled (or not working): not one to find a deviation with.
GYRO_ERROR_LIMIT_DEG = 10.0

AngleStyle = Literal["sign", "letter", "dm"]

# Typographic variants people paste from documents, mapped to what we parse.
_NORMALISE = str.maketrans(
    {
        "\u2212": "-",  # minus sign
        "\u2013": "-",  # en dash
        "\u2012": "-",
        "\u2032": "'",  # prime
        "\u2019": "'",
        "\u00b4": "'",
        "`": "'",
        "\u2033": '"',  # double prime
        "\u201d": '"',
        "\u00ba": "°",  # masculine ordinal, often typed for a degree sign
        "\u02da": "°",
        "\u00a0": " ",
    }
)

_EAST = {"E", "EAST"}
_WEST = {"W", "WEST"}
# A gyro that reads low (or is "east") needs its error added; one that reads high, subtracted.
_GYRO_PLUS = {"L", "LOW", "E", "EAST"}
_GYRO_MINUS = {"H", "HIGH", "W", "WEST"}
_LETTER_RE = re.compile(
    r"^(?P<letter>[A-Za-z]+)\s*(?P<rest>.*)$|^(?P<rest2>.*?)\s*(?P<letter2>[A-Za-z]+)$"
)
_TOKEN_RE = re.compile(r"\s*(\d+(?:\.\d*)?|\.\d+)\s*(°|''|'|\")?")
_UNIT_RANK = {"°": 0, "'": 1, "''": 2, '"': 2}

# The messages every angle parser gives (the example is what this field accepts).
EMPTY_MESSAGE = QT_TRANSLATE_NOOP("InputError", "is empty; write it like {example}")
UNREADABLE_MESSAGE = QT_TRANSLATE_NOOP(
    "InputError", "cannot read {text!r}; write it like {example}"
)


def wrap360(angle_deg: float) -> float:
    """Return the angle in [0, 360)."""
    wrapped = math.fmod(angle_deg, 360.0)
    if wrapped < 0.0:
        wrapped += 360.0
    # fmod of a tiny negative number plus 360 rounds to 360.0 itself
    return 0.0 if wrapped >= 360.0 else wrapped


def wrap360_array(angles_deg: np.ndarray | float) -> np.ndarray:
    """Element-wise :func:`wrap360` (np.mod alone can return 360.0 for −1e-15)."""
    wrapped = np.mod(np.asarray(angles_deg, dtype=float), 360.0)
    return np.where(wrapped >= 360.0, 0.0, wrapped)


def wrap180(angle_deg: float) -> float:
    """Return the angle in (-180, 180]."""
    wrapped = wrap360(angle_deg)
    return wrapped - 360.0 if wrapped > 180.0 else wrapped


def angle_difference(a_deg: float, b_deg: float) -> float:
    """``a − b`` the short way round, in (-180, 180]: 359° and 1° are 2° apart, not 358°."""
    return wrap180(a_deg - b_deg)


def clean_text(text: str) -> str:
    """An angle as typed or pasted, with typographic minus signs, primes and decimal commas
    made what the parsers read (also used by core.position)."""
    text = text.translate(_NORMALISE).strip()
    # A decimal comma (3,5) is how most of Europe writes numbers.
    return re.sub(r"(?<=\d),(?=\d)", ".", text)


def parse_magnitude(body: str) -> float | None:
    """Parse ``12.5``, ``12°30'``, ``12 30``, ``12°30'15"``; None if it is none of them."""
    position = 0
    parts: list[tuple[str, str | None]] = []
    while position < len(body):
        match = _TOKEN_RE.match(body, position)
        if match is None or match.end() == position:
            return None
        parts.append((match.group(1), match.group(2)))
        position = match.end()
        if body[position:].strip() == "":
            break
    if not parts or len(parts) > 3:
        return None
    value = 0.0
    previous_rank = -1
    for index, (digits, unit) in enumerate(parts):
        rank = _UNIT_RANK[unit] if unit is not None else index
        if rank <= previous_rank or rank > 2:
            return None
        previous_rank = rank
        is_last = index == len(parts) - 1
        if "." in digits and not is_last:
            return None  # 1.5 30 mixes a decimal degree with minutes
        amount = float(digits)
        if rank > 0 and amount >= 60.0:
            return None
        value += amount / (60.0**rank)
    return value


def _finite(value: float, field: str, example: str) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise InputError(
            field,
            QT_TRANSLATE_NOOP("InputError", "expected a number like {example}, got {value!r}"),
            example=example,
            value=value,
        )
    result = float(value)
    if not math.isfinite(result):
        raise InputError(
            field,
            QT_TRANSLATE_NOOP("InputError", "{value} is not a number; write it like {example}"),
            value=result,
            example=example,
        )
    return result


def _parse_directed(
    text: str,
    field: str,
    example: str,
    plus: set[str],
    minus: set[str],
    letters_say: str,
) -> float:
    """A magnitude with its direction given by a sign or by a word/letter (before or after), not both."""
    cleaned = clean_text(text)
    if not cleaned:
        raise InputError(field, EMPTY_MESSAGE, example=example)
    letter_match = _LETTER_RE.match(cleaned)
    direction = 1.0
    body = cleaned
    if letter_match:
        letter = (letter_match.group("letter") or letter_match.group("letter2")).upper()
        body = (letter_match.group("rest") or letter_match.group("rest2") or "").strip()
        if letter in plus:
            direction = 1.0
        elif letter in minus:
            direction = -1.0
        else:
            raise InputError(field, UNREADABLE_MESSAGE, text=text, example=example)
    sign = 1.0
    if body and body[0] in "+-":
        if letter_match:
            raise InputError(
                field,
                QT_TRANSLATE_NOOP(
                    "InputError",
                    "{text!r} has both a sign and {letters}; give one of them, like {example}",
                ),
                text=text,
                letters=letters_say,
                example=example,
            )
        sign = -1.0 if body[0] == "-" else 1.0
        body = body[1:].strip()
    magnitude = parse_magnitude(body)
    if magnitude is None:
        raise InputError(field, UNREADABLE_MESSAGE, text=text, example=example)
    return sign * direction * magnitude


def parse_signed_angle(
    text: str | float,
    field: str = QT_TRANSLATE_NOOP("InputField", "angle"),
    *,
    limit_deg: float = 180.0,
    example: str = DEVIATION_EXAMPLE,
) -> float:
    """Parse a signed angle, easterly positive (deviation, variation).

    A sign (+/-) or a letter (E/W, before or after) may give the direction,
    not both. Numbers (from JSON) are accepted as they are.
    """
    if not isinstance(text, str):
        value = _finite(text, field, example)
    else:
        value = _parse_directed(text, field, example, _EAST, _WEST, "E/W")
    if abs(value) > limit_deg:
        raise InputError(
            field,
            QT_TRANSLATE_NOOP("InputError", "{value:g}° is beyond ±{limit:g}°; check the reading"),
            value=value,
            limit=limit_deg,
        )
    return value + 0.0  # turn -0.0 into 0.0


def parse_gyro_error(
    text: str | float, field: str = QT_TRANSLATE_NOOP("InputField", "gyro error")
) -> float:
    """Parse a gyro error as navigators write it; the value to add to the gyro's reading.

    The convention (:data:`GYRO_ERROR_CONVENTION`): true = gyro + error. A gyro
    that reads low needs the error added, so "low", "L", "E" and "+" give a
    positive error; "high", "H", "W" and "−" a negative one. This is the sign
    :func:`compass_gui.core.reductions.from_gyro` adds (MH = GH + error − variation).

    >>> parse_gyro_error("0.4 low"), parse_gyro_error("0,4H"), parse_gyro_error("\u22120.4")
    (0.4, -0.4, -0.4)
    """
    example = f"{GYRO_ERROR_EXAMPLE} ({GYRO_ERROR_CONVENTION})"
    if not isinstance(text, str):
        value = _finite(text, field, example)
    else:
        value = _parse_directed(text, field, example, _GYRO_PLUS, _GYRO_MINUS, "low/high")
    if abs(value) > GYRO_ERROR_LIMIT_DEG:
        raise InputError(
            field,
            QT_TRANSLATE_NOOP(
                "InputError",
                "{value:g}° is beyond ±{limit:g}°: a gyro this far off is not settled; "
                "check the reading (write it like {example})",
            ),
            value=abs(value),
            limit=GYRO_ERROR_LIMIT_DEG,
            example=GYRO_ERROR_EXAMPLE,
        )
    return value + 0.0  # turn -0.0 into 0.0


def format_gyro_error(error_deg: float, decimals: int = 1) -> str:
    """A gyro error as navigators write it: ``0.4° low`` (add it) or ``0.4° high`` (subtract it).

    :func:`parse_gyro_error` reads it back to the rounded value.

    >>> format_gyro_error(0.4), format_gyro_error(-1.25, 2), format_gyro_error(0.01)
    ('0.4° low', '1.25° high', '0.0°')
    """
    rounded = round(error_deg, decimals)
    if rounded == 0.0:
        return f"{number(0.0, f'.{decimals}f')}°"
    return f"{number(abs(rounded), f'.{decimals}f')}° {'low' if rounded > 0 else 'high'}"


def parse_deviation(
    text: str | float, field: str = QT_TRANSLATE_NOOP("InputField", "deviation")
) -> float:
    """Parse a deviation in degrees, easterly positive (|δ| ≤ 90°).

    >>> parse_deviation("3.5E"), parse_deviation("1 30 W"), parse_deviation("-1,2")
    (3.5, -1.5, -1.2)
    """
    return parse_signed_angle(text, field, limit_deg=90.0)


def parse_heading(
    text: str | float, field: str = QT_TRANSLATE_NOOP("InputField", "heading")
) -> float:
    """Parse a heading or bearing in degrees, returned in [0, 360).

    360 is read as north (000). Signs and E/W letters are refused: a heading
    has no direction of its own.

    >>> parse_heading("045°30'"), parse_heading(360)
    (45.5, 0.0)
    """
    if isinstance(text, str):
        cleaned = clean_text(text)
        if not cleaned:
            raise InputError(field, EMPTY_MESSAGE, example=HEADING_EXAMPLE)
        value = parse_magnitude(cleaned)
        if value is None:
            raise InputError(field, UNREADABLE_MESSAGE, text=text, example=HEADING_EXAMPLE)
    else:
        value = _finite(text, field, HEADING_EXAMPLE)
    if not 0.0 <= value <= 360.0:
        raise InputError(
            field,
            QT_TRANSLATE_NOOP("InputError", "{value:g}° is outside 0–360; write it like {example}"),
            value=value,
            example=HEADING_EXAMPLE,
        )
    return wrap360(value)


def _dm(value_deg: float, minute_decimals: int = 0) -> tuple[int, float]:
    """Split a non-negative angle into whole degrees and rounded minutes."""
    total_minutes = round(value_deg * 60.0, minute_decimals)
    degrees = int(total_minutes // 60)
    minutes = total_minutes - 60 * degrees
    return degrees, minutes


def format_heading(heading_deg: float, decimals: int = 1, *, dm: bool = False) -> str:
    """Format a heading as ``045.0°`` (or ``045°30′`` with ``dm``).

    >>> format_heading(5), format_heading(359.96), format_heading(45.5, dm=True)
    ('005.0°', '000.0°', '045°30′')
    """
    if dm:
        degrees, minutes = _dm(wrap360(heading_deg))
        return f"{degrees % 360:03d}°{number(minutes, '02.0f')}′"
    rounded = heading_value(heading_deg, decimals)
    width = 4 + decimals if decimals > 0 else 3
    return f"{number(rounded, f'0{width}.{decimals}f')}°"


def heading_value(heading_deg: float, decimals: int = 1) -> float:
    """The heading :func:`format_heading` shows: in [0, 360), rounded (359.96 is 0.0).

    For a message template that formats it itself (``"{heading:05.1f}°"``).

    >>> heading_value(359.96), heading_value(-45.04)
    (0.0, 315.0)
    """
    rounded = round(wrap360(heading_deg), decimals)
    return 0.0 if rounded >= 360.0 else rounded


def format_deviation(deviation_deg: float, decimals: int = 1, *, style: AngleStyle = "sign") -> str:
    """Format a deviation: ``+1.5°``, ``1.5° E`` (letter) or ``1°30′ E`` (dm).

    Zero (after rounding) has no sign or letter.

    >>> format_deviation(1.5), format_deviation(-0.04), format_deviation(-1.5, style="dm")
    ('+1.5°', '0.0°', '1°30′ W')
    """
    if style == "dm":
        degrees, minutes = _dm(abs(deviation_deg))
        if degrees == 0 and minutes == 0:
            return "0°00′"
        return f"{degrees}°{number(minutes, '02.0f')}′ {'E' if deviation_deg > 0 else 'W'}"
    rounded = round(deviation_deg, decimals)
    if rounded == 0.0:
        return f"{number(0.0, f'.{decimals}f')}°"
    if style == "letter":
        return f"{number(abs(rounded), f'.{decimals}f')}° {'E' if rounded > 0 else 'W'}"
    return f"{number(rounded, f'+.{decimals}f')}°"
