"""Issue 13, the compass error book in the window: typed, kept, judged, printed, and by itself."""

from __future__ import annotations

import datetime as dt
import math
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Literal

import pytest
from PySide6.QtCore import Qt
from PySide6.QtWidgets import QMessageBox, QPushButton, QWidget
from pytestqt.qtbot import QtBot

from compass_gui.core.nmea import HeadingFix, PositionFix
from compass_gui.core.position import Position
from compass_gui.core.records import CompassCheck
from compass_gui.ui.book_view import BookView, book_rows
from compass_gui.ui.main_window import MainWindow
from compass_gui.ui.navigator import NavigatorItem
from tests.ui.helpers import when_modal

HERE = Position(54.5, 18.6)


def _book(window: MainWindow) -> BookView:
    window.tabs.setCurrentWidget(window.book_view)
    assert window.book_view.compass_id is not None
    return window.book_view


def _card_deviation(window: MainWindow, compass_deg: float) -> float:
    context = window.workspace.current_card_context(window.book_view.compass_id or 0)
    assert context is not None
    deviation, _ = context.model.deviation_by_compass(compass_deg)
    return float(deviation)


def _own_vessel(window: MainWindow, tmp_path: Path) -> int:
    """A vessel of the user's own (the demonstration's card exported and imported): its compass."""
    card = window.context
    assert card is not None and card.card.id is not None
    path = tmp_path / "card.json"
    window.workspace.export_card(card.card.id, path)
    assert window.import_file(str(path))
    (vessel,) = [v for v in window.workspace.log.vessels() if not v.demo]
    (compass,) = window.workspace.compasses(vessel.key)
    window.refresh(NavigatorItem("compass", vessel.key, compass.key))
    assert window.book_view.compass_id == compass.key
    return compass.key


def _typed(qtbot: QtBot, view: BookView, **fields: str) -> None:
    for name, text in fields.items():
        edit = view.editor.edits[name]
        edit.clear()
        qtbot.keyClicks(edit, text)


def test_enter_records_a_check_at_once_and_keeps_the_source_variation_and_gyro_error(
    window: MainWindow, qtbot: QtBot
) -> None:
    view = _book(window)
    compass_id = view.compass_id or 0
    before = len(window.workspace.checks(compass_id))
    view.editor.source.setCurrentIndex(view.editor.source.findData("gyro"))
    _typed(qtbot, view, compass="045", gyro_heading="047.5", gyro_error="0.5 low", variation="1E")
    qtbot.keyClicks(view.observer, "Kowalski")
    qtbot.keyClick(view.editor.edits["gyro_heading"], Qt.Key.Key_Return)
    checks = window.workspace.checks(compass_id)
    assert len(checks) == before + 1  # in the log at once
    check = checks[0]
    assert check.deviation_deg == pytest.approx(47.5 + 0.5 - 1.0 - 45.0)
    assert (check.source, check.observer, check.automatic) == ("gyro", "Kowalski", False)
    assert abs(check.observed - dt.datetime.now(dt.UTC)) < dt.timedelta(minutes=1)
    row = book_rows(view)[0]
    options = window.workspace.options()
    card = _card_deviation(window, 45.0)
    assert row[2] == "045.0" and row[3] == "gyro" and row[4] == "+2.0"
    assert row[5] == options.deviation(card).rstrip("°")
    assert row[6] == options.deviation(2.0 - card).rstrip("°")
    # kept for the next check: the source, variation, gyro error and the observer
    assert view.editor.current_source() == "gyro"
    assert view.editor.edits["gyro_error"].text() == "0.5 low"
    assert view.editor.edits["variation"].text() == "1E"
    assert view.editor.edits["compass"].text() == view.editor.edits["gyro_heading"].text() == ""
    assert view.observer.text() == "Kowalski"
    assert "Recorded" in view.problem.text()
    # the second check: two fields and Enter
    _typed(qtbot, view, compass="135", gyro_heading="136")
    qtbot.keyClick(view.editor.edits["gyro_heading"], Qt.Key.Key_Enter)
    assert len(window.workspace.checks(compass_id)) == before + 2
    assert window.workspace.checks(compass_id)[0].deviation_deg == pytest.approx(0.5)


def test_a_bad_entry_is_not_recorded_and_says_why(window: MainWindow, qtbot: QtBot) -> None:
    view = _book(window)
    compass_id = view.compass_id or 0
    before = len(window.workspace.checks(compass_id))
    _typed(qtbot, view, compass="45x", deviation="1E")
    qtbot.mouseClick(view.record_button, Qt.MouseButton.LeftButton)
    assert len(window.workspace.checks(compass_id)) == before
    assert view.problem.text().startswith("Compass heading")
    assert view.editor.edits["compass"].text() == "45x"  # kept as typed


def test_a_check_is_left_out_and_taken_in_again_and_stays_in_the_book(
    window: MainWindow, qtbot: QtBot
) -> None:
    view = _book(window)
    for heading in ("010", "100"):
        _typed(qtbot, view, compass=heading, deviation="0.5W")
        qtbot.keyClick(view.editor.edits["deviation"], Qt.Key.Key_Return)
    view.table.setCurrentCell(1, 0)
    assert view.exclude_button.text().replace("&", "") == "Leave out of the estimate"
    qtbot.mouseClick(view.exclude_button, Qt.MouseButton.LeftButton)
    checks = window.workspace.checks(view.compass_id or 0)
    assert [c.excluded for c in checks[:2]] == [False, True]
    assert book_rows(view)[1][8] == "out"
    assert view.count.text().startswith(f"{len(checks)} checks in the book, {len(checks) - 1}")
    view.table.setCurrentCell(1, 0)
    assert view.exclude_button.text().replace("&", "") == "Take into the estimate"
    qtbot.mouseClick(view.exclude_button, Qt.MouseButton.LeftButton)
    assert not window.workspace.checks(view.compass_id or 0)[1].excluded
    assert book_rows(view)[1][8] == ""


def add_checks_b_moved(
    window: MainWindow,
    compass_id: int,
    headings: Sequence[float],
    moved_b: Sequence[float],
    times: Sequence[dt.datetime],
) -> None:
    """Checks by gyro on ``headings`` at ``times``, as if B had moved from the card's by ``moved_b``."""
    for heading, moved, when in zip(headings, moved_b, times, strict=True):
        deviation = _card_deviation(window, heading) + moved * math.sin(math.radians(heading))
        window.workspace.add_check(
            CompassCheck(
                compass_id, when, float(heading), round(deviation, 2), source="gyro", position=HERE
            )
        )


def _off_checks(window: MainWindow, compass_id: int, moved_b: float = 3.0) -> None:
    """Eight checks on a swing's headings, ten minutes apart, as if B had moved by ``moved_b``."""
    now = dt.datetime.now(dt.UTC)
    headings = [float(h) for h in range(0, 360, 45)]
    times = [now - dt.timedelta(minutes=10 * (8 - k)) for k in range(8)]
    add_checks_b_moved(window, compass_id, headings, [moved_b] * 8, times)


def test_the_book_says_the_card_is_off_and_offers_a_new_card(
    window: MainWindow, qtbot: QtBot, tmp_path: Path
) -> None:
    compass_id = _own_vessel(window, tmp_path)
    view = _book(window)
    assert not view.new_card_button.isVisible()
    _off_checks(window, compass_id)
    _typed(qtbot, view, compass="090", deviation=f"{_card_deviation(window, 90.0) + 3.0:.1f}")
    qtbot.keyClick(view.editor.edits["deviation"], Qt.Key.Key_Return)
    assert view.verdict is not None and view.verdict.card_is_off
    assert "the card is off by up to" in view.verdict_label.text()
    assert window.palettes.colours.warning in view.verdict_label.styleSheet()
    assert view.update_button.isVisible() and view.new_card_button.isVisible()
    # the card view: the verdict, and the nine checks on the curve
    card_view = window.card_view
    assert card_view.book_verdict.text().startswith("⚠ Compass error book: B has moved")
    assert window.palettes.colours.warning in card_view.book_verdict.styleSheet()
    assert card_view.plot.check_count() == 9
    window.tabs.setCurrentWidget(window.history_view)  # the book's history is drawn when shown
    # the estimate at each check but the first (one heading alone cannot separate B and C)
    assert window.history_view.plot.book_points() == 8
    window.tabs.setCurrentWidget(view)
    assert "The compass error book on" in window.history_view.book_line.text()

    cards_before = len(window.workspace.log.cards(compass_id))
    seen: list[str] = []

    def answer(box: QWidget, yes: bool) -> None:
        assert isinstance(box, QMessageBox)
        seen.append(box.informativeText())
        wanted = "Issue the card" if yes else "Not now"
        (button,) = [b for b in box.buttons() if b.text().replace("&", "") == wanted]
        assert isinstance(button, QPushButton)
        button.click()

    when_modal(lambda box: answer(box, False))
    qtbot.mouseClick(view.new_card_button, Qt.MouseButton.LeftButton)
    assert len(window.workspace.log.cards(compass_id)) == cards_before  # Not now: nothing
    when_modal(lambda box: answer(box, True))
    qtbot.mouseClick(view.new_card_button, Qt.MouseButton.LeftButton)
    assert seen and seen[-1].startswith("From the compass error book: 9 checks")
    cards = window.workspace.log.cards(compass_id)
    assert len(cards) == cards_before + 1
    new = window.workspace.log.current_card(compass_id)
    assert new is not None and new.notes == seen[-1]  # the provenance, on the card
    assert window.context is not None and window.context.card.id == new.id  # navigator on it
    assert window.selected == NavigatorItem("card", window.context.vessel.key, compass_id, new.key)
    assert new.coefficients.degrees()["B"] == pytest.approx(
        window.workspace.log.card(new.previous_id).coefficients.degrees()["B"] + 3.0, abs=0.3
    )
    # the new card's book starts afresh from today's checks: no longer off
    assert not (view.verdict is not None and view.verdict.card_is_off)


def test_the_update_is_offered_when_the_card_is_off(
    window: MainWindow, qtbot: QtBot, tmp_path: Path
) -> None:
    compass_id = _own_vessel(window, tmp_path)
    _off_checks(window, compass_id)
    view = _book(window)
    view.reload()
    assert view.update_button.isVisible()
    qtbot.mouseClick(view.update_button, Qt.MouseButton.LeftButton)
    qtbot.waitUntil(lambda: window.wizard is not None and window.wizard.isVisible())
    assert window.wizard.flow.KIND == "update"  # type: ignore[union-attr]
    assert window.wizard.flow.survey.compass_id == compass_id  # type: ignore[union-attr]
    window.wizard.reject()  # type: ignore[union-attr]


def test_a_card_from_the_book_goes_to_its_own_compass_even_the_demonstrations(
    window: MainWindow, qtbot: QtBot
) -> None:
    view = _book(window)
    compass_id = view.compass_id or 0
    _off_checks(window, compass_id)
    view.reload()
    vessels = [v.name for v in window.workspace.log.vessels()]
    cards = len(window.workspace.log.cards(compass_id))

    def issue(box: QWidget) -> None:
        assert isinstance(box, QMessageBox)
        (button,) = [b for b in box.buttons() if b.text().replace("&", "") == "Issue the card"]
        button.click()

    when_modal(issue)
    qtbot.mouseClick(view.new_card_button, Qt.MouseButton.LeftButton)
    assert [v.name for v in window.workspace.log.vessels()] == vessels  # no copy of the vessel
    assert len(window.workspace.log.cards(compass_id)) == cards + 1  # on the compass itself
    new = window.workspace.log.current_card(compass_id)
    assert new is not None and new.notes.startswith("From the compass error book")
    assert window.workspace.backups()  # a card issued is worth a backup, as a finished survey


# --- the feed and the model ---------------------------------------------------------------


@dataclass
class FakeFeed:
    """A heading feed whose fixes a test sets (fresh unless set to None)."""

    true_deg: float | None = 90.0
    magnetic_deg: float | None = 86.0
    position: Position | None = HERE
    running: bool = True

    def latest_heading(self, kind: Literal["true", "magnetic"]) -> HeadingFix | None:
        value = self.true_deg if kind == "true" else self.magnetic_deg
        if value is None:
            return None
        sentence = "HDT" if kind == "true" else "HDG"
        return HeadingFix(kind, value, time.monotonic(), "HE", sentence)

    def latest_position(self) -> PositionFix | None:
        if self.position is None:
            return None
        return PositionFix(self.position, None, time.monotonic(), "GGA")


def test_f5_takes_the_feeds_heading_and_ctrl_m_the_models_variation(
    window: MainWindow, qtbot: QtBot
) -> None:
    view = _book(window)
    feed = FakeFeed(magnetic_deg=123.4)
    view.editor.feed = feed
    view.feed = feed
    compass = view.editor.edits["compass"]
    compass.setFocus()
    qtbot.keyClick(compass, Qt.Key.Key_F5)
    assert compass.text() == "123.4"
    view.editor.source.setCurrentIndex(view.editor.source.findData("gnss"))
    _typed(qtbot, view, true_heading="125", position="54 30 N 18 36 E")
    variation = view.editor.edits["variation"]
    qtbot.keyClick(variation, Qt.Key.Key_M, Qt.KeyboardModifier.ControlModifier)
    from compass_gui.core.geomag import earth_field

    model = earth_field(HERE, dt.date.today()).declination_deg
    assert view.editor.advice is not None
    assert variation.text() == view.editor.advice.text
    assert float(variation.text().rstrip("EW")) == pytest.approx(abs(model), abs=0.06)
    qtbot.keyClick(variation, Qt.Key.Key_Return)
    check = window.workspace.checks(view.compass_id or 0)[0]
    assert check.position == Position(54.5, 18.6)
    assert check.deviation_deg == pytest.approx(125.0 - round(model, 1) - 123.4, abs=1e-6)


def test_automatic_checks_on_a_steady_heading_from_a_fake_feed(
    window: MainWindow, qtbot: QtBot
) -> None:
    view = _book(window)
    compass_id = view.compass_id or 0
    feed = FakeFeed(true_deg=None)
    view.feed = feed
    view.reload()
    assert not view.auto_box.isEnabled()  # no gyro heading: nothing to compare with
    assert "HDT or THS" in view.auto_status.text()
    feed.true_deg = 90.0
    view.reload()
    assert view.auto_box.isEnabled() and not view.auto_box.isChecked()  # off by default
    now = [1000.0]
    view.clock = lambda: now[0]
    start = dt.datetime(2026, 3, 1, 10, 0, tzinfo=dt.UTC)
    view.utc_clock = lambda: start + dt.timedelta(seconds=now[0] - 1000.0)
    qtbot.mouseClick(view.auto_box, Qt.MouseButton.LeftButton)
    assert view.auto_box.isChecked() and view.auto_timer.isActive()
    before = len(window.workspace.checks(compass_id))
    made = []
    for _ in range(200):  # 200 s of fixes, the first check after a minute of steady heading
        if (stored := view.sample_feed()) is not None:
            made.append((now[0], stored))
        now[0] += 1.0
    assert [t for t, _ in made] == [1060.0]
    ((_, check),) = made
    from compass_gui.core.geomag import earth_field

    variation = earth_field(HERE, start + dt.timedelta(seconds=60)).declination_deg
    assert check.automatic and check.position == HERE
    assert check.deviation_deg == pytest.approx(90.0 - variation - 86.0)
    assert len(window.workspace.checks(compass_id)) == before + 1
    assert book_rows(view)[0][8] == "auto"
    assert "next check in" in view.auto_status.text()
    # the ship turns: no check while she does
    for _ in range(200):
        feed.true_deg = (feed.true_deg or 0.0) + 0.5
        assert view.sample_feed() is None
        now[0] += 1.0
    assert "steady heading" in view.auto_status.text()
    # another compass chosen: the box is let go (the feed's compass was this one)
    window.refresh(NavigatorItem("vessel", window.workspace.add_vessel("Nordic Star").key))
    assert not view.auto_box.isChecked() and not view.auto_timer.isActive()


# --- printing and the tab ----------------------------------------------------------------------


def test_the_book_is_saved_as_pdf_and_previewed(
    window: MainWindow, qtbot: QtBot, tmp_path: Path
) -> None:
    import subprocess

    view = _book(window)
    _typed(qtbot, view, compass="200", deviation="1.5E")
    qtbot.keyClick(view.editor.edits["deviation"], Qt.Key.Key_Return)
    path = tmp_path / "book.pdf"
    window.save_book_pdf(str(path))
    qtbot.waitUntil(lambda: not window.tasks.busy, timeout=60000)
    assert path.exists()
    text = subprocess.run(
        ["pdftotext", str(path), "-"], capture_output=True, text=True, check=True
    ).stdout
    assert (
        window.workspace.vessel(window.workspace.compass(view.compass_id).vessel_id).name.split()[0]
        in text
    )
    previews: list[object] = []
    window.printing.preview(window._book_pages(), on_ready=lambda dialog: previews.append(dialog))
    qtbot.waitUntil(lambda: bool(previews), timeout=60000)


def test_the_book_tab_opens_by_ctrl_4_and_f1_opens_its_section(
    window: MainWindow, qtbot: QtBot, monkeypatch: pytest.MonkeyPatch
) -> None:
    import compass_gui.ui.manual as manual

    opened: list[str | None] = []
    monkeypatch.setattr(manual, "show_manual", lambda parent, section=None: opened.append(section))
    window.activateWindow()
    qtbot.keyClick(window, Qt.Key.Key_4, Qt.KeyboardModifier.ControlModifier)
    assert window.tabs.currentWidget() is window.book_view
    qtbot.keyClick(window.book_view.table, Qt.Key.Key_F1)
    assert opened == ["book"]
