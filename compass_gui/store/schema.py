"""The compass log's schema and its migrations, in order.

The schema version is SQLite's ``PRAGMA user_version``; migration *n* takes a
log from version *n − 1* to *n*. A log newer than this program is refused
rather than misread.
"""

from __future__ import annotations

import sqlite3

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
)

SCHEMA_VERSION = len(MIGRATIONS)


class SchemaTooNewError(RuntimeError):
    """The log was written by a newer compass-gui."""


def migrate(connection: sqlite3.Connection) -> int:
    """Bring the log to :data:`SCHEMA_VERSION`; return the version it had."""
    (version,) = connection.execute("PRAGMA user_version").fetchone()
    if version > SCHEMA_VERSION:
        raise SchemaTooNewError(
            f"this compass log was written by a newer compass-gui (schema {version}, "
            f"this program knows {SCHEMA_VERSION}); update the program to open it"
        )
    for number in range(version + 1, SCHEMA_VERSION + 1):
        # executescript commits first; the migration and its version then go together
        connection.executescript(
            f"BEGIN IMMEDIATE;\n{MIGRATIONS[number - 1]}\nPRAGMA user_version = {number};\nCOMMIT;"
        )
    return int(version)
