"""``compass-cli field``: the earth's field (WMM-2025) at a position and date, offline.

    compass-cli field --lat "53°25.8'N" --lon "014°33.0'E" --date 2026-12-14 [--height-km 0] [--json]

prints the declination (the chart's variation, easterly positive) with the
model's 1 σ, the inclination (dip, downwards positive), H, Z (downwards
positive) and F in nT, and any warning (the zones near the magnetic poles, a
date outside the model's 2025.0–2030.0).

The latitude and longitude are read as navigators write them (``53°25.8'N``,
``53 25.8 N``, ``53.43``, ``−33.5``), by :mod:`compass_gui.core.position`.
A bad argument exits with status 2 and one line, like the other commands'.

compass_gui.cli registers it: ``add_parser(commands)`` in ``build_parser``
and ``"field": (cmd_field, text_field)`` in ``COMMANDS``. This module imports
nothing of compass_gui.cli, so either may be imported first.
"""

from __future__ import annotations

import argparse
import datetime as dt
import re
from typing import Any

from compass_gui.cli_args import ranged
from compass_gui.core.angles import format_deviation
from compass_gui.core.errors import CompassError
from compass_gui.core.geomag import decimal_year, earth_field
from compass_gui.core.position import (
    Position,
    format_position,
    format_utc,
    parse_latitude,
    parse_longitude,
    parse_utc,
)

__all__ = ["add_parser", "cmd_field", "text_field"]

Document = dict[str, Any]

_DATE = re.compile(r"^\s*\d{4}-\d{2}-\d{2}\s*$")


def _argument(convert: Any) -> Any:
    """An argparse type from a core parser: its InputError becomes argparse's one-line error."""

    def parse(text: str) -> Any:
        try:
            return convert(text)
        except CompassError as error:
            raise argparse.ArgumentTypeError(str(error)) from None

    # argparse names the type in some messages ("invalid parse value"): give it a real name
    parse.__name__ = getattr(convert, "__name__", "value").lstrip("_")
    return parse


def _date(text: str) -> dt.date | dt.datetime:
    """``2026-12-14``, or a UTC time ``2026-12-14 02:05Z`` (the field changes little in a day)."""
    when: dt.date | dt.datetime
    if _DATE.match(text):
        try:
            when = dt.date.fromisoformat(text.strip())
        except ValueError:
            raise argparse.ArgumentTypeError(
                f"date: {text!r} is not a real date; write it like 2026-12-14"
            ) from None
    else:
        when = parse_utc(text, "date")
    decimal_year(when)  # refuses dates outside 1900–2100, naming the date
    return when


_year = ranged(
    float,
    "the year",
    "a decimal year",
    1900.0,
    2101.0,
    "1900 and 2100",
    example="2026.95",
    high_open=True,
)
# the model's heights; a ship is at 0
_height = ranged(
    float,
    "the height",
    "a number of km",
    -1.0,
    850.0,
    "−1 and 850 km (a ship is at 0)",
    example="0 or 0.05",
)


def add_parser(commands: Any) -> None:
    """Add ``field`` to argparse's subparsers object ``commands`` (with ``--json``)."""
    help_text = "the earth's field (WMM-2025): variation, dip, H, Z, F at a position and date"
    # The same --json as the other commands' (compass_gui.cli's `common` parent is local to
    # build_parser; a parent only lends its arguments, so an equal one does the same).
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument("--json", action="store_true", help="print JSON instead of a table")
    sub = commands.add_parser(
        "field",
        help=help_text,
        description=help_text,
        parents=[common],
        epilog=(
            'Positions as navigators write them: 53°25.8\'N, "53 25.8 N", 53.43, -33.5 or '
            "−33.5 (a text with spaces in quotes). Declination (variation) easterly positive; "
            "inclination and Z downwards positive; intensities in nT."
        ),
    )
    sub.add_argument(
        "--lat",
        required=True,
        type=_argument(parse_latitude),
        metavar="LAT",
        help='latitude: 53°25.8\'N, "53 25.8 N" or 53.43',
    )
    sub.add_argument(
        "--lon",
        required=True,
        type=_argument(parse_longitude),
        metavar="LON",
        help='longitude: 014°33.0\'E, "14 33.0 E" or 14.55',
    )
    when = sub.add_mutually_exclusive_group(required=True)
    when.add_argument(
        "--date", type=_argument(_date), metavar="YYYY-MM-DD", help="the date (UTC), 1900–2100"
    )
    when.add_argument(
        "--year", type=_argument(_year), metavar="DECIMAL", help="a decimal year, like 2026.95"
    )
    sub.add_argument(
        "--height-km",
        type=_argument(_height),
        default=0.0,
        metavar="H",
        help="height above the WGS 84 ellipsoid in km, −1 to 850 (default 0, sea level)",
    )


def _r(value: float, digits: int = 6) -> float:
    return round(float(value), digits) + 0.0


def cmd_field(doc: Any, args: argparse.Namespace) -> Document:
    """The field at ``--lat``/``--lon`` on ``--date`` or ``--year``; ``doc`` is unused (no FILE)."""
    when = args.date if args.date is not None else args.year
    field = earth_field(Position(args.lat, args.lon), when, args.height_km)
    if isinstance(when, dt.datetime):
        date_text: str | None = format_utc(when)
    elif isinstance(when, dt.date):
        date_text = when.isoformat()
    else:
        date_text = None
    return {
        "position": {
            "latitude": _r(field.position.lat_deg, 9),
            "longitude": _r(field.position.lon_deg, 9),
            "text": format_position(field.position),
        },
        "date": date_text,
        "decimal_year": _r(field.decimal_year),
        "height_km": _r(field.height_km),
        "model": field.model,
        "declination": _r(field.declination_deg),
        "declination_sigma": _r(field.declination_sigma_deg),
        "inclination": _r(field.inclination_deg),
        "H": _r(field.h_nt),
        "Z": _r(field.z_nt),
        "F": _r(field.f_nt),
        "warnings": list(field.warnings),
    }


def text_field(result: Document) -> str:
    """The field as a short table: degrees to 0.01° (and in minutes), intensities to 1 nT."""
    height = result["height_km"]
    where = "sea level" if height == 0.0 else f"{height:g} km above the ellipsoid"
    when = result["date"] or f"{result['decimal_year']:.3f}"
    if result["date"]:
        when += f" ({result['decimal_year']:.3f})"
    declination = result["declination"]
    inclination = result["inclination"]
    east = "E" if round(declination, 2) > 0 else "W" if round(declination, 2) < 0 else ""
    dip = "down" if round(inclination, 2) > 0 else "up" if round(inclination, 2) < 0 else ""
    lines = [
        f"Earth's field at {result['position']['text']}, {when}, {where} ({result['model']})",
        f"  {'Declination (variation)':<24}{abs(declination):>8.2f}° {east:<4}"
        f"  ± {result['declination_sigma']:.2f}° (1 σ)   {format_deviation(declination, style='dm')}",
        f"  {'Inclination (dip)':<24}{abs(inclination):>8.2f}° {dip}",
        f"  {'H  horizontal':<24}{result['H']:>8.0f} nT",
        f"  {'Z  vertical (down +)':<24}{result['Z']:>+8.0f} nT",
        f"  {'F  total':<24}{result['F']:>8.0f} nT",
    ]
    lines += [f"Warning: {w}" for w in result["warnings"]]
    return "\n".join(lines)
