"""The printed card tells the truth: a compass that needs adjusting, a card without λ."""

from __future__ import annotations

import datetime as dt
import math
from pathlib import Path

from compass_gui.core import Ship
from compass_gui.core.records import Card, Compass, IssuedCard, UpdateRecord, Vessel
from compass_gui.core.single import single_heading_update
from compass_gui.report.card import card_print, render_card
from compass_gui.report.page import write_pdf
from tests.report.test_printing import pdf_text

SHIP = Ship.example("compensated")


def _printed(card: Card, tmp_path: Path) -> str:
    document = IssuedCard(
        Vessel("MV Truth", "9074729"), Compass(1, serial="T-1"), card, (), 2, (1, "2026-01-05")
    )
    path = tmp_path / "card.pdf"
    write_pdf([render_card(card_print(document))], path)
    return " ".join(pdf_text(path, layout=False).split())


def test_a_card_of_a_compass_that_needs_adjusting_says_so_on_paper(tmp_path: Path) -> None:
    storm = SHIP.with_correctors(dQ=math.radians(2.8) * SHIP.lam * SHIP.H)
    r = storm.readings_by_compass([10.0])
    result = single_heading_update(
        SHIP.coefficients(),
        SHIP.lam,
        10.0,
        float(r.deviation_deg[0]),
        float(r.force[0]),
        r.shore_force,
    )
    record = UpdateRecord(
        10.0, float(r.deviation_deg[0]), float(r.force[0]), r.shore_force, result.B_deg, result.C_deg,
        result.delta_B_deg, result.delta_C_deg, False, "transit",
        table_change_deg=result.table_change_deg, tolerance_deg=1.0,
    )  # fmt: skip
    card = Card(1, dt.date(2026, 12, 1), "update", result.measured, SHIP.lam,
                valid_until=dt.date(2027, 1, 5), update=record)  # fmt: skip
    text = _printed(card, tmp_path)
    assert "Valid until 2027-01-05 — NOT extended: THE COMPASS NEEDS ADJUSTING" in text
    assert f"off by up to {result.table_change_deg:.1f}°, tolerance 1°" in text
    assert "within tolerance" not in text.lower().replace("within tolerance: the card was", "")
    assert "validity extended by the update" not in text


def test_a_card_without_lambda_says_what_updates_need_on_paper(tmp_path: Path) -> None:
    card = Card(1, dt.date(2026, 12, 1), "full", SHIP.coefficients())
    text = _printed(card, tmp_path)
    assert "λ = not determined" in text
    assert "Single-heading updates need λ: determine it with the deflector." in text
