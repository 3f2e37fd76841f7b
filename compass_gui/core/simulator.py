"""A ship by Poisson's equations: what its compass shows and its deflector reads.

The simulator is the tests' oracle, so it does not use the deviation model:
it computes the field vector at the compass and the direction the needle
takes, nothing more.

Ship's frame: x forward, y to starboard, z down. On magnetic heading ζ the
earth's field there is X = H cos ζ, Y = −H sin ζ, Z; Poisson's equations give
the field at the compass::

    X′ = X + aX + bY + cZ + P
    Y′ = Y + dX + eY + fZ + Q

The needle lies along (X′, Y′), so the compass heading is ζ' = atan2(−Y′, X′)
and the horizontal force at the compass is H′ = |(X′, Y′)|; a deflector reads
k·H′ aboard and k·H ashore (k its scale).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from compass_gui.core.angles import wrap360_array
from compass_gui.core.coefficients import ExactCoefficients, exact_from_poisson
from compass_gui.core.errors import UnstableCompassError
from compass_gui.core.i18n import QT_TRANSLATE_NOOP

__all__ = ["Ship", "ShipReadings"]

_LIFT_GRID = 4096


@dataclass(frozen=True)
class ShipReadings:
    """What is observed aboard on a set of headings (arrays of equal shape).

    ``deviation_deg`` is the observed deviation (with noise, if any);
    ``force`` the deflector's reading aboard, ``shore_force`` its reading
    ashore, both in the deflector's scale units.
    """

    magnetic_deg: np.ndarray
    compass_deg: np.ndarray
    deviation_deg: np.ndarray
    force: np.ndarray
    shore_force: float


@dataclass(frozen=True)
class Ship:
    """Soft iron a…f, permanent forces P, Q and the earth's field H, Z.

    Any consistent unit for the forces (μT here, as in the earth-field models).
    ``deflector_scale`` is what the deflector reads per unit of force.
    """

    a: float = 0.0
    b: float = 0.0
    c: float = 0.0
    d: float = 0.0
    e: float = 0.0
    f: float = 0.0
    P: float = 0.0
    Q: float = 0.0
    H: float = 20.0
    Z: float = 40.0
    deflector_scale: float = 1.0

    # --- what the ship is ---------------------------------------------------

    @property
    def lam(self) -> float:
        """λ = 1 + (a + e)/2, the shielding coefficient."""
        return 1.0 + (self.a + self.e) / 2.0

    def coefficients(self) -> ExactCoefficients:
        """The exact coefficients 𝔄…𝔈 of this ship at this place."""
        return exact_from_poisson(
            self.a, self.b, self.c, self.d, self.e, self.f, self.P, self.Q, self.H, self.Z
        )[0]

    def with_correctors(
        self, *, dP: float = 0.0, dQ: float = 0.0, da: float = 0.0, de: float = 0.0
    ) -> Ship:
        """The same ship after moving correctors.

        Fore-and-aft magnets change P, athwartship magnets change Q, the
        spheres add soft iron that changes a and e (and so D and λ).
        """
        return replace(self, P=self.P + dP, Q=self.Q + dQ, a=self.a + da, e=self.e + de)

    def with_spheres(self, strength: float) -> Ship:
        """The same ship with soft-iron spheres athwartships added (strength > 0 moves them closer).

        A sphere on the athwartship line adds its induced field along y at the
        compass and opposes the field along x: e grows and a falls by the same
        amount, so D = (a − e)/2λ falls and λ stays.
        """
        return self.with_correctors(da=-strength, de=strength)

    def turn_corrector_until(
        self, corrector: str, magnetic_deg: float, deviation_deg: float
    ) -> Ship:
        """The adjuster's hand: move one corrector until the deviation on a magnetic heading is as wanted.

        ``corrector`` is ``"B"`` (fore-and-aft magnets: P), ``"C"`` (athwartship
        magnets: Q) or ``"D"`` (the spheres). Solved by bisection on the physics.
        """
        scale = self.lam * self.H
        moves = {
            "B": lambda amount: self.with_correctors(dP=amount * scale),
            "C": lambda amount: self.with_correctors(dQ=amount * scale),
            "D": lambda amount: self.with_spheres(amount),
        }
        if corrector not in moves:
            raise ValueError(f"no corrector {corrector!r}")
        move = moves[corrector]

        def miss(amount: float) -> float:
            return (
                float(move(amount).readings_by_magnetic(np.array([magnetic_deg])).deviation_deg[0])
                - deviation_deg
            )

        low, high = -0.5, 0.5
        f_low, f_high = miss(low), miss(high)
        if f_low * f_high > 0:
            raise ValueError("this corrector cannot bring the deviation there")
        for _ in range(80):
            middle = 0.5 * (low + high)
            f_middle = miss(middle)
            if (f_middle < 0) == (f_low < 0):
                low, f_low = middle, f_middle
            else:
                high = middle
        return move(0.5 * (low + high))

    # --- Poisson's equations ------------------------------------------------

    def field_at_compass(self, magnetic_deg: np.ndarray | float) -> tuple[np.ndarray, np.ndarray]:
        """(X′, Y′), the horizontal field at the compass, on magnetic headings."""
        zeta = np.radians(np.asarray(magnetic_deg, dtype=float))
        x = self.H * np.cos(zeta)
        y = -self.H * np.sin(zeta)
        x_c = x + self.a * x + self.b * y + self.c * self.Z + self.P
        y_c = y + self.d * x + self.e * y + self.f * self.Z + self.Q
        return x_c, y_c

    def _compass_rad(self, magnetic_rad: np.ndarray) -> np.ndarray:
        x_c, y_c = self.field_at_compass(np.degrees(magnetic_rad))
        return np.arctan2(-y_c, x_c)

    def readings_by_magnetic(
        self,
        magnetic_deg: np.ndarray | float,
        *,
        deviation_noise_deg: float = 0.0,
        force_noise_rel: float = 0.0,
        rng: np.random.Generator | None = None,
    ) -> ShipReadings:
        """What is observed with the ship on the given magnetic headings."""
        magnetic = wrap360_array(np.asarray(magnetic_deg, dtype=float))
        x_c, y_c = self.field_at_compass(magnetic)
        compass = wrap360_array(np.degrees(np.arctan2(-y_c, x_c)))
        force = self.deflector_scale * np.hypot(x_c, y_c)
        return self._observed(magnetic, compass, force, deviation_noise_deg, force_noise_rel, rng)

    def readings_by_compass(
        self,
        compass_deg: np.ndarray | float,
        *,
        deviation_noise_deg: float = 0.0,
        force_noise_rel: float = 0.0,
        rng: np.random.Generator | None = None,
    ) -> ShipReadings:
        """What is observed with the ship steadied on the given compass headings.

        The magnetic heading is found by bisection on the needle's direction,
        which the stable compass makes a monotonic function of the heading.
        """
        compass = wrap360_array(np.asarray(compass_deg, dtype=float))
        magnetic = np.degrees(self._magnetic_for_compass(np.radians(compass)))
        magnetic = wrap360_array(magnetic)
        x_c, y_c = self.field_at_compass(magnetic)
        force = self.deflector_scale * np.hypot(x_c, y_c)
        return self._observed(magnetic, compass, force, deviation_noise_deg, force_noise_rel, rng)

    def shore_force(self) -> float:
        """The deflector's reading ashore, far from iron: k·H."""
        return self.deflector_scale * self.H

    def _observed(
        self,
        magnetic: np.ndarray,
        compass: np.ndarray,
        force: np.ndarray,
        deviation_noise_deg: float,
        force_noise_rel: float,
        rng: np.random.Generator | None,
    ) -> ShipReadings:
        deviation = np.degrees(np.angle(np.exp(1j * np.radians(magnetic - compass))))
        if deviation_noise_deg or force_noise_rel:
            rng = rng if rng is not None else np.random.default_rng()
            deviation = deviation + rng.normal(0.0, deviation_noise_deg, np.shape(deviation))
            force = force * (1.0 + rng.normal(0.0, force_noise_rel, np.shape(force)))
        return ShipReadings(magnetic, compass, deviation, force, self.shore_force())

    def _lifted_compass(self) -> tuple[np.ndarray, np.ndarray]:
        """Magnetic grid and the compass heading along it, unwrapped (radians)."""
        grid = np.arange(_LIFT_GRID + 1) * (2.0 * np.pi / _LIFT_GRID)
        lifted = np.unwrap(self._compass_rad(grid))
        turn = lifted[-1] - lifted[0]
        if not np.all(np.diff(lifted) > 0.0) or not math.isclose(turn, 2 * np.pi, abs_tol=1e-6):
            raise UnstableCompassError(
                QT_TRANSLATE_NOOP(
                    "InputError",
                    "this ship's compass cannot settle on every heading (its heading does not "
                    "increase steadily with the ship's)",
                )
            )
        return grid, lifted

    def _magnetic_for_compass(self, compass_rad: np.ndarray) -> np.ndarray:
        grid, lifted = self._lifted_compass()
        flat = np.atleast_1d(compass_rad).ravel()
        # Lift each target into [lifted[0], lifted[0] + 2π) and bracket it on the grid.
        target = lifted[0] + np.mod(flat - lifted[0], 2.0 * np.pi)
        index = np.clip(np.searchsorted(lifted, target) - 1, 0, _LIFT_GRID - 1)
        low, high = grid[index], grid[index + 1]
        for _ in range(64):
            middle = 0.5 * (low + high)
            miss = np.angle(np.exp(1j * (self._compass_rad(middle) - target)))
            below = miss < 0.0
            low = np.where(below, middle, low)
            high = np.where(below, high, middle)
        return (0.5 * (low + high)).reshape(np.shape(compass_rad))

    # --- ships for tests and practice -----------------------------------------

    @classmethod
    def example(cls, name: str) -> Ship:
        """A named example ship.

        ``"compensated"``: residual deviations within 2°, λ 0.88 (as after a good
        compensation). ``"new building"``: B 8°, C −6°, D 3° before any correction.
        """
        if name == "compensated":
            return cls(
                a=-0.09,
                b=0.004,
                c=0.011,
                d=0.007,
                e=-0.15,
                f=-0.008,
                P=0.35,
                Q=-0.25,
                H=19.0,
                Z=45.0,
                deflector_scale=2.2,
            )
        if name == "new building":
            a, e, c, f, H, Z = -0.12, -0.2, 0.02, -0.012, 18.0, 45.0
            lam_h = (1.0 + (a + e) / 2.0) * H
            return cls(
                a=a,
                b=0.005,
                c=c,
                d=0.008,
                e=e,
                f=f,
                P=math.radians(8.0) * lam_h - c * Z,
                Q=math.radians(-6.0) * lam_h - f * Z,
                H=H,
                Z=Z,
                deflector_scale=2.0,
            )
        raise ValueError(f"no example ship {name!r}; try 'compensated' or 'new building'")

    @classmethod
    def random(cls, rng: np.random.Generator, *, compensated: bool = True) -> Ship:
        """A realistic ship: λ 0.8–0.98, |A|, |E| ≲ 1°, D up to a few degrees.

        Compensated ships have B and C up to about ±3°; uncompensated ones up
        to about ±12° (the seed's figures for new ships).
        """
        H = rng.uniform(12.0, 40.0)
        Z = rng.uniform(-50.0, 55.0)
        a = rng.uniform(-0.18, 0.0)
        e = rng.uniform(-0.25, -0.02)
        b = rng.uniform(-0.015, 0.015)
        d = rng.uniform(-0.015, 0.015)
        c = rng.uniform(-0.05, 0.05)
        f = rng.uniform(-0.03, 0.03)
        lam = 1.0 + (a + e) / 2.0
        limit = math.radians(3.0 if compensated else 12.0)
        B = rng.uniform(-limit, limit)
        C = rng.uniform(-limit, limit)
        P = B * lam * H - c * Z
        Q = C * lam * H - f * Z
        scale = rng.uniform(20.0, 80.0) / H  # deflector divisions per μT
        return cls(a, b, c, d, e, f, P, Q, H, Z, scale)
