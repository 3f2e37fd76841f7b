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
from compass_gui.core.i18n import QT_TRANSLATE_NOOP
from compass_gui.core.model import DeviationModel

__all__ = [
    "InstrumentErrors",
    "UpdateErrors",
    "monte_carlo_update_errors",
    "update_errors",
]

_CHUNK = 250_000  # trials drawn at a time (the order of the draws: a seed gives the same result)
_BLOCK = 4096  # trials worked through at a time, so that the temporaries stay in the L2 cache
_BLOCK_CELLS = 65_536  # at most this many misses (headings × 2 × trials) in one block …
_MIN_BLOCK = 256  # … but never fewer trials than this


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
                raise InputError(
                    "sigma." + item.name,
                    QT_TRANSLATE_NOOP("InputError", "expected a number, got {value!r}"),
                    value=value,
                )
            if not math.isfinite(value) or value < 0.0:
                raise InputError(
                    "sigma." + item.name,
                    QT_TRANSLATE_NOOP("InputError", "must be a number ≥ 0, got {value!r}"),
                    value=value,
                )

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
    if given, is called with the fraction done after each chunk of trials.

    How it is computed: the draws are made in chunks of 250,000 trials (four
    rows: δ, H_k, H, λ), as they always were, so a seed gives the same m_B, m_C.
    Each chunk is then worked through in cache-sized blocks of trials. On
    heading KK with the true deviation t, eq. (8)'s B and C are linear in
    cos d, sin d (d the deviation's error; sin(t+d) = sin t cos d + cos t sin d,
    and the same for 2KK+t+d) and in the observed force ratio, so sin d and cos d
    are taken once per block for all headings, and every trial's miss of B
    and C on every heading is one small matrix product (headings × 4 by 4 × trials).
    """
    if isinstance(trials, bool) or not isinstance(trials, int) or trials < 2:
        raise InputError(
            QT_TRANSLATE_NOOP("InputField", "monte_carlo"),
            QT_TRANSLATE_NOOP(
                "InputError", "the number of trials must be an integer ≥ 2, got {value!r}"
            ),
            value=trials,
        )
    rng = rng if rng is not None else np.random.default_rng()
    card = coefficients if coefficients is not None else ExactCoefficients()
    compass = np.atleast_1d(np.asarray(compass_deg, dtype=float))
    weights = _miss_weights(compass, card)
    rows = weights.shape[0]
    block = max(_MIN_BLOCK, min(_BLOCK, _BLOCK_CELLS // rows))
    m_delta = math.radians(errors.deviation_deg)
    sums = np.zeros(rows)
    basis = np.empty((4, block))  # cos d, sin d, the observed H_k/(λH) relative to the true, 1
    done = 0
    while done < trials:
        count = min(_CHUNK, trials - done)
        noise = rng.standard_normal((4, count))
        for start in range(0, count, block):
            stop = min(start + block, count)
            x = basis[:, : stop - start]
            x[3] = 1.0
            np.multiply(noise[0, start:stop], m_delta, out=x[2])  # d, for a moment
            np.cos(x[2], out=x[0])
            np.sin(x[2], out=x[1])
            # H_k/(λH) as the observer computes it: λh(1+ε)/((1+ε')·(1+ε'')); λ cancels
            below = 1.0 + errors.shore_rel * noise[2, start:stop]
            below *= 1.0 + errors.lambda_rel * noise[3, start:stop]
            np.multiply(noise[1, start:stop], errors.force_rel, out=x[2])
            x[2] += 1.0
            x[2] /= below
            miss = weights @ x  # the miss of B (first half of the rows) and C, every trial
            sums += np.einsum("ij,ij->i", miss, miss)
        done += count
        if progress is not None:
            progress(done / trials)
    m_b, m_c = np.split(np.sqrt(sums / trials) * DEG_PER_RAD, 2)
    return UpdateErrors(compass, m_b, m_c)


def _miss_weights(compass: np.ndarray, card: ExactCoefficients) -> np.ndarray:
    """The miss of eq. (8)'s B and C as weights on (cos d, sin d, ρ', 1), one row per heading.

    On compass heading KK the ship's true deviation is t and its force ratio h;
    with the observed deviation δ = t + d and the observed ratio q = hρ'::

        Δ₁ = sin δ − A cos δ − D sin(2KK+δ) − E cos(2KK+δ)
        Δ₂ = q − cos δ − A sin δ − D cos(2KK+δ) + E sin(2KK+δ)
        B' − B = Δ₁ sin KK + Δ₂ cos KK − B,   C' − C = Δ₁ cos KK − Δ₂ sin KK − C

    and sin(t+d), cos(t+d), sin(2KK+t+d), cos(2KK+t+d) are linear in cos d, sin d.
    Returns the B rows for every heading, then the C rows.
    """
    true_delta, true_h = DeviationModel(card).deviation_by_compass(compass)
    t = np.radians(true_delta)
    kk = np.radians(compass)
    st, ct = np.sin(t), np.cos(t)
    sp, cp = np.sin(2.0 * kk + t), np.cos(2.0 * kk + t)
    a, d, e = card.A, card.D, card.E
    # Δ₁ = u₁ cos d + v₁ sin d;  Δ₂ = h ρ' + u₂ cos d + v₂ sin d
    u1 = st - a * ct - d * sp - e * cp
    v1 = ct + a * st - d * cp + e * sp
    u2 = -ct - a * st - d * cp + e * sp
    v2 = st - a * ct + d * sp + e * cp
    sk, ck = np.sin(kk), np.cos(kk)
    n = compass.size
    weights = np.empty((2 * n, 4))
    weights[:n] = np.column_stack(
        [u1 * sk + u2 * ck, v1 * sk + v2 * ck, true_h * ck, np.full(n, -card.B)]
    )
    weights[n:] = np.column_stack(
        [u1 * ck - u2 * sk, v1 * ck - v2 * sk, -true_h * sk, np.full(n, -card.C)]
    )
    return weights
