"""Test set-up shared by every test.

Qt runs offscreen unless a display is asked for with COMPASS_TEST_DISPLAY=1
(a run with no display would otherwise abort). Tests that use a Qt
application are marked ``gui`` automatically, so ``pytest -m "not gui"``
runs the core alone.
"""

from __future__ import annotations

import compileall
import os
from collections.abc import Iterator
from pathlib import Path

import pytest
from hypothesis import settings

# The same examples on every run, so CI cannot fail by chance; explore with
# `uv run pytest --hypothesis-profile=explore` (ten times the examples, new ones each run).
settings.register_profile("default", derandomize=True, print_blob=True)
settings.register_profile("explore", derandomize=False, max_examples=1000, print_blob=True)
settings.load_profile("default")

# The tests read English with a decimal point whatever the machine's language; the tests of
# the translations install Russian and Polish themselves.
os.environ["LANGUAGE"] = "en"
os.environ["LC_ALL"] = "C.UTF-8"
if os.environ.get("COMPASS_TEST_DISPLAY") != "1":
    os.environ["QT_QPA_PLATFORM"] = "offscreen"

_GUI_FIXTURES = {"qtbot", "qapp", "qtmodeltester"}


def pytest_configure(config: pytest.Config) -> None:
    """Compile the package's bytecode once, before the workers start (not in each of them).

    With PYTHONDONTWRITEBYTECODE set (as on the CI machine) every process the
    tests start — the workers, and some sixty ``compass-cli``, ``compass-gui
    --check`` and SIGKILL drivers — would otherwise compile compass_gui anew:
    0.1 s each. An installed package has its bytecode; so does this one now.
    """
    if not hasattr(config, "workerinput"):  # the controller (or a run without workers)
        compileall.compile_dir(Path(__file__).resolve().parents[1] / "compass_gui", quiet=1)


def pytest_collection_modifyitems(items: list[pytest.Item]) -> None:
    for item in items:
        if _GUI_FIXTURES & set(getattr(item, "fixturenames", ())):
            item.add_marker(pytest.mark.gui)


@pytest.fixture
def umask() -> Iterator[None]:
    """Each test sets its own umask; the one before is put back whatever happens."""
    before = os.umask(0o022)
    try:
        yield
    finally:
        os.umask(before)
