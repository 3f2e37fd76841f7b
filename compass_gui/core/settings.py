"""Every setting declared once: key, type, default, limits and a translatable description.

Plain declarations (no Qt, no SQL), so every layer may name a setting. The
values live in the compass log itself (table ``setting``), so a test's
temporary data folder isolates them and a corrupt config file cannot happen.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from typing import Any, Generic, TypeVar

from compass_gui.core.i18n import QT_TRANSLATE_NOOP

T = TypeVar("T", int, float, str)


@dataclass(frozen=True)
class Setting(Generic[T]):
    """One setting: its stored key, type and default, and what it means."""

    key: str
    type: type[T]
    default: T
    description: str
    choices: tuple[T, ...] = ()
    minimum: float | None = None
    maximum: float | None = None

    def check(self, value: Any) -> T:
        """The value if it fits this setting; ValueError naming the setting if not."""
        if self.type is float and isinstance(value, int) and not isinstance(value, bool):
            value = float(value)
        if not isinstance(value, self.type) or isinstance(value, bool):
            raise ValueError(f"{self.key}: expected {self.type.__name__}, got {value!r}")
        if self.choices and value not in self.choices:
            raise ValueError(f"{self.key}: must be one of {self.choices}, got {value!r}")
        if self.minimum is not None and value < self.minimum:  # type: ignore[operator]
            raise ValueError(f"{self.key}: must be at least {self.minimum}")
        if self.maximum is not None and value > self.maximum:  # type: ignore[operator]
            raise ValueError(f"{self.key}: must be at most {self.maximum}")
        return value

    def decode(self, stored: str | None) -> T:
        """The stored value, or the default if none is stored or it no longer fits."""
        if stored is None:
            return self.default
        try:
            return self.check(json.loads(stored))
        except (ValueError, TypeError):
            return self.default


TABLE_STEP = Setting(
    "table_step",
    int,
    10,
    QT_TRANSLATE_NOOP("settings", "Step of the deviation table (degrees)"),
    choices=(10, 15),
)
ANGLE_FORMAT = Setting(
    "angle_format",
    str,
    "decimal",
    QT_TRANSLATE_NOOP("settings", "Show angles as decimal degrees or degrees and minutes"),
    choices=("decimal", "dm"),
)
CARD_AGE_LIMIT_DAYS = Setting(
    "card_age_limit_days",
    int,
    365,
    QT_TRANSLATE_NOOP("settings", "A card older than this many days is marked old"),
    minimum=1,
    maximum=3650,
)
DRIFT_TOLERANCE_DEG = Setting(
    "drift_tolerance_deg",
    float,
    1.0,
    QT_TRANSLATE_NOOP(
        "settings", "Mark a coefficient that moved more than this between cards (degrees)"
    ),
    minimum=0.1,
    maximum=20.0,
)
RESIDUAL_TOLERANCE_DEG = Setting(
    "residual_tolerance_deg",
    float,
    3.0,
    QT_TRANSLATE_NOOP("settings", "Largest residual deviation of a compensated compass (degrees)"),
    minimum=0.5,
    maximum=10.0,
)
UPDATE_TOLERANCE_DEG = Setting(
    "update_tolerance_deg",
    float,
    1.0,
    QT_TRANSLATE_NOOP(
        "settings", "A single-heading update within this needs no adjustment (degrees)"
    ),
    minimum=0.1,
    maximum=5.0,
)
PROVISIONAL_VALIDITY_DAYS = Setting(
    "provisional_validity_days",
    int,
    0,
    QT_TRANSLATE_NOOP(
        "settings",
        "An update that leaves the compass out of tolerance: valid this many days (0: the card's own expiry)",
    ),
    minimum=0,
    maximum=365,
)
OBSERVER = Setting(
    "observer",
    str,
    "",
    QT_TRANSLATE_NOOP("settings", "Observer's or adjuster's name, put on new cards"),
)
PALETTE = Setting(
    "palette",
    str,
    "day",
    QT_TRANSLATE_NOOP("settings", "Colours: day, dusk or night"),
    choices=("day", "dusk", "night"),
)
PAPER = Setting(
    "paper",
    str,
    "A4",
    QT_TRANSLATE_NOOP("settings", "Paper size for printing"),
    choices=("A4", "Letter"),
)
# The language of the program and of what it prints; empty: the system's (English if it is
# none of these). Read at start-up: a change takes effect when the program starts again.
LANGUAGE = Setting(
    "language",
    str,
    "",
    QT_TRANSLATE_NOOP(
        "settings", "Language of the program and of what it prints (empty: the system's)"
    ),
    choices=("", "en", "ru", "pl"),
)
VALIDITY_DAYS = Setting(
    "validity_days",
    int,
    365,
    QT_TRANSLATE_NOOP("settings", "How long a new card is valid (days)"),
    minimum=1,
    maximum=3650,
)

# The ship's heading feed (NMEA 0183): chosen in its own dialog (Tools → Heading feed…),
# not in the Settings dialog, so these are not in ALL_SETTINGS. Off unless asked for.
FEED_SOURCE = Setting(
    "feed_source",
    str,
    "off",
    QT_TRANSLATE_NOOP("settings", "Heading feed: off, UDP or a serial port"),
    choices=("off", "udp", "serial"),
)
FEED_UDP_PORT = Setting(
    "feed_udp_port",
    int,
    10110,
    QT_TRANSLATE_NOOP("settings", "Heading feed: UDP port"),
    minimum=1,
    maximum=65535,
)
FEED_UDP_ADDRESS = Setting(
    "feed_udp_address",
    str,
    "0.0.0.0",
    QT_TRANSLATE_NOOP(
        "settings", "Heading feed: address to listen on, or an IEC 61162-450 multicast group"
    ),
)
FEED_SERIAL_PORT = Setting(
    "feed_serial_port", str, "", QT_TRANSLATE_NOOP("settings", "Heading feed: serial port")
)
FEED_SERIAL_BAUD = Setting(
    "feed_serial_baud",
    int,
    4800,
    QT_TRANSLATE_NOOP(
        "settings", "Heading feed: baud rate (4800 for NMEA 0183, 38400 for high speed)"
    ),
    choices=(4800, 9600, 19200, 38400, 57600, 115200),
)
# Sending the true heading computed from the magnetic compass through the card (HDT, talker
# HC) to an ECDIS or autopilot when the gyro fails: off unless ticked in the feed's dialog.
FEED_SEND = Setting(
    "feed_send",
    int,
    0,
    QT_TRANSLATE_NOOP("settings", "Send the corrected heading (HDT from the magnetic compass)"),
    choices=(0, 1),
)
FEED_SEND_ADDRESS = Setting(
    "feed_send_address",
    str,
    "127.0.0.1",
    QT_TRANSLATE_NOOP("settings", "Send the corrected heading to this address"),
)
FEED_SEND_PORT = Setting(
    "feed_send_port",
    int,
    10111,
    QT_TRANSLATE_NOOP("settings", "Send the corrected heading to this UDP port"),
    minimum=1,
    maximum=65535,
)
FEED_SETTINGS: tuple[Setting[Any], ...] = (
    FEED_SOURCE,
    FEED_UDP_PORT,
    FEED_UDP_ADDRESS,
    FEED_SERIAL_PORT,
    FEED_SERIAL_BAUD,
    FEED_SEND,
    FEED_SEND_ADDRESS,
    FEED_SEND_PORT,
)

# Not a user's setting: set once, in the transaction that seeds a new log.
LOG_INITIALISED = Setting("log_initialised", int, 0, "The new log has been set up", choices=(0, 1))

ALL_SETTINGS: tuple[Setting[Any], ...] = (
    TABLE_STEP,
    ANGLE_FORMAT,
    CARD_AGE_LIMIT_DAYS,
    DRIFT_TOLERANCE_DEG,
    RESIDUAL_TOLERANCE_DEG,
    UPDATE_TOLERANCE_DEG,
    VALIDITY_DAYS,
    PROVISIONAL_VALIDITY_DAYS,
    OBSERVER,
    PALETTE,
    PAPER,
    LANGUAGE,
)
