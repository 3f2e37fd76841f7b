"""The simulator itself: the physics it is trusted for."""

from __future__ import annotations

import numpy as np
import pytest

from compass_gui.core import Ship, UnstableCompassError


def test_a_ship_without_iron_has_no_deviation() -> None:
    r = Ship().readings_by_compass(np.arange(0.0, 360.0, 30.0))
    assert np.allclose(r.deviation_deg, 0.0)
    assert np.allclose(r.force, Ship().H)


def test_permanent_force_forward_gives_easterly_deviation_on_east() -> None:
    """P (towards the bow) pulls the north end of the needle towards the bow: on east, δ > 0."""
    r = Ship(P=2.0, H=20.0).readings_by_magnetic(np.array([90.0]))
    assert r.deviation_deg[0] == pytest.approx(np.degrees(np.arctan(0.1)))


def test_by_compass_and_by_magnetic_agree() -> None:
    ship = Ship.random(np.random.default_rng(3), compensated=False)
    r = ship.readings_by_compass(np.arange(0.0, 360.0, 10.0))
    back = ship.readings_by_magnetic(r.magnetic_deg)
    assert np.allclose(back.compass_deg, r.compass_deg, atol=1e-9)


def test_noise_is_added_when_asked() -> None:
    ship = Ship.random(np.random.default_rng(3))
    clean = ship.readings_by_compass(np.zeros(2000))
    noisy = ship.readings_by_compass(
        np.zeros(2000), deviation_noise_deg=0.5, force_noise_rel=0.01, rng=np.random.default_rng(1)
    )
    assert np.std(noisy.deviation_deg - clean.deviation_deg) == pytest.approx(0.5, rel=0.1)
    assert np.std(noisy.force / clean.force - 1) == pytest.approx(0.01, rel=0.1)


def test_spheres_change_d_and_lambda() -> None:
    ship = Ship(a=-0.05, e=-0.2)
    moved = ship.with_correctors(da=0.05, de=-0.05)
    assert moved.coefficients().D != ship.coefficients().D
    assert moved.lam == pytest.approx(ship.lam)


def test_unstable_ship() -> None:
    with pytest.raises(UnstableCompassError):
        Ship(P=30.0, H=20.0).readings_by_compass(np.array([0.0]))
