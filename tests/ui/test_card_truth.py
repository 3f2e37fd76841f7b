"""The card view tells the truth: an update beyond tolerance, a card without λ, a damaged card."""

from __future__ import annotations

import datetime as dt
import math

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
    text = view.update_text.text()
    assert "needs adjusting" in text and "NOT extended" in text
    assert "Within tolerance" not in text
    assert f"{result.table_change_deg:.1f}°" in text and "(tolerance 1°)" in text
    assert "The compass needs adjusting" in view.validity.text()
    assert view.update_text.property("warn") is True
    # History: B and C as found against the card in force before, 2.8° beyond the 1° tolerance
    point = window.workspace.history(compass.id).points[-1]
    assert point.drifted == ("C",)
    assert "⚠" in window.history_view.summary.text()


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
