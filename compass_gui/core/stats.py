"""The χ² distribution's upper tail, for testing whether readings fit a curve.

Q(k/2, x/2), the regularised upper incomplete gamma function, by its power
series below a + 1 and by Lentz's continued fraction above (Numerical
Recipes, §6.2); both converge to rounding within a few hundred terms.
"""

from __future__ import annotations

import math

__all__ = ["chi2_survival"]

_EPS = 1e-15
_TINY = 1e-300


def chi2_survival(x: float, dof: int) -> float:
    """P(χ² ≥ x) for ``dof`` degrees of freedom.

    >>> round(chi2_survival(6.635, 1), 4), round(chi2_survival(23.209, 10), 4)
    (0.01, 0.01)
    """
    if dof < 1:
        raise ValueError("χ² needs at least one degree of freedom")
    if not x > 0.0:
        return 1.0
    if math.isinf(x):
        return 0.0
    a, half = dof / 2.0, x / 2.0
    if half < a + 1.0:
        return 1.0 - _lower_series(a, half)
    return _upper_fraction(a, half)


def _prefix(a: float, x: float) -> float:
    return math.exp(-x + a * math.log(x) - math.lgamma(a))


def _lower_series(a: float, x: float) -> float:
    """P(a, x) by its series Σ xⁿ/(a(a+1)…(a+n))."""
    term = total = 1.0 / a
    n = a
    for _ in range(1000):
        n += 1.0
        term *= x / n
        total += term
        if abs(term) < abs(total) * _EPS:
            break
    return total * _prefix(a, x)


def _upper_fraction(a: float, x: float) -> float:
    """Q(a, x) by its continued fraction (modified Lentz)."""
    b = x + 1.0 - a
    c = 1.0 / _TINY
    d = 1.0 / b
    h = d
    for i in range(1, 1000):
        an = -i * (i - a)
        b += 2.0
        d = an * d + b
        d = _TINY if abs(d) < _TINY else d
        c = b + an / c
        c = _TINY if abs(c) < _TINY else c
        d = 1.0 / d
        step = d * c
        h *= step
        if abs(step - 1.0) < _EPS:
            break
    return h * _prefix(a, x)
