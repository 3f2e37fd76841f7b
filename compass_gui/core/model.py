"""The exact deviation model and the deviation tables both ways.

All of the model is one complex equation (DOMAIN.md)::

    h·e^{iδ} = (1 + i𝔄) + (𝔅 + iℭ)·e^{iζ} + (𝔇 + i𝔈)·e^{2iζ}

with ζ the magnetic heading, δ the deviation and h = H′/(λH) the directive
force at the compass relative to λH.

* By magnetic heading it is closed form: δ = arg(RHS), h = |RHS|.
* By compass heading ζ' = ζ − δ its imaginary part is the seed's eq. (1),
  implicit in δ, and its real part eq. (4). Conjugated and multiplied by
  e^{iζ}, the equation says H′e^{iζ'} ∝ W(ζ) = αe^{iζ} + βe^{−iζ} + γ with
  α = 1 − i𝔄, β = 𝔇 − i𝔈, γ = 𝔅 − iℭ: as the ship turns, W runs round an
  ellipse. The compass heading for a given ζ' is where the ray of direction ζ'
  from the origin meets that ellipse — a trigonometric equation of first
  order in ζ, solved in closed form and polished by Newton's method on (1).
* The compass can settle on every heading, with ζ' increasing steadily with
  ζ, exactly when the origin lies inside the ellipse and the ellipse runs
  anticlockwise (|α| > |β|). Otherwise there is no deviation to compute and
  :class:`UnstableCompassError` is raised.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import numpy as np

from compass_gui.core.angles import wrap360, wrap360_array
from compass_gui.core.coefficients import (
    DEG_PER_RAD,
    ApproximateCoefficients,
    ExactCoefficients,
)
from compass_gui.core.errors import InputError, UnstableCompassError
from compass_gui.core.i18n import QT_TRANSLATE_NOOP

__all__ = [
    "CompassJacobian",
    "DeviationModel",
    "DeviationTable",
    "force_bracket",
    "largest_difference",
    "table_headings",
]

_HARMONIC_GRID = 720  # compass headings for the Fourier analysis; exact to rounding
_FORCE_GRID = 2880


def table_headings(step_deg: float = 15.0, *, intercardinals: bool = False) -> np.ndarray:
    """Headings 0, step, 2·step, … below 360 (plus 045/135/225/315 if asked).

    >>> table_headings(30).tolist()[:4]
    [0.0, 30.0, 60.0, 90.0]
    >>> table_headings(10, intercardinals=True).tolist()[4:7]
    [40.0, 45.0, 50.0]
    """
    if isinstance(step_deg, bool) or not isinstance(step_deg, int | float):
        raise InputError(
            QT_TRANSLATE_NOOP("InputField", "step"),
            QT_TRANSLATE_NOOP("InputError", "expected a number of degrees, got {value!r}"),
            value=step_deg,
        )
    if not math.isfinite(step_deg) or not 0.1 <= step_deg <= 90.0:
        raise InputError(
            QT_TRANSLATE_NOOP("InputField", "step"),
            QT_TRANSLATE_NOOP(
                "InputError", "must be between {low:g}° and {high:g}°, got {value:g}"
            ),
            low=0.1,
            high=90.0,
            value=step_deg,
        )
    count = math.ceil(360.0 / step_deg - 1e-9)
    headings = np.round(np.arange(count) * float(step_deg), 9)
    if intercardinals:
        headings = np.union1d(headings, [45.0, 135.0, 225.0, 315.0])
    return headings


@dataclass(frozen=True)
class DeviationTable:
    """A deviation table entered by compass or by magnetic heading.

    ``heading_deg`` is the entering argument; ``result_deg`` the other heading
    (magnetic = compass + δ by compass; compass = magnetic − δ by magnetic);
    ``directive_force`` is h = H′/(λH).
    """

    by: Literal["compass", "magnetic"]
    heading_deg: np.ndarray
    deviation_deg: np.ndarray
    result_deg: np.ndarray
    directive_force: np.ndarray

    @property
    def compass_deg(self) -> np.ndarray:
        return self.heading_deg if self.by == "compass" else self.result_deg

    @property
    def magnetic_deg(self) -> np.ndarray:
        return self.result_deg if self.by == "compass" else self.heading_deg

    def __len__(self) -> int:
        return int(self.heading_deg.size)


@dataclass(frozen=True)
class CompassJacobian:
    """Model values at compass headings and their derivatives by 𝔄…𝔈.

    ``deviation_rad`` and ``force`` (h of eq. 4) have shape (n,);
    ``d_deviation`` and ``d_force`` have shape (n, 5).
    """

    deviation_rad: np.ndarray
    force: np.ndarray
    d_deviation: np.ndarray
    d_force: np.ndarray


class DeviationModel:
    """The exact model of one compass with coefficients 𝔄…𝔈.

    On magnetic east a pure 𝔅 gives δ = arctan 𝔅 (3° shown: 𝔅 = 0.05236):

    >>> model = DeviationModel(ExactCoefficients.from_degrees(B=3.0))
    >>> round(float(model.deviation_by_magnetic(90.0)[0]), 6)
    2.997263
    """

    __slots__ = ("_alpha", "_beta", "_gamma", "coefficients")

    def __init__(self, coefficients: ExactCoefficients) -> None:
        self.coefficients = coefficients
        c = coefficients
        self._alpha = complex(1.0, -c.A)
        self._beta = complex(c.D, -c.E)
        self._gamma = complex(c.B, -c.C)
        if self.stability_margin() <= 0.0:
            raise UnstableCompassError(
                QT_TRANSLATE_NOOP(
                    "InputError",
                    "coefficients so large that no compass could settle: the compass heading "
                    "would not increase steadily with the magnetic heading "
                    "(A={A:.3g}°, B={B:.3g}°, C={C:.3g}°, D={D:.3g}°, E={E:.3g}°)",
                ),
                **c.degrees(),
            )

    def stability_margin(self) -> float:
        """How far the compass is from instability: 1 − |v| (0 < margin ≤ 1 if stable).

        v solves −γ = αv + βv̄, i.e. it is the origin in the coordinates where the
        ellipse W is the unit circle; the compass is stable iff |v| < 1 and
        |α| > |β|.
        """
        a, b, g = self._alpha, self._beta, self._gamma
        try:
            det = abs(a) ** 2 - abs(b) ** 2
            if det <= 0.0:
                return -1.0
            v = (-g * a.conjugate() + b * g.conjugate()) / det
            margin = 1.0 - abs(v)
        except (OverflowError, ZeroDivisionError):
            return -1.0  # coefficients beyond any float arithmetic: no compass settles
        return margin if math.isfinite(margin) else -1.0

    # --- by magnetic heading: closed form ---------------------------------

    def _rhs(self, magnetic_rad: np.ndarray) -> np.ndarray:
        c = self.coefficients
        u = np.exp(1j * magnetic_rad)
        return complex(1.0, c.A) + complex(c.B, c.C) * u + complex(c.D, c.E) * u * u

    def deviation_by_magnetic(
        self, magnetic_deg: np.ndarray | float
    ) -> tuple[np.ndarray, np.ndarray]:
        """Deviation (degrees) and directive force h at magnetic headings."""
        rhs = self._rhs(np.radians(np.asarray(magnetic_deg, dtype=float)))
        return np.angle(rhs) * DEG_PER_RAD, np.abs(rhs)

    # --- by compass heading: eq. (1) --------------------------------------

    def _solve_compass(self, compass_rad: np.ndarray) -> np.ndarray:
        """δ (radians) at compass headings: closed form, then Newton on eq. (1).

        With a = αe^{−iζ'}, b = βe^{−iζ'}, g = γe^{−iζ'}, the ray condition
        Im(a u + b ū + g) = 0 reads p cos ζ + q sin ζ = −Im g, whose two roots
        are the ray's two crossings of the ellipse; the one with
        Re(a u + b ū + g) > 0 is the compass's heading. Written out in reals
        because this is the hot path of every fit.
        """
        c = self.coefficients
        s, k = np.sin(compass_rad), np.cos(compass_rad)
        a_re, a_im = k - c.A * s, -(s + c.A * k)
        b_re, b_im = c.D * k - c.E * s, -(c.D * s + c.E * k)
        g_re, g_im = c.B * k - c.C * s, -(c.B * s + c.C * k)
        p = a_im + b_im
        q = a_re - b_re
        phase = np.arctan2(q, p)
        cosine = -g_im / np.hypot(p, q)
        spread = np.arccos(np.minimum(np.maximum(cosine, -1.0), 1.0))
        first, second = phase + spread, phase - spread
        x_re, x_im = a_re + b_re, b_im - a_im

        def real_part(zeta: np.ndarray) -> np.ndarray:
            return x_re * np.cos(zeta) + x_im * np.sin(zeta) + g_re

        zeta = np.where(real_part(first) >= real_part(second), first, second)
        delta = np.mod(zeta - compass_rad + np.pi, 2.0 * np.pi) - np.pi
        for _ in range(2):
            two = 2.0 * compass_rad + delta
            s2, c2 = np.sin(two), np.cos(two)
            sd, cd = np.sin(delta), np.cos(delta)
            residual = -sd + c.A * cd + c.B * s + c.C * k + c.D * s2 + c.E * c2
            slope = cd + c.A * sd - c.D * c2 + c.E * s2
            delta = delta + residual / slope
        return delta

    def deviation_by_compass(
        self, compass_deg: np.ndarray | float
    ) -> tuple[np.ndarray, np.ndarray]:
        """Deviation (degrees) and directive force h at compass headings (eqs. 1, 4)."""
        compass_rad = np.radians(np.asarray(compass_deg, dtype=float))
        delta = self._solve_compass(np.atleast_1d(compass_rad)).reshape(compass_rad.shape)
        return delta * DEG_PER_RAD, force_bracket(self.coefficients, compass_rad, delta)

    def jacobian_by_compass(self, compass_deg: np.ndarray) -> CompassJacobian:
        """δ and h at compass headings with their derivatives by 𝔄…𝔈.

        Implicit differentiation of eq. (1), F(δ; 𝔄…𝔈) = 0:
        ∂δ/∂c = (∂F/∂c) / G with G = cos δ + 𝔄 sin δ − 𝔇 cos(2ζ'+δ) + 𝔈 sin(2ζ'+δ),
        ∂F/∂c = (cos δ, sin ζ', cos ζ', sin(2ζ'+δ), cos(2ζ'+δ)); then eq. (4)
        differentiated through δ.
        """
        c = self.coefficients
        z = np.radians(np.atleast_1d(np.asarray(compass_deg, dtype=float)))
        delta = self._solve_compass(z)
        two = 2.0 * z + delta
        sd, cd, s2, c2 = np.sin(delta), np.cos(delta), np.sin(two), np.cos(two)
        sz, cz = np.sin(z), np.cos(z)
        slope = cd + c.A * sd - c.D * c2 + c.E * s2
        d_delta = np.column_stack([cd, sz, cz, s2, c2]) / slope[:, None]
        force = cd + c.A * sd + c.B * cz - c.C * sz + c.D * c2 - c.E * s2
        force_by_delta = -sd + c.A * cd - c.D * s2 - c.E * c2
        d_force = np.column_stack([sd, cz, -sz, c2, -s2]) + force_by_delta[:, None] * d_delta
        return CompassJacobian(delta, force, d_delta, d_force)

    # --- tables -------------------------------------------------------------

    def magnetic_from_compass(self, compass_deg: np.ndarray | float) -> np.ndarray:
        """Magnetic heading = compass heading + δ, in [0, 360)."""
        deviation, _ = self.deviation_by_compass(compass_deg)
        return wrap360_array(np.asarray(compass_deg, dtype=float) + deviation)

    def compass_from_magnetic(self, magnetic_deg: np.ndarray | float) -> np.ndarray:
        """Compass heading = magnetic heading − δ, in [0, 360)."""
        deviation, _ = self.deviation_by_magnetic(magnetic_deg)
        return wrap360_array(np.asarray(magnetic_deg, dtype=float) - deviation)

    def table_by_compass(self, compass_deg: np.ndarray) -> DeviationTable:
        """The table entered by compass heading (the card's residual deviations)."""
        headings = np.asarray(compass_deg, dtype=float)
        deviation, force = self.deviation_by_compass(headings)
        return DeviationTable(
            "compass", headings, deviation, wrap360_array(headings + deviation), force
        )

    def table_by_magnetic(self, magnetic_deg: np.ndarray) -> DeviationTable:
        """The table entered by magnetic heading (for the course to steer)."""
        headings = np.asarray(magnetic_deg, dtype=float)
        deviation, force = self.deviation_by_magnetic(headings)
        return DeviationTable(
            "magnetic", headings, deviation, wrap360_array(headings - deviation), force
        )

    # --- summaries ------------------------------------------------------------

    def harmonics(self) -> ApproximateCoefficients:
        """The approximate coefficients of the deviation curve δ(ζ'), in degrees.

        Least-squares harmonics of degree ≤ 2 by compass heading; on a uniform
        grid they are its Fourier coefficients, exact to rounding here.
        """
        z = np.arange(_HARMONIC_GRID) * (2.0 * np.pi / _HARMONIC_GRID)
        delta = self._solve_compass(z) * DEG_PER_RAD
        n = float(_HARMONIC_GRID)
        return ApproximateCoefficients(
            float(delta.mean()),
            float(2.0 * (delta @ np.sin(z)) / n),
            float(2.0 * (delta @ np.cos(z)) / n),
            float(2.0 * (delta @ np.sin(2 * z)) / n),
            float(2.0 * (delta @ np.cos(2 * z)) / n),
        )

    def max_deviation(self) -> tuple[float, float]:
        """The largest |δ| (degrees, signed) and the compass heading where it occurs.

        Searched by magnetic heading, where δ is closed form: every deviation
        the compass shows occurs on some magnetic heading, so the largest is
        the same; refined by a parabola through the grid's best three points.
        """
        step = 2.0 * np.pi / _FORCE_GRID
        zeta = np.arange(_FORCE_GRID) * step
        deviation = np.angle(self._rhs(zeta))
        i = int(np.argmax(np.abs(deviation)))
        left, middle, right = np.abs(deviation[[i - 1, i, (i + 1) % _FORCE_GRID]])
        curvature = left - 2.0 * middle + right
        shift = 0.5 * (left - right) / curvature if curvature < 0.0 else 0.0
        best = zeta[i] + shift * step
        value = float(np.angle(self._rhs(np.array([best])))[0])
        return value * DEG_PER_RAD, wrap360((best - value) * DEG_PER_RAD)

    def min_directive_force(self) -> float:
        """The smallest h = H′/(λH) over all headings (a sluggish compass if small)."""
        zeta = np.arange(_FORCE_GRID) * (2.0 * np.pi / _FORCE_GRID)
        return float(np.abs(self._rhs(zeta)).min())

    @classmethod
    def from_harmonics(cls, approximate: ApproximateCoefficients) -> DeviationModel:
        """The exact model whose curve has the given approximate coefficients.

        Solves harmonics(𝔄…𝔈) = A…E by a chord-Newton iteration; the Jacobian is
        near the identity (×180/π), so a few steps reach rounding level.
        """
        target = approximate.as_array() / DEG_PER_RAD
        x = target.copy()

        def harmonics_rad(values: np.ndarray) -> np.ndarray:
            return cls(ExactCoefficients.from_array(values)).harmonics().as_array() / DEG_PER_RAD

        try:
            step = 1e-6
            jac = np.empty((5, 5))
            for j in range(5):
                e = np.zeros(5)
                e[j] = step
                jac[:, j] = (harmonics_rad(x + e) - harmonics_rad(x - e)) / (2 * step)
            for _ in range(60):
                miss = target - harmonics_rad(x)
                if np.max(np.abs(miss)) < 1e-14:
                    break
                x = x + np.linalg.solve(jac, miss)
            else:
                raise UnstableCompassError(
                    QT_TRANSLATE_NOOP(
                        "InputError", "no settled compass has these approximate coefficients"
                    )
                )
        except (UnstableCompassError, np.linalg.LinAlgError):
            raise UnstableCompassError(
                QT_TRANSLATE_NOOP(
                    "InputError",
                    "no compass that could settle has these approximate coefficients "
                    "(A={A:g}°, B={B:g}°, C={C:g}°, D={D:g}°, E={E:g}°)",
                ),
                **approximate.as_dict(),
            ) from None
        return cls(ExactCoefficients.from_array(x))


def force_bracket(
    c: ExactCoefficients, compass_rad: np.ndarray, delta_rad: np.ndarray
) -> np.ndarray:
    """h of eq. (4): cos δ + 𝔄 sin δ + 𝔅 cos ζ' − ℭ sin ζ' + 𝔇 cos(2ζ'+δ) − 𝔈 sin(2ζ'+δ).

    H_k = λH·h: what a deflector reads aboard on compass heading ζ' with deviation δ.
    """
    two = 2.0 * compass_rad + delta_rad
    return (
        np.cos(delta_rad)
        + c.A * np.sin(delta_rad)
        + c.B * np.cos(compass_rad)
        - c.C * np.sin(compass_rad)
        + c.D * np.cos(two)
        - c.E * np.sin(two)
    )


def largest_difference(
    first: ExactCoefficients, second: ExactCoefficients, step_deg: float = 1.0
) -> tuple[float, float]:
    """The largest difference of two deviation curves by compass heading: (first − second in degrees, where).

    >>> a, b = ExactCoefficients.from_degrees(B=1.0), ExactCoefficients()
    >>> [round(v, 3) for v in largest_difference(a, b)]
    [1.0, 90.0]
    """
    headings = table_headings(step_deg)
    one, _ = DeviationModel(first).deviation_by_compass(headings)
    other, _ = DeviationModel(second).deviation_by_compass(headings)
    worst = int(np.argmax(np.abs(one - other)))
    return float(one[worst] - other[worst]), float(headings[worst])
