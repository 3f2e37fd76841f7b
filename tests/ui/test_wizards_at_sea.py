"""At sea, away from leading lines: δ from the sun or a star, the variation from the model, the feed.

The wizards are driven through their real widgets and keys: the sun's bearing
typed on the update's observation page with the variation from the World
Magnetic Model (Ctrl+M), a body below the horizon refused, the position and
time kept from heading to heading, H by the model on the shore page, and the
heading feed's live values taken with F5 (a fake feed: the feed's own UDP tests
are elsewhere).
"""

from __future__ import annotations

import datetime as dt
import math
import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pytest
from PySide6.QtCore import Qt
from PySide6.QtWidgets import QApplication, QWizard
from pytestqt.qtbot import QtBot

from compass_gui.core import Ship
from compass_gui.core.celestial import body_azimuth
from compass_gui.core.geomag import earth_field
from compass_gui.core.position import Position, parse_position
from compass_gui.ui.main_window import MainWindow
from compass_gui.ui.wizards import common
from compass_gui.ui.wizards.common import NO_FRESH_HEADING, EntryEditor, FlowWizard
from tests.ui.test_wizard_flow import _card
from tests.ui.test_wizard_walk import SWING
from tests.ui.test_wizards import _fill, _new_compass, _next, _page, _start, _type

# typing into the body's list opens its completer's popup, which the offscreen platform cannot
# raise or give the keyboard to (it says so; on a real screen it is the list one picks from)
pytestmark = pytest.mark.qt_log_ignore(
    "This plugin does not support raise", "This plugin does not support grabbing the keyboard"
)

SHIP = Ship.example("compensated")
STORM = SHIP.with_correctors(
    dP=math.radians(2.2) * SHIP.lam * SHIP.H, dQ=math.radians(-1.4) * SHIP.lam * SHIP.H
)
GDANSK = "54°22.0'N 018°40.0'E"
MORNING = "2026-06-01 08:00:00Z"  # the sun 45.6° high, in the south-east
NIGHT = "2026-06-01 22:00Z"  # the sun 12.9° below the horizon
WIDTH, HEIGHT = common.SMALL_SCREEN


@dataclass
class _Fix:
    heading_deg: float = 0.0
    sentence: str = "HDT"
    received: float = 0.0
    position: Position | None = None
    utc: dt.datetime | None = None


@dataclass
class FakeFeed:
    """A HeadingFeed as the entry sees it: ``latest_*`` give None when stale, ``running`` says on."""

    running: bool = True
    headings: dict[str, _Fix] = field(default_factory=dict)
    where: _Fix | None = None

    def latest_heading(self, kind: str) -> _Fix | None:
        return self.headings.get(kind)

    def latest_position(self) -> _Fix | None:
        return self.where


@pytest.fixture
def feed(monkeypatch: pytest.MonkeyPatch) -> FakeFeed:
    fake = FakeFeed()
    monkeypatch.setattr(common, "heading_feed", lambda: fake)
    return fake


def _to_observation(window: MainWindow, qtbot: QtBot) -> tuple[FlowWizard, object]:
    """An update wizard on its observation page (the shore read); and the storm's reading on 063."""
    _new_compass(window, _card())
    reading = STORM.readings_by_compass(np.array([63.0]))
    wizard = _start(window, "update")
    _type(qtbot, _page(wizard, "start").observer, "Second officer")
    _next(qtbot, wizard)
    _type(qtbot, _page(wizard, "shore").readings, f"{reading.shore_force:.6f}")
    _next(qtbot, wizard)
    return wizard, reading


def _choose_body(qtbot: QtBot, editor: EntryEditor, name: str) -> None:
    line = editor.body.lineEdit()
    line.setFocus()
    line.selectAll()
    qtbot.keyClick(line, Qt.Key.Key_Backspace)
    qtbot.keyClicks(line, name)


def test_the_sun_s_bearing_with_the_model_s_variation_updates_b_and_c(
    window: MainWindow, qtbot: QtBot, tmp_path: Path
) -> None:
    wizard, reading = _to_observation(window, qtbot)
    page = _page(wizard, "observation")
    editor = page.editor
    _fill(qtbot, editor, source="celestial", compass="063")
    assert editor.body.isVisible() and editor.edits["position"].isVisible()
    _choose_body(qtbot, editor, "Sun")
    _fill(qtbot, editor, time=MORNING, position=GDANSK)
    # the model's variation is offered as soon as the position is known; Ctrl+M takes it
    wmm = earth_field(parse_position(GDANSK), dt.date(2026, 6, 1))
    note = editor.variation_note.text()
    assert (
        f"{abs(wmm.declination_deg):.1f}° E from WMM-2025 ± {wmm.declination_sigma_deg:.1f}°"
        in (note)
        and "the chart's value overrides it" in note
    )
    assert editor.variation_note.isVisible() and editor.use_model.isVisible()
    editor.edits["variation"].setFocus()
    qtbot.keyClick(editor.edits["variation"], Qt.Key.Key_M, Qt.KeyboardModifier.ControlModifier)
    assert editor.edits["variation"].text() == f"{wmm.declination_deg:.1f}E"
    assert editor.variation_note.text().startswith("In the field: ")
    variation = round(wmm.declination_deg, 1)
    sun = body_azimuth("sun", dt.datetime(2026, 6, 1, 8, 0, tzinfo=dt.UTC), parse_position(GDANSK))
    # as read off the azimuth circle: to 0.1° (the deviation is then off by up to 0.05°)
    bearing = round(sun.azimuth_deg - variation - reading.deviation_deg[0], 1)
    _fill(qtbot, editor, compass_bearing=f"{bearing:.1f}", readings=f"{reading.force[0]:.2f}")
    formula = editor.formula.text()
    assert (
        f"true azimuth {sun.azimuth_deg:05.1f}° (Sun, altitude {sun.altitude_deg:.1f}°)" in formula
    )
    assert f"compass bearing {bearing:05.1f}°" in formula
    deviation = sun.azimuth_deg - variation - bearing
    assert f"variation +{variation:.1f}° → deviation {deviation:+.1f}°" in formula
    assert "compass error" in formula
    assert "for 0.1° the time must be right to" in editor.info.text()  # how exact the time must be
    assert wizard.button(QWizard.WizardButton.NextButton).isEnabled(), page.problem.text()
    wizard.resize(WIDTH, HEIGHT)
    QApplication.processEvents()
    shots = Path(os.environ.get("COMPASS_SCREENSHOTS", tmp_path))
    wizard.grab().save(str(shots / "wizard-update-celestial.png"))
    _next(qtbot, wizard)
    page = _page(wizard, "result")
    flow = page.flow
    found = flow.summary_numbers()
    truth = STORM.coefficients().degrees()
    assert (
        abs(found["B"] - truth["B"]) < 0.1 and abs(found["C"] - truth["C"]) < 0.1
    )  # moved 2.2, 1.4
    observation = flow.observations("update")[-1]
    assert observation.source == "celestial"
    assert observation.position == parse_position(GDANSK)
    assert observation.observed == dt.datetime(2026, 6, 1, 8, 0, tzinfo=dt.UTC)
    assert observation.inputs["variation_source"] == "wmm"
    assert observation.inputs["reduction"]["azimuth"] == pytest.approx(sun.azimuth_deg)
    wizard.reject()


def test_a_typed_variation_wins_and_a_body_below_the_horizon_is_refused(
    window: MainWindow, qtbot: QtBot
) -> None:
    wizard, reading = _to_observation(window, qtbot)
    page = _page(wizard, "observation")
    editor = page.editor
    next_button = wizard.button(QWizard.WizardButton.NextButton)
    _fill(qtbot, editor, source="celestial", compass="063", position=GDANSK, time=NIGHT)
    _choose_body(qtbot, editor, "Sun")
    qtbot.keyClick(editor.edits["position"], Qt.Key.Key_M, Qt.KeyboardModifier.ControlModifier)
    _fill(qtbot, editor, compass_bearing="120.0", readings=f"{reading.force[0]:.8f}")
    problem = page.problem.text()
    assert "Body" in problem and "below the horizon" in problem and "UTC" in problem
    assert not next_button.isEnabled()
    # the chart's value typed over the model's: the officer's wins, and is recorded as typed
    _fill(qtbot, editor, time=MORNING, variation="5.0E")
    assert "deviation" in editor.formula.text() and "variation +5.0°" in editor.formula.text()
    assert "Ctrl+M puts it in" not in editor.variation_note.text()  # offered no more, still shown
    assert next_button.isEnabled(), page.problem.text()
    _next(qtbot, wizard)
    observation = _page(wizard, "result").flow.observations("update")[-1]
    assert observation.inputs["variation_source"] == "typed"
    assert observation.inputs["reduction"]["variation"] == 5.0
    wizard.reject()


def test_a_bad_position_or_time_is_refused_naming_the_field(
    window: MainWindow, qtbot: QtBot
) -> None:
    wizard, reading = _to_observation(window, qtbot)
    page = _page(wizard, "observation")
    editor = page.editor
    next_button = wizard.button(QWizard.WizardButton.NextButton)
    _fill(qtbot, editor, compass="063", deviation="1.5E", readings=f"{reading.force[0]:.8f}")
    assert next_button.isEnabled()
    _fill(qtbot, editor, position="54 22 X 18 40 E")
    assert page.problem.text().startswith("Position") and not next_button.isEnabled()
    _fill(qtbot, editor, position="54 22 N 18 40 E", time="25:99")
    assert page.problem.text().startswith("Time (UTC)") and not next_button.isEnabled()
    _fill(qtbot, editor, time="09:05+01:00")  # a local time with its zone
    assert next_button.isEnabled(), page.problem.text()
    _next(qtbot, wizard)
    observation = _page(wizard, "result").flow.observations("update")[-1]
    assert observation.position == Position(54 + 22 / 60, 18 + 40 / 60)
    assert observation.observed is not None and observation.observed.utcoffset() == dt.timedelta(0)
    assert (observation.observed.hour, observation.observed.minute) == (8, 5)
    assert "variation_source" not in observation.inputs  # δ typed directly: no variation used
    wizard.reject()


def test_the_body_list_has_the_sun_polaris_and_the_stars_and_is_searched_by_typing(
    window: MainWindow, qtbot: QtBot
) -> None:
    wizard, _ = _to_observation(window, qtbot)
    editor = _page(wizard, "observation").editor
    _fill(qtbot, editor, source="celestial")
    names = [editor.body.itemText(i) for i in range(editor.body.count())]
    assert names[:2] == ["Sun", "Polaris"] and "Sirius" in names and len(names) == 59
    completer = editor.body.completer()
    completer.setCompletionPrefix("iriu")  # a part of the name finds it
    assert completer.currentCompletion() == "Sirius"
    _choose_body(qtbot, editor, "vega")  # any case
    assert editor.entry().texts["body"] == "Vega"
    _choose_body(qtbot, editor, "Nostar")
    _fill(qtbot, editor, compass="063", position=GDANSK, time=NIGHT, compass_bearing="300")
    assert "Body" in wizard.currentPage().problem.text()
    wizard.reject()


def test_position_and_time_kept_through_a_swing_the_time_taken_anew(
    window: MainWindow, qtbot: QtBot
) -> None:
    from tests.ui.test_wizard_walk import walk_to

    wizard = walk_to(qtbot, window, "full", "swing")
    page = wizard.currentPage()
    editor = page.editor
    _fill(qtbot, editor, compass="000", deviation="1.0E", position=GDANSK, time="07:58:10")
    qtbot.keyClick(editor.edits["deviation"], Qt.Key.Key_Return)
    assert page.list.rowCount() == 1
    assert editor.edits["position"].text() == GDANSK  # kept, like the variation
    assert editor.edits["time"].text() == ""  # each heading has its own time: now, unless typed
    _fill(qtbot, editor, compass="045", deviation="0.5E")
    qtbot.keyClick(editor.edits["deviation"], Qt.Key.Key_Return)
    first, second = page.flow.observations("residual")
    assert first.position == second.position == parse_position(GDANSK)
    assert (first.observed.hour, first.observed.minute, first.observed.second) == (7, 58, 10)
    now = dt.datetime.now(dt.UTC)
    assert second.observed is not None and abs((now - second.observed).total_seconds()) < 60
    # F5 in the time field puts the time now in, as if typed
    editor.edits["time"].setFocus()
    qtbot.keyClick(editor.edits["time"], Qt.Key.Key_F5)
    assert editor.edits["time"].text().endswith("Z") and page.flow.entry("swing").text("time")
    wizard.reject()


def test_the_feed_s_fresh_heading_is_shown_and_taken_with_f5_and_a_stale_one_never(
    window: MainWindow, qtbot: QtBot, feed: FakeFeed
) -> None:
    feed.headings["true"] = _Fix(71.34, "HDT")
    wizard, _ = _to_observation(window, qtbot)
    editor = _page(wizard, "observation").editor
    _fill(qtbot, editor, source="gyro", compass="063")
    note = editor.feed_notes["gyro_heading"]
    assert note.isVisible() and note.text() == "HDT 071.3° — F5 takes it"
    assert not editor.feed_notes["compass"].isVisible()  # no magnetic heading from this feed
    gyro = editor.edits["gyro_heading"]
    gyro.setFocus()
    qtbot.keyClick(gyro, Qt.Key.Key_F5)
    assert gyro.text() == "071.3" and editor.flow.entry("update").text("gyro_heading") == "071.3"
    # stale: nothing is taken, and the field says so
    del feed.headings["true"]
    _type(qtbot, gyro, "070.0")
    qtbot.keyClick(gyro, Qt.Key.Key_F5)
    assert gyro.text() == "070.0"
    assert note.isVisible() and note.text() == NO_FRESH_HEADING
    # a magnetic heading (HDG) beside the compass heading
    feed.headings["magnetic"] = _Fix(62.96, "HDG")
    editor.show_feed()
    assert editor.feed_notes["compass"].text() == "HDG 063.0° — F5 takes it"
    compass = editor.edits["compass"]
    _type(qtbot, compass, "")
    qtbot.keyClick(compass, Qt.Key.Key_F5)
    assert compass.text() == "063.0"
    # the feed turned off: nothing beside the fields, F5 takes nothing
    feed.running = False
    feed.headings["true"] = _Fix(75.0, "HDT")
    editor.show_feed()
    assert not note.isVisible() and not editor.feed_notes["compass"].isVisible()
    qtbot.keyClick(gyro, Qt.Key.Key_F5)
    assert gyro.text() == "070.0"
    wizard.reject()


def test_the_feed_s_position_gives_the_variation_and_h_on_the_shore_page(
    window: MainWindow, qtbot: QtBot, feed: FakeFeed
) -> None:
    feed.where = _Fix(position=parse_position(GDANSK), sentence="RMC")
    _new_compass(window, _card())
    wizard = _start(window, "update")
    _type(qtbot, _page(wizard, "start").observer, "Second officer")
    _next(qtbot, wizard)
    page = _page(wizard, "shore")
    wmm = earth_field(parse_position(GDANSK), dt.datetime.now(dt.UTC).date())
    h = f"{round(wmm.h_nt):,}".replace(",", "\u2009")
    assert page.field_here.isVisible()
    assert page.field_here.text().startswith(f"H here {h} nT (WMM-2025), at the feed's position")
    _type(qtbot, page.readings, "44.4")
    _next(qtbot, wizard)
    editor = _page(wizard, "observation").editor
    _fill(qtbot, editor, source="gnss", compass="063")
    assert editor.advice is not None and editor.advice.where == "feed"
    assert editor.edits["variation"].placeholderText().startswith(f"{editor.advice.text} (model)")
    # F5 in the position field takes the feed's position
    position = editor.edits["position"]
    position.setFocus()
    qtbot.keyClick(position, Qt.Key.Key_F5)
    assert position.text() == GDANSK
    feed.where = None  # stale: the position stays as it was taken, nothing new is taken
    _type(qtbot, position, "")
    qtbot.keyClick(position, Qt.Key.Key_F5)
    assert position.text() == ""
    wizard.reject()


def test_no_position_anywhere_offers_no_variation_and_no_h(
    window: MainWindow, qtbot: QtBot
) -> None:
    wizard, _ = _to_observation(window, qtbot)
    wizard.back()
    assert not _page(wizard, "shore").field_here.isVisible()
    _next(qtbot, wizard)
    editor = _page(wizard, "observation").editor
    _fill(qtbot, editor, source="transit", compass="063")
    assert editor.advice is None and not editor.use_model.isVisible()
    assert not editor.variation_note.isVisible()
    editor.edits["variation"].setFocus()
    qtbot.keyClick(editor.edits["variation"], Qt.Key.Key_M, Qt.KeyboardModifier.ControlModifier)
    assert editor.edits["variation"].text() == ""  # nothing to put in
    wizard.reject()


def test_a_swing_by_the_sun_fits_the_ship(window: MainWindow, qtbot: QtBot) -> None:
    """Eight headings by the sun's bearing, the time typed for each: the fit finds the ship."""
    from tests.ui.test_wizard_walk import walk_to

    wizard = walk_to(qtbot, window, "full", "swing")
    page = wizard.currentPage()
    editor = page.editor
    ship = Ship.example("compensated")
    _fill(qtbot, editor, source="celestial", position=GDANSK, variation="6.8E")
    _choose_body(qtbot, editor, "sun")
    where = parse_position(GDANSK)
    for index, heading in enumerate(SWING):
        when = dt.datetime(2026, 6, 1, 8, 5 * index, tzinfo=dt.UTC)
        sun = body_azimuth("sun", when, where)
        reading = ship.readings_by_compass(np.array([heading]))
        bearing = (sun.azimuth_deg - 6.8 - reading.deviation_deg[0]) % 360
        _fill(
            qtbot,
            editor,
            compass=f"{heading:05.1f}",
            time=when.strftime("%Y-%m-%d %H:%M:%SZ"),
            compass_bearing=f"{bearing:.6f}",
        )
        qtbot.keyClick(editor.edits["compass_bearing"], Qt.Key.Key_Return)
        assert page.list.rowCount() == index + 1, page.problem.text()
    _next(qtbot, wizard)
    fit = _page(wizard, "fit").flow.fit()
    truth = ship.coefficients().degrees()
    for name, value in fit.coefficients.degrees().items():
        assert abs(value - truth[name]) < 0.02, name
    wizard.reject()


# the pages with an observation entry, as the walk reaches them
_ENTRY_PAGES = {
    "full": ("airy", "swing"),
    "lambda": ("ship",),
    "update": ("observation", "check"),
}


@pytest.mark.parametrize("kind", sorted(_ENTRY_PAGES))
def test_every_entry_page_fits_1280_by_720_with_a_celestial_bearing_and_the_feed_on(
    window: MainWindow, qtbot: QtBot, feed: FakeFeed, kind: str, tmp_path: Path
) -> None:
    """The longest an entry gets: the sun low (the amplitude beside), the model's note, the feed."""
    from tests.ui.test_wizard_bridge import assert_fits_small_screen
    from tests.ui.test_wizard_walk import walk

    feed.headings["true"] = _Fix(71.3, "HDT")
    feed.headings["magnetic"] = _Fix(63.0, "HDG")
    feed.where = _Fix(position=parse_position(GDANSK), sentence="RMC")
    shots = Path(os.environ.get("COMPASS_SCREENSHOTS", tmp_path))
    seen = []
    for wizard in walk(qtbot, window, kind):
        page = wizard.currentPage()
        if page.page_name not in _ENTRY_PAGES[kind] or not page.editor.isEnabled():
            continue
        editor = page.editor
        before = editor.entry()
        _fill(qtbot, editor, source="celestial", compass="063", position=GDANSK)
        _choose_body(qtbot, editor, "Sun")
        _fill(qtbot, editor, time="2026-06-01 02:30Z", compass_bearing="045.0")
        if "readings" in editor.edits:
            _fill(qtbot, editor, readings="41.2 41.5 41.3")
        qtbot.keyClick(editor.edits["position"], Qt.Key.Key_M, Qt.KeyboardModifier.ControlModifier)
        assert "amplitude" in editor.info.text() and editor.variation_note.isVisible()
        assert editor.formula.isVisible() and editor.warning.isVisible()
        assert_fits_small_screen(wizard, f"{kind}/{page.page_name}")
        wizard.grab().save(str(shots / f"at-sea-{kind}-{page.page_name}.png"))
        seen.append(page.page_name)
        editor.set_entry(before)  # the walk goes on with what it typed
        editor.changed.emit()
    assert seen == list(_ENTRY_PAGES[kind])
    wizard.reject()


def test_the_real_feed_s_signals_reach_an_open_entry_and_a_closed_wizard_is_left_alone(
    window: MainWindow, qtbot: QtBot
) -> None:
    """The application's one feed outlives the wizards: its signals must not call a closed one."""
    from compass_gui.ui.nmea_feed import shared_feed

    real = shared_feed()
    wizard, _ = _to_observation(window, qtbot)
    editor = _page(wizard, "observation").editor
    assert editor.feed is real and not real.running  # off until the user turns it on
    real.status.emit("heading feed off")  # reaches the editor: nothing to show while off
    assert not any(note.isVisible() for note in editor.feed_notes.values())
    import shiboken6

    shiboken6.delete(editor)  # as when its wizard is gone
    real.status.emit("heading feed off")  # no editor left to call: no error
    wizard.reject()
