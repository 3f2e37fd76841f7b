"""Test set-up shared by every test.

Qt runs offscreen unless a display is asked for with COMPASS_TEST_DISPLAY=1
(a run with no display would otherwise abort). Tests that use a Qt
application are marked ``gui`` automatically, so ``pytest -m "not gui"``
runs the core alone.
"""

from __future__ import annotations

import os
from collections.abc import Iterator

import pytest
from hypothesis import settings

# The same examples on every run, so CI cannot fail by chance; explore with
# `uv run pytest --hypothesis-profile=explore` (ten times the examples, new ones each run).
settings.register_profile("default", derandomize=True, print_blob=True)
settings.register_profile("explore", derandomize=False, max_examples=1000, print_blob=True)
settings.load_profile("default")

if os.environ.get("COMPASS_TEST_DISPLAY") != "1":
    os.environ["QT_QPA_PLATFORM"] = "offscreen"

_GUI_FIXTURES = {"qtbot", "qapp", "qtmodeltester"}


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
