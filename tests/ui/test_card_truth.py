"""The card view tells the truth: an update beyond tolerance, a card without λ, a damaged card."""

from __future__ import annotations

import datetime as dt
import math

from pytestqt.qtbot import QtBot

from compass_gui.core import Ship
from compass_gui.core.records import Card, Compass, UpdateRecord, Vessel
from compass_gui.core.single import single_heading_update
from compass_gui.ui.main_window import MainWindow
from compass_gui.ui.navigator import NavigatorItem


def _compass(window: MainWindow, name: str) -> Compass:
    log = window.workspace.log
    vessel = log.add_vessel(Vessel(name))
    return log.add_compass(Compass(vessel.id, serial="T-1"))


def _show(window: MainWindow, card: Card) -> None:
    compass = window.workspace.log.compass(card.compass_id)
    window.refresh(NavigatorItem("card", compass.vessel_id, compass.id, card.id))


def test_an_update_that_left_the_compass_out_of_tolerance_says_so(window: MainWindow) -> None:
    log = window.workspace.log
    ship = Ship.example("compensated")
    compass = _compass(window, "Storm Petrel")
    first = log.add_card(
        Card(compass.id, dt.date(2026, 1, 5), "full", ship.coefficients(), ship.lam,
             valid_until=dt.date(2027, 1, 5))
    )  # fmt: skip
    storm = ship.with_correctors(dQ=math.radians(2.8) * ship.lam * ship.H)
    reading = storm.readings_by_compass([10.0])
    result = single_heading_update(
        ship.coefficients(), ship.lam, 10.0, float(reading.deviation_deg[0]),
        float(reading.force[0]), reading.shore_force,
    )  # fmt: skip
    record = UpdateRecord(
        10.0, float(reading.deviation_deg[0]), float(reading.force[0]), reading.shore_force,
        result.B_deg, result.C_deg, result.delta_B_deg, result.delta_C_deg, False, "transit",
        table_change_deg=result.table_change_deg, tolerance_deg=1.0,
    )  # fmt: skip
    update = log.add_card(
        Card(compass.id, dt.date(2026, 12, 1), "update", result.measured, ship.lam,
             valid_until=first.valid_until, previous_id=first.id, update=record,
             notes=record.describe())
    )  # fmt: skip
    _show(window, update)
    view = window.card_view
    text = view.update_verdict.text()
    assert "needs adjusting" in text and "NOT extended" in text
    assert "Within tolerance" not in text
    assert f"{result.table_change_deg:.1f}°" in text and "(tolerance 1°)" in text
    assert "The compass needs adjusting" in view.validity.text()
    assert view.update_verdict.property("warn") is True
    # History: B and C as found against the card in force before, 2.8° beyond the 1° tolerance
    point = window.workspace.history(compass.id).points[-1]
    assert point.drifted == ("C",)
    assert "⚠" in window.history_view.summary.text()
    table = window.history_view.table
    moved = table.item(0, table.columnCount() - 1)  # the newest card is the first row
    assert moved.text().startswith("⚠ C +2.80°")
    # legible: the warning colour, not the palette's white "bright text" — in every palette
    assert moved.foreground().color().name() == window.palettes.colours.warning.lower()
    day = window.palettes.colours.warning.lower()
    window.palettes.apply("night")
    moved = table.item(0, table.columnCount() - 1)
    assert moved.foreground().color().name() == window.palettes.colours.warning.lower() != day
    window.palettes.apply("day")


def test_a_card_without_lambda_says_what_updates_need(window: MainWindow) -> None:
    log = window.workspace.log
    compass = _compass(window, "No Lambda")
    card = log.add_card(Card(compass.id, dt.date(2026, 3, 1), "full", Ship().coefficients()))
    _show(window, card)
    assert "needed for single-heading updates" in window.card_view.lam.text()
    assert "λ from the deflector" in window.card_view.validity.text()


def test_a_damaged_card_is_neither_shown_nor_printed(window: MainWindow) -> None:
    log = window.workspace.log
    cards = log.cards(log.compasses(log.vessels()[0].id)[0].id)
    log._db.execute("UPDATE card SET coef_c = coef_c + 0.02 WHERE id = ?", (cards[-1].id,))
    _show(window, cards[-1])
    assert window.context is None
    assert "damaged in the compass log" in window.card_view.empty.text()
    assert window.card_view.empty.isVisible() and not window.card_view.body.isVisible()
    for action in (window.print_card_action, window.card_pdf_action, window.export_card_action):
        assert not action.isEnabled()
    # the card before it is whole and still shown
    _show(window, cards[0])
    assert window.context is not None and window.context.card.id == cards[0].id


def test_the_update_wizard_not_moving_the_correctors_issues_a_card_that_says_so(
    window: MainWindow, qtbot: QtBot
) -> None:
    from tests.ui.test_wizards import (
        SHIP,
        _fill,
        _finish,
        _new_compass,
        _next,
        _page,
        _start,
        _tick,
        _type,
    )

    valid = dt.date.today() + dt.timedelta(days=65)
    _new_compass(
        window,
        Card(None, dt.date.today() - dt.timedelta(days=300), "full", SHIP.coefficients(),
             SHIP.lam, valid_until=valid),
    )  # fmt: skip
    storm = SHIP.with_correctors(dQ=math.radians(-2.5) * SHIP.lam * SHIP.H)
    reading = storm.readings_by_compass([10.0])
    wizard = _start(window, "update")
    _type(qtbot, _page(wizard, "start").observer, "Second officer")
    _next(qtbot, wizard)
    _type(qtbot, _page(wizard, "shore").readings, f"{reading.shore_force:.6f}")
    _next(qtbot, wizard)
    page = _page(wizard, "observation")
    _fill(qtbot, page.editor, compass="010", deviation=f"{reading.deviation_deg[0]:.8f}",
          readings=f"{reading.force[0]:.8f}")  # fmt: skip
    _next(qtbot, wizard)
    assert "Beyond tolerance" in _page(wizard, "result").decision.text()
    _next(qtbot, wizard)
    page = _page(wizard, "adjust")
    _tick(qtbot, page.not_moved)
    _next(qtbot, wizard)
    _next(qtbot, wizard)  # no check observation
    page = _page(wizard, "finish")
    assert "NEEDS ADJUSTING" in page.summary.text()
    assert valid.isoformat() in page.summary.text()  # the old expiry, not a year from now
    with qtbot.waitSignal(wizard.card_made) as made:
        _finish(qtbot, wizard)
    card: Card = made.args[0]
    assert card.valid_until == valid and card.update.verdict == "not_adjusted"
    assert "needs adjusting" in window.card_view.update_verdict.text()


def test_the_fit_page_says_when_the_card_will_have_no_lambda(
    window: MainWindow, qtbot: QtBot
) -> None:
    from compass_gui.survey.entries import ObservationEntry
    from compass_gui.survey.full import CHECKLIST, FullCompensationFlow
    from compass_gui.ui.wizards.full_wizard import FullWizard

    compass = _compass(window, "No Deflector")
    flow = FullCompensationFlow.start(window.workspace.log, compass.id)
    flow.set_field("observer", "A. Adjuster")
    for key, _ in CHECKLIST:
        flow.tick(key)
    flow.skip_airy()
    ship = Ship.example("compensated")
    readings = ship.readings_by_compass([float(h) for h in range(0, 360, 40)])
    for heading, deviation in zip(readings.compass_deg, readings.deviation_deg, strict=True):
        flow.set_entry(
            "swing",
            ObservationEntry("direct", {"compass": f"{heading}", "deviation": f"{deviation:.6f}"}),
        )
        flow.add_swing()
    flow.go_to("fit")
    wizard = FullWizard(flow, window.palettes, window)
    qtbot.addWidget(wizard)
    wizard.show()
    page = wizard.currentPage()
    assert page.page_name == "fit"
    assert "No λ" in page.numbers.text() and "λ from the deflector" in page.numbers.text()
    wizard.reject()
    card = flow.finish()
    assert card.lam is None and "single-heading updates need it" in card.notes


def test_the_card_view_draws_the_limit_the_card_was_issued_with(
    window: MainWindow, qtbot: QtBot
) -> None:
    """A changed setting does not move an old card's tolerance lines (the printed card neither)."""
    from compass_gui.core.settings import RESIDUAL_TOLERANCE_DEG
    from compass_gui.ui.lazy_plot import LazyPlot

    qtbot.waitUntil(lambda: all(slot.built for slot in window.findChildren(LazyPlot)))
    context = window.context
    assert context is not None and context.card.residual_tolerance_deg is not None
    issued_with = context.card.residual_tolerance_deg
    window.workspace.set_setting(RESIDUAL_TOLERANCE_DEG, issued_with + 2.0)
    window.refresh()
    window._picked(window.selected)
    qtbot.waitUntil(lambda: window.card_view.plot_widget()._tolerance == issued_with)
