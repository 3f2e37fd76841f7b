"""The compass log's schema and its migrations, in order.

The schema version is SQLite's ``PRAGMA user_version``; migration *n* takes a
log from version *n − 1* to *n*. A log newer than this program is refused
rather than misread.
"""

from __future__ import annotations

import json
import sqlite3
from collections.abc import Callable

from compass_gui.core.i18n import QT_TRANSLATE_NOOP
from compass_gui.store.messages import Translatable

MIGRATIONS: tuple[str, ...] = (
    # 1: the first compass log
    """
    CREATE TABLE vessel (
        id INTEGER PRIMARY KEY,
        name TEXT NOT NULL,
        imo TEXT NOT NULL DEFAULT '',
        call_sign TEXT NOT NULL DEFAULT '',
        demo INTEGER NOT NULL DEFAULT 0,
        created TEXT NOT NULL
    );
    CREATE TABLE compass (
        id INTEGER PRIMARY KEY,
        vessel_id INTEGER NOT NULL REFERENCES vessel(id) ON DELETE CASCADE,
        position TEXT NOT NULL CHECK (position IN ('standard', 'steering', 'spare')),
        maker TEXT NOT NULL DEFAULT '',
        model TEXT NOT NULL DEFAULT '',
        serial TEXT NOT NULL DEFAULT '',
        created TEXT NOT NULL
    );
    CREATE INDEX compass_vessel ON compass(vessel_id);
    CREATE TABLE survey (
        id INTEGER PRIMARY KEY,
        compass_id INTEGER NOT NULL REFERENCES compass(id) ON DELETE CASCADE,
        kind TEXT NOT NULL CHECK (kind IN ('full', 'lambda', 'update')),
        status TEXT NOT NULL DEFAULT 'open' CHECK (status IN ('open', 'finished', 'abandoned')),
        started TEXT NOT NULL,
        finished TEXT,
        place TEXT NOT NULL DEFAULT '',
        observer TEXT NOT NULL DEFAULT '',
        state TEXT NOT NULL DEFAULT '{}'
    );
    CREATE INDEX survey_compass ON survey(compass_id);
    CREATE TABLE observation (
        id INTEGER PRIMARY KEY,
        survey_id INTEGER NOT NULL REFERENCES survey(id) ON DELETE CASCADE,
        phase TEXT NOT NULL,
        entered TEXT NOT NULL,
        compass_deg REAL,
        deviation_deg REAL,
        source TEXT NOT NULL DEFAULT 'direct',
        inputs TEXT NOT NULL DEFAULT '{}',
        forces TEXT NOT NULL DEFAULT '[]',
        note TEXT NOT NULL DEFAULT '',
        withdrawn INTEGER NOT NULL DEFAULT 0
    );
    CREATE INDEX observation_survey ON observation(survey_id);
    CREATE TABLE card (
        id INTEGER PRIMARY KEY,
        compass_id INTEGER NOT NULL REFERENCES compass(id) ON DELETE CASCADE,
        survey_id INTEGER REFERENCES survey(id) ON DELETE SET NULL,
        previous_id INTEGER REFERENCES card(id) ON DELETE SET NULL,
        kind TEXT NOT NULL CHECK (kind IN ('full', 'update', 'lambda', 'imported')),
        issued TEXT NOT NULL,
        valid_until TEXT,
        observer TEXT NOT NULL DEFAULT '',
        place TEXT NOT NULL DEFAULT '',
        coef_a REAL NOT NULL,
        coef_b REAL NOT NULL,
        coef_c REAL NOT NULL,
        coef_d REAL NOT NULL,
        coef_e REAL NOT NULL,
        lambda REAL,
        correctors TEXT NOT NULL DEFAULT '{}',
        update_record TEXT,
        notes TEXT NOT NULL DEFAULT '',
        created TEXT NOT NULL
    );
    CREATE INDEX card_compass ON card(compass_id, issued);
    CREATE TABLE setting (
        key TEXT PRIMARY KEY,
        value TEXT NOT NULL
    );
    """,
    # 2: every card keeps the tables it was issued with (core.card_check), filled in below
    """
    ALTER TABLE card ADD COLUMN seal TEXT;
    """,
    # 3: the conditions the card was made under (core.records.CardConditions, as JSON); the cards
    # of older logs had none recorded, and '{}' reads as exactly that
    """
    ALTER TABLE card ADD COLUMN conditions TEXT NOT NULL DEFAULT '{}';
    """,
    # 4: where and when each observation was made (core.records.LogObservation.position and
    # .observed): degrees north and east, and ISO UTC with Z; NULL where not given, as for every
    # observation of an older log
    """
    ALTER TABLE observation ADD COLUMN lat REAL;
    ALTER TABLE observation ADD COLUMN lon REAL;
    ALTER TABLE observation ADD COLUMN observed TEXT;
    """,
    # 5: the compass error book (core.records.CompassCheck): every check of the compass error,
    # kept per compass and never deleted by the program (a wrong one is excluded); observed is ISO
    # UTC with Z like an observation's, inputs and forces JSON as theirs, entered when it was
    # written (ISO UTC with Z). No CHECK on the values: the log reads each row itself and tells
    # what it cannot read, rather than letting one bad row refuse a whole write or migration.
    """
    CREATE TABLE compass_check (
        id INTEGER PRIMARY KEY,
        compass_id INTEGER NOT NULL REFERENCES compass(id) ON DELETE CASCADE,
        observed TEXT NOT NULL,
        compass_deg REAL NOT NULL,
        deviation_deg REAL NOT NULL,
        source TEXT NOT NULL DEFAULT 'direct',
        inputs TEXT NOT NULL DEFAULT '{}',
        lat REAL,
        lon REAL,
        forces TEXT NOT NULL DEFAULT '[]',
        shore_force REAL,
        observer TEXT NOT NULL DEFAULT '',
        automatic INTEGER NOT NULL DEFAULT 0,
        excluded INTEGER NOT NULL DEFAULT 0,
        note TEXT NOT NULL DEFAULT '',
        entered TEXT NOT NULL
    );
    CREATE INDEX compass_check_observed ON compass_check(compass_id, observed);
    """,
    # 6: the largest residual deviation allowed when the card was issued (core.records.Card
    # .residual_tolerance_deg, degrees), printed on it for good; NULL for every card of an older
    # log (its limit was never recorded: the printer says it takes today's setting). No CHECK:
    # the log reads the value itself and takes one it cannot read as not recorded.
    """
    ALTER TABLE card ADD COLUMN residual_tolerance_deg REAL;
    """,
)

SCHEMA_VERSION = len(MIGRATIONS)


class SchemaTooNewError(Translatable, RuntimeError):
    """The log was written by a newer compass-gui."""

    def __init__(self, template: str, /, **values: object) -> None:
        super().__init__(self._words(template, values))


def migrate(connection: sqlite3.Connection) -> int:
    """Bring the log to :data:`SCHEMA_VERSION`; return the version it had."""
    (version,) = connection.execute("PRAGMA user_version").fetchone()
    if version > SCHEMA_VERSION:
        raise SchemaTooNewError(
            QT_TRANSLATE_NOOP(
                "InputError",
                "this compass log was written by a newer compass-gui (schema {version}, "
                "this program knows {known}); update the program to open it",
            ),
            version=version,
            known=SCHEMA_VERSION,
        )
    for number in range(version + 1, SCHEMA_VERSION + 1):
        # the migration, its data and its version go together or not at all
        connection.execute("BEGIN IMMEDIATE")
        try:
            for statement in _statements(MIGRATIONS[number - 1]):
                connection.execute(statement)
            _DATA_STEPS.get(number, lambda _: None)(connection)
            connection.execute(f"PRAGMA user_version = {number}")
        except BaseException:
            connection.execute("ROLLBACK")
            raise
        connection.execute("COMMIT")
    return int(version)


def _statements(script: str) -> list[str]:
    """The statements of a migration (ours hold no semicolons inside literals)."""
    return [part.strip() for part in script.split(";") if part.strip()]


def _seal_cards(connection: sqlite3.Connection) -> None:
    """Cards stored before version 2 get the tables their coefficients give now."""
    from compass_gui.core.card_check import card_seal
    from compass_gui.core.coefficients import ExactCoefficients

    rows = connection.execute(
        "SELECT id, coef_a, coef_b, coef_c, coef_d, coef_e FROM card WHERE seal IS NULL"
    ).fetchall()
    for card_id, *values in rows:
        try:
            seal = json.dumps(card_seal(ExactCoefficients(*values)))
        except ValueError:
            continue  # unreadable already: left unsealed, refused when shown
        connection.execute("UPDATE card SET seal = ? WHERE id = ?", (seal, card_id))


_DATA_STEPS: dict[int, Callable[[sqlite3.Connection], None]] = {2: _seal_cards}
