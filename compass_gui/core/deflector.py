"""What a card expects of the deflector: the ratio H_k/H of the reading aboard to the reading ashore.

By eq. (4) the horizontal force at the compass is λH·h(ζ'), h the model's
relative force on the compass heading; the deflector aboard reads the shore
reading times λ·h. The λ and update procedures check readings against it and
draw it.
"""

from __future__ import annotations

import numpy as np

from compass_gui.core.coefficients import ExactCoefficients
from compass_gui.core.model import DeviationModel

__all__ = ["expected_deviation_and_ratio", "expected_ratio_curve"]


def expected_ratio_curve(
    coefficients: ExactCoefficients, lam: float, compass_deg: np.ndarray | float
) -> np.ndarray:
    """λ·h on the compass headings: the deflector ratio (aboard / ashore) the card expects."""
    _, h = DeviationModel(coefficients).deviation_by_compass(compass_deg)
    return lam * np.asarray(h, dtype=float)


def expected_deviation_and_ratio(
    coefficients: ExactCoefficients, lam: float, compass_deg: float
) -> tuple[float, float]:
    """On one compass heading: the card's deviation (degrees) and the deflector ratio λ·h."""
    deviation, h = DeviationModel(coefficients).deviation_by_compass(compass_deg)
    return float(deviation), float(lam * h)
