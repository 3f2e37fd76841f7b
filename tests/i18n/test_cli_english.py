"""compass-cli stays English with a decimal point, whatever language is installed around it."""

from __future__ import annotations

import contextlib
import io
from collections.abc import Iterator
from pathlib import Path

import pytest

from compass_gui import cli
from compass_gui.core import i18n

EXAMPLE = Path(__file__).resolve().parents[2] / "resources" / "examples" / "card.json"


@pytest.fixture
def russian_installed() -> Iterator[None]:
    """A translator that changes every text, and the decimal comma, as the GUI in Russian has."""
    i18n.install(lambda context, text, disambiguation=None, n=-1: "Ж" + text, ",")
    yield
    i18n.install(None, ".")


def _run(*argv: str) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = cli.main(list(argv))
    return code, out.getvalue(), err.getvalue()


def test_the_table_is_english_with_a_point(russian_installed: None) -> None:
    code, out, _ = _run("table", str(EXAMPLE))
    assert code == 0
    assert "Exact coefficients" in out and "Ж" not in out
    assert "+0.16°" in out and "+0,16°" not in out


def test_an_error_is_english(russian_installed: None, tmp_path: Path) -> None:
    bad = tmp_path / "bad.json"
    bad.write_text('{"coefficients": {"A": "x"}}', encoding="utf-8")
    code, _, err = _run("table", str(bad))
    assert code != 0 and err.startswith("compass-cli: ")
    assert "Ж" not in err
