"""Compass ↔ magnetic ↔ true heading for a card and a variation.

true = compass + δ + d; magnetic = compass + δ (DOMAIN.md). Going back from
magnetic (or true) uses the table by magnetic heading, which is exact too.

>>> from compass_gui.core.coefficients import ExactCoefficients
>>> model = DeviationModel(ExactCoefficients())
>>> convert(model, 5.0, true=95.0).compass_deg
90.0
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from compass_gui.core.angles import wrap360
from compass_gui.core.errors import InputError
from compass_gui.core.i18n import QT_TRANSLATE_NOOP
from compass_gui.core.model import DeviationModel

__all__ = ["Headings", "convert"]


@dataclass(frozen=True)
class Headings:
    compass_deg: float
    magnetic_deg: float
    true_deg: float
    deviation_deg: float
    variation_deg: float


def convert(
    model: DeviationModel,
    variation_deg: float,
    *,
    compass: float | None = None,
    magnetic: float | None = None,
    true: float | None = None,
) -> Headings:
    """All three headings from the one given (exactly one of compass, magnetic, true)."""
    given = [value for value in (compass, magnetic, true) if value is not None]
    if len(given) != 1:
        raise InputError(
            QT_TRANSLATE_NOOP("InputField", "heading"),
            QT_TRANSLATE_NOOP(
                "InputError", "give exactly one of the compass, magnetic or true heading"
            ),
        )
    if not math.isfinite(variation_deg) or abs(variation_deg) > 180.0:
        raise InputError(
            QT_TRANSLATE_NOOP("InputField", "variation"),
            QT_TRANSLATE_NOOP("InputError", "must be a finite angle within ±180°"),
        )
    if compass is not None:
        deviation = float(model.deviation_by_compass(compass)[0])
        magnetic_value = wrap360(compass + deviation)
        return Headings(
            wrap360(compass),
            magnetic_value,
            wrap360(magnetic_value + variation_deg),
            deviation,
            variation_deg,
        )
    magnetic_value = wrap360(magnetic if magnetic is not None else true - variation_deg)  # type: ignore[operator]
    deviation = float(model.deviation_by_magnetic(magnetic_value)[0])
    return Headings(
        wrap360(magnetic_value - deviation),
        magnetic_value,
        wrap360(magnetic_value + variation_deg),
        deviation,
        variation_deg,
    )
