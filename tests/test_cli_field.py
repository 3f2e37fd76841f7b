"""``compass-cli field``: the earth's field from the command line, and one-line refusals.

The tests run through compass_gui.cli.main and build_parser. Until cli.py registers
``field`` itself, the fixture registers it the way cli.py will (``add_parser`` on
build_parser's subparsers, ``(cmd_field, text_field)`` in COMMANDS), so the same tests hold
before and after.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
from collections.abc import Callable, Iterator
from typing import Any

import pytest

from compass_gui import cli
from compass_gui.cli_field import add_parser, cmd_field, text_field
from compass_gui.core.geomag import earth_field
from compass_gui.core.position import Position

REGISTERED = "field" in cli.COMMANDS

Run = Callable[..., tuple[int, str, str]]


@pytest.fixture
def run(monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]) -> Iterator[Run]:
    if not REGISTERED:
        build = cli.build_parser

        def build_with_field() -> argparse.ArgumentParser:
            parser = build()
            commands = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
            add_parser(commands)
            return parser

        monkeypatch.setattr(cli, "build_parser", build_with_field)
        monkeypatch.setitem(cli.COMMANDS, "field", (cmd_field, text_field))

    def run(*argv: str) -> tuple[int, str, str]:
        code = cli.main(["field", *argv])
        captured = capsys.readouterr()
        return code, captured.out, captured.err

    yield run


def run_json(run: Run, *argv: str) -> dict[str, Any]:
    code, out, err = run(*argv, "--json")
    assert (code, err) == (0, "")
    result: dict[str, Any] = json.loads(out)
    return result


SZCZECIN = ("--lat", "53°25.8'N", "--lon", "014°33.0'E", "--date", "2026-12-14")


def test_the_contract(run: Run) -> None:
    result = run_json(run, *SZCZECIN)
    field = earth_field(Position(53.43, 14.55), 2026 + 347 / 365)
    assert result["position"] == {
        "latitude": 53.43,
        "longitude": 14.55,
        "text": "53°25.8'N 014°33.0'E",
    }
    assert result["date"] == "2026-12-14"
    assert result["decimal_year"] == pytest.approx(2026 + 347 / 365, abs=1e-6)
    assert result["height_km"] == 0.0
    assert result["model"] == "WMM-2025"
    assert result["declination"] == pytest.approx(field.declination_deg, abs=1e-6)
    assert result["declination_sigma"] == pytest.approx(field.declination_sigma_deg, abs=1e-6)
    assert result["inclination"] == pytest.approx(field.inclination_deg, abs=1e-6)
    assert result["H"] == pytest.approx(field.h_nt, abs=1e-6)
    assert result["Z"] == pytest.approx(field.z_nt, abs=1e-6)
    assert result["F"] == pytest.approx(field.f_nt, abs=1e-6)
    assert result["warnings"] == []


def test_the_text(run: Run) -> None:
    code, out, err = run(*SZCZECIN)
    assert (code, err) == (0, "")
    assert out.splitlines() == [
        "Earth's field at 53°25.8'N 014°33.0'E, 2026-12-14 (2026.951), sea level (WMM-2025)",
        "  Declination (variation)     5.62° E     ± 0.40° (1 σ)   5°37′ E",
        "  Inclination (dip)          68.85° down",
        "  H  horizontal              18187 nT",
        "  Z  vertical (down +)      +47001 nT",
        "  F  total                   50397 nT",
    ]


@pytest.mark.parametrize(
    ("lat", "lon"),
    [
        ("53°25.8'N", "014°33.0'E"),
        ("53 25.8 N", "14 33.0 E"),
        ("53.43", "14.55"),
        ("N53°25.8'", "E014°33'"),
        ("53°25'48\"N", "14°33'00\"E"),
    ],
)
def test_positions_as_navigators_write_them(run: Run, lat: str, lon: str) -> None:
    result = run_json(run, "--lat", lat, "--lon", lon, "--year", "2026.5")
    assert result["position"]["latitude"] == pytest.approx(53.43)
    assert result["position"]["longitude"] == pytest.approx(14.55)


@pytest.mark.parametrize(
    ("lat", "lon"),
    [("-33.8688", "151.2093"), ("\u221233.8688", "151.2093"), ("33 52.128 S", "151 12.558 E")],
)
def test_southern_latitudes_with_a_minus_or_a_letter(run: Run, lat: str, lon: str) -> None:
    result = run_json(run, "--lat", lat, "--lon", lon, "--year", "2026.5")
    assert result["position"]["latitude"] == pytest.approx(-33.8688, abs=1e-6)
    assert result["inclination"] < 0 and result["Z"] < 0  # the southern magnetic hemisphere


def test_a_negative_longitude_and_a_utc_time(run: Run) -> None:
    result = run_json(run, "--lat", "50", "--lon", "-5.5", "--date", "2026-12-14 02:05Z")
    assert result["position"]["longitude"] == -5.5
    assert result["date"] == "2026-12-14 02:05:00Z"
    assert result["decimal_year"] == pytest.approx(2026 + (347 + (2 + 5 / 60) / 24) / 365, abs=1e-6)


def test_year_and_height(run: Run) -> None:
    result = run_json(run, "--lat", "0", "--lon", "120", "--year", "2027.5", "--height-km", "100")
    # the WMM2025 report's test value: 2027.5, 100 km, 0°, 120°E
    assert result["declination"] == pytest.approx(-0.23, abs=0.005)
    assert result["H"] == pytest.approx(37711.8, abs=0.051)
    assert result["date"] is None and result["height_km"] == 100.0


def test_warnings_are_printed(run: Run) -> None:
    code, out, err = run("--lat", "86 N", "--lon", "150 E", "--year", "2031.2")
    assert (code, err) == (0, "")
    warnings = [line for line in out.splitlines() if line.startswith("Warning: ")]
    assert len(warnings) == 2
    assert "the compass is unreliable here; the model's declination is not to be trusted" in out
    assert "1.2 years after WMM-2025 ends" in out


@pytest.mark.parametrize(
    ("argv", "words"),
    [
        (("--lat", "91", "--lon", "0", "--year", "2026"), "latitude"),
        (("--lat", "abc", "--lon", "0", "--year", "2026"), "latitude"),
        (("--lat", "nan", "--lon", "0", "--year", "2026"), "latitude"),
        (("--lat", "53N", "--lon", "14N", "--year", "2026"), "longitude"),
        (("--lat", "0", "--lon", "181", "--year", "2026"), "longitude"),
        (("--lat", "0", "--lon", "0", "--date", "2026-02-30"), "date"),
        (("--lat", "0", "--lon", "0", "--date", "14.12.2026"), "date"),
        (("--lat", "0", "--lon", "0", "--date", "1899-12-31"), "1900–2100"),
        (("--lat", "0", "--lon", "0", "--year", "2101"), "between 1900 and 2100"),
        (("--lat", "0", "--lon", "0", "--year", "nan"), "year"),
        (("--lat", "0", "--lon", "0", "--year", "soon"), "year"),
        (("--lat", "0", "--lon", "0", "--year", "2026", "--height-km", "900"), "850 km"),
        (("--lat", "0", "--lon", "0", "--year", "2026", "--height-km", "inf"), "850 km"),
        (("--lat", "0", "--lon", "0"), "--date --year is required"),
        (("--lat", "0", "--lon", "0", "--year", "2026", "--date", "2026-01-01"), "not allowed"),
        (("--lon", "0", "--year", "2026"), "--lat"),
        (("--lat", "0", "--lon", "0", "--year", "2026", "FILE"), "unrecognized"),
    ],
)
def test_bad_arguments_are_one_line_with_status_2(
    run: Run, argv: tuple[str, ...], words: str
) -> None:
    code, out, err = run(*argv)
    assert code == 2
    assert out == ""
    assert err.startswith("compass-cli: ") and err.endswith("\n")
    assert err.count("\n") == 1
    assert words in err, err


def test_the_help(run: Run, capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as exited:
        cli.main(["field", "--help"])
    assert exited.value.code == 0
    help_text = capsys.readouterr().out
    assert all(word in help_text for word in ("--lat", "--lon", "--date", "--year", "--height-km"))


@pytest.mark.skipif(not REGISTERED, reason="compass_gui.cli does not register `field` yet")
def test_the_installed_command() -> None:
    done = subprocess.run(
        [sys.executable, "-m", "compass_gui.cli", "field", *SZCZECIN],
        capture_output=True,
        text=True,
        timeout=60,
        check=False,
    )
    assert done.returncode == 0, done.stderr
    assert "5.62° E" in done.stdout
