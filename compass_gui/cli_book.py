"""``compass-cli book``: B and C from the compass error book's checks, without a swing.

    compass-cli book BOOK.json [--json]

BOOK.json::

    {"card": {"coefficients": {"A", "B", "C", "D", "E"}, "lambda": 0.885},
     "checks": [{"compass": 45, "deviation": "2.1E",
                 "force": 40.6, "shore_force": 44.4,          (optional: a deflector reading)
                 "time": "2026-12-14 08:00Z", "source": "gyro",   (optional)
                 "excluded": false, "automatic": false}, …],  (optional)
     "shore_force": 44.4,       (optional: the shore reading of checks that give none)
     "sigma": {"deviation", "force", "shore_force", "lambda"},   (optional, 1 σ)
     "tolerance": 1.0}          (optional, degrees)

The card is read as ``update`` reads it (exact ``coefficients``, or an old
card's ``harmonics`` or ``table``; ``lambda`` is needed only for deflector
readings). It prints B and C with their standard errors, how far the table
would change if the card took them, whether that is within the tolerance,
the verdict and the advice (the heading to check next), and each check's
residual: compass_gui.core.book.

Registered in :mod:`compass_gui.cli` as ``"book": (cmd_book, text_book)`` with
:func:`add_parser` called on its subparsers. This module imports nothing from
:mod:`compass_gui.cli`, so the cli can import it at its top without a cycle.
"""

from __future__ import annotations

import argparse
import datetime as dt
from typing import Any

from compass_gui.cli_args import FORCE_RATIO_RANGE
from compass_gui.core.angles import format_deviation, format_heading
from compass_gui.core.book import BookSigma, book_verdict
from compass_gui.core.coefficients import COEFFICIENT_NAMES, DEG_PER_RAD, ExactCoefficients
from compass_gui.core.inputs import (
    read_force,
    read_instrument_errors,
    read_lambda,
    read_model,
    read_shore,
)
from compass_gui.core.json_fields import Field
from compass_gui.core.position import format_utc, parse_utc
from compass_gui.core.records import CHECK_SOURCES, CompassCheck

__all__ = ["add_parser", "cmd_book", "text_book"]

Document = dict[str, Any]

_HELP = "B and C from the compass error book's checks on two or more headings (no swing)"
# A check without a time is still a check: the estimate does not use the time.
_NO_TIME = dt.datetime(1970, 1, 1, tzinfo=dt.UTC)
_DEFAULT_TOLERANCE_DEG = 1.0


def add_parser(commands: Any) -> None:
    """Add the ``book`` subcommand (``FILE`` and ``--json``) to argparse's subparsers object."""
    sub = commands.add_parser("book", help=_HELP, description=_HELP)
    sub.add_argument("--json", action="store_true", help="print JSON instead of a table")
    sub.add_argument("file", metavar="FILE", help="JSON input, or - for standard input")


def _r(value: float, digits: int = 6) -> float:
    """Round for JSON output (as compass_gui.cli does): 1e-6°, none of the float noise."""
    return round(float(value), digits) + 0.0


def _optional(value: float | None, digits: int = 6) -> float | None:
    return None if value is None else _r(value, digits)


def _flag(item: Field, key: str) -> bool:
    sub = item.get(key)
    if sub is None:
        return False
    if not isinstance(sub.value, bool):
        raise sub.error(f"expected true or false, got {sub.value!r}")
    return sub.value


def _forces(field: Field) -> tuple[float, ...]:
    """A check's deflector reading: one number, or a list of readings (averaged)."""
    if isinstance(field.value, list):
        values = tuple(read_force(item) for item in field.items())
        if not values:
            raise field.error("needs at least one reading, like [40.6, 40.8]")
        return values
    return (read_force(field),)


def _read_check(
    item: Field, lam: float | None, default_shore: float | None, has_lambda_path: str
) -> CompassCheck:
    compass = item["compass"].heading()
    deviation = item["deviation"].deviation()
    when = _NO_TIME
    if item.has("time"):
        time = item["time"]
        if not isinstance(time.value, str):
            raise time.error("expected a time like 2026-12-14 08:00Z")
        when = parse_utc(time.value, time.path)
    source = "direct"
    if item.has("source"):
        sub = item["source"]
        if sub.value not in CHECK_SOURCES:
            raise sub.error(f"must be one of {', '.join(CHECK_SOURCES)}, got {sub.value!r}")
        source = sub.value
    forces: tuple[float, ...] = ()
    shore: float | None = None
    if item.has("force"):
        force_field = item["force"]
        forces = _forces(force_field)
        if item.has("shore_force"):
            shore = read_shore(item["shore_force"]).mean
        elif default_shore is not None:
            shore = default_shore
        else:
            raise force_field.error(
                "a deflector reading needs the deflector's shore reading: give shore_force "
                "(in the check, or for all checks at the top)"
            )
        if lam is None:
            raise force_field.error(
                f"a deflector reading needs the card's λ: give {has_lambda_path}, like 0.87"
            )
        ratio = sum(forces) / len(forces) / shore
        low, high = FORCE_RATIO_RANGE
        if not low <= ratio <= high:
            raise force_field.error(
                f"{sum(forces) / len(forces):g} is {ratio:.3g} times the shore reading {shore:g}; "
                "aboard a deflector reads about 0.5–1.2 times what it reads ashore: check both"
            )
    elif item.has("shore_force"):
        read_shore(item["shore_force"])  # validated, though there is nothing to compare it with
    return CompassCheck(
        compass_id=None,
        observed=when,
        compass_deg=compass,
        deviation_deg=deviation,
        source=source,
        forces=forces,
        shore_force=shore,
        automatic=_flag(item, "automatic"),
        excluded=_flag(item, "excluded"),
    )


def _sigma(doc: Field) -> BookSigma:
    field = doc.get("sigma")
    errors = read_instrument_errors(field)
    if field is not None:
        for key, value, like in (
            ("deviation", errors.deviation_deg, "0.5 (degrees)"),
            ("force", errors.force_rel, "0.01 (1 %)"),
        ):
            if value == 0.0:
                raise field[key].error(
                    f"must be positive: no reading is without error; write it like {like}"
                )
    return BookSigma(errors.deviation_deg, errors.force_rel, errors.shore_rel, errors.lambda_rel)


def _tolerance(doc: Field) -> float:
    if not doc.has("tolerance"):
        return _DEFAULT_TOLERANCE_DEG
    sub = doc["tolerance"]
    value = sub.positive(f"{_DEFAULT_TOLERANCE_DEG:g}")
    if value > 90.0:
        raise sub.error(
            f"{value:g}° is not a tolerance; write degrees, like {_DEFAULT_TOLERANCE_DEG:g}"
        )
    return value


def _bc(values: ExactCoefficients) -> dict[str, float]:
    return {"B": _r(values.B * DEG_PER_RAD), "C": _r(values.C * DEG_PER_RAD)}


def cmd_book(doc: Field, args: argparse.Namespace) -> Document:
    """The book's verdict on the card as a JSON-ready dict."""
    del args
    card_field = doc["card"]
    card = read_model(card_field).coefficients
    lam = read_lambda(card_field["lambda"]) if card_field.has("lambda") else None
    default_shore = read_shore(doc["shore_force"]).mean if doc.has("shore_force") else None
    checks_field = doc["checks"]
    checks = [
        _read_check(item, lam, default_shore, f"{card_field.path}.lambda")
        for item in checks_field.items()
    ]
    sigma = _sigma(doc)
    tolerance = _tolerance(doc)
    verdict = book_verdict(card, lam, checks, sigma, tolerance)
    e = verdict.estimate
    used = [c for c in checks if not c.excluded]
    residual = dict(zip(map(id, used), e.residuals_deg, strict=True)) if e else {}
    score = dict(zip(map(id, used), e.standardised, strict=True)) if e else {}
    rows = []
    for check in checks:
        standardised = score.get(id(check))
        rows.append(
            {
                "compass": _r(check.compass_deg),
                "deviation": _r(check.deviation_deg),
                "force": _optional(check.force),
                "shore_force": _optional(check.shore_force),
                "time": None if check.observed == _NO_TIME else format_utc(check.observed),
                "source": check.source,
                "used": not check.excluded,
                "residual": _optional(residual.get(id(check))),
                "standardised": _optional(standardised, 3),
            }
        )
    found = e.coefficients(card) if e else None
    return {
        "B": _r(e.B_deg) if e else None,
        "C": _r(e.C_deg) if e else None,
        "std": {"B": _r(e.std_B_deg), "C": _r(e.std_C_deg)} if e else None,
        "corr_BC": _r(e.corr_BC) if e else None,
        "delta": {"B": _r(e.delta_B_deg), "C": _r(e.delta_C_deg)} if e else None,
        "card": _bc(card),
        "coefficients": {name: _r(v) for name, v in found.degrees().items()} if found else None,
        "lambda": lam,
        "table_change": _r(e.table_change_deg) if e else None,
        "table_change_std": _r(e.table_change_std_deg) if e else None,
        "tolerance": tolerance,
        "within_tolerance": e.within_tolerance if e else None,
        "significant": e.significant if e else None,
        "card_is_off": verdict.card_is_off,
        "well_fixed": e.well_fixed if e else False,
        "geometry": _r(e.geometry, 3) if e else None,
        "used": len(used),
        "excluded": len(checks) - len(used),
        "forces_used": e.forces_used if e else 0,
        "dof": e.dof if e else None,
        "chi2": _optional(e.chi2, 3) if e else None,
        "a_posteriori": e.a_posteriori if e else False,
        "next_heading": verdict.next_heading_deg,
        "advice": verdict.advice,
        "message": verdict.message,
        "checks": rows,
        "sigma": {
            "deviation": sigma.deviation_deg,
            "force": sigma.force_rel,
            "shore_force": sigma.shore_rel,
            "lambda": sigma.lambda_rel,
        },
        "warnings": list(e.warnings) if e else [],
    }


def text_book(result: Document) -> str:
    """The book's verdict as the lines a terminal shows."""
    used, excluded = result["used"], result["excluded"]
    head = f"Compass error book: {used} check{'s' if used != 1 else ''} used"
    if excluded:
        head += f", {excluded} excluded"
    if result["forces_used"]:
        head += f", {result['forces_used']} with a deflector reading"
    lines = [head]
    if result["B"] is not None:
        lines += [
            f"{'':<4}{'found':>9}{'±':>8}{'card':>9}{'moved':>9}",
            *(
                f"{name:<4}{result[name]:>+8.2f}°{result['std'][name]:>7.2f}°"
                f"{result['card'][name]:>+8.2f}°{result['delta'][name]:>+8.2f}°"
                for name in ("B", "C")
            ),
            f"correlation of B and C {result['corr_BC']:+.2f}; geometry {result['geometry']:.2f}"
            + ("" if result["well_fixed"] else " (B and C not well separated)"),
            f"The table would change by up to {result['table_change']:.2f}° ± "
            f"{result['table_change_std']:.2f}° (tolerance {result['tolerance']:g}°): "
            + ("within" if result["within_tolerance"] else "beyond")
            + (", significantly" if result["significant"] else ""),
        ]
        if result["a_posteriori"]:
            lines.append("Standard errors scaled by the checks' own scatter (see the warning)")
    lines += ["", result["message"]]
    advice = result["advice"]
    if advice and advice.rstrip(".").lower() not in result["message"].lower():
        lines.append(advice)
    lines += ["", f"  {'Compass':>8}  {'Deviation':>9}  {'Residual':>8}  {'Time':<20}  Source"]
    for row in result["checks"]:
        if not row["used"]:
            residual = "excluded"
        else:
            residual = "—" if row["residual"] is None else format_deviation(row["residual"], 2)
        lines.append(
            f"  {format_heading(row['compass']):>8}  {format_deviation(row['deviation'], 2):>9}  "
            f"{residual:>8}  {row['time'] or '':<20}  {row['source']}"
            + (" + deflector" if row["force"] is not None else "")
        )
    lines += [f"Warning: {w}" for w in result["warnings"]]
    if result["coefficients"] is not None:
        cells = "   ".join(f"{n} {result['coefficients'][n]:+.2f}°" for n in COEFFICIENT_NAMES)
        lines += ["", f"The card with these B and C:  {cells}"]
    return "\n".join(lines)
