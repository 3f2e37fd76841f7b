"""The three wizards driven from start to finish with the keyboard and the mouse, on simulated ships."""

from __future__ import annotations

import datetime as dt
import math
from pathlib import Path

import numpy as np
import pytest
from PySide6.QtCore import QPoint, Qt
from PySide6.QtWidgets import QLineEdit, QMessageBox, QWidget, QWizard
from pytestqt.qtbot import QtBot

from compass_gui.app import build_window
from compass_gui.core import Ship
from compass_gui.core.records import Card, Compass, Vessel
from compass_gui.survey.full import AIRY_SEQUENCE
from compass_gui.ui.language import current_language
from compass_gui.ui.main_window import MainWindow
from compass_gui.ui.navigator import NavigatorItem
from compass_gui.ui.wizards.common import EntryEditor, FlowWizard
from tests.ui.helpers import read_next_message, when_modal

DEG = 180.0 / math.pi
SHIP = Ship.example("compensated")


def _new_compass(window: MainWindow, card: Card | None = None) -> int:
    log = window.workspace.log
    vessel = log.add_vessel(Vessel("Wizard Test"))
    compass = log.add_compass(Compass(vessel.id, serial="W-1"))
    if card is not None:
        log.add_card(
            Card(
                compass.id,
                card.issued,
                card.kind,
                card.coefficients,
                card.lam,
                valid_until=card.valid_until,
            )
        )
    window.refresh(NavigatorItem("compass", vessel.id, compass.id))
    return compass.id  # type: ignore[return-value]


def _type(qtbot: QtBot, edit: QLineEdit, text: str) -> None:
    edit.setFocus()
    edit.selectAll()
    qtbot.keyClick(edit, Qt.Key.Key_Backspace)
    qtbot.keyClicks(edit, text)


def _next(qtbot: QtBot, wizard: QWizard) -> None:
    button = wizard.button(QWizard.WizardButton.NextButton)
    assert button.isEnabled(), wizard.currentPage().problem.text()
    qtbot.mouseClick(button, Qt.MouseButton.LeftButton)


def _finish(qtbot: QtBot, wizard: QWizard) -> None:
    button = wizard.button(QWizard.WizardButton.FinishButton)
    assert button.isVisible() and button.isEnabled(), wizard.currentPage().problem.text()
    qtbot.mouseClick(button, Qt.MouseButton.LeftButton)


def _tick(qtbot: QtBot, button: QWidget) -> None:
    """Click a radio button or check box on its indicator (a wide one is not hit in the middle)."""
    qtbot.mouseClick(button, Qt.MouseButton.LeftButton, pos=QPoint(8, button.height() // 2))


def _fill(qtbot: QtBot, editor: EntryEditor, **texts: str) -> None:
    if "source" in texts:
        editor.source.setCurrentIndex(editor.source.findData(texts.pop("source")))
    for name, text in texts.items():
        _type(qtbot, editor.edits[name], text)


def _page(wizard: QWizard, name: str) -> QWidget:
    page = wizard.currentPage()
    assert page.page_name == name, page.page_name
    return page


def _start(window: MainWindow, kind: str) -> FlowWizard:
    action = {
        "full": window.full_action,
        "lambda": window.lambda_action,
        "update": window.update_action,
    }[kind]
    action.trigger()
    assert window.wizard is not None and window.wizard.isVisible()
    return window.wizard


# --- the single-heading update -----------------------------------------------------------------


def test_update_wizard_restores_b_and_c_on_a_simulated_ship(
    window: MainWindow, qtbot: QtBot
) -> None:
    card = Card(
        None,
        dt.date.today() - dt.timedelta(days=300),
        "full",
        SHIP.coefficients(),
        SHIP.lam,
        valid_until=dt.date.today() + dt.timedelta(days=65),
    )
    compass_id = _new_compass(window, card)
    storm = SHIP.with_correctors(
        dP=math.radians(2.2) * SHIP.lam * SHIP.H, dQ=math.radians(-1.4) * SHIP.lam * SHIP.H
    )
    reading = storm.readings_by_compass(np.array([63.0]))
    wizard = _start(window, "update")

    page = _page(wizard, "start")
    _type(qtbot, page.observer, "Second officer")
    qtbot.keyClick(page.observer, Qt.Key.Key_Return)  # Enter goes on
    page = _page(wizard, "shore")
    _type(
        qtbot,
        page.readings,
        f"{reading.shore_force * 1.0005:.6f} {reading.shore_force * 0.9995:.6f}",
    )
    _next(qtbot, wizard)
    page = _page(wizard, "observation")
    # the deviation from the leading line: true bearing 70.0, variation 2.5E, compass bearing from the simulated error
    compass_bearing = 70.0 - 2.5 - reading.deviation_deg[0]
    _fill(
        qtbot,
        page.editor,
        source="transit",
        compass="063",
        true_bearing="70.0",
        variation="2.5E",
        compass_bearing=f"{compass_bearing:.8f}",
        readings=f"{reading.force[0]:.8f}",
    )
    assert "δ = (true bearing − variation) − compass bearing" in page.editor.formula.text()
    _next(qtbot, wizard)
    page = _page(wizard, "result")
    assert "Beyond tolerance" in page.decision.text()
    _next(qtbot, wizard)
    page = _page(wizard, "adjust")
    assert "reduce by 2.2°" in page.b.text() and "red end forward" in page.b.text()
    assert "increase by 1.4°" in page.c.text()
    assert not wizard.button(QWizard.WizardButton.NextButton).isEnabled()  # say what was done first
    _tick(qtbot, page.moved)
    _next(qtbot, wizard)
    page = _page(wizard, "check")
    check = SHIP.readings_by_compass(np.array([150.0]))
    # the check starts with the update's source and variation (typed once); here δ is typed directly
    assert page.editor.current_source() == "transit"
    assert page.editor.edits["variation"].text() == "2.5E"
    _fill(
        qtbot,
        page.editor,
        source="direct",
        compass="150",
        deviation=f"{check.deviation_deg[0]:.6f}",
    )
    assert "The card expects" in page.verdict.text()
    _next(qtbot, wizard)
    _page(wizard, "finish")
    with qtbot.waitSignal(wizard.card_made) as made:
        _finish(qtbot, wizard)
    new: Card = made.args[0]
    assert new.kind == "update" and new.update is not None and new.update.adjusted
    truth = storm.coefficients().degrees()
    assert abs(new.update.found_B_deg - truth["B"]) < 0.05
    assert abs(new.update.found_C_deg - truth["C"]) < 0.05
    assert new.coefficients == SHIP.coefficients()  # restored: the card's table stands
    assert (
        window.context is not None and window.context.card.id == new.id
    )  # the main window shows the new card
    assert window.workspace.log.current_card(compass_id).id == new.id


def test_update_bad_entries_block_next_with_a_visible_message(
    window: MainWindow, qtbot: QtBot
) -> None:
    _new_compass(window, Card(None, dt.date.today(), "full", SHIP.coefficients(), SHIP.lam))
    wizard = _start(window, "update")
    next_button = wizard.button(QWizard.WizardButton.NextButton)
    page = _page(wizard, "start")
    assert (
        not next_button.isEnabled()
        and "Observer" in page.problem.text()
        and page.problem.isVisible()
    )
    _type(qtbot, page.observer, "Me")
    _next(qtbot, wizard)
    page = _page(wizard, "shore")
    assert (
        not next_button.isEnabled() and "at least one reading" in page.problem.text()
    )  # a missing shore reading
    _type(qtbot, page.readings, "44.1")
    _next(qtbot, wizard)
    page = _page(wizard, "observation")
    _fill(qtbot, page.editor, compass="400", deviation="1", readings="40")
    assert not next_button.isEnabled()
    assert (
        "400° is outside 0–360" in page.problem.text()
        and "400° is outside 0–360" in page.editor.message.text()
    )
    _fill(qtbot, page.editor, compass="045", deviation="abc")
    assert not next_button.isEnabled() and "cannot read 'abc'" in page.problem.text()
    _fill(qtbot, page.editor, deviation="1.5E", readings="forty")
    assert not next_button.isEnabled() and "cannot read 'forty'" in page.problem.text()
    _fill(qtbot, page.editor, deviation="14", readings="40")
    assert next_button.isEnabled()  # possible, but flagged
    assert "check this reading" in page.editor.warning.text()
    wizard.close()


def test_update_needs_lambda_on_the_card(window: MainWindow) -> None:
    _new_compass(window, Card(None, dt.date.today(), "full", SHIP.coefficients(), None))
    texts = read_next_message()
    window.update_action.trigger()
    assert texts and "no λ" in texts[0]


# --- λ from the deflector ------------------------------------------------------------------------


def test_lambda_wizard_on_a_simulated_ship(window: MainWindow, qtbot: QtBot) -> None:
    compass_id = _new_compass(
        window,
        Card(None, dt.date.today() - dt.timedelta(days=30), "full", SHIP.coefficients(), 0.97),
    )
    wizard = _start(window, "lambda")
    page = _page(wizard, "start")
    _type(qtbot, page.observer, "Chief officer")
    _next(qtbot, wizard)
    page = _page(wizard, "shore")
    for factor in (1.001, 0.999):
        _type(qtbot, page.entry, f"{SHIP.shore_force() * factor:.6f}")
        qtbot.keyClick(page.entry, Qt.Key.Key_Return)  # Enter adds the reading
    assert page.list.rowCount() == 2 and "mean" in page.summary.text()
    _next(qtbot, wizard)
    page = _page(wizard, "ship")
    readings = SHIP.readings_by_compass(np.arange(0.0, 360.0, 45.0))
    for k in range(8):
        deviation = {"deviation": f"{readings.deviation_deg[k]:.8f}"} if k % 3 == 0 else {}
        _fill(
            qtbot,
            page.editor,
            compass=f"{readings.compass_deg[k]:05.1f}",
            readings=f"{readings.force[k]:.8f}",
            **deviation,
        )
        if k < 7:
            qtbot.keyClick(page.editor.edits["readings"], Qt.Key.Key_Return)
            assert page.list.rowCount() == k + 1
    _next(qtbot, wizard)  # the eighth, typed, is recorded by Next
    page = _page(wizard, "result")
    assert "Known well enough" in page.numbers.text()
    _next(qtbot, wizard)
    with qtbot.waitSignal(wizard.card_made) as made:
        _finish(qtbot, wizard)
    card: Card = made.args[0]
    assert card.kind == "lambda" and abs(card.lam - SHIP.lam) < 1e-5
    assert window.workspace.log.current_card(compass_id).lam == card.lam


# --- full compensation ---------------------------------------------------------------------------


def _uncompensated() -> Ship:
    return Ship.example("new building")


def _airy_steps(qtbot: QtBot, page: QWidget, ship: Ship, steps: range) -> Ship:
    english = current_language() == "en"  # the walk goes through the translated wizards too
    for index in steps:
        step = AIRY_SEQUENCE[index]
        heading = f"{step.magnetic_deg:03.0f}°"
        assert (f"magnetic {heading}" if english else heading) in page.step_label.text()
        r = ship.readings_by_magnetic(np.array([step.magnetic_deg]))
        _fill(
            qtbot,
            page.editor,
            compass=f"{r.compass_deg[0]:.6f}",
            deviation=f"{r.deviation_deg[0]:.6f}",
        )
        qtbot.mouseClick(page.observe_button, Qt.MouseButton.LeftButton)
        assert page.position_box.isVisible()
        instruction = page.flow.pending_instruction()
        assert not english or "until the compass reads" in page.instruction.text()
        wanted = step.magnetic_deg - instruction.target_compass_deg
        ship = ship.turn_corrector_until(
            step.coefficient, step.magnetic_deg, (wanted + 180) % 360 - 180
        )
        if step.coefficient == "D":
            _type(qtbot, page.spheres, "2 × 12 cm, 30 cm from the card")
        else:
            editor = page.b_editor if step.coefficient == "B" else page.c_editor
            editor.count.setValue(2)
            _type(qtbot, editor.magnet_size, "10 cm")
            _type(qtbot, editor.position, f"tray {index + 2}")
            editor.red_end.setCurrentIndex(editor.red_end.findData(instruction.advice.strengthen))
        qtbot.mouseClick(page.done_button, Qt.MouseButton.LeftButton)
    return ship


def _swing(qtbot: QtBot, page: QWidget, ship: Ship, headings: list[float]) -> None:
    for heading in headings:
        r = ship.readings_by_compass(np.array([heading]))
        _fill(
            qtbot,
            page.editor,
            compass=f"{heading:05.1f}",
            deviation=f"{r.deviation_deg[0]:.8f}",
            readings=f"{r.force[0]:.8f}",
        )
        qtbot.keyClick(page.editor.edits["readings"], Qt.Key.Key_Return)


SWING = [2.0, 44.0, 91.0, 133.0, 178.0, 226.0, 271.0, 316.0, 15.0]


def _check_card(card: Card, ship: Ship) -> None:
    assert card.kind == "full"
    error = np.abs(card.coefficients.as_array() - ship.coefficients().as_array()) * DEG
    assert np.max(error) < 0.05, error
    assert card.lam == pytest.approx(ship.lam, abs=1e-4)


def test_full_compensation_wizard_on_a_simulated_ship(window: MainWindow, qtbot: QtBot) -> None:
    _new_compass(window)
    ship = _uncompensated()
    wizard = _start(window, "full")
    page = _page(wizard, "start")
    _type(qtbot, page.observer, "A. Adjuster")
    _type(qtbot, page.place, "Swinging ground")
    _next(qtbot, wizard)
    page = _page(wizard, "checklist")
    for box in page.boxes.values():
        assert not wizard.button(QWizard.WizardButton.NextButton).isEnabled()
        _tick(qtbot, box)
    _next(qtbot, wizard)
    page = _page(wizard, "airy")
    ship = _airy_steps(qtbot, page, ship, range(len(AIRY_SEQUENCE)))
    assert "sequence is done" in page.step_label.text()
    _next(qtbot, wizard)
    page = _page(wizard, "shore")
    _type(qtbot, page.entry, f"{ship.shore_force():.6f}")
    qtbot.mouseClick(page.add_button, Qt.MouseButton.LeftButton)
    _next(qtbot, wizard)
    page = _page(wizard, "swing")
    _swing(qtbot, page, ship, SWING)
    assert page.list.rowCount() == len(SWING)
    _next(qtbot, wizard)
    page = _page(wizard, "fit")
    assert "λ =" in page.numbers.text()
    assert page.residuals.rowCount() == len(SWING)
    _next(qtbot, wizard)
    page = _page(wizard, "correctors")
    assert page.spheres.text() == "2 × 12 cm, 30 cm from the card"
    _type(qtbot, page.flinders, "15 cm forward")
    _next(qtbot, wizard)
    with qtbot.waitSignal(wizard.card_made) as made:
        _finish(qtbot, wizard)
    card: Card = made.args[0]
    _check_card(card, ship)
    assert card.correctors.flinders_bar == "15 cm forward"
    assert card.correctors.b_magnets.count == 2 and card.correctors.b_magnets.position == "tray 5"


def test_full_wizard_interrupted_and_resumed_after_a_restart_loses_nothing(
    qtbot: QtBot, data_dir: Path
) -> None:
    window = build_window(data_dir)
    qtbot.addWidget(window)
    window.show()
    compass_id = _new_compass(window)
    ship = _uncompensated()
    wizard = _start(window, "full")
    page = _page(wizard, "start")
    _type(qtbot, page.observer, "A. Adjuster")
    _next(qtbot, wizard)
    for box in _page(wizard, "checklist").boxes.values():
        box.setChecked(True)
    _next(qtbot, wizard)
    page = _page(wizard, "airy")
    ship = _airy_steps(qtbot, page, ship, range(3))
    # half-way through step 4: typed but not recorded when the power goes
    r = ship.readings_by_magnetic(np.array([AIRY_SEQUENCE[3].magnetic_deg]))
    _fill(qtbot, page.editor, compass=f"{r.compass_deg[0]:.6f}")
    wizard.close()
    window.close()
    window.workspace.log.close()

    again = build_window(data_dir)
    qtbot.addWidget(again)
    again.show()
    vessel_id = again.workspace.log.compass(compass_id).vessel_id
    again.refresh(NavigatorItem("compass", vessel_id, compass_id))

    def resume(box: QWidget) -> None:
        assert isinstance(box, QMessageBox)
        assert "3 observations recorded" in box.text()
        next(b for b in box.buttons() if "Resume" in b.text()).click()

    seen = when_modal(resume)
    wizard = _start(again, "full")
    assert seen
    page = _page(wizard, "airy")
    assert (
        page.editor.edits["compass"].text() == f"{r.compass_deg[0]:.6f}"
    )  # even what was only typed
    assert page.history.rowCount() == 3
    ship = _airy_steps(qtbot, page, ship, range(3, len(AIRY_SEQUENCE)))
    _next(qtbot, wizard)
    page = _page(wizard, "shore")
    _type(qtbot, page.entry, f"{ship.shore_force():.6f}")
    _next(qtbot, wizard)  # Next records the typed shore reading
    page = _page(wizard, "swing")
    _swing(qtbot, page, ship, SWING[:5])
    wizard.close()  # closed again mid-swing
    wizard = None

    when_modal(lambda box: next(b for b in box.buttons() if "Resume" in b.text()).click())
    wizard = _start(again, "full")
    page = _page(wizard, "swing")
    assert page.list.rowCount() == 5
    _swing(qtbot, page, ship, SWING[5:])
    for _ in ("swing", "fit", "correctors"):
        _next(qtbot, wizard)
    with qtbot.waitSignal(wizard.card_made) as made:
        _finish(qtbot, wizard)
    _check_card(made.args[0], ship)
    survey = again.workspace.log.survey(made.args[0].survey_id)
    assert survey.status == "finished"
    assert len(again.workspace.log.observations(survey.id)) == 6 + 1 + len(SWING)
    again.close()
    again.workspace.log.close()


def test_full_wizard_swing_refuses_bad_entries(window: MainWindow, qtbot: QtBot) -> None:
    _new_compass(window)
    wizard = _start(window, "full")
    _type(qtbot, _page(wizard, "start").observer, "X")
    _next(qtbot, wizard)
    for box in _page(wizard, "checklist").boxes.values():
        box.setChecked(True)
    _next(qtbot, wizard)
    page = _page(wizard, "airy")
    qtbot.mouseClick(page.skip_button, Qt.MouseButton.LeftButton)
    _next(qtbot, wizard)
    _next(qtbot, wizard)  # no shore readings: optional
    page = _page(wizard, "swing")
    _fill(qtbot, page.editor, compass="abc", deviation="1")
    qtbot.keyClick(page.editor.edits["deviation"], Qt.Key.Key_Return)
    assert page.list.rowCount() == 0
    assert "cannot read 'abc'" in page.problem.text()
    assert not wizard.button(QWizard.WizardButton.NextButton).isEnabled()
    _fill(qtbot, page.editor, compass="010", deviation="1")
    qtbot.keyClick(page.editor.edits["deviation"], Qt.Key.Key_Return)
    assert page.list.rowCount() == 1
    assert "7 more heading" in page.problem.text()
    # a wrong reading can be withdrawn: it leaves the computation, not the log
    page.list.selectRow(0)
    qtbot.mouseClick(page.withdraw_button, Qt.MouseButton.LeftButton)
    assert page.list.rowCount() == 0
    assert len(page.flow.log.observations(page.flow.survey.id, include_withdrawn=True)) == 1
    wizard.close()


def test_update_wizard_by_keyboard_alone(window: MainWindow, qtbot: QtBot) -> None:
    """Tab between the fields, Enter for Next: no mouse anywhere."""
    from PySide6.QtWidgets import QApplication

    card = Card(
        None, dt.date.today() - dt.timedelta(days=100), "full", SHIP.coefficients(), SHIP.lam
    )
    _new_compass(window, card)
    reading = SHIP.with_correctors(dP=math.radians(1.5) * SHIP.lam * SHIP.H).readings_by_compass(
        np.array([120.0])
    )
    wizard = _start(window, "update")
    qtbot.waitUntil(lambda: isinstance(QApplication.focusWidget(), QLineEdit))

    def type_here(text: str) -> None:
        focused = QApplication.focusWidget()
        assert isinstance(focused, QLineEdit), focused
        qtbot.keyClicks(focused, text)

    def key(k: Qt.Key) -> None:
        qtbot.keyClick(QApplication.focusWidget(), k)

    _page(wizard, "start")
    type_here("Third officer")
    key(Qt.Key.Key_Return)
    _page(wizard, "shore")
    qtbot.waitUntil(lambda: QApplication.focusWidget() is wizard.currentPage().readings)
    type_here(f"{reading.shore_force:.6f}")
    key(Qt.Key.Key_Return)
    page = _page(wizard, "observation")
    qtbot.waitUntil(
        lambda: QApplication.focusWidget() is page.editor.edits["compass"]
    )  # the first field
    type_here("120")
    key(Qt.Key.Key_Tab)  # to the source: leave it "typed directly"
    key(Qt.Key.Key_Tab)
    type_here(f"{reading.deviation_deg[0]:.6f}")
    key(Qt.Key.Key_Tab)
    type_here(f"{reading.force[0]:.6f}")
    key(Qt.Key.Key_Return)
    _page(wizard, "result")
    key(Qt.Key.Key_Return)
    page = _page(wizard, "adjust")
    page.moved.setFocus()
    key(Qt.Key.Key_Space)  # tick the radio button
    key(Qt.Key.Key_Return)
    _page(wizard, "check")
    key(Qt.Key.Key_Return)
    _page(wizard, "finish")
    with qtbot.waitSignal(wizard.card_made) as made:
        key(Qt.Key.Key_Return)
    assert made.args[0].update.found_B_deg == pytest.approx(
        SHIP.coefficients().degrees()["B"] + 1.5, abs=0.05
    )
