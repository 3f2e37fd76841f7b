"""Fuzzing compass-cli in-process: no input reaches a traceback, NaN or infinity.

Every run ends in exit 0 with output that parses (no NaN/inf, λ in (0, 2)),
or in exit 1/2 with exactly one line on stderr starting ``compass-cli:``.
The default run is small and derandomised; ``pytest -m slow`` runs thousands.
"""

from __future__ import annotations

import contextlib
import io
import json
import math
import re
import warnings
from pathlib import Path
from typing import Any

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from compass_gui.cli import main
from tests.fuzz_json import EXAMPLE_DOCUMENTS, EXAMPLES, documents, text_of

FAST = settings(deadline=None, suppress_health_check=[HealthCheck.too_slow])
SLOW_EXAMPLES = 5000

SUBCOMMAND_DOCUMENTS = {
    "table": ["table", "old_table", "exported_card"],
    "fit": ["fit", "survey"],
    "lambda": ["lambda"],
    "update": ["update"],
    "errors": ["errors", "table"],
}


def _no_constants(constant: str) -> None:
    raise AssertionError(f"{constant} in the output")


def _check_lambda(result: dict[str, Any]) -> None:
    for key in ("lambda", "lambda_mean"):
        value = result.get(key)
        if value is not None:
            assert 0.0 < value < 2.0, (key, value)
    truth = result.get("truth")
    if isinstance(truth, dict):
        assert 0.0 < truth["lambda"] < 2.0


def run_cli(argv: list[str]) -> tuple[int, str, str]:
    """main(argv) in-process; an exception escaping it fails the test."""
    out, err = io.StringIO(), io.StringIO()
    with (
        contextlib.redirect_stdout(out),
        contextlib.redirect_stderr(err),
        warnings.catch_warnings(),
    ):
        warnings.simplefilter("error")
        code = main(argv)
    return code, out.getvalue(), err.getvalue()


def check_run(argv: list[str], *, json_output: bool = True) -> tuple[int, Any]:
    code, out, err = run_cli(argv)
    if code == 0:
        assert err == "", err
        if json_output:
            result = json.loads(out, parse_constant=_no_constants)
            _check_lambda(result)
            return code, result
        assert not re.search(r"\b(nan|inf)\b", out, re.IGNORECASE), out
        return code, None
    assert code in (1, 2), (code, err)
    assert out == ""
    lines = err.split("\n")
    assert len(lines) == 2 and lines[1] == "" and lines[0].strip(), repr(err)
    assert lines[0].startswith("compass-cli: "), err
    assert "internal error" not in err, err
    return code, None


def _write(tmp: Path, document: Any) -> str:
    path = tmp / "input.json"
    path.write_text(text_of(document), encoding="utf-8")
    return str(path)


@pytest.fixture(scope="module")
def tmp(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return tmp_path_factory.mktemp("fuzz")


def _argv(command: str, data: st.DataObject) -> list[str]:
    extra: list[str] = []
    if command in ("table", "errors") and data.draw(st.booleans()):
        extra += ["--step", data.draw(st.sampled_from(["15", "45", "90", "7.5", "30"]))]
    if command == "errors" and data.draw(st.booleans()):
        extra += ["--monte-carlo", "200", "--seed", "1"]
    return extra


def fuzz_subcommand(command: str, tmp: Path, data: st.DataObject) -> None:
    name = data.draw(st.sampled_from(SUBCOMMAND_DOCUMENTS[command]))
    document = data.draw(documents(name))
    path = _write(tmp, document)
    as_json = data.draw(st.booleans(), "json") or command == "errors"
    argv = [command, path, *_argv(command, data)] + (["--json"] if as_json else [])
    check_run(argv, json_output=as_json)


@pytest.mark.parametrize("command", sorted(SUBCOMMAND_DOCUMENTS))
def test_the_examples_pass(command: str, tmp: Path) -> None:
    """The fuzzer's starting points are valid: they exit 0."""
    for name in SUBCOMMAND_DOCUMENTS[command]:
        path = _write(tmp, EXAMPLE_DOCUMENTS[name])
        code, _ = check_run([command, path, "--json"])
        assert code == 0, name


@pytest.mark.parametrize("command", sorted(SUBCOMMAND_DOCUMENTS))
@settings(FAST, max_examples=60)
@given(data=st.data())
def test_fuzz_subcommand(command: str, tmp: Path, data: st.DataObject) -> None:
    fuzz_subcommand(command, tmp, data)


@pytest.mark.slow
@pytest.mark.parametrize("command", sorted(SUBCOMMAND_DOCUMENTS))
@settings(FAST, max_examples=SLOW_EXAMPLES)
@given(data=st.data())
def test_fuzz_subcommand_slow(command: str, tmp: Path, data: st.DataObject) -> None:
    fuzz_subcommand(command, tmp, data)


# --- the command line itself ---------------------------------------------------

ARGUMENT_TEXTS = [
    "0",
    "1",
    "-1",
    "4",
    "8",
    "360",
    "361",
    "nan",
    "inf",
    "-inf",
    "1e308",
    "1e9",
    "0.5",
    "10",
    "x",
    "",
    "99999999999999999999999",
    "2.5",
]


def _arguments() -> st.SearchStrategy[str]:
    return st.one_of(st.sampled_from(ARGUMENT_TEXTS), st.text(max_size=6))


def fuzz_command_line(tmp: Path, data: st.DataObject) -> None:
    command = data.draw(st.sampled_from(["simulate", "simulate", "errors", "table"]))
    argv = [command]
    if command != "simulate":
        argv.append(str(EXAMPLES / ("errors.json" if command == "errors" else "card.json")))
    options = {
        "simulate": ["--seed", "--headings", "--noise"],
        "errors": ["--step", "--seed", "--monte-carlo"],
        "table": ["--step"],
    }[command]
    for option in data.draw(st.lists(st.sampled_from(options), max_size=3, unique=True)):
        value = data.draw(_arguments())
        if option == "--monte-carlo" and value.isdigit() and int(value) > 2000:
            value = "2000"  # a valid but slow run proves nothing more
        argv += [f"{option}={value}"]
    if data.draw(st.booleans()):
        argv.append("--uncompensated" if command == "simulate" else "--json")
    if command == "simulate" and data.draw(st.booleans()):
        argv.append("--json")
    check_run(argv, json_output=command == "simulate" or "--json" in argv)


@settings(FAST, max_examples=60)
@given(data=st.data())
def test_fuzz_command_line(tmp: Path, data: st.DataObject) -> None:
    fuzz_command_line(tmp, data)


@pytest.mark.slow
@settings(FAST, max_examples=SLOW_EXAMPLES)
@given(data=st.data())
def test_fuzz_command_line_slow(tmp: Path, data: st.DataObject) -> None:
    fuzz_command_line(tmp, data)


# --- the PDFs (slow to render: few examples) ---------------------------------


def fuzz_pdf(command: str, tmp: Path, data: st.DataObject) -> None:
    if command == "card":
        document = data.draw(documents(data.draw(st.sampled_from(["exported_card", "table"]))))
        argv = ["card", _write(tmp, document)]
    else:
        document = data.draw(documents("survey"))
        card = tmp / "card.json"
        card.write_text(text_of(data.draw(documents("exported_card"))), encoding="utf-8")
        argv = ["report", _write(tmp, document), "--card", str(card)]
    argv += ["-o", str(tmp / "out.pdf"), "--json"]
    code, result = check_run(argv)
    if code == 0:
        assert result["pages"] >= 1


@pytest.mark.parametrize("command", ["card", "report"])
@settings(FAST, max_examples=8)
@given(data=st.data())
def test_fuzz_pdf(command: str, tmp: Path, data: st.DataObject) -> None:
    fuzz_pdf(command, tmp, data)


@pytest.mark.slow
@pytest.mark.parametrize("command", ["card", "report"])
@settings(FAST, max_examples=300)
@given(data=st.data())
def test_fuzz_pdf_slow(command: str, tmp: Path, data: st.DataObject) -> None:
    fuzz_pdf(command, tmp, data)


def test_check_run_notices_nan() -> None:
    """The fuzzer's own check: NaN in the output fails it."""
    with pytest.raises(AssertionError):
        json.loads('{"lambda": NaN}', parse_constant=_no_constants)
    assert math.isfinite(1e308)


# --- valid documents of simulated ships: exit 0, and the answer is the ship's -------------------


def _ship_documents(command: str, data: st.DataObject) -> tuple[dict[str, Any], dict[str, float]]:
    """A document ``command`` must answer, and what the answer must be (the simulated truth)."""
    from tests.core.strategies import ships, spread_headings

    ship = data.draw(ships(max_bc_deg=6.0), "ship")
    truth = ship.coefficients().degrees()
    headings = data.draw(spread_headings(min_count=8, max_count=16), "headings")
    r = ship.readings_by_compass(headings)
    rows = [
        {"compass": round(float(c), 9), "deviation": float(d), "force": float(f)}
        for c, d, f in zip(r.compass_deg, r.deviation_deg, r.force, strict=True)
    ]
    card = {"coefficients": truth, "lambda": ship.lam}
    if command == "fit":
        return {"observations": rows, "shore_force": r.shore_force}, truth | {"lambda": ship.lam}
    if command == "lambda":
        return {"card": card, "observations": rows, "shore_force": r.shore_force}, {
            "lambda": ship.lam
        }
    if command == "table":
        return card, truth
    # update: B and C moved by up to 3° since the card; one heading observed
    dB, dC = data.draw(st.floats(-3, 3), "dB"), data.draw(st.floats(-3, 3), "dC")
    moved = ship.with_correctors(
        dP=math.radians(dB) * ship.lam * ship.H, dQ=math.radians(dC) * ship.lam * ship.H
    )
    heading = data.draw(st.floats(0, 359.9), "heading")
    one = moved.readings_by_compass([heading])
    observation = {
        "compass": heading, "deviation": float(one.deviation_deg[0]),
        "force": float(one.force[0]), "shore_force": one.shore_force,
    }  # fmt: skip
    return {"card": card, "observation": observation}, moved.coefficients().degrees()


def fuzz_valid(command: str, tmp: Path, data: st.DataObject) -> None:
    document, expected = _ship_documents(command, data)
    code, result = check_run([command, _write(tmp, document), "--json"])
    assert code == 0
    for name, value in expected.items():
        if name == "lambda":
            assert result["lambda"] == pytest.approx(value, abs=1e-6)
        elif command == "update":
            if name in ("B", "C"):  # the others come from the card
                assert result[name] == pytest.approx(value, abs=1e-4), name
        else:
            assert result["coefficients"][name] == pytest.approx(value, abs=1e-4), name


@pytest.mark.parametrize("command", ["fit", "lambda", "table", "update"])
@settings(FAST, max_examples=25)
@given(data=st.data())
def test_valid_documents_get_the_ships_answer(command: str, tmp: Path, data: st.DataObject) -> None:
    fuzz_valid(command, tmp, data)


@pytest.mark.slow
@pytest.mark.parametrize("command", ["fit", "lambda", "table", "update"])
@settings(FAST, max_examples=SLOW_EXAMPLES)
@given(data=st.data())
def test_valid_documents_get_the_ships_answer_slow(
    command: str, tmp: Path, data: st.DataObject
) -> None:
    fuzz_valid(command, tmp, data)
