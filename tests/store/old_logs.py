"""Compass logs as older versions of the program wrote them, for the migration tests."""

from __future__ import annotations

import json
import sqlite3
from pathlib import Path

from compass_gui.core.card_check import card_seal
from compass_gui.core.coefficients import ExactCoefficients
from compass_gui.store.log import DATABASE_NAME
from compass_gui.store.schema import MIGRATIONS


def old_log(folder: Path, version: int, now: str = "2025-06-01T12:00:00") -> sqlite3.Connection:
    """A new folder with a log of schema ``version``: vessel 1 "MV Old" and its compass 1, "O-1".

    Returned open: add what the test needs, then commit and close it.
    """
    folder.mkdir()
    raw = sqlite3.connect(folder / DATABASE_NAME)
    for script in MIGRATIONS[:version]:
        raw.executescript(script)
    raw.execute(f"PRAGMA user_version = {version}")
    raw.execute("INSERT INTO vessel (name, imo, created) VALUES ('MV Old', '9074729', ?)", (now,))
    raw.execute(
        "INSERT INTO compass (vessel_id, position, serial, created) VALUES (1, 'standard', 'O-1', ?)",
        (now,),
    )
    return raw


def add_sealed_card(
    raw: sqlite3.Connection,
    coefficients: ExactCoefficients,
    issued: str,
    now: str,
    conditions: str | None = None,
) -> int:
    """A full card on compass 1, sealed as it was then ("old card", observer A. Adjuster, λ 0.9);
    ``conditions``: the JSON of the column that schema 3 added (None: a log before it)."""
    c = coefficients
    columns = "compass_id, kind, issued, observer, coef_a, coef_b, coef_c, coef_d, coef_e, "
    columns += "lambda, correctors, notes, created, seal"
    values: tuple[object, ...] = (issued, c.A, c.B, c.C, c.D, c.E, now, json.dumps(card_seal(c)))
    marks = "1, 'full', ?, 'A. Adjuster', ?, ?, ?, ?, ?, 0.9, '{}', 'old card', ?, ?"
    if conditions is not None:
        columns += ", conditions"
        marks += ", ?"
        values += (conditions,)
    cursor = raw.execute(f"INSERT INTO card ({columns}) VALUES ({marks})", values)
    assert cursor.lastrowid is not None
    return cursor.lastrowid
