"""compass-cli: the calculation core from a terminal, JSON in and out.

Each subcommand reads a JSON document from a file or ``-`` (standard input)
and prints a readable table, or JSON with ``--json``. Angles are in degrees,
deviation easterly positive; coefficient objects are ``{"A", "B", "C", "D",
"E"}`` in degrees. Bad input exits with status 1 and one line on stderr that
names the problem; bad arguments exit with status 2.

This module imports the core, never Qt; the `card` and `report` commands import
the printing (matplotlib) when they run, so the other commands start fast.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any, NoReturn

import numpy as np

from compass_gui import __version__, cli_azimuth, cli_book, cli_field
from compass_gui.cli_args import FORCE_RATIO_RANGE, ranged
from compass_gui.core import (
    COEFFICIENT_NAMES,
    CompassError,
    InstrumentErrors,
    ShieldingConstants,
    Ship,
    fit_lambda,
    fit_swing,
    format_deviation,
    format_heading,
    i18n,
    monte_carlo_update_errors,
    single_heading_update,
    table_headings,
    update_errors,
)
from compass_gui.core.errors import InputError
from compass_gui.core.inputs import (
    old_table_departure,
    read_force,
    read_instrument_errors,
    read_lambda,
    read_model,
    read_observations,
    read_shore,
    read_table,
)
from compass_gui.core.json_fields import Field, loads
from compass_gui.core.single import DEFAULT_UPDATE_TOLERANCE_DEG
from compass_gui.core.swing import DEFAULT_TOLERANCE_DEG, Observation

Document = dict[str, Any]


class UsageError(Exception):
    """A bad command line (exit status 2)."""


class _Parser(argparse.ArgumentParser):
    """argparse that reports a bad command line in one line, not a usage block."""

    def error(self, message: str) -> NoReturn:
        raise UsageError(f"{message} (see {self.prog} --help)")


# --- reading ------------------------------------------------------------------


def _read_document(source: str) -> Field:
    if source == "-":
        text: str | bytes = sys.stdin.buffer.read()
        where = "standard input"
    else:
        path = Path(source)
        try:
            text = path.read_bytes()
        except FileNotFoundError:
            raise CompassError(f"{source}: no such file") from None
        except IsADirectoryError:
            raise CompassError(f"{source}: is a folder, not a JSON file") from None
        except OSError as error:
            raise CompassError(f"{source}: cannot be read ({error.strerror})") from None
        where = source
    try:
        document = loads(text)
    except CompassError as error:
        raise CompassError(f"{where}: {error}") from None
    root = Field(document)
    if not isinstance(document, dict):
        raise CompassError(f"{where}: expected a JSON object {{…}} at the top")
    return root


def _card(doc: Field) -> Field:
    """The card a document refers to: its ``"card"`` object, or the document itself."""
    return doc["card"] if doc.has("card") else doc


def _r(value: float, digits: int = 6) -> float:
    """Round for JSON output: enough digits for 1e-6°, none of the float noise."""
    return round(float(value), digits) + 0.0


def _coefficients_json(values: dict[str, float]) -> dict[str, float]:
    return {name: _r(values[name]) for name in COEFFICIENT_NAMES}


def _check_force_ratios(
    observations: Sequence[Observation], shore_mean: float, path: str = "observations[{}].force"
) -> None:
    """Refuse a deflector reading that cannot be a reading aboard, given the shore reading."""
    low, high = FORCE_RATIO_RANGE
    for index, o in enumerate(observations):
        if o.force is None:
            continue
        ratio = o.force / shore_mean
        if not low <= ratio <= high:
            raise InputError(
                path.format(index),
                f"{o.force:g} is {ratio:.3g} times the shore reading {shore_mean:g}; aboard a "
                "deflector reads about 0.5–1.2 times what it reads ashore: check both",
            )


def _check_lambda(value: float | None, what: str = "the fitted λ") -> None:
    if value is not None and not (math.isfinite(value) and 0.0 < value < 2.0):
        raise CompassError(
            f"{what} = {value:.4g} is not a shielding coefficient (0 < λ < 2); "
            "check the deflector readings and shore_force"
        )


def _tolerance(doc: Field, default: float) -> float:
    if not doc.has("tolerance"):
        return default
    value = doc["tolerance"].positive(f"{default:g}")
    if value > 90.0:
        raise doc["tolerance"].error(
            f"{value:g}° is not a tolerance; write degrees, like {default:g}"
        )
    return value


# --- subcommands --------------------------------------------------------------


def cmd_table(doc: Field, args: argparse.Namespace) -> Document:
    model = read_model(doc)
    lam = read_lambda(doc["lambda"]) if doc.has("lambda") else None
    warnings: list[str] = []
    old_table = None
    if doc.has("table") and not doc.has("coefficients") and not doc.has("harmonics"):
        departure = old_table_departure(read_table(doc["table"]), model)
        old_table = {
            "largest_difference": _r(departure.largest_deg),
            "compass": _r(departure.compass_deg),
        }
        if departure.warning:
            warnings.append(departure.warning)
    headings = table_headings(args.step)
    by_compass = model.table_by_compass(headings)
    by_magnetic = model.table_by_magnetic(headings)

    def rows(table: Any, first: str, second: str) -> list[dict[str, float]]:
        out = []
        for i in range(len(table)):
            row = {
                first: _r(table.heading_deg[i]),
                "deviation": _r(table.deviation_deg[i]),
                second: _r(table.result_deg[i]),
                "directive_force": _r(table.directive_force[i]),
            }
            if lam is not None:
                row["force_ratio"] = _r(lam * table.directive_force[i])
            out.append(row)
        return out

    largest, where = model.max_deviation()
    return {
        "coefficients": _coefficients_json(model.coefficients.degrees()),
        "harmonics": _coefficients_json(model.harmonics().as_dict()),
        "lambda": lam,
        "max_deviation": {"deviation": _r(largest), "compass": _r(where)},
        "old_table": old_table,
        "by_compass": rows(by_compass, "compass", "magnetic"),
        "by_magnetic": rows(by_magnetic, "magnetic", "compass"),
        "warnings": warnings,
    }


def _sigma_options(doc: Field) -> tuple[InstrumentErrors, dict[str, float]]:
    errors = read_instrument_errors(doc.get("sigma"))
    return errors, {
        "deviation_sigma_deg": errors.deviation_deg,
        "force_sigma_rel": errors.force_rel,
    }


def cmd_fit(doc: Field, args: argparse.Namespace) -> Document:
    observations = read_observations(doc["observations"], deviation=True, force=False)
    shore = read_shore(doc["shore_force"]) if doc.has("shore_force") else None
    if shore is not None:
        _check_force_ratios(observations, shore.mean)
    tolerance = _tolerance(doc, DEFAULT_TOLERANCE_DEG)
    _, options = _sigma_options(doc)
    fit = fit_swing(observations, shore.mean if shore else None, tolerance_deg=tolerance, **options)
    _check_lambda(fit.lam)
    warnings = list(fit.warnings)
    if shore is None and any(o.force is not None for o in observations):
        warnings.append("deflector readings were given without a shore_force: λ not fitted")
    residuals = []
    for r in fit.residuals:
        row: dict[str, Any] = {
            "compass": _r(r.compass_deg),
            "observed": _r(r.observed_deg),
            "fitted": _r(r.fitted_deg),
            "residual": _r(r.residual_deg),
            "standardised": _r(r.standardised, 3),
            "suspect": r.suspect,
        }
        if r.force_ratio is not None and r.fitted_force_ratio is not None:
            row["force_ratio"] = _r(r.force_ratio)
            row["fitted_force_ratio"] = _r(r.fitted_force_ratio)
        residuals.append(row)
    result: Document = {
        "coefficients": _coefficients_json(fit.coefficients.degrees()),
        "harmonics": _coefficients_json(fit.harmonics.as_dict()),
        "std": _coefficients_json(fit.std_deg) if fit.std_deg else None,
        "lambda": _r(fit.lam) if fit.lam is not None else None,
        "lambda_std": _r(fit.lambda_std) if fit.lambda_std is not None else None,
        "constants": {
            k: _r(v)
            for k, v in ShieldingConstants.from_coefficients(fit.coefficients).as_dict().items()
        },
        "sigma": _r(fit.sigma_deg) if fit.sigma_deg is not None else None,
        "dof": fit.dof,
        "residuals": residuals,
        "warnings": warnings,
    }
    if fit.classical is not None:
        result["classical"] = _coefficients_json(fit.classical.as_dict())
    return result


def cmd_lambda(doc: Field, args: argparse.Namespace) -> Document:
    shore = read_shore(doc["shore_force"])
    observations = read_observations(doc["observations"], deviation=False, force=True)
    _check_force_ratios(observations, shore.mean)
    card = _card(doc)
    coefficients = (
        read_model(card).coefficients if card.has("coefficients") or card.has("harmonics") else None
    )
    fit = fit_lambda(observations, shore, coefficients)
    _check_lambda(fit.lam)
    _check_lambda(fit.lambda_mean, "λ by the mean ΣH_k/(nH)")
    return {
        "lambda": _r(fit.lam),
        "lambda_mean": _r(fit.lambda_mean),
        "std": _r(fit.lambda_std) if fit.lambda_std is not None else None,
        "relative_std": _r(fit.relative_std) if fit.relative_std is not None else None,
        "mean_error": _r(fit.mean_error_rel),
        "adequate_for_update": fit.adequate,
        "method": fit.method,
        "shore": {
            "mean": _r(shore.mean),
            "spread": _r(shore.spread) if shore.spread is not None else None,
            "count": shore.count,
        },
        "constants": {k: _r(v) for k, v in fit.constants.as_dict().items()},
        "warnings": list(fit.warnings),
    }


def cmd_update(doc: Field, args: argparse.Namespace) -> Document:
    card = doc["card"]
    coefficients = read_model(card).coefficients
    lam = read_lambda(card["lambda"])
    obs = doc["observation"]
    compass = obs["compass"].heading()
    deviation = obs["deviation"].deviation()
    force = read_force(obs["force"])
    shore = read_shore(obs["shore_force"])
    _check_force_ratios([Observation(compass, deviation, force)], shore.mean, "observation.force")
    errors = read_instrument_errors(doc.get("sigma"))
    tolerance = _tolerance(doc, DEFAULT_UPDATE_TOLERANCE_DEG)
    result = single_heading_update(
        coefficients,
        lam,
        compass,
        deviation,
        force,
        shore.mean,
        errors=errors,
        tolerance_deg=tolerance,
    )
    return {
        "B": _r(result.B_deg),
        "C": _r(result.C_deg),
        "delta_B": _r(result.delta_B_deg),
        "delta_C": _r(result.delta_C_deg),
        "simplified": {"B": _r(result.simplified_B_deg), "C": _r(result.simplified_C_deg)},
        "m_B": _r(result.m_B_deg),
        "m_C": _r(result.m_C_deg),
        "M": _r(result.M_deg),
        "card": {"B": _r(result.card_B_deg), "C": _r(result.card_C_deg)},
        "force_ratio": _r(result.force_ratio),
        "table_change": _r(result.table_change_deg),
        "tolerance": result.tolerance_deg,
        "within_tolerance": result.within_tolerance,
        "significant": result.significant,
        "sigma": _sigma_json(errors),
    }


def _sigma_json(errors: InstrumentErrors) -> dict[str, float]:
    return {
        "deviation": errors.deviation_deg,
        "force": errors.force_rel,
        "shore_force": errors.shore_rel,
        "lambda": errors.lambda_rel,
    }


def cmd_errors(doc: Field, args: argparse.Namespace) -> Document:
    errors = read_instrument_errors(doc.get("sigma"))
    headings = table_headings(args.step)
    card = _card(doc)
    coefficients = None
    if card.has("coefficients") or card.has("harmonics"):
        coefficients = read_model(card).coefficients
    ratio = None
    if doc.has("force_ratio"):
        low, high = FORCE_RATIO_RANGE
        ratio = doc["force_ratio"].bounded(low, high, "1.0", "H_k/H")
    analytic = update_errors(headings, errors, ratio, coefficients=coefficients)
    rows = [
        {
            "compass": _r(h),
            "m_B": _r(analytic.m_B_deg[i]),
            "m_C": _r(analytic.m_C_deg[i]),
            "M": _r(analytic.M_deg[i]),
        }
        for i, h in enumerate(headings)
    ]
    result: Document = {
        "sigma": _sigma_json(errors),
        "rows": rows,
        "M": _r(float(np.max(analytic.M_deg))),
        "best_heading": analytic.best_heading(),
        "worst_heading": analytic.worst_heading(),
    }
    if args.monte_carlo is not None:
        rng = np.random.default_rng(args.seed)
        simulated = monte_carlo_update_errors(
            headings, errors, args.monte_carlo, coefficients=coefficients, rng=rng
        )
        for i, row in enumerate(rows):
            row["m_B_mc"] = _r(simulated.m_B_deg[i])
            row["m_C_mc"] = _r(simulated.m_C_deg[i])
        result["monte_carlo"] = {"trials": args.monte_carlo, "seed": args.seed}
    return result


def _pdf_target(args: argparse.Namespace) -> Path:
    target = Path(args.output)
    if target.is_dir():
        raise CompassError(f"{args.output}: is a folder; give the PDF's file name")
    if not target.parent.exists():
        raise CompassError(f"{args.output}: the folder {target.parent} does not exist")
    return target


def cmd_card(doc: Field, args: argparse.Namespace) -> Document:
    """The deviation card as a one-page PDF (matplotlib is imported here, only here)."""
    from compass_gui.core.record_json import card_from_document
    from compass_gui.report.card import card_print, render_card
    from compass_gui.report.page import write_pdf

    target = _pdf_target(args)
    card = card_from_document(doc)
    write_pdf([render_card(card_print(card, step_deg=args.step), args.paper)], target)
    return {
        "written": str(target),
        "pages": 1,
        "vessel": card.vessel.name,
        "date": card.card.issued.isoformat(),
    }


def cmd_report(doc: Field, args: argparse.Namespace) -> Document:
    """The survey report as a PDF, with the card issued (``--card``) as its last page."""
    from compass_gui.core.record_json import card_from_document, survey_from_document
    from compass_gui.report.page import write_pdf
    from compass_gui.report.survey import render_report

    target = _pdf_target(args)
    survey = survey_from_document(doc)
    card = card_from_document(_read_document(args.card)) if args.card else None
    pages = render_report(survey, card, paper=args.paper, step_deg=args.step)
    write_pdf(pages, target)
    return {"written": str(target), "pages": len(pages), "vessel": survey.vessel.name}


def text_written(result: Document) -> str:
    return f"{result['written']}: {result['pages']} page(s)"


def cmd_simulate(doc: Field | None, args: argparse.Namespace) -> Document:
    """A swing observed on a random ship: an input for ``fit`` or ``lambda`` to practise on."""
    rng = np.random.default_rng(args.seed)
    ship = Ship.random(rng, compensated=not args.uncompensated)
    headings = table_headings(360.0 / args.headings)
    readings = ship.readings_by_compass(
        headings, deviation_noise_deg=args.noise, force_noise_rel=args.noise / 50.0, rng=rng
    )
    return {
        "observations": [
            {
                "compass": _r(readings.compass_deg[i], 3),
                "deviation": _r(readings.deviation_deg[i], 2),
                "force": _r(readings.force[i], 2),
            }
            for i in range(headings.size)
        ],
        "shore_force": _r(readings.shore_force, 2),
        "truth": {
            "coefficients": _coefficients_json(ship.coefficients().degrees()),
            "lambda": _r(ship.lam),
        },
    }


# --- text output --------------------------------------------------------------


def _coefficient_lines(
    title: str, values: dict[str, float] | None, std: dict[str, float] | None = None
) -> list[str]:
    if values is None:
        return []
    cells = []
    for name in COEFFICIENT_NAMES:
        cell = f"{name} {values[name]:+.2f}°"
        if std:
            cell += f" ±{std[name]:.2f}"
        cells.append(cell)
    return [f"{title:<24}" + "   ".join(cells)]


def text_table(result: Document) -> str:
    lines = _coefficient_lines("Exact coefficients", result["coefficients"])
    lines += _coefficient_lines("Harmonics (old card)", result["harmonics"])
    if result["lambda"] is not None:
        lines.append(f"{'λ':<24}{result['lambda']:.4f}")
    with_force = result["lambda"] is not None
    header_force = "   H′/H" if with_force else ""

    def block(title: str, rows: list[dict[str, float]], first: str, second: str) -> list[str]:
        out = [
            "",
            title,
            f"  {first.capitalize():>9}  {'Deviation':>9}  {second.capitalize():>9}{header_force}",
        ]
        for row in rows:
            line = (
                f"  {format_heading(row[first]):>9}  {format_deviation(row['deviation']):>9}  "
                f"{format_heading(row[second]):>9}"
            )
            if with_force:
                line += f"  {row['force_ratio']:.4f}"
            out.append(line)
        return out

    lines += block("By compass heading", result["by_compass"], "compass", "magnetic")
    lines += block("By magnetic heading", result["by_magnetic"], "magnetic", "compass")
    old = result.get("old_table")
    if old is not None:
        lines += [
            "",
            f"The old table departs from the fitted curve by at most "
            f"{format_deviation(old['largest_difference'], 2)} at {format_heading(old['compass'])}",
        ]
    if result.get("warnings"):
        lines += [""] + [f"Warning: {w}" for w in result["warnings"]]
    return "\n".join(lines)


def text_fit(result: Document) -> str:
    lines = _coefficient_lines("Exact coefficients", result["coefficients"], result["std"])
    lines += _coefficient_lines("Harmonics (old card)", result["harmonics"])
    lines += _coefficient_lines("Classical (8 headings)", result.get("classical"))
    if result["lambda"] is not None:
        std = f" ± {result['lambda_std']:.4f}" if result["lambda_std"] is not None else ""
        lines.append(f"{'λ':<24}{result['lambda']:.4f}{std}")
    if result["sigma"] is not None:
        lines.append(
            f"{'σ of one deviation':<24}{result['sigma']:.2f}°  ({result['dof']} degrees of freedom)"
        )
    lines += ["", f"  {'Compass':>9}  {'Observed':>9}  {'Fitted':>9}  {'Residual':>9}"]
    for row in result["residuals"]:
        flag = "  suspect" if row["suspect"] else ""
        lines.append(
            f"  {format_heading(row['compass']):>9}  {format_deviation(row['observed'], 2):>9}  "
            f"{format_deviation(row['fitted'], 2):>9}  {format_deviation(row['residual'], 2):>9}{flag}"
        )
    lines += [""] + [f"Warning: {w}" for w in result["warnings"]]
    return "\n".join(lines).rstrip()


def text_lambda(result: Document) -> str:
    how = "with the card" if result["method"] == "card" else "fitted with the deviations"
    std = (
        f" ± {result['std']:.4f} ({100 * result['relative_std']:.2f} %)"
        if result["std"] is not None
        else ""
    )
    lines = [
        f"λ exact, eq. (4) {how}:  {result['lambda']:.4f}{std}",
        f"λ by the seed's mean ΣH_k/(nH):  {result['lambda_mean']:.4f}  ({100 * result['mean_error']:+.2f} % off)",
        f"Shore reading:  {result['shore']['mean']:.3f}"
        + (
            f" ± {result['shore']['spread']:.3f} ({result['shore']['count']} readings)"
            if result["shore"]["spread"] is not None
            else ""
        ),
        "Good enough for single-heading updates (0.8 %): "
        + ("yes" if result["adequate_for_update"] else "no"),
    ]
    lines += [f"Warning: {w}" for w in result["warnings"]]
    return "\n".join(lines)


def text_update(result: Document) -> str:
    lines = [
        f"{'':<12}{'exact (8)':>11}{'seed (12)':>11}{'card':>9}{'Δ = card − now':>17}{'±':>7}",
        f"{'B':<12}{result['B']:>+10.2f}°{result['simplified']['B']:>+10.2f}°{result['card']['B']:>+8.2f}°"
        f"{result['delta_B']:>+16.2f}°{result['m_B']:>6.2f}°",
        f"{'C':<12}{result['C']:>+10.2f}°{result['simplified']['C']:>+10.2f}°{result['card']['C']:>+8.2f}°"
        f"{result['delta_C']:>+16.2f}°{result['m_C']:>6.2f}°",
        f"M_δ (eq. 18): {result['M']:.2f}°",
        f"If nothing is moved the card is off by up to {result['table_change']:.2f}° "
        f"(tolerance {result['tolerance']:g}°): "
        + (
            "no adjustment needed, the card stays valid."
            if result["within_tolerance"]
            else "restore B and C with the corrector magnets."
        ),
    ]
    return "\n".join(lines)


def text_errors(result: Document) -> str:
    mc = "monte_carlo" in result
    header = f"  {'Compass':>9}  {'m_B':>6}  {'m_C':>6}"
    if mc:
        header += f"  {'m_B (MC)':>9}  {'m_C (MC)':>9}"
    lines = [header]
    for row in result["rows"]:
        line = f"  {format_heading(row['compass']):>9}  {row['m_B']:>5.2f}°  {row['m_C']:>5.2f}°"
        if mc:
            line += f"  {row['m_B_mc']:>8.2f}°  {row['m_C_mc']:>8.2f}°"
        lines.append(line)
    lines.append(
        f"M_δ = {result['M']:.2f}°; best heading {format_heading(result['best_heading'], 0)}, "
        f"worst {format_heading(result['worst_heading'], 0)}"
    )
    return "\n".join(lines)


def text_simulate(result: Document) -> str:
    return json.dumps(result, indent=2, ensure_ascii=False)


# --- the command line ---------------------------------------------------------

Handler = Callable[[Any, argparse.Namespace], Document]
COMMANDS: dict[str, tuple[Handler, Callable[[Document], str]]] = {
    "table": (cmd_table, text_table),
    "fit": (cmd_fit, text_fit),
    "lambda": (cmd_lambda, text_lambda),
    "update": (cmd_update, text_update),
    "errors": (cmd_errors, text_errors),
    "simulate": (cmd_simulate, text_simulate),
    "card": (cmd_card, text_written),
    "report": (cmd_report, text_written),
    "field": (cli_field.cmd_field, cli_field.text_field),
    "azimuth": (cli_azimuth.cmd_azimuth, cli_azimuth.text_azimuth),
    "book": (cli_book.cmd_book, cli_book.text_book),
}


_step = ranged(float, "the step", "a number of degrees", 0.1, 90.0, "0.1 and 90 degrees")
_trials = ranged(int, "the number of trials", "a whole number", 2, 10**8, "2 and 10⁸")
_seed = ranged(int, "the seed", "a whole number", 0, 2**64 - 1, "0 and 2⁶⁴ − 1")
_headings = ranged(int, "the number of headings", "a whole number", 4, 360, "4 and 360")
_noise = ranged(float, "the noise", "a number of degrees", 0.0, 10.0, "0 and 10 degrees")


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(
        prog="compass-cli",
        description="Magnetic compass deviation: tables, swing fits, λ, single-heading updates.",
        epilog="Angles in degrees, deviation easterly positive. FILE is a JSON document or - for stdin.",
    )
    parser.add_argument("--version", action="version", version=f"compass-cli {__version__}")
    commands = parser.add_subparsers(
        dest="command", required=True, metavar="COMMAND", parser_class=_Parser
    )
    common = _Parser(add_help=False)
    common.add_argument("--json", action="store_true", help="print JSON instead of a table")

    def add(name: str, help_text: str, *, file: bool = True) -> argparse.ArgumentParser:
        sub = commands.add_parser(name, help=help_text, description=help_text, parents=[common])
        if file:
            sub.add_argument("file", metavar="FILE", help="JSON input, or - for standard input")
        return sub

    table = add("table", "deviation table by compass and by magnetic heading")
    table.add_argument("--step", type=_step, default=15.0, help="step in degrees (default 15)")
    add("fit", "fit the coefficients (and λ) to a swing on any headings")
    add("lambda", "λ from deflector readings ashore and aboard")
    add("update", "restore B and C from one heading (the seed's method)")
    errors = add("errors", "m_B, m_C against compass heading (the seed's Fig. 1)")
    errors.add_argument("--step", type=_step, default=15.0, help="step in degrees (default 15)")
    errors.add_argument("--monte-carlo", type=_trials, metavar="N", help="also simulate N trials")
    errors.add_argument("--seed", type=_seed, default=None, help="seed for the simulation")
    card = add("card", "the deviation card as a PDF to print and post by the compass")
    report = add("report", "the survey report as a PDF (a survey exported by compass-gui)")
    for printing in (card, report):
        printing.add_argument(
            "-o", "--output", required=True, metavar="PDF", help="the PDF file to write"
        )
        printing.add_argument(
            "--paper", choices=("A4", "Letter"), default="A4", help="paper size (default A4)"
        )
        printing.add_argument(
            "--step",
            type=int,
            choices=(10, 15),
            default=10,
            help="table step in degrees (default 10)",
        )
    report.add_argument(
        "--card", metavar="CARD", help="the card issued, as exported (its last page)"
    )
    simulate = add("simulate", "observations of a random ship, to practise on", file=False)
    simulate.add_argument("--seed", type=_seed, default=None, help="seed of the ship and the noise")
    simulate.add_argument(
        "--headings", type=_headings, default=8, help="number of headings, 4–360 (default 8)"
    )
    simulate.add_argument(
        "--noise", type=_noise, default=0.0, help="deviation noise in degrees, 0–10"
    )
    simulate.add_argument("--uncompensated", action="store_true", help="B and C up to 12°")
    cli_field.add_parser(commands)  # the earth's field (WMM) at a position and date
    cli_azimuth.add_parser(commands)  # the true azimuth of the sun or a star
    cli_book.add_parser(commands)  # B and C from the compass error book's checks
    return parser


def _one_line(message: object) -> str:
    """A message on one line, whatever the input put in it."""
    return " ".join(str(message).split()) or "failed"


def _check_finite(value: Any, path: str = "") -> None:
    """Refuse a result with NaN or infinity anywhere in it (an input made the arithmetic overflow)."""
    if isinstance(value, float) and not math.isfinite(value):
        raise CompassError(
            f"the result {path or 'value'} is not a finite number: the input's numbers are too "
            "large for the computation; check them"
        )
    if isinstance(value, dict):
        for key, item in value.items():
            _check_finite(item, f"{path}.{key}" if path else str(key))
    elif isinstance(value, list | tuple):
        for index, item in enumerate(value):
            _check_finite(item, f"{path}[{index}]")


def run(argv: Sequence[str] | None) -> tuple[argparse.Namespace, Document]:
    """Parse the command line and run the subcommand (raises UsageError or CompassError)."""
    args = build_parser().parse_args(argv)
    handler, _ = COMMANDS[args.command]
    doc = _read_document(args.file) if hasattr(args, "file") else None
    try:
        # Overflow in the arithmetic is an error, not a warning on stderr and an inf in the output.
        with np.errstate(over="raise", divide="raise", invalid="raise", under="ignore"):
            result = handler(doc, args)
    except (FloatingPointError, OverflowError, ZeroDivisionError) as error:
        raise CompassError(
            f"the computation overflows with these numbers ({_one_line(error)}); check the input"
        ) from None
    _check_finite(result)
    return args, result


def main(argv: Sequence[str] | None = None) -> int:
    # compass-cli speaks English with a decimal point, whatever the program around it installed:
    # its output is read by scripts (and its JSON keys never change)
    i18n.install(None, ".")
    try:
        args, result = run(argv)
        _, as_text = COMMANDS[args.command]
        output = json.dumps(result, indent=2, ensure_ascii=False) if args.json else as_text(result)
    except UsageError as error:
        print(f"compass-cli: {_one_line(error)}", file=sys.stderr)
        return 2
    except CompassError as error:
        print(f"compass-cli: {_one_line(error)}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("compass-cli: interrupted", file=sys.stderr)
        return 130
    except Exception as error:  # a bug: still one line, and a way to report it
        print(
            f"compass-cli: internal error, please report it: {type(error).__name__}: "
            f"{_one_line(error)}",
            file=sys.stderr,
        )
        return 1
    try:
        print(output)
        sys.stdout.flush()
    except BrokenPipeError:
        sys.stderr.close()  # the reader went away (| head); nothing to report
    return 0


if __name__ == "__main__":
    sys.exit(main())
