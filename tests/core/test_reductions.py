"""Reductions: δ from a transit, a distant object, a gyrocompass, a GNSS heading."""

from __future__ import annotations

import math

import pytest

from compass_gui.core import (
    InputError,
    direct,
    from_distant_object,
    from_gnss,
    from_gyro,
    from_transit,
)


def test_transit() -> None:
    # true bearing 123.4, variation 5° E → magnetic bearing 118.4; compass 116.9 → δ +1.5
    r = from_transit(123.4, 5.0, 116.9)
    assert r.deviation_deg == pytest.approx(1.5)
    assert r.source == "transit"
    assert r.formula.endswith("= +1.5°")


def test_transit_across_north_and_westerly_variation() -> None:
    # true 002, variation 3° W → magnetic 005; compass 358 → δ = +7
    assert from_transit(2.0, -3.0, 358.0).deviation_deg == pytest.approx(7.0)
    assert from_distant_object(2.0, -3.0, 358.0).source == "object"


def test_gyro() -> None:
    # gyro 090, gyro error 1° W (reads high), variation 4° E → magnetic 085; compass 087 → δ −2
    r = from_gyro(90.0, -1.0, 4.0, 87.0)
    assert r.deviation_deg == pytest.approx(-2.0)
    assert r.inputs["gyro_error"] == -1.0


def test_gnss() -> None:
    assert from_gnss(359.0, -2.0, 0.5).deviation_deg == pytest.approx(0.5)


def test_direct_and_impossible() -> None:
    assert direct(-1.25).deviation_deg == -1.25
    with pytest.raises(InputError, match="no compass has"):
        from_transit(100.0, 0.0, 300.0)
    with pytest.raises(InputError, match="true_bearing"):
        from_transit(math.nan, 0.0, 10.0)
