"""Hypothesis strategies: realistic ships and swings."""

from __future__ import annotations

import math

from hypothesis import strategies as st

from compass_gui.core import Ship


@st.composite
def ships(draw: st.DrawFn, *, max_bc_deg: float = 12.0) -> Ship:
    """A realistic ship: soft iron of real ships, B and C up to ``max_bc_deg``."""
    H = draw(st.floats(10.0, 40.0))
    Z = draw(st.floats(-55.0, 55.0))
    a = draw(st.floats(-0.18, 0.02))
    e = draw(st.floats(-0.25, 0.0))
    b = draw(st.floats(-0.015, 0.015))
    d = draw(st.floats(-0.015, 0.015))
    c = draw(st.floats(-0.05, 0.05))
    f = draw(st.floats(-0.03, 0.03))
    limit = math.radians(max_bc_deg)
    B = draw(st.floats(-limit, limit))
    C = draw(st.floats(-limit, limit))
    lam = 1.0 + (a + e) / 2.0
    scale = draw(st.floats(0.5, 5.0))
    return Ship(a, b, c, d, e, f, B * lam * H - c * Z, C * lam * H - f * Z, H, Z, scale)


@st.composite
def spread_headings(draw: st.DrawFn, *, min_count: int = 8, max_count: int = 24) -> list[float]:
    """Compass headings round the whole card, no gap above 90° (a real swing)."""
    count = draw(st.integers(min_count, max_count))
    base = draw(st.floats(0.0, 360.0 / count, exclude_max=True))
    jitter = 0.35 * 360.0 / count
    headings = [
        (base + k * 360.0 / count + draw(st.floats(-jitter, jitter))) % 360.0 for k in range(count)
    ]
    return headings
