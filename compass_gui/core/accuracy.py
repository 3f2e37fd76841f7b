"""How well a single-heading update restores B and C (the seed's eqs. 16–18).

With m_δ the deviation's error (radians) and ρ = H_k/(λH) the ship's reading
relative to λ times the shore reading, eq. (16) in relative errors reads::

    m_B² = m_δ² sin²KK + ρ²[(m_Hk/H_k)² + (m_H/H)² + (m_λ/λ)²] cos²KK
    m_C² = m_δ² cos²KK + ρ²[(m_Hk/H_k)² + (m_H/H)² + (m_λ/λ)²] sin²KK
    M_δ  = √(m_B² + m_C²)                                          (18)

With ρ = 1 this is eq. (17). Given the card, :func:`update_errors` takes the
sensitivity to δ from the exact eq. (8), of which (16) is the small-angle
form (they differ by about D: 5 % at D = 3°). :func:`monte_carlo_update_errors`
checks both by drawing the instrument errors and solving eq. (8) per trial.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, fields

import numpy as np

from compass_gui.core.coefficients import DEG_PER_RAD, ExactCoefficients
from compass_gui.core.errors import InputError
from compass_gui.core.model import DeviationModel

__all__ = [
    "InstrumentErrors",
    "UpdateErrors",
    "monte_carlo_update_errors",
    "update_errors",
]

_CHUNK = 250_000


@dataclass(frozen=True)
class InstrumentErrors:
    """Random errors of the observations (standard deviations).

    ``deviation_deg`` is m_δ in degrees; the others are relative:
    m_Hk/H_k (``force_rel``), m_H/H (``shore_rel``) and m_λ/λ (``lambda_rel``).
    The defaults are the seed's Fig. 1: 0.5° and 1 %.
    """

    deviation_deg: float = 0.5
    force_rel: float = 0.01
    shore_rel: float = 0.01
    lambda_rel: float = 0.01

    def __post_init__(self) -> None:
        for item in fields(self):
            value = getattr(self, item.name)
            if isinstance(value, bool) or not isinstance(value, int | float):
                raise InputError(f"sigma.{item.name}", f"expected a number, got {value!r}")
            if not math.isfinite(value) or value < 0.0:
                raise InputError(f"sigma.{item.name}", f"must be a number ≥ 0, got {value!r}")

    @property
    def force_terms_rel(self) -> float:
        """√((m_Hk/H_k)² + (m_H/H)² + (m_λ/λ)²)."""
        return math.sqrt(self.force_rel**2 + self.shore_rel**2 + self.lambda_rel**2)


@dataclass(frozen=True)
class UpdateErrors:
    """m_B, m_C against compass heading and M_δ, all in degrees."""

    compass_deg: np.ndarray
    m_B_deg: np.ndarray
    m_C_deg: np.ndarray

    @property
    def M_deg(self) -> np.ndarray:
        """M_δ = √(m_B² + m_C²), eq. (18)."""
        return np.hypot(self.m_B_deg, self.m_C_deg)

    def best_heading(self) -> float:
        """The compass heading where the larger of m_B, m_C is smallest."""
        worst_of_two = np.round(np.maximum(self.m_B_deg, self.m_C_deg), 9)  # ties: the first
        return float(self.compass_deg[int(np.argmin(worst_of_two))])

    def worst_heading(self) -> float:
        """The compass heading where the larger of m_B, m_C is largest."""
        worst_of_two = np.round(np.maximum(self.m_B_deg, self.m_C_deg), 9)
        return float(self.compass_deg[int(np.argmax(worst_of_two))])

    def largest_gap(self, other: UpdateErrors) -> float:
        """The largest difference of m_B or m_C from ``other``'s on the same headings (degrees).

        >>> one = UpdateErrors(np.array([0.0]), np.array([1.0]), np.array([0.5]))
        >>> one.largest_gap(UpdateErrors(np.array([0.0]), np.array([0.98]), np.array([0.53])))
        0.03
        """
        if not np.array_equal(self.compass_deg, other.compass_deg):
            raise ValueError("the two are not on the same headings")
        gaps = np.abs(np.concatenate([self.m_B_deg - other.m_B_deg, self.m_C_deg - other.m_C_deg]))
        return round(float(np.max(gaps)), 12)


def update_errors(
    compass_deg: np.ndarray | float,
    errors: InstrumentErrors,
    force_ratio: np.ndarray | float | None = None,
    *,
    coefficients: ExactCoefficients | None = None,
    deviation_deg: np.ndarray | float | None = None,
) -> UpdateErrors:
    """m_B, m_C at compass headings by eq. (16); ``force_ratio`` is H_k/(λH).

    Without ``coefficients`` this is the seed's eq. (16) (ρ defaults to 1:
    eq. 17). With the card's coefficients the sensitivity to δ is taken from
    the exact eq. (8) instead of its small-angle form::

        ∂B/∂δ = p₁ sin KK + p₂ cos KK,   ∂C/∂δ = p₁ cos KK − p₂ sin KK
        p₁ = cos δ + A sin δ − D cos(2KK+δ) + E sin(2KK+δ)
        p₂ = sin δ − A cos δ + D sin(2KK+δ) + E cos(2KK+δ)

    which is (16) when A, D, E and δ are small; δ and ρ default to the card's
    prediction on each heading.
    """
    compass = np.atleast_1d(np.asarray(compass_deg, dtype=float))
    z = np.radians(compass)
    card = coefficients if coefficients is not None else ExactCoefficients()
    if coefficients is not None and (deviation_deg is None or force_ratio is None):
        predicted, h = DeviationModel(coefficients).deviation_by_compass(compass)
        deviation_deg = predicted if deviation_deg is None else deviation_deg
        force_ratio = h if force_ratio is None else force_ratio
    delta = np.radians(np.asarray(deviation_deg if deviation_deg is not None else 0.0, dtype=float))
    ratio = np.asarray(force_ratio if force_ratio is not None else 1.0, dtype=float)
    two = 2.0 * z + delta
    p1 = np.cos(delta) + card.A * np.sin(delta) - card.D * np.cos(two) + card.E * np.sin(two)
    p2 = np.sin(delta) - card.A * np.cos(delta) + card.D * np.sin(two) + card.E * np.cos(two)
    m_delta = math.radians(errors.deviation_deg)
    force = ratio * errors.force_terms_rel
    b_by_delta = p1 * np.sin(z) + p2 * np.cos(z)
    c_by_delta = p1 * np.cos(z) - p2 * np.sin(z)
    m_b = np.hypot(m_delta * b_by_delta, force * np.cos(z))
    m_c = np.hypot(m_delta * c_by_delta, force * np.sin(z))
    return UpdateErrors(compass, m_b * DEG_PER_RAD, m_c * DEG_PER_RAD)


def monte_carlo_update_errors(
    compass_deg: np.ndarray | float,
    errors: InstrumentErrors,
    trials: int,
    *,
    coefficients: ExactCoefficients | None = None,
    rng: np.random.Generator | None = None,
    progress: Callable[[float], None] | None = None,
) -> UpdateErrors:
    """m_B, m_C by simulation: the exact eq. (8) solved with perturbed readings.

    The ship has the given coefficients (default: none); on each compass
    heading the true deviation and deflector ratio come from the exact model,
    then δ, H_k, H and λ are perturbed by their errors. The result is the RMS
    error of the recovered B and C. The same draws serve every heading
    (common random numbers), so the curve is smooth and cheap. ``progress``,
    if given, is called with the fraction done after each block of trials.
    """
    if isinstance(trials, bool) or not isinstance(trials, int) or trials < 2:
        raise InputError(
            "monte_carlo", f"the number of trials must be an integer ≥ 2, got {trials!r}"
        )
    rng = rng if rng is not None else np.random.default_rng()
    card = coefficients if coefficients is not None else ExactCoefficients()
    compass = np.atleast_1d(np.asarray(compass_deg, dtype=float))
    true_delta, true_h = DeviationModel(card).deviation_by_compass(compass)
    true_delta = np.radians(true_delta)
    m_delta = math.radians(errors.deviation_deg)
    sum_b = np.zeros(compass.size)
    sum_c = np.zeros(compass.size)
    done = 0
    while done < trials:
        count = min(_CHUNK, trials - done)
        noise = rng.standard_normal((4, count))
        d_delta = m_delta * noise[0]
        # H_k/(λH) as the observer computes it: λh(1+ε)/((1+ε')·(1+ε'')); λ cancels
        relative = (1.0 + errors.force_rel * noise[1]) / (
            (1.0 + errors.shore_rel * noise[2]) * (1.0 + errors.lambda_rel * noise[3])
        )
        for k in range(compass.size):
            kk = math.radians(compass[k])
            delta = true_delta[k] + d_delta
            q = true_h[k] * relative
            sd, cd = np.sin(delta), np.cos(delta)
            s2k, c2k = math.sin(2 * kk), math.cos(2 * kk)
            s2 = s2k * cd + c2k * sd  # sin(2KK + δ)
            c2 = c2k * cd - s2k * sd  # cos(2KK + δ)
            delta1 = sd - card.A * cd - card.D * s2 - card.E * c2
            delta2 = q - cd - card.A * sd - card.D * c2 + card.E * s2
            sk, ck = math.sin(kk), math.cos(kk)
            miss_b = delta1 * sk + delta2 * ck - card.B
            miss_c = delta1 * ck - delta2 * sk - card.C
            sum_b[k] += float(miss_b @ miss_b)
            sum_c[k] += float(miss_c @ miss_c)
        done += count
        if progress is not None:
            progress(done / trials)
    return UpdateErrors(
        compass, np.sqrt(sum_b / trials) * DEG_PER_RAD, np.sqrt(sum_c / trials) * DEG_PER_RAD
    )
