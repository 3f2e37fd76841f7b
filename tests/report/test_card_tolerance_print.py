"""The printed card judges itself by the limit it was issued under, whatever the setting says later.

A card certified "within the limit (limit 2°)" must reprint so after the
residual tolerance setting is changed; only a card that recorded no limit
(issued before the log kept it, or imported from a file without it) is judged
by today's setting, and then the page says so.
"""

from __future__ import annotations

import datetime as dt
from collections.abc import Iterator
from pathlib import Path

import pytest

from compass_gui.core import ExactCoefficients, i18n
from compass_gui.core.records import Card, Compass, Vessel
from compass_gui.core.settings import RESIDUAL_TOLERANCE_DEG
from compass_gui.report.card import card_print, card_standing, render_card
from compass_gui.report.page import write_pdf
from compass_gui.store import CompassLog
from compass_gui.survey.workspace import Workspace
from tests.report.pdf_tools import pdf_text

TODAY = dt.date(2026, 12, 14)
# at most about 1.7° (on 125°): within 2°, beyond 1.5°
MODERATE = ExactCoefficients.from_degrees(A=0.2, B=1.0, C=-0.8, D=0.5, E=0.1)
FALLBACK = "in use now; the card recorded none"


@pytest.fixture
def workspace(tmp_path: Path) -> Iterator[Workspace]:
    log = CompassLog.open(tmp_path / "data")
    yield Workspace(log, TODAY)
    log.close()


@pytest.fixture(autouse=True)
def english_afterwards() -> Iterator[None]:
    yield
    i18n.install(None, ".")


def _compass(workspace: Workspace) -> Compass:
    vessel = workspace.log.add_vessel(Vessel("MV Certified", "9074729"))
    return workspace.log.add_compass(Compass(vessel.id, "standard", serial="C-1"))


def _issue(workspace: Workspace, compass: Compass, day: int = 1) -> Card:
    """A card issued today through the window's card path (it takes the setting now)."""
    return workspace.issue_card(
        Card(compass.id, dt.date(2026, 12, day), "full", MODERATE, 0.9, observer="A. Adjuster")
    )


def _printed(workspace: Workspace, card: Card, tmp_path: Path, name: str) -> str:
    assert card.id is not None
    path = tmp_path / f"{name}.pdf"
    write_pdf([render_card(card_print(workspace.card_context(card.id)))], path)
    return " ".join(pdf_text(path).split())


def test_a_card_within_its_limit_stays_within_after_the_setting_is_tightened(
    workspace: Workspace, tmp_path: Path
) -> None:
    compass = _compass(workspace)
    workspace.set_setting(RESIDUAL_TOLERANCE_DEG, 2.0)
    card = _issue(workspace, compass)
    largest = card_standing(workspace.card_context(card.key)).largest_deg
    assert 1.5 < largest < 2.0
    before = _printed(workspace, card, tmp_path, "before")
    assert f"Largest residual deviation {largest:.1f}° (limit 2°)" in before
    assert "within the limit" in before and "PROVISIONAL" not in before

    workspace.set_setting(RESIDUAL_TOLERANCE_DEG, 1.5)  # the old card would now be beyond it
    after = _printed(workspace, card, tmp_path, "after")
    assert f"Largest residual deviation {largest:.1f}° (limit 2°)" in after
    assert "within the limit" in after
    assert "BEYOND THE LIMIT" not in after and "PROVISIONAL" not in after
    assert FALLBACK not in after and "limit 1.5°" not in after
    # a card issued now is judged by the limit in force now
    newer = _issue(workspace, compass, day=2)
    text = _printed(workspace, newer, tmp_path, "newer")
    assert "(limit 1.5°)" in text and "BEYOND THE LIMIT" in text and "PROVISIONAL" in text


def test_a_card_beyond_its_limit_stays_beyond_after_the_setting_is_relaxed(
    workspace: Workspace, tmp_path: Path
) -> None:
    compass = _compass(workspace)
    workspace.set_setting(RESIDUAL_TOLERANCE_DEG, 1.5)
    card = _issue(workspace, compass)
    workspace.set_setting(RESIDUAL_TOLERANCE_DEG, 5.0)
    text = _printed(workspace, card, tmp_path, "relaxed")
    assert "(limit 1.5°)" in text and "BEYOND THE LIMIT" in text
    assert "PROVISIONAL" in text and "exceeds the limit 1.5°" in text
    assert "limit 5°" not in text
    standing = card_standing(workspace.card_context(card.key))
    assert standing.limit_deg == 1.5 and standing.limit_recorded and standing.beyond_limit


def test_a_card_without_a_recorded_limit_says_it_is_judged_by_todays_setting(
    workspace: Workspace, tmp_path: Path
) -> None:
    compass = _compass(workspace)
    card = _issue(workspace, compass)
    # as a card of a log from before migration 6 has it
    workspace.log._db.execute(
        "UPDATE card SET residual_tolerance_deg = NULL WHERE id = ?", (card.id,)
    )
    workspace.log._db.commit()
    assert workspace.log.card(card.id).residual_tolerance_deg is None
    workspace.set_setting(RESIDUAL_TOLERANCE_DEG, 2.0)
    text = _printed(workspace, card, tmp_path, "unrecorded")
    assert f"(limit 2° {FALLBACK})" in text and "within the limit" in text
    standing = card_standing(workspace.card_context(card.key))
    assert standing.limit_deg == 2.0 and not standing.limit_recorded
    # judged by the setting, it follows the setting, and says so each time
    workspace.set_setting(RESIDUAL_TOLERANCE_DEG, 1.5)
    text = _printed(workspace, card, tmp_path, "tightened")
    assert f"(limit 1.5° {FALLBACK})" in text and "BEYOND THE LIMIT" in text


def test_a_card_with_a_damaged_limit_prints_with_the_fallback(
    workspace: Workspace, tmp_path: Path
) -> None:
    compass = _compass(workspace)
    card = _issue(workspace, compass)
    workspace.log._db.execute(
        "UPDATE card SET residual_tolerance_deg = 'a lot' WHERE id = ?", (card.id,)
    )
    workspace.log._db.commit()
    text = _printed(workspace, card, tmp_path, "damaged")
    assert f"(limit 3° {FALLBACK})" in text and "MAGNETIC COMPASS DEVIATION CARD" in text


@pytest.mark.parametrize("paper", ["A4", "Letter"])
def test_the_fallback_wording_fits_the_page_in_a_longer_language(
    workspace: Workspace, tmp_path: Path, paper: str
) -> None:
    from tests.report.test_report_language import _overlaps, longer

    compass = _compass(workspace)
    card = _issue(workspace, compass)
    workspace.log._db.execute(
        "UPDATE card SET residual_tolerance_deg = NULL WHERE id = ?", (card.id,)
    )
    workspace.log._db.commit()
    i18n.install(longer, ",")
    path = tmp_path / f"longer-{paper}.pdf"
    write_pdf([render_card(card_print(workspace.card_context(card.key)), paper)], path)
    assert _overlaps(path) == []
    assert "—" in pdf_text(path)
