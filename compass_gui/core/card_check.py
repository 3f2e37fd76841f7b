"""Every card is checked before it is stored, shown or printed.

A card is a safety document: what the officer reads off it must be what the
adjuster issued. When a card is stored, its deviation tables (by compass and
by magnetic heading, every 5°, which holds every entry of a 10° or 15°
table with 045/135/225/315) are kept beside its coefficients: the *seal*.
Before a card is shown or printed the tables are computed again from the
coefficients and held against the seal; a coefficient changed behind the
program's back (a damaged disk, an edited file) no longer gives them, and
the card is refused instead of printed wrong.
"""

from __future__ import annotations

import datetime as dt
import math
from collections.abc import Sequence

import numpy as np

from compass_gui.core.coefficients import ExactCoefficients
from compass_gui.core.errors import CompassError, InputError
from compass_gui.core.i18n import QT_TRANSLATE_NOOP
from compass_gui.core.model import DeviationModel, table_headings
from compass_gui.core.records import Card

__all__ = ["SEAL_HEADINGS", "DamagedCardError", "card_seal", "check_card", "check_seal"]

SEAL_HEADINGS = table_headings(5.0)
_SEAL_DECIMALS = 4  # 0.0001°: far below the printed 0.1°, far above rounding noise
_SEAL_MISS_DEG = 5e-4
EARLIEST, LATEST = dt.date(1900, 1, 1), dt.date(2100, 12, 31)


class DamagedCardError(CompassError):
    """A stored card whose coefficients no longer give the tables it was issued with."""


# Why a card is refused, said of "the card" (what=None) or of the card the caller names
# ({what}, e.g. "the new card"): (of the card, of {what}).
_INCOMPLETE = (
    QT_TRANSLATE_NOOP(
        "InputError", "the card is damaged in the compass log: its stored table is incomplete"
    ),
    QT_TRANSLATE_NOOP(
        "InputError", "{what} is damaged in the compass log: its stored table is incomplete"
    ),
)
_NO_COMPASS = (
    QT_TRANSLATE_NOOP(
        "InputError",
        "the card is damaged in the compass log: its coefficients describe no compass",
    ),
    QT_TRANSLATE_NOOP(
        "InputError", "{what} is damaged in the compass log: its coefficients describe no compass"
    ),
)
_COMPASS_MISSED = (
    QT_TRANSLATE_NOOP(
        "InputError",
        "the card is damaged in the compass log: on compass heading {heading:03.0f}° its "
        "coefficients give {now:+.2f}° where the card was issued with {sealed:+.2f}°. It is not "
        "shown or printed; restore a backup (File → Restore from backup) or import the card again",
    ),
    QT_TRANSLATE_NOOP(
        "InputError",
        "{what} is damaged in the compass log: on compass heading {heading:03.0f}° its "
        "coefficients give {now:+.2f}° where the card was issued with {sealed:+.2f}°. It is not "
        "shown or printed; restore a backup (File → Restore from backup) or import the card again",
    ),
)
_MAGNETIC_MISSED = (
    QT_TRANSLATE_NOOP(
        "InputError",
        "the card is damaged in the compass log: on magnetic heading {heading:03.0f}° its "
        "coefficients give {now:+.2f}° where the card was issued with {sealed:+.2f}°. It is not "
        "shown or printed; restore a backup (File → Restore from backup) or import the card again",
    ),
    QT_TRANSLATE_NOOP(
        "InputError",
        "{what} is damaged in the compass log: on magnetic heading {heading:03.0f}° its "
        "coefficients give {now:+.2f}° where the card was issued with {sealed:+.2f}°. It is not "
        "shown or printed; restore a backup (File → Restore from backup) or import the card again",
    ),
)
_DAMAGED = (
    QT_TRANSLATE_NOOP(
        "InputError",
        "the card is damaged in the compass log: {damage}. It is not shown or printed; restore a "
        "backup (File → Restore from backup) or import the card again",
    ),
    QT_TRANSLATE_NOOP(
        "InputError",
        "{what} is damaged in the compass log: {damage}. It is not shown or printed; restore a "
        "backup (File → Restore from backup) or import the card again",
    ),
)


def _said(texts: tuple[str, str], what: str | None) -> str:
    return texts[0] if what is None else texts[1]


def card_seal(coefficients: ExactCoefficients) -> tuple[float, ...]:
    """The card's tables: deviations by compass heading, then by magnetic heading, at :data:`SEAL_HEADINGS`."""
    model = DeviationModel(coefficients)
    by_compass = model.table_by_compass(SEAL_HEADINGS).deviation_deg
    by_magnetic = model.table_by_magnetic(SEAL_HEADINGS).deviation_deg
    values = np.round(np.concatenate([by_compass, by_magnetic]), _SEAL_DECIMALS)
    if not np.all(np.isfinite(values)):
        raise InputError(
            QT_TRANSLATE_NOOP("InputField", "coefficients"),
            QT_TRANSLATE_NOOP("InputError", "they give no finite deviation table"),
        )
    return tuple(float(v) + 0.0 for v in values)


def check_seal(
    coefficients: ExactCoefficients, seal: Sequence[float], what: str | None = None
) -> None:
    """DamagedCardError unless the coefficients give the sealed tables.

    ``what`` names the card in the message (``"the new card"``); None: "the card".
    """
    if len(seal) != 2 * SEAL_HEADINGS.size:
        raise DamagedCardError(_said(_INCOMPLETE, what), what=what)
    try:
        now = np.array(card_seal(coefficients))
    except CompassError:
        raise DamagedCardError(_said(_NO_COMPASS, what), what=what) from None
    miss = np.abs(now - np.asarray(seal, dtype=float))
    worst = int(np.argmax(np.where(np.isfinite(miss), miss, np.inf)))
    if not math.isfinite(float(miss[worst])) or miss[worst] > _SEAL_MISS_DEG:
        missed = _COMPASS_MISSED if worst < SEAL_HEADINGS.size else _MAGNETIC_MISSED
        heading = float(SEAL_HEADINGS[worst % SEAL_HEADINGS.size])
        raise DamagedCardError(
            _said(missed, what),
            what=what,
            heading=heading,
            now=float(now[worst]),
            sealed=float(seal[worst]),
        )


def check_card(card: Card, what: str | None = None) -> None:
    """Everything a card must be before it is stored, shown or printed (InputError/DamagedCardError).

    The coefficients describe a compass that settles on every heading, λ is a
    shielding coefficient (checked by :class:`Card` itself), the dates are
    dates a card can have, and — for a stored card — the coefficients still
    give the tables it was issued with. (A card may be issued already expired:
    an update that left the compass out of tolerance keeps the old expiry.)
    ``what`` names the card in the messages (``"the new card"``); None: "the card".
    """
    if card.damage:
        raise DamagedCardError(_said(_DAMAGED, what), what=what, damage=card.damage)
    DeviationModel(card.coefficients)  # UnstableCompassError for coefficients no compass has
    for name, day in (
        (QT_TRANSLATE_NOOP("InputField", "date"), card.issued),
        (QT_TRANSLATE_NOOP("InputField", "valid until"), card.valid_until),
    ):
        if day is not None and not EARLIEST <= day <= LATEST:
            raise InputError(
                name,
                QT_TRANSLATE_NOOP("InputError", "{date} is not a date a card can have (1900–2100)"),
                date=day.isoformat(),
            )
    if card.seal:
        check_seal(card.coefficients, card.seal, what)
