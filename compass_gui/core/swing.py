"""Least-squares fit of a swing: coefficients (and λ) from observations on any headings.

Deviations alone: the exact coefficients 𝔄…𝔈 minimising Σ(δ_obs − δ(ζ'))², with
δ(ζ') the exact model by compass heading. Eq. (1) is linear in 𝔄…𝔈 given
(δ, ζ'), which gives the start; Gauss–Newton on the model itself finishes.

With deflector readings and a shore reading, the joint fit adds λ and the
force residuals ρ_obs − λh(ζ') of eq. (4) (ρ = H_k/H), each group weighted by
its a-priori error; the standard errors are scaled by the a-posteriori
variance factor.

A suspect reading is one whose standardised residual e/(σ√(1 − h_ii)) exceeds
3, σ being the larger of the a-priori error and the leave-one-out estimate
from the other readings (so neither a lucky fit nor one bad reading hides it).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from compass_gui.core.angles import format_heading, wrap360
from compass_gui.core.coefficients import (
    COEFFICIENT_NAMES,
    DEG_PER_RAD,
    EIGHT_HEADINGS,
    ApproximateCoefficients,
    ExactCoefficients,
    classical_eight,
)
from compass_gui.core.errors import GeometryError, InputError, UnstableCompassError
from compass_gui.core.i18n import QT_TRANSLATE_NOOP, format_text, translate
from compass_gui.core.model import DeviationModel
from compass_gui.core.stats import chi2_survival

__all__ = [
    "DEFAULT_DEVIATION_SIGMA_DEG",
    "DEFAULT_FORCE_SIGMA_REL",
    "Observation",
    "Residual",
    "SwingFit",
    "check_lambda",
    "fit_swing",
    "heading_gaps",
]

DEFAULT_DEVIATION_SIGMA_DEG = 0.5
DEFAULT_FORCE_SIGMA_REL = 0.01
DEFAULT_TOLERANCE_DEG = 3.0
_OUTLIER_LIMIT = 3.0
_GAP_LIMIT_DEG = 90.0
_GEOMETRY_LIMIT = 2.0
_CHI2_SIGNIFICANCE = 0.01  # the fit is refused as a curve when χ² is beyond its 99 % point
LAMBDA_LIMITS = (0.0, 2.0)  # no compass has λ outside (refused)
LAMBDA_USUAL = (0.6, 1.1)  # ships' compasses lie here (warned outside)
_UNIFORM_VARIANCE = np.array([1.0, 2.0, 2.0, 2.0, 2.0])  # n·(JᵀJ)⁻¹ for evenly spread headings


@dataclass(frozen=True)
class Observation:
    """One reading of a swing: compass heading, deviation, deflector reading.

    ``deviation_deg`` or ``force`` may be missing (None) where not observed.
    ``force`` is in the deflector's own scale units.
    """

    compass_deg: float
    deviation_deg: float | None = None
    force: float | None = None

    def __post_init__(self) -> None:
        for name in (
            QT_TRANSLATE_NOOP("InputField", "compass_deg"),
            QT_TRANSLATE_NOOP("InputField", "deviation_deg"),
            QT_TRANSLATE_NOOP("InputField", "force"),
        ):
            value = getattr(self, name)
            if value is not None and not math.isfinite(value):
                raise InputError(
                    name,
                    QT_TRANSLATE_NOOP("InputError", "must be a finite number, got {value!r}"),
                    value=value,
                )
        if not 0.0 <= self.compass_deg < 360.0:
            raise InputError(
                QT_TRANSLATE_NOOP("InputField", "compass"),
                QT_TRANSLATE_NOOP("InputError", "{value:g}° is outside 0–360"),
                value=self.compass_deg,
            )
        if self.force is not None and self.force <= 0.0:
            raise InputError(
                QT_TRANSLATE_NOOP("InputField", "force"),
                QT_TRANSLATE_NOOP(
                    "InputError", "a deflector reading must be positive, got {value:g}"
                ),
                value=self.force,
            )


@dataclass(frozen=True)
class Residual:
    """How one observation sits against the fitted curve."""

    compass_deg: float
    observed_deg: float
    fitted_deg: float
    residual_deg: float
    standardised: float
    suspect: bool
    force_ratio: float | None = None
    fitted_force_ratio: float | None = None


@dataclass(frozen=True)
class SwingFit:
    """The result of fitting a swing.

    ``std_deg`` holds the standard error of each coefficient in degrees (None
    when there is no redundancy); ``lambda_std`` that of λ.
    """

    coefficients: ExactCoefficients
    std_deg: dict[str, float] | None
    lam: float | None
    lambda_std: float | None
    sigma_deg: float | None
    residuals: tuple[Residual, ...]
    dof: int
    classical: ApproximateCoefficients | None
    warnings: tuple[str, ...] = field(default=())

    @property
    def model(self) -> DeviationModel:
        return DeviationModel(self.coefficients)

    @property
    def harmonics(self) -> ApproximateCoefficients:
        return self.model.harmonics()

    @property
    def suspects(self) -> tuple[Residual, ...]:
        return tuple(r for r in self.residuals if r.suspect)


def heading_gaps(headings_deg: Sequence[float] | np.ndarray) -> list[tuple[float, float]]:
    """(from, to) of every gap between neighbouring headings wider than 90°."""
    ordered = sorted({wrap360(float(h)) for h in np.asarray(headings_deg, dtype=float).ravel()})
    if not ordered:
        return []
    following = [*ordered[1:], ordered[0] + 360.0]
    return [
        (start, wrap360(end))
        for start, end in zip(ordered, following, strict=True)
        if end - start > _GAP_LIMIT_DEG
    ]


def _linear_start(compass_rad: np.ndarray, delta_rad: np.ndarray) -> np.ndarray:
    """𝔄…𝔈 from eq. (1), which is linear in them given (δ, ζ')."""
    two = 2.0 * compass_rad + delta_rad
    design = np.column_stack(
        [np.cos(delta_rad), np.sin(compass_rad), np.cos(compass_rad), np.sin(two), np.cos(two)]
    )
    solution, _, rank, _ = np.linalg.lstsq(design, np.sin(delta_rad), rcond=None)
    if rank < 5:
        raise GeometryError(
            QT_TRANSLATE_NOOP(
                "InputError",
                "these headings cannot separate the five coefficients; observe on more different "
                "headings, spread round the compass",
            )
        )
    return solution


def fit_swing(
    observations: Sequence[Observation],
    shore_force: float | None = None,
    *,
    deviation_sigma_deg: float = DEFAULT_DEVIATION_SIGMA_DEG,
    force_sigma_rel: float = DEFAULT_FORCE_SIGMA_REL,
    tolerance_deg: float = DEFAULT_TOLERANCE_DEG,
) -> SwingFit:
    """Fit the exact coefficients (and λ, with forces) to a swing.

    At least five different compass headings with deviations are needed. λ is
    fitted when ``shore_force`` is given and some observations carry forces.
    """
    if deviation_sigma_deg <= 0.0 or force_sigma_rel <= 0.0:
        raise InputError(
            QT_TRANSLATE_NOOP("InputField", "sigma"),
            QT_TRANSLATE_NOOP("InputError", "a-priori errors must be positive"),
        )
    used = [o for o in observations if o.deviation_deg is not None]
    distinct = {round(o.compass_deg, 6) for o in used}
    if len(distinct) < 5:
        raise GeometryError(
            QT_TRANSLATE_NOOP(
                "InputError",
                "fewer headings than unknowns: the five coefficients need deviations on at least "
                "five different compass headings, got {count}",
            ),
            count=len(distinct),
        )
    compass = np.array([o.compass_deg for o in used])
    observed = np.array([o.deviation_deg for o in used], dtype=float)
    z = np.radians(compass)
    delta_obs = np.radians(observed)
    n = compass.size

    with_force = shore_force is not None and any(o.force is not None for o in used)
    if shore_force is not None and shore_force <= 0.0:
        raise InputError(
            QT_TRANSLATE_NOOP("InputField", "shore_force"),
            QT_TRANSLATE_NOOP("InputError", "must be a positive reading, got {value:g}"),
            value=shore_force,
        )
    ratio = np.array(
        [
            o.force / shore_force
            if shore_force is not None and with_force and o.force is not None
            else np.nan
            for o in used
        ]
    )
    has_force = ~np.isnan(ratio)

    x = _linear_start(z, delta_obs)
    sigma_d = math.radians(deviation_sigma_deg)
    params = np.append(x, float(np.mean(ratio[has_force]))) if with_force else x

    def build(values: np.ndarray) -> tuple[np.ndarray, np.ndarray, DeviationModel]:
        model = DeviationModel(ExactCoefficients.from_array(values[:5]))
        jac = model.jacobian_by_compass(compass)
        rows = [jac.d_deviation / sigma_d]
        res = [(delta_obs - jac.deviation_rad) / sigma_d]
        if with_force:
            rows[0] = np.column_stack([rows[0], np.zeros(n)])
            lam_value = values[5]
            force_rows = np.column_stack([lam_value * jac.d_force, jac.force])[has_force]
            rows.append(force_rows / force_sigma_rel)
            res.append((ratio - lam_value * jac.force)[has_force] / force_sigma_rel)
        return np.vstack(rows), np.concatenate(res), model

    try:
        for _ in range(30):
            design, residual, model = build(params)
            step, *_ = np.linalg.lstsq(design, residual, rcond=None)
            params = params + step
            if np.max(np.abs(step)) < 1e-12:
                # Converged: the residuals at the new parameters, to second order in a
                # step of 1e-12, without building the model once more.
                residual = residual - design @ step
                model = DeviationModel(ExactCoefficients.from_array(params[:5]))
                break
        else:
            raise UnstableCompassError(QT_TRANSLATE_NOOP("InputError", "the fit did not converge"))
    except UnstableCompassError:
        raise UnstableCompassError(
            QT_TRANSLATE_NOOP(
                "InputError",
                "these observations fit no compass that could settle on every heading; check the "
                "signs (easterly positive) and the headings",
            )
        ) from None

    unknowns = params.size
    dof = residual.size - unknowns
    normal_inv = np.linalg.inv(design.T @ design)
    chi2 = float(residual @ residual)
    variance_factor = chi2 / dof if dof > 0 else None

    coefficients = ExactCoefficients.from_array(params[:5])
    std_deg = lambda_std = sigma_deg = None
    if variance_factor is not None:
        std = np.sqrt(np.diag(normal_inv) * variance_factor)
        std_deg = dict(zip(COEFFICIENT_NAMES, (std[:5] * DEG_PER_RAD).tolist(), strict=True))
        lambda_std = float(std[5]) if with_force else None
        sigma_deg = deviation_sigma_deg * math.sqrt(variance_factor)

    # Standardised residuals of the deviations (the first n rows).
    leverage = np.einsum("ij,jk,ik->i", design, normal_inv, design)[:n]
    spare = np.clip(1.0 - leverage, 0.0, None)
    raw = residual[:n]  # in units of the a-priori sigma
    if dof >= 2:
        leave_one_out = (chi2 - np.divide(raw**2, spare, out=np.zeros(n), where=spare > 1e-12)) / (
            dof - 1
        )
        sigma_units = np.sqrt(np.maximum(leave_one_out, 1.0))
    else:
        sigma_units = np.ones(n)
    score = np.divide(raw, sigma_units * np.sqrt(spare), out=np.zeros(n), where=spare > 1e-12)
    fitted_deg = observed - raw * deviation_sigma_deg
    fitted_force = None
    if with_force:
        fitted_force = params[5] * model.deviation_by_compass(compass)[1]
    residuals = tuple(
        Residual(
            compass_deg=float(compass[i]),
            observed_deg=float(observed[i]),
            fitted_deg=float(fitted_deg[i]),
            residual_deg=float(raw[i] * deviation_sigma_deg),
            standardised=float(score[i]),
            suspect=bool(abs(score[i]) > _OUTLIER_LIMIT),
            force_ratio=float(ratio[i]) if has_force[i] else None,
            fitted_force_ratio=float(fitted_force[i])
            if fitted_force is not None and has_force[i]
            else None,
        )
        for i in range(n)
    )

    fitted_lambda = float(params[5]) if with_force else None
    lambda_warnings = check_lambda(fitted_lambda) if fitted_lambda is not None else []
    warnings = _warnings(
        compass,
        design[:n, :5] * sigma_d,
        dof,
        residuals,
        model,
        tolerance_deg,
        deviation_sigma_deg,
        with_force,
        int(has_force.sum()),
    )
    if dof > 0 and chi2_survival(chi2, dof) < _CHI2_SIGNIFICANCE:
        warnings.append(_misfit_warning(chi2, dof, deviation_sigma_deg, with_force))
    warnings.extend(lambda_warnings)
    return SwingFit(
        coefficients=coefficients,
        std_deg=std_deg,
        lam=fitted_lambda,
        lambda_std=lambda_std,
        sigma_deg=sigma_deg,
        residuals=residuals,
        dof=dof,
        classical=_classical(compass, observed),
        warnings=tuple(warnings),
    )


def check_lambda(lam: float) -> list[str]:
    """Refuse a λ no compass can have (InputError); warn (returned) outside the usual 0.6–1.1.

    λ = 1 + (a + e)/2 with the soft-iron parameters a, e well inside ±1: a
    value ≤ 0 or ≥ 2 comes from wrong readings, not from a ship.
    """
    if not math.isfinite(lam) or not LAMBDA_LIMITS[0] < lam < LAMBDA_LIMITS[1]:
        raise InputError(
            QT_TRANSLATE_NOOP("InputField", "lambda"),
            QT_TRANSLATE_NOOP(
                "InputError",
                "these readings give λ = {value:.4g}, which no compass has (λ lies between 0 and "
                "2, usually 0.6–1.1): check the shore reading and the deflector readings aboard",
            ),
            value=lam,
        )
    low, high = LAMBDA_USUAL
    if not low <= lam <= high:
        return [
            format_text(
                translate(
                    "Swing",
                    "λ = {value:.4f} is outside the usual {low:g}–{high:g}: check the shore reading "
                    "(away from iron, the same deflector) and the readings aboard",
                ),
                value=lam,
                low=low,
                high=high,
            )
        ]
    return []


def _misfit_warning(chi2: float, dof: int, sigma_deg: float, with_force: bool) -> str:
    """The readings scatter far more than their errors allow: say so, and what usually causes it."""
    values = {"sigma": sigma_deg * math.sqrt(chi2 / dof), "expected": sigma_deg, "chi2": chi2}
    if with_force:
        text = translate(
            "Swing",
            "the readings do not fit a deviation curve: they scatter {sigma:.2f}° where "
            "±{expected:g}° is expected (χ² = {chi2:.1f} on {dof} degrees of freedom, beyond the "
            "99 % limit). Check the deviations and deflector readings for a sign entered the "
            "wrong way (E/W), a mistyped compass heading, a reading taken before the ship "
            "steadied, or magnetism that changed during the swing (heel, a crane, cargo moved)",
        )
    else:
        text = translate(
            "Swing",
            "the readings do not fit a deviation curve: they scatter {sigma:.2f}° where "
            "±{expected:g}° is expected (χ² = {chi2:.1f} on {dof} degrees of freedom, beyond the "
            "99 % limit). Check the deviations for a sign entered the wrong way (E/W), a mistyped "
            "compass heading, a reading taken before the ship steadied, or magnetism that "
            "changed during the swing (heel, a crane, cargo moved)",
        )
    return format_text(text, dof=dof, **values)


def _classical(compass: np.ndarray, observed: np.ndarray) -> ApproximateCoefficients | None:
    """The classical eight-heading coefficients, if all eight headings were observed.

    A reading within 0.5° of a heading counts for it; several are averaged.
    """
    offset = np.abs(
        (compass[None, :] - np.asarray(EIGHT_HEADINGS)[:, None] + 180.0) % 360.0 - 180.0
    )
    near = offset <= 0.5
    counts = near.sum(axis=1)
    if np.any(counts == 0):
        return None
    return classical_eight((near @ observed) / counts)


def _warnings(
    compass: np.ndarray,
    deviation_jacobian: np.ndarray,
    dof: int,
    residuals: Sequence[Residual],
    model: DeviationModel,
    tolerance_deg: float,
    deviation_sigma_deg: float,
    with_force: bool,
    force_count: int,
) -> list[str]:
    warnings: list[str] = []
    for start, end in heading_gaps(compass):
        warnings.append(
            format_text(
                translate(
                    "Swing",
                    "no observations between {start} and {end}: the curve there is not checked by "
                    "any reading",
                ),
                start=format_heading(start, 0),
                end=format_heading(end, 0),
            )
        )
    n = compass.size
    spread = n * np.diag(np.linalg.inv(deviation_jacobian.T @ deviation_jacobian))
    factor = np.sqrt(spread / _UNIFORM_VARIANCE)
    worst = int(np.argmax(factor))
    if factor[worst] > _GEOMETRY_LIMIT:
        warnings.append(
            format_text(
                translate(
                    "Swing",
                    "poor geometry: coefficient {name} is determined {factor:.1f} times worse than "
                    "from {count} evenly spread headings",
                ),
                name=COEFFICIENT_NAMES[worst],
                factor=float(factor[worst]),
                count=int(n),
            )
        )
    if dof == 0:
        warnings.append(
            translate(
                "Swing",
                "no redundancy: the readings determine the coefficients exactly and cannot be "
                "checked against each other; observe on more headings",
            )
        )
    elif dof < 2:
        warnings.append(
            format_text(
                translate(
                    "Swing",
                    "little redundancy: suspect readings are judged against the assumed "
                    "±{sigma:g}° only",
                ),
                sigma=deviation_sigma_deg,
            )
        )
    for r in residuals:
        if r.suspect:
            warnings.append(
                format_text(
                    translate(
                        "Swing",
                        "suspect reading on {heading}: observed {observed:+.1f}°, the curve "
                        "through the others gives {fitted:+.1f}° ({score:.1f}σ); check it or "
                        "observe again",
                    ),
                    heading=format_heading(r.compass_deg),
                    observed=r.observed_deg,
                    fitted=r.fitted_deg,
                    score=abs(r.standardised),
                )
            )
    largest, where = model.max_deviation()
    if abs(largest) > tolerance_deg:
        warnings.append(
            format_text(
                translate(
                    "Swing",
                    "residual deviation reaches {largest:+.1f}° near compass heading {heading}, "
                    "beyond the {tolerance:g}° tolerance",
                ),
                largest=largest,
                heading=format_heading(where, 0),
                tolerance=tolerance_deg,
            )
        )
    if with_force and force_count < 4:
        warnings.append(
            translate(
                "Swing", "λ rests on deflector readings on only %n heading(s)", None, force_count
            )
        )
    return warnings
