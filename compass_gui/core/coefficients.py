"""The deviation coefficients in their three forms.

* :class:`ExactCoefficients` — 𝔄…𝔈 of the exact model (DOMAIN.md), dimensionless.
  They are the truth we store. Shown in degrees they are multiplied by 180/π.
* :class:`ApproximateCoefficients` — A…E in degrees, the harmonics of the
  deviation curve δ(ζ') ≈ A + B sin ζ' + C cos ζ' + D sin 2ζ' + E cos 2ζ' that
  old cards print (computed from a model in :mod:`compass_gui.core.model`).
* :func:`classical_eight` — the classical eight-heading formulas, which are the
  harmonic analysis of eight deviations at 000, 045, …, 315.

Also the constants M, N, U, V of the seed's simplified formula (12).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, fields

import numpy as np

from compass_gui.core.errors import InputError
from compass_gui.core.i18n import QT_TRANSLATE_NOOP

__all__ = [
    "COEFFICIENT_NAMES",
    "EIGHT_HEADINGS",
    "ApproximateCoefficients",
    "ExactCoefficients",
    "ShieldingConstants",
    "classical_eight",
    "exact_from_poisson",
    "harmonic_deviation",
    "harmonic_term",
]

COEFFICIENT_NAMES = ("A", "B", "C", "D", "E")
EIGHT_HEADINGS = (0.0, 45.0, 90.0, 135.0, 180.0, 225.0, 270.0, 315.0)
DEG_PER_RAD = 180.0 / math.pi


def _check_finite(owner: object) -> None:
    for item in fields(owner):  # type: ignore[arg-type]
        value = getattr(owner, item.name)
        if (
            isinstance(value, bool)
            or not isinstance(value, int | float)
            or not math.isfinite(value)
        ):
            raise InputError(
                item.name,
                QT_TRANSLATE_NOOP(
                    "InputError", "coefficient must be a finite number, got {value!r}"
                ),
                value=value,
            )


@dataclass(frozen=True)
class ExactCoefficients:
    """The exact coefficients 𝔄, 𝔅, ℭ, 𝔇, 𝔈 (dimensionless).

    𝔄 = (d − b)/2λ, 𝔅 = (P + cZ)/λH, ℭ = (Q + fZ)/λH, 𝔇 = (a − e)/2λ,
    𝔈 = (d + b)/2λ (DOMAIN.md; the seed's D = (a + e)/2λ is a misprint).

    >>> ExactCoefficients.from_degrees(B=2.0).degrees()["B"]
    2.0
    """

    A: float = 0.0
    B: float = 0.0
    C: float = 0.0
    D: float = 0.0
    E: float = 0.0

    def __post_init__(self) -> None:
        _check_finite(self)

    @classmethod
    def from_degrees(
        cls, A: float = 0.0, B: float = 0.0, C: float = 0.0, D: float = 0.0, E: float = 0.0
    ) -> ExactCoefficients:
        """Build from values shown in degrees (each divided by 180/π)."""
        return cls(
            A / DEG_PER_RAD, B / DEG_PER_RAD, C / DEG_PER_RAD, D / DEG_PER_RAD, E / DEG_PER_RAD
        )

    @classmethod
    def from_array(cls, values: Sequence[float] | np.ndarray) -> ExactCoefficients:
        """Build from five dimensionless values in the order A…E."""
        a, b, c, d, e = (float(v) for v in values)
        return cls(a, b, c, d, e)

    def as_array(self) -> np.ndarray:
        """The five dimensionless values in the order A…E."""
        return np.array([self.A, self.B, self.C, self.D, self.E])

    def degrees(self) -> dict[str, float]:
        """``{"A": …, …}`` in degrees (×180/π), for showing and for JSON."""
        return {name: getattr(self, name) * DEG_PER_RAD for name in COEFFICIENT_NAMES}

    def __repr__(self) -> str:
        shown = ", ".join(f"{k}={v:.4f}°" for k, v in self.degrees().items())
        return f"ExactCoefficients({shown})"


@dataclass(frozen=True)
class ApproximateCoefficients:
    """Approximate coefficients A…E in degrees: harmonics of the deviation curve.

    δ(ζ') ≈ A + B sin ζ' + C cos ζ' + D sin 2ζ' + E cos 2ζ', ζ' the compass heading.
    """

    A_deg: float = 0.0
    B_deg: float = 0.0
    C_deg: float = 0.0
    D_deg: float = 0.0
    E_deg: float = 0.0

    def __post_init__(self) -> None:
        _check_finite(self)

    @classmethod
    def from_mapping(cls, values: Mapping[str, float]) -> ApproximateCoefficients:
        """Build from ``{"A": …, …, "E": …}`` in degrees."""
        return cls(*(float(values[name]) for name in COEFFICIENT_NAMES))

    def as_dict(self) -> dict[str, float]:
        """``{"A": …, …}`` in degrees."""
        return dict(zip(COEFFICIENT_NAMES, self.as_array().tolist(), strict=True))

    def as_array(self) -> np.ndarray:
        """The five values in degrees, in the order A…E."""
        return np.array([self.A_deg, self.B_deg, self.C_deg, self.D_deg, self.E_deg])

    def deviation_deg(self, compass_deg: np.ndarray | float) -> np.ndarray:
        """The five-term curve at the given compass headings, in degrees."""
        z = np.radians(np.asarray(compass_deg, dtype=float))
        return (
            self.A_deg
            + self.B_deg * np.sin(z)
            + self.C_deg * np.cos(z)
            + self.D_deg * np.sin(2 * z)
            + self.E_deg * np.cos(2 * z)
        )


@dataclass(frozen=True)
class ShieldingConstants:
    """The seed's constants for the simplified formula (12), dimensionless.

    M = A − E, N = 1 + D, U = A + E, V = 1 − D, with the card's exact A, D, E.
    """

    M: float
    N: float
    U: float
    V: float

    @classmethod
    def from_coefficients(cls, coefficients: ExactCoefficients) -> ShieldingConstants:
        c = coefficients
        return cls(M=c.A - c.E, N=1.0 + c.D, U=c.A + c.E, V=1.0 - c.D)

    def as_dict(self) -> dict[str, float]:
        """M and U in degrees (they are angles), N and V as they are."""
        return {"M": self.M * DEG_PER_RAD, "N": self.N, "U": self.U * DEG_PER_RAD, "V": self.V}


def classical_eight(deviations_deg: Sequence[float]) -> ApproximateCoefficients:
    """The classical formulas from deviations on 000, 045, …, 315 (in that order).

    A = Σδ/8, B = Σδ sin ζ'/4, C = Σδ cos ζ'/4, D = Σδ sin 2ζ'/4, E = Σδ cos 2ζ'/4.

    >>> classical_eight([1, 1, 1, 1, 1, 1, 1, 1]).A_deg
    1.0
    """
    values = np.asarray(deviations_deg, dtype=float)
    if values.shape != (8,):
        raise InputError(
            QT_TRANSLATE_NOOP("InputField", "deviations"),
            QT_TRANSLATE_NOOP("InputError", "the classical formulas need exactly eight deviations"),
        )
    z = np.radians(np.asarray(EIGHT_HEADINGS))
    return ApproximateCoefficients(
        float(values.sum() / 8.0),
        float(values @ np.sin(z) / 4.0),
        float(values @ np.cos(z) / 4.0),
        float(values @ np.sin(2 * z) / 4.0),
        float(values @ np.cos(2 * z) / 4.0),
    )


def exact_from_poisson(
    a: float,
    b: float,
    c: float,
    d: float,
    e: float,
    f: float,
    P: float,
    Q: float,
    H: float,
    Z: float,
) -> tuple[ExactCoefficients, float]:
    """The exact coefficients and λ of a ship from Poisson's parameters.

    λ = 1 + (a + e)/2; 𝔄 = (d − b)/2λ, 𝔅 = (P + cZ)/λH, ℭ = (Q + fZ)/λH,
    𝔇 = (a − e)/2λ, 𝔈 = (d + b)/2λ.
    """
    lam = 1.0 + (a + e) / 2.0
    if lam <= 0.0 or H <= 0.0:
        raise InputError(
            QT_TRANSLATE_NOOP("InputField", "poisson"),
            QT_TRANSLATE_NOOP("InputError", "λ = 1 + (a + e)/2 and H must be positive"),
        )
    coefficients = ExactCoefficients(
        A=(d - b) / (2 * lam),
        B=(P + c * Z) / (lam * H),
        C=(Q + f * Z) / (lam * H),
        D=(a - e) / (2 * lam),
        E=(d + b) / (2 * lam),
    )
    return coefficients, lam


_HARMONICS = {
    "A": lambda z: 1.0,
    "B": math.sin,
    "C": math.cos,
    "D": lambda z: math.sin(2.0 * z),
    "E": lambda z: math.cos(2.0 * z),
}


def harmonic_term(name: str, compass_deg: float) -> float:
    """The factor of coefficient ``name`` in A + B sin ζ' + C cos ζ' + D sin 2ζ' + E cos 2ζ'.

    >>> round(harmonic_term("B", 90.0), 12)
    1.0
    """
    if name not in _HARMONICS:
        raise ValueError(f"no coefficient {name!r}")
    return float(_HARMONICS[name](math.radians(compass_deg)))


def harmonic_deviation(values_deg: Mapping[str, float], compass_deg: float) -> float:
    """The five-term curve of (some of) A…E in degrees at one compass heading; a missing one is zero.

    Used where only a running estimate of the harmonics is known (Airy's sequence).
    """
    return sum(value * harmonic_term(name, compass_deg) for name, value in values_deg.items())
