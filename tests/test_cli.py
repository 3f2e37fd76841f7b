"""compass-cli: the contract of each subcommand, and one-line refusals of bad input."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from compass_gui.cli import main
from compass_gui.core import ExactCoefficients, Ship

EXAMPLES = Path(__file__).resolve().parents[1] / "resources" / "examples"


def run(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def run_json(
    capsys: pytest.CaptureFixture[str], tmp_path: Path, command: str, document: Any, *extra: str
) -> dict[str, Any]:
    path = tmp_path / "input.json"
    path.write_text(json.dumps(document), encoding="utf-8")
    code, out, err = run(capsys, command, str(path), "--json", *extra)
    assert code == 0, err
    assert err == ""
    return json.loads(out)


def ship_document(ship: Ship) -> dict[str, Any]:
    return {"coefficients": ship.coefficients().degrees(), "lambda": ship.lam}


SHIP = Ship(
    a=-0.08,
    b=0.004,
    c=0.01,
    d=0.006,
    e=-0.16,
    f=-0.01,
    P=0.6,
    Q=-0.45,
    H=19.0,
    Z=44.0,
    deflector_scale=2.2,
)


def test_table_contract(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    result = run_json(capsys, tmp_path, "table", ship_document(SHIP), "--step", "10")
    assert len(result["by_compass"]) == 36
    assert set(result["by_compass"][0]) >= {"compass", "deviation", "magnetic"}
    assert set(result["by_magnetic"][0]) >= {"magnetic", "deviation", "compass"}
    truth = SHIP.readings_by_compass(np.arange(0.0, 360.0, 10.0))
    got = np.array([row["deviation"] for row in result["by_compass"]])
    assert np.max(np.abs(got - truth.deviation_deg)) < 1e-5
    ratio = np.array([row["force_ratio"] for row in result["by_compass"]])
    assert np.allclose(ratio, truth.force / truth.shore_force, atol=1e-5)
    for row in result["by_magnetic"]:
        assert math.isclose(
            (row["compass"] + row["deviation"]) % 360, row["magnetic"], abs_tol=1e-5
        )


def test_table_from_an_old_cards_harmonics(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    exact = run_json(capsys, tmp_path, "table", ship_document(SHIP))
    old = run_json(capsys, tmp_path, "table", {"harmonics": exact["harmonics"]})
    assert old["coefficients"] == pytest.approx(exact["coefficients"], abs=2e-6)


def test_fit_contract(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    r = SHIP.readings_by_compass(np.arange(0.0, 360.0, 45.0))
    observations = [
        {"compass": c, "deviation": d, "force": f}
        for c, d, f in zip(
            r.compass_deg.tolist(), r.deviation_deg.tolist(), r.force.tolist(), strict=True
        )
    ]
    result = run_json(
        capsys, tmp_path, "fit", {"observations": observations, "shore_force": r.shore_force}
    )
    assert set(result) >= {
        "coefficients",
        "harmonics",
        "classical",
        "std",
        "lambda",
        "residuals",
        "warnings",
    }
    assert result["coefficients"] == pytest.approx(SHIP.coefficients().degrees(), abs=1e-5)
    assert result["lambda"] == pytest.approx(SHIP.lam, abs=1e-6)
    assert set(result["std"]) == {"A", "B", "C", "D", "E"}
    assert len(result["residuals"]) == 8
    without = run_json(
        capsys,
        tmp_path,
        "fit",
        {
            "observations": observations[:7]
            + [{"compass": 300, "deviation": float(r.deviation_deg[7])}]
        },
    )
    assert "classical" not in without
    assert without["lambda"] is None


def test_lambda_contract(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    r = SHIP.readings_by_compass(np.arange(0.0, 360.0, 45.0))
    shore = [r.shore_force * 1.001, r.shore_force * 0.999]
    observations = [
        {"compass": c, "force": f, "deviation": d}
        for c, f, d in zip(
            r.compass_deg.tolist(), r.force.tolist(), r.deviation_deg.tolist(), strict=True
        )
    ]
    result = run_json(
        capsys, tmp_path, "lambda", {"shore_force": shore, "observations": observations}
    )
    assert set(result) >= {"lambda", "lambda_mean", "std"}
    assert result["lambda"] == pytest.approx(SHIP.lam, rel=1e-6)
    assert result["lambda_mean"] == pytest.approx(float(np.mean(r.force)) / r.shore_force, rel=1e-6)
    with_card = run_json(
        capsys,
        tmp_path,
        "lambda",
        {
            "shore_force": r.shore_force,
            "card": ship_document(SHIP),
            "observations": [{"compass": o["compass"], "force": o["force"]} for o in observations],
        },
    )
    assert with_card["lambda"] == pytest.approx(SHIP.lam, abs=1e-6)


def test_update_contract(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    storm = SHIP.with_correctors(dP=0.5, dQ=-0.3)
    r = storm.readings_by_compass(np.array([63.0]))
    doc = {
        "card": ship_document(SHIP),
        "observation": {
            "compass": 63,
            "deviation": float(r.deviation_deg[0]),
            "force": float(r.force[0]),
            "shore_force": r.shore_force,
        },
        "sigma": {"deviation": 0.5, "force": 0.01, "shore_force": 0.01, "lambda": 0.01},
    }
    result = run_json(capsys, tmp_path, "update", doc)
    assert set(result) >= {"B", "C", "delta_B", "delta_C", "simplified", "m_B", "m_C", "M"}
    now = storm.coefficients().degrees()
    card = SHIP.coefficients().degrees()
    assert result["B"] == pytest.approx(now["B"], abs=1e-5)
    assert result["delta_B"] == pytest.approx(card["B"] - now["B"], abs=1e-5)
    assert result["delta_C"] == pytest.approx(card["C"] - now["C"], abs=1e-5)
    assert set(result["simplified"]) == {"B", "C"}
    assert result["M"] == pytest.approx(math.hypot(result["m_B"], result["m_C"]), abs=1e-5)


def test_errors_contract(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    result = run_json(
        capsys,
        tmp_path,
        "errors",
        {"sigma": {"deviation": 0.5, "force": 0.01, "shore_force": 0.01, "lambda": 0.01}},
        "--monte-carlo",
        "20000",
        "--seed",
        "3",
    )
    assert len(result["rows"]) == 24
    assert result["M"] == pytest.approx(1.11, abs=0.01)
    assert {"compass", "m_B", "m_C", "m_B_mc", "m_C_mc"} <= set(result["rows"][0])
    assert result["rows"][0]["m_B_mc"] == pytest.approx(result["rows"][0]["m_B"], rel=0.05)


def test_readable_tables_without_json(capsys: pytest.CaptureFixture[str]) -> None:
    for command, file, expected in [
        ("table", "card.json", "By magnetic heading"),
        ("fit", "swing.json", "Residual"),
        ("lambda", "lambda.json", "seed's mean"),
        ("update", "update.json", "M_δ (eq. 18)"),
        ("errors", "errors.json", "M_δ = 1.11°"),
    ]:
        code, out, err = run(capsys, command, str(EXAMPLES / file))
        assert code == 0, err
        assert expected in out


BAD = [
    ("table", "not json at all", "not valid JSON"),
    (
        "table",
        '{"coefficients": {"A": 0, "B": NaN, "C": 0, "D": 0, "E": 0}}',
        "NaN is not a number",
    ),
    ("table", '{"coefficients": {"A": 0, "B": 1, "C": 0, "D": 0}}', "coefficients.E: is missing"),
    (
        "table",
        '{"coefficients": {"A": 0, "B": "x", "C": 0, "D": 0, "E": 0}}',
        "coefficients.B: expected a number",
    ),
    (
        "table",
        '{"coefficients": {"A": 0, "B": 70, "C": 0, "D": 0, "E": 0}}',
        "no compass could settle",
    ),
    (
        "table",
        '{"coefficients": {"A": 0, "B": 1, "C": 0, "D": 0, "E": 0}, "lambda": 0}',
        "lambda: λ must be positive",
    ),
    ("table", "[1, 2]", "expected a JSON object"),
    (
        "fit",
        '{"observations": [{"compass": 0, "deviation": 1}, {"compass": 90, "deviation": 1}]}',
        "fewer headings than unknowns",
    ),
    (
        "fit",
        '{"observations": [{"compass": 400, "deviation": 1}]}',
        "observations[0].compass: 400° is outside 0–360",
    ),
    ("fit", '{"observations": "none"}', "observations: expected a list"),
    (
        "lambda",
        '{"shore_force": 0, "observations": [{"compass": 0, "force": 1}]}',
        "shore_force: must be positive",
    ),
    (
        "lambda",
        '{"shore_force": 40, "observations": [{"compass": 0, "force": 0}]}',
        "observations[0].force: must be positive",
    ),
    (
        "lambda",
        '{"shore_force": 40, "observations": [{"compass": 0, "force": 40}]}',
        "deviation on 000° is missing",
    ),
    (
        "update",
        '{"card": {"coefficients": {"A": 0, "B": 1, "C": 0, "D": 0, "E": 0}, "lambda": -1}, "observation": {"compass": 0, "deviation": 0, "force": 40, "shore_force": 40}}',
        "card.lambda",
    ),
    (
        "update",
        '{"card": {"coefficients": {"A": 0, "B": 1, "C": 0, "D": 0, "E": 0}, "lambda": 0.9}, "observation": {"compass": 0, "deviation": 0, "force": 40}}',
        "observation.shore_force: is missing",
    ),
    (
        "update",
        '{"card": {"coefficients": {"A": 0, "B": 1, "C": 0, "D": 0, "E": 0}, "lambda": 0.9}, "observation": {"compass": 0, "deviation": 0, "force": 0, "shore_force": 40}}',
        "observation.force: must be positive",
    ),
    ("errors", '{"sigma": {"deviation": -1}}', "sigma.deviation"),
    ("table", '{"coefficients": {"A": 1e308, "B": 0, "C": 0, "D": 0, "E": 0}}', "coefficients.A"),
    ("table", '{"coefficients": {"A": 1e400, "B": 0, "C": 0, "D": 0, "E": 0}}', "coefficients.A"),
    (
        "table",
        '{"coefficients": {"A": 0, "A": 1, "B": 0, "C": 0, "D": 0, "E": 0}}',
        "duplicate key 'A'",
    ),
    ("table", '{"lambda": ' + "1" * 5000 + "}", "lambda: a number of 5000 digits"),
    ("table", '{"lambda": ' + "1" * 400 + "}", "lambda: a number of 400 digits"),
    ("fit", '{"observations": {"a": 1}}', "observations: expected a list"),
    ("fit", '{"observations": [{"compass": true, "deviation": 1}]}', "observations[0].compass"),
    ("errors", '{"sigma": {"deviation": 1e308}}', "sigma.deviation"),
]


@pytest.mark.parametrize(("command", "text", "message"), BAD)
def test_bad_input_gives_one_line_and_status_1(
    capsys: pytest.CaptureFixture[str], tmp_path: Path, command: str, text: str, message: str
) -> None:
    path = tmp_path / "bad.json"
    path.write_text(text, encoding="utf-8")
    code, out, err = run(capsys, command, str(path))
    assert code == 1
    assert out == ""
    assert err.count("\n") == 1, err
    assert message in err
    assert "Traceback" not in err


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["table", "/no/such/file.json"], "no such file"),
        (["table", "/"], "is a folder"),
        (["table", "x.json", "--step", "0"], "step must be between"),
        (["errors", "x.json", "--monte-carlo", "lots"], "whole number"),
        (["frobnicate"], "invalid choice"),
        ([], "required"),
    ],
)
def test_bad_command_lines(
    capsys: pytest.CaptureFixture[str], argv: list[str], message: str
) -> None:
    code, _, err = run(capsys, *argv)
    assert code in (1, 2)
    assert err.count("\n") == 1
    assert message in err


def _cli(*argv: str, stdin: str | None = None) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "compass_gui.cli", *argv],
        input=stdin,
        capture_output=True,
        text=True,
        timeout=60,
        check=False,
    )


def test_reads_standard_input() -> None:
    card = json.dumps({"coefficients": ExactCoefficients.from_degrees(B=2.0).degrees()})
    done = _cli("table", "-", "--json", "--step", "90", stdin=card)
    assert done.returncode == 0, done.stderr
    assert [row["compass"] for row in json.loads(done.stdout)["by_compass"]] == [0, 90, 180, 270]


def test_cli_never_loads_qt_or_matplotlib() -> None:
    code = (
        "import sys, runpy; sys.argv=['compass-cli','table','-','--json']; "
        'import io; sys.stdin=io.TextIOWrapper(io.BytesIO(b\'{"coefficients":{"A":0,"B":1,"C":0,"D":0,"E":0}}\'));'
        "from compass_gui import cli\n"
        "try:\n  cli.main(sys.argv[1:])\nexcept SystemExit: pass\n"
        "bad=[m for m in sys.modules if m.split('.')[0] in ('PySide6','shiboken6','matplotlib','pyqtgraph')]\n"
        "print('LOADED', bad, file=sys.stderr); sys.exit(1 if bad else 0)"
    )
    done = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=60, check=False
    )
    assert done.returncode == 0, done.stderr


def test_simulate_makes_a_fit_input(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    code, out, _ = run(capsys, "simulate", "--seed", "4", "--headings", "12")
    assert code == 0
    document = json.loads(out)
    result = run_json(capsys, tmp_path, "fit", document)
    assert result["coefficients"] == pytest.approx(document["truth"]["coefficients"], abs=0.05)


@pytest.mark.parametrize(
    "argv",
    [
        ["table", "x.json", "--step", "nan"],
        ["errors", "x.json", "--seed", "-1"],
        ["errors", "x.json", "--monte-carlo", "1e9"],
        ["simulate", "--headings", "0"],
        ["simulate", "--noise", "nan"],
        ["simulate", "--noise", "inf"],
        ["simulate", "--noise", "1e308"],
        ["simulate", "--seed", "-1"],
    ],
)
def test_bad_numbers_on_the_command_line(
    capsys: pytest.CaptureFixture[str], argv: list[str]
) -> None:
    code, out, err = run(capsys, *argv)
    assert (code, out, err.count("\n")) == (2, "", 1), err
    assert err.startswith("compass-cli: ")


def test_an_old_table_is_kept_and_checked(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    rows = [{"compass": h, "deviation": 1.0} for h in range(0, 360, 45)]
    rows[2]["deviation"] = 3.0
    result = run_json(capsys, tmp_path, "table", {"table": rows})
    assert result["old_table"]["compass"] == 90.0
    assert result["old_table"]["largest_difference"] > 0.5
    assert any("departs from a deviation curve" in w for w in result["warnings"])
    code, out, _ = run(capsys, "table", str(tmp_path / "input.json"))
    assert code == 0 and "Warning: the old table departs" in out
    exact = run_json(capsys, tmp_path, "table", ship_document(SHIP))
    assert exact["old_table"] is None and exact["warnings"] == []
