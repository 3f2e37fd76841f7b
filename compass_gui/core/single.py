"""The single-heading update of B and C (the seed's method, eqs. 2–12).

On one compass heading KK, one deviation δ (from a leading line, a gyro, …)
and one deflector reading H_k (with the same deflector's shore reading H)
give, with the card's A, D, E and λ::

    Δ1 = sin δ − A cos δ − D sin(2KK+δ) − E cos(2KK+δ)                     (3)
    Δ2 = H_k/(λH) − cos δ − A sin δ − D cos(2KK+δ) + E sin(2KK+δ)         (6)
    B = Δ1 sin KK + Δ2 cos KK,   C = Δ1 cos KK − Δ2 sin KK               (8)
    ΔB = B_T − B,   ΔC = C_T − C                                         (9)

(8) with the exact Δ1, Δ2 is exact. The seed's simplified form (12),
B = (δ − M) sin KK + (H_k/λH − N) cos KK, C = (δ − U) cos KK − (H_k/λH − V) sin KK,
drops second-order terms; it is computed beside the exact one only for
comparison. ΔB, ΔC are what the corrector magnets must add to bring B and C
back to the card's values.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from compass_gui.core.accuracy import InstrumentErrors, update_errors
from compass_gui.core.coefficients import DEG_PER_RAD, ExactCoefficients, ShieldingConstants
from compass_gui.core.errors import InputError, UnstableCompassError
from compass_gui.core.i18n import QT_TRANSLATE_NOOP
from compass_gui.core.model import DeviationModel

__all__ = ["DEFAULT_UPDATE_TOLERANCE_DEG", "UpdateResult", "single_heading_update"]

DEFAULT_UPDATE_TOLERANCE_DEG = 1.0
_TABLE_GRID = np.arange(0.0, 360.0, 1.0)
_LAMBDA = QT_TRANSLATE_NOOP("InputField", "lambda")


@dataclass(frozen=True)
class UpdateResult:
    """B and C found on one heading, the corrections, and how sure they are.

    Angles in degrees; ``measured`` is the card with B and C as found now.
    ``table_change_deg`` is the largest difference, over all compass headings,
    between the card's deviation and the deviation with B and C as found:
    how far the card is off if nothing is moved.
    """

    compass_deg: float
    deviation_deg: float
    force_ratio: float  # H_k/(λH)
    B_deg: float
    C_deg: float
    card_B_deg: float
    card_C_deg: float
    simplified_B_deg: float
    simplified_C_deg: float
    m_B_deg: float
    m_C_deg: float
    M_deg: float
    table_change_deg: float
    tolerance_deg: float
    measured: ExactCoefficients

    @property
    def delta_B_deg(self) -> float:
        """ΔB = B_T − B, eq. (9)."""
        return self.card_B_deg - self.B_deg

    @property
    def delta_C_deg(self) -> float:
        """ΔC = C_T − C, eq. (9)."""
        return self.card_C_deg - self.C_deg

    @property
    def within_tolerance(self) -> bool:
        """No adjustment needed: the card is nowhere off by more than the tolerance."""
        return self.table_change_deg <= self.tolerance_deg

    @property
    def significant(self) -> bool:
        """The change is larger than twice its own error (M_δ)."""
        return math.hypot(self.delta_B_deg, self.delta_C_deg) > 2.0 * self.M_deg


def _positive(value: float, name: str) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise InputError(
            name,
            QT_TRANSLATE_NOOP("InputError", "expected a finite number, got {value!r}"),
            value=value,
        )
    if value <= 0.0:
        raise InputError(
            name, QT_TRANSLATE_NOOP("InputError", "must be positive, got {value:g}"), value=value
        )
    return float(value)


def single_heading_update(
    card: ExactCoefficients,
    lam: float,
    compass_deg: float,
    deviation_deg: float,
    force: float,
    shore_force: float,
    *,
    errors: InstrumentErrors | None = None,
    tolerance_deg: float = DEFAULT_UPDATE_TOLERANCE_DEG,
) -> UpdateResult:
    """B, C, ΔB, ΔC from one heading, exact by eq. (8), with eqs. (12) and (16)–(18)."""
    lam = _positive(lam, _LAMBDA)
    if lam >= 2.0:
        raise InputError(
            _LAMBDA,
            QT_TRANSLATE_NOOP(
                "InputError", "λ = {value:g} is not a shielding coefficient (it lies below 2)"
            ),
            value=lam,
        )
    force = _positive(force, QT_TRANSLATE_NOOP("InputField", "force"))
    shore_force = _positive(shore_force, QT_TRANSLATE_NOOP("InputField", "shore_force"))
    errors = errors if errors is not None else InstrumentErrors()
    kk = math.radians(compass_deg)
    delta = math.radians(deviation_deg)
    q = force / (lam * shore_force)
    A, D, E = card.A, card.D, card.E
    s2, c2 = math.sin(2 * kk + delta), math.cos(2 * kk + delta)
    delta1 = math.sin(delta) - A * math.cos(delta) - D * s2 - E * c2
    delta2 = q - math.cos(delta) - A * math.sin(delta) - D * c2 + E * s2
    sk, ck = math.sin(kk), math.cos(kk)
    B = delta1 * sk + delta2 * ck
    C = delta1 * ck - delta2 * sk

    k = ShieldingConstants.from_coefficients(card)
    simple_B = (delta - k.M) * sk + (q - k.N) * ck
    simple_C = (delta - k.U) * ck - (q - k.V) * sk

    measured = ExactCoefficients(A, B, C, D, E)
    try:
        now = DeviationModel(measured)
    except UnstableCompassError:
        raise UnstableCompassError(
            QT_TRANSLATE_NOOP(
                "InputError",
                "these readings give B = {B:+.1f}°, C = {C:+.1f}°, more than any settled compass "
                "could have; check the deviation's sign, the deflector readings and λ",
            ),
            B=B * DEG_PER_RAD,
            C=C * DEG_PER_RAD,
        ) from None
    before, _ = DeviationModel(card).deviation_by_compass(_TABLE_GRID)
    after, _ = now.deviation_by_compass(_TABLE_GRID)
    spread = update_errors(compass_deg, errors, q, coefficients=card, deviation_deg=deviation_deg)
    return UpdateResult(
        compass_deg=float(compass_deg),
        deviation_deg=float(deviation_deg),
        force_ratio=q,
        B_deg=B * DEG_PER_RAD,
        C_deg=C * DEG_PER_RAD,
        card_B_deg=card.B * DEG_PER_RAD,
        card_C_deg=card.C * DEG_PER_RAD,
        simplified_B_deg=simple_B * DEG_PER_RAD,
        simplified_C_deg=simple_C * DEG_PER_RAD,
        m_B_deg=float(spread.m_B_deg[0]),
        m_C_deg=float(spread.m_C_deg[0]),
        M_deg=float(spread.M_deg[0]),
        table_change_deg=float(np.max(np.abs(after - before))),
        tolerance_deg=float(tolerance_deg),
        measured=measured,
    )
