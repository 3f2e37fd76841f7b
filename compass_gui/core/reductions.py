"""Where a deviation comes from: reductions of the observations.

* Leading line (transit) or distant object: δ = (true bearing − variation) − compass bearing.
* Gyrocompass: magnetic heading = gyro heading + gyro error − variation; δ = magnetic − compass.
* GNSS (satellite compass) true heading: magnetic = true − variation; δ = magnetic − compass.

Signs: variation, gyro error and deviation are easterly positive (DOMAIN.md).
Each reduction keeps its inputs and the formula with the numbers put in, so a
wizard can show the officer how the deviation was reached; the formula names
its terms in words (the officer reads it on the bridge, not in the manual).
The gyro error is added to the gyro's reading (true = gyro + error: a gyro
that reads low has a positive error), as :func:`compass_gui.core.angles.parse_gyro_error`
reads it.

>>> r = from_transit(true_bearing_deg=123.4, variation_deg=5.0, compass_bearing_deg=116.9)
>>> round(r.deviation_deg, 1), r.formula
(1.5, 'δ = (true bearing − variation) − compass bearing = (123.4° − (+5.0°)) − 116.9° = +1.5°')
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

from compass_gui.core.angles import format_deviation, format_heading, wrap180, wrap360
from compass_gui.core.errors import InputError
from compass_gui.core.i18n import QT_TRANSLATE_NOOP

__all__ = [
    "SOURCES",
    "Reduction",
    "direct",
    "from_celestial",
    "from_distant_object",
    "from_gnss",
    "from_gyro",
    "from_transit",
]

Source = Literal["transit", "object", "gyro", "gnss", "direct", "celestial"]
SOURCES: tuple[Source, ...] = ("transit", "object", "gyro", "gnss", "direct", "celestial")
_PLAUSIBLE_DEG = 90.0
# The field an implausible deviation is said of: the observation's source
_SOURCE_FIELDS: dict[Source, str] = {
    "transit": QT_TRANSLATE_NOOP("InputField", "transit"),
    "object": QT_TRANSLATE_NOOP("InputField", "object"),
    "gyro": QT_TRANSLATE_NOOP("InputField", "gyro"),
    "gnss": QT_TRANSLATE_NOOP("InputField", "gnss"),
    "direct": QT_TRANSLATE_NOOP("InputField", "direct"),
    "celestial": QT_TRANSLATE_NOOP("InputField", "celestial"),
}


@dataclass(frozen=True)
class Reduction:
    """A deviation with the observation it was reduced from."""

    source: Source
    deviation_deg: float
    inputs: dict[str, float]
    formula: str


def _checked(value: float, name: str) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise InputError(
            name,
            QT_TRANSLATE_NOOP("InputError", "expected a finite number, got {value!r}"),
            value=value,
        )
    return float(value)


def _result(deviation: float, source: Source, inputs: dict[str, float], formula: str) -> Reduction:
    if abs(deviation) > _PLAUSIBLE_DEG:
        raise InputError(
            _SOURCE_FIELDS[source],
            QT_TRANSLATE_NOOP(
                "InputError",
                "these readings give a deviation of {deviation:+.1f}°, which no compass has; "
                "check the bearings and the sign of the variation",
            ),
            deviation=deviation,
        )
    return Reduction(source, deviation + 0.0, inputs, f"{formula} = {format_deviation(deviation)}")


def _true_minus_compass(
    source: Source,
    names: tuple[str, str],
    symbols: tuple[str, str],
    true: float,
    variation: float,
    compass: float,
) -> Reduction:
    """δ = (true − variation) − compass, for a bearing (transit, object) or a heading (GNSS)."""
    true_value = wrap360(_checked(true, names[0]))
    var = _checked(variation, QT_TRANSLATE_NOOP("InputField", "variation"))
    compass_value = wrap360(_checked(compass, names[1]))
    deviation = wrap180(true_value - var - compass_value)
    formula = (
        f"δ = ({symbols[0]} − variation) − {symbols[1]} = ({format_heading(true_value)} − "
        f"({format_deviation(var)})) − {format_heading(compass_value)}"
    )
    inputs = {names[0]: true_value, "variation": var, names[1]: compass_value}
    return _result(deviation, source, inputs, formula)


def from_transit(
    true_bearing_deg: float, variation_deg: float, compass_bearing_deg: float
) -> Reduction:
    """δ from a leading line: its true bearing (chart), the variation, its compass bearing."""
    return _true_minus_compass(
        "transit",
        (
            QT_TRANSLATE_NOOP("InputField", "true_bearing"),
            QT_TRANSLATE_NOOP("InputField", "compass_bearing"),
        ),
        ("true bearing", "compass bearing"),
        true_bearing_deg,
        variation_deg,
        compass_bearing_deg,
    )


def from_distant_object(
    true_bearing_deg: float, variation_deg: float, compass_bearing_deg: float
) -> Reduction:
    """δ from a distant object's true bearing (from the position), as for a transit."""
    reduction = from_transit(true_bearing_deg, variation_deg, compass_bearing_deg)
    return Reduction("object", reduction.deviation_deg, reduction.inputs, reduction.formula)


def from_celestial(
    true_azimuth_deg: float, variation_deg: float, compass_bearing_deg: float, body: str = "sun"
) -> Reduction:
    """δ from a celestial body: δ = (true azimuth − variation) − compass bearing.

    The true azimuth is the body's time azimuth for the UTC and the position
    (:func:`compass_gui.core.celestial.body_azimuth`); the body is the most distant of
    objects, so the reduction is a distant object's (inputs ``true_bearing``, ``variation``,
    ``compass_bearing``), kept as source ``"celestial"`` with the body named in the formula.

    >>> r = from_celestial(139.6, 6.2, 140.0)
    >>> round(r.deviation_deg, 1), r.formula
    (-6.6, 'δ = (true azimuth of the sun − variation) − compass bearing = (139.6° − (+6.2°)) − 140.0° = -6.6°')
    """
    name = body.strip() if isinstance(body, str) and body.strip() else "the body"
    name = {"sun": "the sun", "polaris": "Polaris"}.get(name.lower(), name)
    return _true_minus_compass(
        "celestial",
        ("true_bearing", "compass_bearing"),
        (f"true azimuth of {name}", "compass bearing"),
        true_azimuth_deg,
        variation_deg,
        compass_bearing_deg,
    )


def from_gyro(
    gyro_heading_deg: float, gyro_error_deg: float, variation_deg: float, compass_heading_deg: float
) -> Reduction:
    """δ from the gyrocompass: MH = GH + gyro error − variation; δ = MH − CH.

    The gyro error is what is added to the gyro's reading (true = GH + error):
    positive when the gyro reads low.
    """
    gh = wrap360(_checked(gyro_heading_deg, QT_TRANSLATE_NOOP("InputField", "gyro_heading")))
    ge = _checked(gyro_error_deg, QT_TRANSLATE_NOOP("InputField", "gyro_error"))
    var = _checked(variation_deg, QT_TRANSLATE_NOOP("InputField", "variation"))
    ch = wrap360(_checked(compass_heading_deg, QT_TRANSLATE_NOOP("InputField", "compass_heading")))
    deviation = wrap180(gh + ge - var - ch)
    formula = (
        f"δ = (gyro heading + gyro error − variation) − compass heading = ({format_heading(gh)} + ({format_deviation(ge)}) "
        f"− ({format_deviation(var)})) − {format_heading(ch)}"
    )
    inputs = {"gyro_heading": gh, "gyro_error": ge, "variation": var, "compass_heading": ch}
    return _result(deviation, "gyro", inputs, formula)


def from_gnss(
    true_heading_deg: float, variation_deg: float, compass_heading_deg: float
) -> Reduction:
    """δ from a satellite compass's true heading: MH = TH − d; δ = MH − CH."""
    return _true_minus_compass(
        "gnss",
        (
            QT_TRANSLATE_NOOP("InputField", "true_heading"),
            QT_TRANSLATE_NOOP("InputField", "compass_heading"),
        ),
        ("true heading", "compass heading"),
        true_heading_deg,
        variation_deg,
        compass_heading_deg,
    )


def direct(deviation_deg: float) -> Reduction:
    """A deviation typed in as it is."""
    deviation = _checked(deviation_deg, QT_TRANSLATE_NOOP("InputField", "deviation"))
    return _result(deviation, "direct", {"deviation": deviation}, "δ")
