"""Which corrector changes which coefficient, and which way to move it.

Signs follow from Poisson's equations: B grows with a force towards the bow
at the compass, C with a force to starboard. A corrector magnet below the
compass makes, at the compass, a field opposite to its own direction: laid
red end forward it pushes towards the stern (reducing B); laid red end to
starboard it pushes to port (reducing C). Hence the old rule: easterly
deviation on east (+B) is corrected with red ends forward. The soft-iron
spheres athwartships reduce a positive D, more so the closer they are.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

from compass_gui.core.angles import wrap360
from compass_gui.core.coefficients import harmonic_deviation, harmonic_term
from compass_gui.core.i18n import QT_TRANSLATE_NOOP, format_text, translate

__all__ = [
    "CORRECTOR_NAMES",
    "Advice",
    "AiryCorrection",
    "advice",
    "airy_correction",
    "estimate_after_observation",
]

CORRECTOR_NAMES = {"B": "fore-and-aft magnets", "C": "athwartship magnets", "D": "spheres"}
_REDUCING_RED_END = {"B": "forward", "C": "starboard"}
_INCREASING_RED_END = {"B": "aft", "C": "port"}


@dataclass(frozen=True)
class Advice:
    """How to change one coefficient by ``change_deg`` (negative: reduce it)."""

    coefficient: str  # "B", "C" or "D"
    change_deg: float
    corrector: str  # "fore-and-aft magnets", …
    strengthen: str  # for magnets: the red-end direction whose effect must grow
    weaken: str  # … or the one whose effect must shrink
    spheres: str = ""  # for D: "closer" or "apart"

    @property
    def negligible(self) -> bool:
        return abs(self.change_deg) < 0.05

    def describe(self) -> str:
        """The advice in plain words, in the installed language."""
        reduce = self.change_deg < 0
        if self.coefficient == "D":
            key = "D-" if reduce else "D+"
        else:
            key = f"{self.coefficient}{'-' if reduce else '+'}"
        template = _ADVICE.get(key)
        if template is None:  # a coefficient without a corrector: never made by advice()
            return f"{self.coefficient} {self.change_deg:+.1f}°"
        return format_text(translate("Correctors", template), amount=abs(self.change_deg))


# Whole sentences, one for each corrector and way (a sentence made of pieces cannot be
# translated): which red ends to strengthen or weaken follows from the coefficient and the sign.
_ADVICE = {
    "B-": QT_TRANSLATE_NOOP(
        "Correctors",
        "reduce B by {amount:.1f}°: strengthen the fore-and-aft magnets laid red end forward "
        "(raise them or add one), or weaken those laid red end aft; on a corrector with a scale "
        "in degrees, lower its reading by {amount:.1f}°",
    ),
    "B+": QT_TRANSLATE_NOOP(
        "Correctors",
        "increase B by {amount:.1f}°: strengthen the fore-and-aft magnets laid red end aft "
        "(raise them or add one), or weaken those laid red end forward; on a corrector with a "
        "scale in degrees, raise its reading by {amount:.1f}°",
    ),
    "C-": QT_TRANSLATE_NOOP(
        "Correctors",
        "reduce C by {amount:.1f}°: strengthen the athwartship magnets laid red end starboard "
        "(raise them or add one), or weaken those laid red end port; on a corrector with a scale "
        "in degrees, lower its reading by {amount:.1f}°",
    ),
    "C+": QT_TRANSLATE_NOOP(
        "Correctors",
        "increase C by {amount:.1f}°: strengthen the athwartship magnets laid red end port "
        "(raise them or add one), or weaken those laid red end starboard; on a corrector with a "
        "scale in degrees, raise its reading by {amount:.1f}°",
    ),
    "D-": QT_TRANSLATE_NOOP(
        "Correctors", "reduce D by {amount:.1f}°: move the spheres closer to the compass"
    ),
    "D+": QT_TRANSLATE_NOOP(
        "Correctors", "increase D by {amount:.1f}°: move the spheres away from the compass"
    ),
}


def advice(coefficient: str, change_deg: float) -> Advice:
    """How to move the corrector of ``coefficient`` ("B", "C" or "D") to change it by ``change_deg``."""
    if coefficient == "D":
        return Advice(
            "D",
            change_deg,
            CORRECTOR_NAMES["D"],
            "",
            "",
            "closer to" if change_deg < 0 else "away from",
        )
    if coefficient not in _REDUCING_RED_END:
        raise ValueError(f"no corrector for coefficient {coefficient!r}")
    reducing, increasing = _REDUCING_RED_END[coefficient], _INCREASING_RED_END[coefficient]
    strengthen, weaken = (reducing, increasing) if change_deg < 0 else (increasing, reducing)
    return Advice(coefficient, change_deg, CORRECTOR_NAMES[coefficient], strengthen, weaken)


@dataclass(frozen=True)
class AiryCorrection:
    """What one step of Airy's sequence asks of its corrector."""

    change_deg: float  # the change of the step's coefficient (negative: reduce it)
    target_compass_deg: float  # what the compass reads when the corrector is set


def airy_correction(
    coefficient: str,
    fraction: float,
    magnetic_deg: float,
    compass_deg: float,
    deviation_deg: float,
) -> AiryCorrection:
    """Remove ``fraction`` of the deviation observed on a step with the corrector of ``coefficient``.

    The deviation left is (1 − fraction)·δ, so the compass is brought to read
    the magnetic heading less that; the coefficient changes by the removed
    part over its harmonic factor on the heading.
    """
    change = -fraction * deviation_deg / harmonic_term(coefficient, compass_deg)
    target = wrap360(magnetic_deg - (1.0 - fraction) * deviation_deg)
    return AiryCorrection(change, target)


def estimate_after_observation(
    estimates_deg: Mapping[str, float], coefficient: str, compass_deg: float, deviation_deg: float
) -> float:
    """The running estimate of ``coefficient`` made to fit a deviation observed on one heading."""
    miss = deviation_deg - harmonic_deviation(estimates_deg, compass_deg)
    return estimates_deg.get(coefficient, 0.0) + miss / harmonic_term(coefficient, compass_deg)
