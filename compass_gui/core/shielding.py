"""λ, the shielding coefficient, from deflector readings.

* The seed's estimate: λ = ΣH_k/(nH), the mean of the ship's readings over the
  shore reading. Its methodical error is about 0.1 % for deviations ≤ 3° on
  eight evenly spread headings, and grows with the deviations.
* The exact value by least squares on eq. (4): H_k/H = λ·h(δ_k, ζ'_k), with h
  the bracket of eq. (4). With a card's coefficients, h is known on each
  heading (the deviation observed, or predicted by the card where it was not)
  and λ = Σh·ρ / Σh². Without a card, the deviations observed on five or more
  headings give the coefficients too: the joint fit of :func:`fit_swing`.

λ must be known to about 0.8 % for a single-heading update to reach 0.5°.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from compass_gui.core.angles import format_heading
from compass_gui.core.coefficients import ExactCoefficients, ShieldingConstants
from compass_gui.core.errors import InputError
from compass_gui.core.i18n import QT_TRANSLATE_NOOP, format_text, translate
from compass_gui.core.model import DeviationModel, force_bracket
from compass_gui.core.swing import Observation, check_lambda, fit_swing, heading_gaps

__all__ = [
    "LAMBDA_REQUIRED_REL",
    "LambdaFit",
    "ShoreReading",
    "fit_lambda",
    "shore_reading",
]

LAMBDA_REQUIRED_REL = 0.008  # the seed: λ to 0.8 % for the update to reach 0.5°
_MAX_READING = 1e7  # a deflector's scale reads far below this
_RATIO_LIMITS = (0.02, 10.0)  # H_k/H aboard: λh lies far inside this for any settled compass
_OBSERVATIONS = QT_TRANSLATE_NOOP("InputField", "observations")


@dataclass(frozen=True)
class ShoreReading:
    """The deflector ashore: the mean of its readings and their spread."""

    mean: float
    spread: float | None  # sample standard deviation; None for one reading
    count: int


def shore_reading(
    readings: float | Sequence[float],
    field_name: str = QT_TRANSLATE_NOOP("InputField", "shore_force"),
) -> ShoreReading:
    """Average one or several shore readings of the deflector."""
    values = [readings] if isinstance(readings, int | float) else list(readings)
    if not values:
        raise InputError(
            field_name,
            QT_TRANSLATE_NOOP("InputError", "needs at least one reading of the deflector ashore"),
        )
    array = np.asarray(values, dtype=float)
    if not np.all(np.isfinite(array)):
        raise InputError(
            field_name, QT_TRANSLATE_NOOP("InputError", "every reading must be a finite number")
        )
    if np.any(array <= 0.0):
        raise InputError(
            field_name, QT_TRANSLATE_NOOP("InputError", "a deflector reading must be positive")
        )
    if np.any(array > _MAX_READING):
        raise InputError(
            field_name,
            QT_TRANSLATE_NOOP("InputError", "{value:g} is no deflector reading"),
            value=float(array.max()),
        )
    spread = float(array.std(ddof=1)) if array.size > 1 else None
    return ShoreReading(float(array.mean()), spread, int(array.size))


@dataclass(frozen=True)
class LambdaFit:
    """λ by the exact fit and by the seed's mean, with what they rest on."""

    lam: float
    lambda_std: float | None
    lambda_mean: float
    method: str  # "card" (coefficients given) or "joint" (fitted with them)
    coefficients: ExactCoefficients
    shore: ShoreReading
    count: int
    warnings: tuple[str, ...] = field(default=())

    @property
    def relative_std(self) -> float | None:
        return None if self.lambda_std is None else self.lambda_std / self.lam

    @property
    def mean_error_rel(self) -> float:
        """The seed's mean formula's methodical error, relative: λ_mean/λ − 1."""
        return self.lambda_mean / self.lam - 1.0

    @property
    def adequate(self) -> bool:
        """Known well enough for a single-heading update (±0.8 %); never for an error that is not a number."""
        error = self.relative_std
        return error is not None and math.isfinite(error) and abs(error) <= LAMBDA_REQUIRED_REL

    @property
    def constants(self) -> ShieldingConstants:
        return ShieldingConstants.from_coefficients(self.coefficients)


def fit_lambda(
    observations: Sequence[Observation],
    shore_force: ShoreReading | float | Sequence[float],
    coefficients: ExactCoefficients | None = None,
) -> LambdaFit:
    """λ from the deflector's readings aboard (``force``) and ashore.

    With ``coefficients`` (the card's), any number of headings with forces;
    deviations not observed are predicted by the card. Without, every reading
    needs its deviation and at least five headings are needed.
    """
    shore = shore_force if isinstance(shore_force, ShoreReading) else shore_reading(shore_force)
    with_force = [o for o in observations if o.force is not None]
    if not with_force:
        raise InputError(
            _OBSERVATIONS,
            QT_TRANSLATE_NOOP("InputError", "no deflector readings aboard were given"),
        )
    compass = np.array([o.compass_deg for o in with_force])
    with np.errstate(over="ignore"):  # an overflow is an inf, refused just below
        ratio = np.array([o.force for o in with_force], dtype=float) / shore.mean
    low, high = _RATIO_LIMITS
    if not np.all((ratio >= low) & (ratio <= high)):
        raise InputError(
            _OBSERVATIONS,
            QT_TRANSLATE_NOOP(
                "InputError",
                "the readings aboard must lie between {low:g} and {high:g} times the shore "
                "reading ({shore:g}); check that both are of the same deflector",
            ),
            low=low,
            high=high,
            shore=shore.mean,
        )
    lambda_mean = float(ratio.mean())
    warnings: list[str] = []
    distinct = np.unique(np.round(compass, 6))
    if distinct.size < 8 or heading_gaps(compass):
        warnings.append(
            format_text(
                translate(
                    "Shielding",
                    "the simplified formula (the mean of the readings) assumes eight evenly spread "
                    "headings; these are {count} ({headings})",
                ),
                count=int(distinct.size),
                headings=", ".join(format_heading(h, 0) for h in distinct),
            )
        )

    if coefficients is None:
        missing = [o for o in with_force if o.deviation_deg is None]
        if missing:
            raise InputError(
                _OBSERVATIONS,
                QT_TRANSLATE_NOOP(
                    "InputError",
                    "the deviation on {heading} is missing; give the deviation on every heading, "
                    "or the card's coefficients",
                ),
                heading=format_heading(missing[0].compass_deg, 0),
            )
        # The residual-deviation tolerance is the swing's business, not λ's.
        fit = fit_swing(with_force, shore.mean, tolerance_deg=math.inf)
        assert fit.lam is not None
        warnings.extend(fit.warnings)
        return LambdaFit(
            fit.lam,
            fit.lambda_std,
            lambda_mean,
            "joint",
            fit.coefficients,
            shore,
            len(with_force),
            tuple(warnings),
        )

    model = DeviationModel(coefficients)
    predicted, _ = model.deviation_by_compass(compass)
    deviation = np.array(
        [
            o.deviation_deg if o.deviation_deg is not None else p
            for o, p in zip(with_force, predicted, strict=True)
        ]
    )
    h = force_bracket(coefficients, np.radians(compass), np.radians(deviation))
    lam = float(h @ ratio / (h @ h))
    warnings.extend(check_lambda(lam))
    lambda_std = None
    if ratio.size >= 2:
        scatter = float(np.sum((ratio - lam * h) ** 2)) / (ratio.size - 1)
        lambda_std = math.sqrt(scatter / float(h @ h))
    else:
        warnings.append(translate("Shielding", "one heading gives λ but no estimate of its error"))
    return LambdaFit(
        lam, lambda_std, lambda_mean, "card", coefficients, shore, len(with_force), tuple(warnings)
    )
