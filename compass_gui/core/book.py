"""The compass error book: B and C from the watch's checks, without swinging the ship.

Ships check the compass error every watch. Each check is a compass heading KK
and the deviation δ observed on it (a :class:`~compass_gui.core.records.CompassCheck`),
sometimes with a deflector reading H_k and the deflector's shore reading H.
With the card's A, D, E (and λ for a deflector reading), checks on two or more
headings fix B and C: this is the seed's single-heading update (core.single)
generalised to any number of checks by weighted least squares.

The equations (exact, not the small-angle ones)
------------------------------------------------
The model's eq. (1), by compass heading KK, is linear in 𝔄…𝔈 at fixed δ and KK::

    sin δ = A cos δ + B sin KK + C cos KK + D sin(2KK+δ) + E cos(2KK+δ)         (1)

With A, D, E from the card, the known terms move to the left and one
deviation check gives one linear equation in B and C, the seed's eq. (3)::

    Δ₁ ≡ sin δ − A cos δ − D sin(2KK+δ) − E cos(2KK+δ) = B sin KK + C cos KK     (3)

A deflector reading gives the real part, eq. (4), with h = H_k/(λH); the same
rearrangement is the second equation of the seed's eq. (6)::

    Δ₂ ≡ H_k/(λH) − cos δ − A sin δ − D cos(2KK+δ) + E sin(2KK+δ)
       = B cos KK − C sin KK                                                    (6)

One check with both is two equations in two unknowns whose matrix
[[sin KK, cos KK], [cos KK, −sin KK]] is its own inverse: B = Δ₁ sin KK +
Δ₂ cos KK, C = Δ₁ cos KK − Δ₂ sin KK, the seed's eq. (8). Many checks are
solved together by generalised least squares.

The weights (BookSigma, 1 σ)
----------------------------
To first order in the readings' errors ε_δ (radians), ε_F = dH_k/H_k,
ε_S = dH/H and ε_λ = dλ/λ (q = H_k/(λH))::

    e₁ = p₁ ε_δ,        p₁ = ∂Δ₁/∂δ = cos δ + A sin δ − D cos(2KK+δ) + E sin(2KK+δ)
    e₂ = p₂ ε_δ + q (ε_F − ε_S − ε_λ),
                        p₂ = ∂Δ₂/∂δ = sin δ − A cos δ + D sin(2KK+δ) + E cos(2KK+δ)

(the sensitivities of core.accuracy.update_errors). So a check's two
equations are correlated through its δ, and all deflector equations share
ε_λ (one λ on the card) and ε_S (one shore reading: checks giving the same
shore reading share its error). The shared errors are carried as extra
unknowns u_λ, u_S with prior equations 0 = u ± σ (the same estimate as GLS
with the full covariance, without building it), so that what remains is
independent per check and is whitened by the check's 2 × 2 Cholesky factor
L = [[p₁σ_δ, 0], [p₂σ_δ, qσ_F]]. The deflector's σ_F is that of the reading
the check records (several readings on one heading are averaged but not
credited with √n: they share the ship's steadying and the deflector).

Standard errors
---------------
From the a-priori covariance (AᵀA)⁻¹ of the whitened equations: the book
holds a few checks (often two to six), so the a-posteriori factor χ²/ν has
only one to four degrees of freedom and would swing by a factor of several
from day to day, while BookSigma states what the instruments do. The factor
is used only when the checks refute the a-priori errors (χ² beyond its 99 %
point, as core.swing does): they then scatter more than the instruments can
explain (a wrong sign, A, D or E changed too) and the scatter is the better
measure. ``a_posteriori`` says which was used.

Geometry
--------
B and C are well fixed when no direction of (B, C) is determined much worse
than the average: with μ₁ ≥ μ₂ the eigenvalues of their information matrix,
``geometry = √((μ₁ + μ₂)/(2μ₂))`` is 1 for checks spread evenly round the
card and 1/√(1 − |cos Δ|) for two deviation checks Δ apart; above 2 (two
checks closer than about 41°, as core.swing's geometry limit) the estimate
is flagged. The heading to check next is found by adding a deviation check
on each compass heading 0…359° and keeping the one that minimises the
larger of std_B and std_C (the trace breaks ties).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from compass_gui.core.accuracy import InstrumentErrors
from compass_gui.core.angles import format_heading
from compass_gui.core.coefficients import DEG_PER_RAD, ExactCoefficients
from compass_gui.core.errors import GeometryError, InputError, UnstableCompassError
from compass_gui.core.i18n import QT_TRANSLATE_NOOP, format_text, translate
from compass_gui.core.model import DeviationModel
from compass_gui.core.position import format_utc
from compass_gui.core.records import CompassCheck
from compass_gui.core.stats import chi2_survival

__all__ = [
    "GEOMETRY_LIMIT",
    "BookEstimate",
    "BookSigma",
    "BookVerdict",
    "book_verdict",
    "estimate_from_checks",
]

GEOMETRY_LIMIT = 2.0  # as core.swing: a direction determined twice worse than evenly spread checks
_SIGNIFICANCE_SIGMAS = 2.0  # "significantly beyond": the change less 2σ of it still exceeds it
_CHI2_SIGNIFICANCE = 0.01  # the a-priori errors are refuted beyond χ²'s 99 % point (core.swing)
_SUSPECT_LIMIT = 3.0  # a check whose standardised residual exceeds 3 is named
_SINGULAR = 1e-12  # det J / (trace J)² below this: B and C are not separated at all
_TABLE_GRID = np.arange(0.0, 360.0, 1.0)  # the deviation table, every degree by compass heading
_CANDIDATES = np.arange(0.0, 360.0, 1.0)  # the headings the next check is sought among
_OPPOSITE_TIE = 1.01  # name the opposite heading too when it is this nearly as good


@dataclass(frozen=True)
class BookSigma(InstrumentErrors):
    """The instruments' errors (1 σ): core.accuracy.InstrumentErrors, with its defaults.

    ``deviation_deg`` is m_δ in degrees; the others are relative: m_Hk/H_k
    (``force_rel``), m_H/H (``shore_rel``) and m_λ/λ (``lambda_rel``). The
    deviation's and the aboard reading's errors must be positive here (each
    check's own error keeps the weights finite); the shore reading's and λ's may be 0.
    """

    def __post_init__(self) -> None:
        super().__post_init__()
        for name in ("deviation_deg", "force_rel"):
            if getattr(self, name) == 0.0:
                raise InputError(
                    "sigma." + name,
                    QT_TRANSLATE_NOOP(
                        "InputError", "must be positive: no reading is without error"
                    ),
                )


@dataclass(frozen=True)
class BookEstimate:
    """B and C from the book's checks, how sure they are, and what the card would change by.

    Angles in degrees; B and C exact (×180/π, as ExactCoefficients.degrees()).
    ``delta_B_deg`` = estimate − card (the move since the card; note that
    core.single's ΔB of eq. (9) is card − now, what the correctors must add).
    ``table_change_deg`` is the largest change of the deviation table, by
    compass heading every degree, if the card took these B and C, and
    ``table_change_std_deg`` its 1 σ (the gradient of δ by B, C at that heading
    through the covariance). ``significant``: table change − 2σ > tolerance.
    ``next_heading_deg`` is set when B and C are not well fixed (geometry above
    :data:`GEOMETRY_LIMIT`) or the change exceeds the tolerance but not
    significantly: a check there decides it best.
    """

    B_deg: float
    C_deg: float
    std_B_deg: float
    std_C_deg: float
    corr_BC: float
    delta_B_deg: float
    delta_C_deg: float
    table_change_deg: float
    tolerance_deg: float
    significant: bool
    within_tolerance: bool
    used: int
    headings_deg: tuple[float, ...]
    residuals_deg: tuple[float, ...]
    next_heading_deg: float | None
    advice: str
    # beyond the agreed names: how it was judged
    table_change_std_deg: float = 0.0
    well_fixed: bool = True
    geometry: float = 1.0
    forces_used: int = 0  # checks whose deflector reading was used
    dof: int = 0  # equations − 2
    chi2: float | None = None  # None without redundancy
    a_posteriori: bool = False  # the errors were scaled by χ²/ν (the checks refute BookSigma)
    standardised: tuple[float | None, ...] = ()  # each used check's deviation residual / its σ
    warnings: tuple[str, ...] = field(default=())

    def coefficients(self, card: ExactCoefficients) -> ExactCoefficients:
        """The card's A, D, E with these B and C."""
        return ExactCoefficients(
            card.A, self.B_deg / DEG_PER_RAD, self.C_deg / DEG_PER_RAD, card.D, card.E
        )


@dataclass(frozen=True)
class BookVerdict:
    """What the book says about the card: the estimate (None if B, C cannot be fixed yet) in words.

    ``checks`` are the checks judged, as given (excluded ones included: the
    estimate says how many were used). ``advice`` and ``next_heading_deg`` are
    the estimate's, or, without one, where to check to get one.
    """

    estimate: BookEstimate | None
    checks: tuple[CompassCheck, ...]
    message: str
    advice: str = ""
    next_heading_deg: float | None = None

    @property
    def card_is_off(self) -> bool:
        """B and C are well fixed and the card is off by significantly more than the tolerance."""
        return self.estimate is not None and self.estimate.well_fixed and self.estimate.significant


# --- the equations --------------------------------------------------------------


@dataclass(frozen=True)
class _System:
    """The whitened equations: A θ = b with θ = (B, C, nuisances…), unit errors."""

    design: np.ndarray  # rows × unknowns
    rhs: np.ndarray
    deviation_rows: np.ndarray  # the row of each used check's deviation equation
    equations: int  # the real equations (not the priors)
    forces: int
    warnings: tuple[str, ...]


def _check_arguments(lam: float | None, tolerance_deg: float) -> None:
    if lam is not None and (
        isinstance(lam, bool)
        or not isinstance(lam, int | float)
        or not (math.isfinite(lam) and 0.0 < lam < 2.0)
    ):
        raise InputError(
            QT_TRANSLATE_NOOP("InputField", "lambda"),
            QT_TRANSLATE_NOOP(
                "InputError", "λ = {value!r} is not a shielding coefficient (0 < λ < 2)"
            ),
            value=lam,
        )
    if (
        isinstance(tolerance_deg, bool)
        or not isinstance(tolerance_deg, int | float)
        or not (math.isfinite(tolerance_deg) and tolerance_deg > 0.0)
    ):
        raise InputError(
            QT_TRANSLATE_NOOP("InputField", "tolerance"),
            QT_TRANSLATE_NOOP("InputError", "must be a positive number of degrees, got {value!r}"),
            value=tolerance_deg,
        )


def _used(checks: Sequence[CompassCheck]) -> list[CompassCheck]:
    """The checks the estimate uses: all not excluded (automatic ones too)."""
    return [c for c in checks if not c.excluded]


def _system(
    card: ExactCoefficients, lam: float | None, used: Sequence[CompassCheck], sigma: BookSigma
) -> _System:
    """The whitened equations (3) and (6) of the used checks, with the shared errors' priors."""
    A, D, E = card.A, card.D, card.E
    sd = math.radians(sigma.deviation_deg)
    shore_groups: dict[float, int] = {}
    rows: list[tuple[list[float], float, dict[str, float]]] = []  # (B, C) part, rhs, nuisances
    deviation_rows: list[int] = []
    skipped = 0
    forces = 0
    for check in used:
        kk = math.radians(check.compass_deg)
        delta = math.radians(check.deviation_deg)
        sk, ck = math.sin(kk), math.cos(kk)
        s2, c2 = math.sin(2 * kk + delta), math.cos(2 * kk + delta)
        sdel, cdel = math.sin(delta), math.cos(delta)
        p1 = cdel + A * sdel - D * c2 + E * s2
        if p1 <= 0.0:
            # the slope of eq. (1) is positive for every compass that settles (core.model)
            raise UnstableCompassError(
                QT_TRANSLATE_NOOP(
                    "InputError",
                    "a deviation of {deviation:+.1f}° on {heading} is more than the card's A, D, E "
                    "allow any settled compass: check its sign",
                ),
                deviation=check.deviation_deg,
                heading=format_heading(check.compass_deg),
            )
        delta1 = sdel - A * cdel - D * s2 - E * c2
        # eq. (3), whitened by p₁σ_δ
        deviation_rows.append(len(rows))
        rows.append(([sk / (p1 * sd), ck / (p1 * sd)], delta1 / (p1 * sd), {}))
        force = check.force
        if force is None:
            continue
        if lam is None or check.shore_force is None:
            skipped += 1
            continue
        if force <= 0.0 or check.shore_force <= 0.0:
            raise InputError(
                QT_TRANSLATE_NOOP("InputField", "force"),
                QT_TRANSLATE_NOOP("InputError", "deflector readings are positive"),
            )
        forces += 1
        q = force / (lam * check.shore_force)
        p2 = sdel - A * cdel + D * s2 + E * c2
        delta2 = q - cdel - A * sdel - D * c2 + E * s2
        # eq. (6) less p₂/p₁ times eq. (3): its own error q·ε_F is then independent of δ's
        ratio = p2 / p1
        scale = q * sigma.force_rel
        group = shore_groups.setdefault(float(check.shore_force), len(shore_groups))
        nuisance: dict[str, float] = {}
        if sigma.lambda_rel > 0.0:
            nuisance["lambda"] = -q / scale
        if sigma.shore_rel > 0.0:
            nuisance[f"shore{group}"] = -q / scale
        rows.append(
            (
                [(ck - ratio * sk) / scale, (-sk - ratio * ck) / scale],
                (delta2 - ratio * delta1) / scale,
                nuisance,
            )
        )
    names: list[str] = []
    if forces and sigma.lambda_rel > 0.0:
        names.append("lambda")
    if forces and sigma.shore_rel > 0.0:
        names += [f"shore{g}" for g in range(len(shore_groups))]
    index = {name: 2 + i for i, name in enumerate(names)}
    equations = len(rows)
    design = np.zeros((equations + len(names), 2 + len(names)))
    rhs = np.zeros(equations + len(names))
    for i, (bc, value, nuisance) in enumerate(rows):
        design[i, :2] = bc
        rhs[i] = value
        for name, weight in nuisance.items():
            design[i, index[name]] = weight
    for j, name in enumerate(names):
        # the prior: 0 = u ± σ (λ's or the shore reading's relative error)
        design[equations + j, index[name]] = 1.0 / (
            sigma.lambda_rel if name == "lambda" else sigma.shore_rel
        )
    warnings = []
    if skipped:
        warnings.append(
            translate(
                "Book",
                "%n deflector reading(s) left out: the card has no λ; their deviations are used",
                None,
                skipped,
            )
            if lam is None
            else translate(
                "Book",
                "%n deflector reading(s) left out: it has no shore reading; their deviations are "
                "used",
                None,
                skipped,
            )
        )
    return _System(
        design, rhs, np.array(deviation_rows, dtype=int), equations, forces, tuple(warnings)
    )


def _information(system: _System) -> np.ndarray:
    """The information matrix of (B, C) alone: the Schur complement of the nuisances."""
    normal = system.design.T @ system.design
    if normal.shape[0] == 2:
        return normal
    nuisance = normal[2:, 2:]  # positive definite: every nuisance has its prior
    cross = normal[:2, 2:]
    return normal[:2, :2] - cross @ np.linalg.solve(nuisance, cross.T)


def _is_singular(info: np.ndarray) -> bool:
    trace = float(np.trace(info))
    return trace <= 0.0 or float(np.linalg.det(info)) <= _SINGULAR * trace * trace


def _geometry(info: np.ndarray) -> float:
    """√((μ₁ + μ₂)/(2μ₂)): 1 for evenly spread checks, large when B and C are not separated."""
    low, high = np.linalg.eigvalsh(info)
    return math.sqrt((low + high) / (2.0 * low)) if low > 0.0 else math.inf


@dataclass(frozen=True)
class _Next:
    heading_deg: float
    opposite_deg: float | None  # as good (a deviation check's row only changes sign there)
    std_deg: float  # the larger of std_B, std_C with that check added


def _best_next(
    info: np.ndarray, model: DeviationModel, sigma: BookSigma, scale: float = 1.0
) -> _Next | None:
    """The compass heading whose deviation check minimises the larger of std_B, std_C.

    The candidate adds x xᵀ to the information, x = (sin KK, cos KK)/(p₁σ_δ)
    (eq. 3 whitened, p₁ from the model's deviation there); the 2 × 2 inverse is
    written out. None when no single check can separate B and C (no checks yet).
    ``scale`` multiplies the variances (the a-posteriori factor, if used).
    """
    try:
        predicted, _ = model.deviation_by_compass(_CANDIDATES)
    except UnstableCompassError:
        return None
    c = model.coefficients
    kk = np.radians(_CANDIDATES)
    delta = np.radians(predicted)
    two = 2.0 * kk + delta
    p1 = np.cos(delta) + c.A * np.sin(delta) - c.D * np.cos(two) + c.E * np.sin(two)
    sd = math.radians(sigma.deviation_deg)
    xb, xc = np.sin(kk) / (p1 * sd), np.cos(kk) / (p1 * sd)
    j00 = info[0, 0] + xb * xb
    j11 = info[1, 1] + xc * xc
    j01 = info[0, 1] + xb * xc
    det = j00 * j11 - j01 * j01
    trace_j = j00 + j11
    good = det > _SINGULAR * trace_j * trace_j
    if not np.any(good):
        return None
    var_b = np.where(good, j11 / np.where(good, det, 1.0), np.inf) * scale
    var_c = np.where(good, j00 / np.where(good, det, 1.0), np.inf) * scale
    worst = np.sqrt(np.maximum(var_b, var_c))
    # the larger std first, the trace for ties (rounded so that float noise does not decide)
    order = np.lexsort((np.round(var_b + var_c, 12), np.round(worst, 9)))
    best = int(order[0])
    opposite = (best + 180) % 360
    return _Next(
        float(_CANDIDATES[best]),
        float(_CANDIDATES[opposite]) if worst[opposite] <= _OPPOSITE_TIE * worst[best] else None,
        float(worst[best] * DEG_PER_RAD),
    )


def _where(next_check: _Next) -> str:
    text = format_heading(next_check.heading_deg, 0)
    if next_check.opposite_deg is not None:
        return format_text(
            translate("Book", "{heading} (or {opposite})"),
            heading=text,
            opposite=format_heading(next_check.opposite_deg, 0),
        )
    return text


def _on_values(headings: Sequence[float]) -> dict[str, str]:
    """The headings as :func:`_on` says them: ``headings`` (four or fewer) or ``low`` and ``high``."""
    shown = [format_heading(h, 0) for h in headings]
    if len(shown) <= 4:
        return {"headings": ", ".join(shown)}
    return {"low": min(shown), "high": max(shown)}


def _on(headings: Sequence[float]) -> str:
    """``on 040°, 130°``, or ``between 010° and 350°`` for more than four headings."""
    values = _on_values(headings)
    if "headings" in values:
        return format_text(translate("Book", "on {headings}"), **values)
    return format_text(translate("Book", "between {low} and {high}"), **values)


def _too_few_advice(
    card: ExactCoefficients, lam: float | None, checks: Sequence[CompassCheck], sigma: BookSigma
) -> tuple[str, _Next | None]:
    """Advice when B and C cannot be fixed at all yet (no checks, one heading, opposite ones)."""
    used = _used(checks)
    model = DeviationModel(card)
    next_check = None
    if used:
        next_check = _best_next(_information(_system(card, lam, used, sigma)), model, sigma)
    if next_check is None:
        if lam is not None:
            return (
                translate(
                    "Book",
                    "check the compass error on two headings about 90° apart (or on one with a "
                    "deflector reading)",
                ),
                None,
            )
        return (
            translate("Book", "check the compass error on two headings about 90° apart"),
            None,
        )
    return (
        format_text(translate("Book", "check on {heading} next"), heading=_where(next_check)),
        next_check,
    )


def estimate_from_checks(
    card: ExactCoefficients,
    lam: float | None,
    checks: Sequence[CompassCheck],
    sigma: BookSigma = BookSigma(),  # noqa: B008 - frozen, so one shared default is safe
    tolerance_deg: float = 1.0,
) -> BookEstimate:
    """B and C by weighted least squares on eqs. (3) and (6) of the checks not excluded.

    Raises :class:`GeometryError` when the checks cannot separate B and C at
    all (fewer than two equations, all on one heading or on opposite ones), and
    :class:`UnstableCompassError` when they give B and C no settled compass has.
    A flagged estimate (``well_fixed`` False, ``next_heading_deg`` set) is
    returned when they separate them only poorly.
    """
    _check_arguments(lam, tolerance_deg)
    used = _used(checks)
    if not used:
        raise GeometryError(
            QT_TRANSLATE_NOOP(
                "InputError", "no checks to use: every check is excluded or there are none"
            )
        )
    system = _system(card, lam, used, sigma)
    info = _information(system)
    if system.equations < 2 or _is_singular(info):
        where = _on_values(sorted({c.compass_deg for c in used}))
        raise GeometryError(
            QT_TRANSLATE_NOOP(
                "InputError",
                "{count} check(s) on {headings} cannot separate B and C: a deviation check on "
                "another heading is needed",
            )
            if "headings" in where
            else QT_TRANSLATE_NOOP(
                "InputError",
                "{count} check(s) between {low} and {high} cannot separate B and C: a deviation "
                "check on another heading is needed",
            ),
            count=len(used),
            **where,
        )
    design, rhs = system.design, system.rhs
    normal = design.T @ design
    inverse = np.linalg.inv(normal)
    theta = inverse @ (design.T @ rhs)
    residual = rhs - design @ theta
    dof = system.equations - 2
    chi2 = float(residual @ residual) if dof > 0 else None
    warnings = list(system.warnings)
    scale = 1.0
    a_posteriori = False
    if chi2 is not None and chi2_survival(chi2, dof) < _CHI2_SIGNIFICANCE:
        scale = chi2 / dof
        a_posteriori = True
        warnings.append(
            format_text(
                translate(
                    "Book",
                    "the checks scatter {factor:.1f} times more than the instruments' errors allow "
                    "(χ² = {chi2:.1f} on {dof} degrees of freedom, beyond the 99 % limit): the "
                    "standard errors are scaled by it; look for a sign entered the wrong way "
                    "(E/W), a mistyped heading, or A, D, E changed since the card (a swing is "
                    "then due)",
                ),
                factor=math.sqrt(scale),
                chi2=chi2,
                dof=dof,
            )
        )
    cov = inverse[:2, :2] * scale
    B, C = float(theta[0]), float(theta[1])
    std_b, std_c = math.sqrt(cov[0, 0]), math.sqrt(cov[1, 1])
    corr = float(cov[0, 1] / (std_b * std_c))

    found = ExactCoefficients(card.A, B, C, card.D, card.E)
    try:
        now = DeviationModel(found)
        after, _ = now.deviation_by_compass(_TABLE_GRID)
    except UnstableCompassError:
        raise UnstableCompassError(
            QT_TRANSLATE_NOOP(
                "InputError",
                "these checks give B = {B:+.1f}°, C = {C:+.1f}°, more than any settled compass "
                "could have; check the deviations' signs (easterly positive), the headings and "
                "the deflector readings",
            ),
            B=B * DEG_PER_RAD,
            C=C * DEG_PER_RAD,
        ) from None
    before, _ = DeviationModel(card).deviation_by_compass(_TABLE_GRID)
    change = after - before
    worst = int(np.argmax(np.abs(change)))
    table_change = float(abs(change[worst]))
    gradient = now.jacobian_by_compass(_TABLE_GRID[worst : worst + 1]).d_deviation[0, 1:3]
    change_std = float(math.sqrt(max(gradient @ cov @ gradient, 0.0)) * DEG_PER_RAD)
    significant = table_change - _SIGNIFICANCE_SIGMAS * change_std > tolerance_deg
    within = table_change <= tolerance_deg

    # each used check against the estimate, in degrees (the exact model, by compass heading)
    headings = np.array([c.compass_deg for c in used])
    predicted, _ = now.deviation_by_compass(headings)
    residuals = tuple(
        float(c.deviation_deg - p) + 0.0 for c, p in zip(used, predicted.tolist(), strict=True)
    )
    # Standardised residuals of the deviation equations, e/(σ√(1 − h)) with h the leverage
    # and σ the larger of the a-priori one and the others' scatter (leave one out, as
    # core.swing): a wrong check does not hide in the scatter it causes itself, and a
    # lucky small scatter does not make a good check look wrong.
    rows = design[system.deviation_rows]
    leverage = np.einsum("ij,jk,ik->i", rows, inverse, rows)
    standardised: list[float | None] = []
    for i, r in enumerate(system.deviation_rows):
        spare = 1.0 - float(leverage[i])
        if spare <= 1e-9:
            standardised.append(None)  # the check fixes its own equation: nothing to compare
            continue
        units = 1.0
        if chi2 is not None and dof >= 2:
            units = max(1.0, (chi2 - float(residual[r]) ** 2 / spare) / (dof - 1))
        standardised.append(float(residual[r]) / math.sqrt(spare * units))

    geometry = _geometry(info)
    well_fixed = geometry <= GEOMETRY_LIMIT
    undecided = not within and not significant
    next_check = None
    if not well_fixed or undecided:
        next_check = _best_next(info, now, sigma, scale)
    advice = []
    if next_check is not None:
        if not well_fixed:
            advice.append(
                format_text(
                    translate(
                        "Book",
                        "Check on {heading} next: the checks {on} cannot separate B and C well "
                        "(geometry {geometry:.1f}, more than {limit:g}); it would fix B and C to "
                        "±{std:.1f}°.",
                    ),
                    heading=_where(next_check),
                    on=_on(sorted(set(headings.tolist()))),
                    geometry=geometry,
                    limit=GEOMETRY_LIMIT,
                    std=next_check.std_deg,
                )
            )
        else:
            advice.append(
                format_text(
                    translate(
                        "Book",
                        "Check on {heading} next: the card may be off by more than the tolerance, "
                        "not yet certainly; it would fix B and C to ±{std:.1f}°.",
                    ),
                    heading=_where(next_check),
                    std=next_check.std_deg,
                )
            )
    if dof >= 2:
        for check, score in zip(used, standardised, strict=True):
            if score is not None and abs(score) > _SUSPECT_LIMIT:
                advice.append(
                    format_text(
                        translate(
                            "Book",
                            "The check on {heading} at {time} lies {score:.1f}σ from the others: "
                            "check it, or exclude it.",
                        ),
                        heading=format_heading(check.compass_deg),
                        time=format_utc(check.observed),
                        score=abs(score),
                    )
                )
    return BookEstimate(
        B_deg=B * DEG_PER_RAD,
        C_deg=C * DEG_PER_RAD,
        std_B_deg=std_b * DEG_PER_RAD,
        std_C_deg=std_c * DEG_PER_RAD,
        corr_BC=corr,
        delta_B_deg=(B - card.B) * DEG_PER_RAD,
        delta_C_deg=(C - card.C) * DEG_PER_RAD,
        table_change_deg=table_change,
        tolerance_deg=float(tolerance_deg),
        significant=bool(significant),
        within_tolerance=bool(within),
        used=len(used),
        headings_deg=tuple(float(h) for h in headings),
        residuals_deg=residuals,
        next_heading_deg=None if next_check is None else next_check.heading_deg,
        advice=" ".join(advice),
        table_change_std_deg=change_std,
        well_fixed=well_fixed,
        geometry=geometry,
        forces_used=system.forces,
        dof=dof,
        chi2=chi2,
        a_posteriori=a_posteriori,
        standardised=tuple(standardised),
        warnings=tuple(warnings),
    )


def _moved(estimate: BookEstimate) -> str:
    """``B has moved +1.8° ± 0.3°`` (and C, if it moved too; both if neither alone is clear)."""
    b_moved = abs(estimate.delta_B_deg) > _SIGNIFICANCE_SIGMAS * estimate.std_B_deg
    c_moved = abs(estimate.delta_C_deg) > _SIGNIFICANCE_SIGMAS * estimate.std_C_deg
    b = {"delta": estimate.delta_B_deg, "std": estimate.std_B_deg}
    c = {"delta": estimate.delta_C_deg, "std": estimate.std_C_deg}
    if b_moved and not c_moved:
        return format_text(translate("Book", "B has moved {delta:+.1f}° ± {std:.1f}°"), **b)
    if c_moved and not b_moved:
        return format_text(translate("Book", "C has moved {delta:+.1f}° ± {std:.1f}°"), **c)
    return format_text(
        translate("Book", "B has moved {b:+.1f}° ± {b_std:.1f}° and C {c:+.1f}° ± {c_std:.1f}°"),
        b=b["delta"],
        b_std=b["std"],
        c=c["delta"],
        c_std=c["std"],
    )


def book_verdict(
    card: ExactCoefficients,
    lam: float | None,
    checks: Sequence[CompassCheck],
    sigma: BookSigma = BookSigma(),  # noqa: B008 - frozen, so one shared default is safe
    tolerance_deg: float = 1.0,
) -> BookVerdict:
    """What the book says about the card, in one sentence.

    * ``The book agrees with the card (…)``: B and C well fixed, the table
      would change by no more than the tolerance;
    * ``B has moved +1.8° ± 0.3° since the card: the card is off by up to 2.1° …``:
      well fixed and significantly beyond the tolerance (:attr:`BookVerdict.card_is_off`);
    * ``The card may be off by up to …, not yet certainly: check on … next``;
    * ``Too few checks to fix B and C (…): check on 135° next``: no estimate,
      or one the headings cannot separate.

    UnstableCompassError (checks no settled compass gives) is raised, not judged.
    """
    _check_arguments(lam, tolerance_deg)
    given = tuple(checks)
    used = _used(given)
    try:
        estimate = estimate_from_checks(card, lam, given, sigma, tolerance_deg)
    except GeometryError:
        advice, next_check = _too_few_advice(card, lam, given, sigma)
        next_deg = None if next_check is None else next_check.heading_deg
        sentence = advice[0].upper() + advice[1:] + "."
        if not used:
            if given:
                message = format_text(
                    translate(
                        "Book", "No checks to use yet (%n excluded): {advice}", None, len(given)
                    ),
                    advice=advice,
                )
            else:
                message = format_text(
                    translate("Book", "No checks to use yet: {advice}"), advice=advice
                )
            return BookVerdict(None, given, message, sentence, next_deg)
        message = format_text(
            translate("Book", "Too few checks to fix B and C ({count}, {where}): {advice}"),
            count=translate("Book", "%n check(s)", None, len(used)),
            where=_on(sorted({c.compass_deg for c in used})),
            advice=advice,
        )
        return BookVerdict(None, given, message, sentence, next_deg)
    tolerance = format_text(translate("Book", "tolerance {tolerance:g}°"), tolerance=tolerance_deg)
    e = estimate
    change = {"change": e.table_change_deg, "tolerance": tolerance}
    if not e.well_fixed:
        heading = (
            format_text(
                translate("Book", "check on {heading} next"),
                heading=format_heading(e.next_heading_deg, 0),
            )
            if e.next_heading_deg is not None
            else translate("Book", "check on a heading about 90° from these")
        )
        message = format_text(
            translate(
                "Book", "Too few well-spread checks to fix B and C ({count}, {where}): {heading}"
            ),
            count=translate("Book", "%n check(s)", None, e.used),
            where=_on(sorted(set(e.headings_deg))),
            heading=heading,
        )
    elif e.significant:
        message = format_text(
            translate(
                "Book",
                "{moved} since the card: the card is off by up to {change:.1f}° ({tolerance}); "
                "restore B and C with the corrector magnets or issue a new card",
            ),
            moved=_moved(e),
            **change,
        )
    elif not e.within_tolerance:
        if e.next_heading_deg is not None:
            message = format_text(
                translate(
                    "Book",
                    "The card may be off by up to {change:.1f}° ± {std:.1f}° ({tolerance}), not "
                    "yet certainly: check on {heading} next",
                ),
                std=e.table_change_std_deg,
                heading=format_heading(e.next_heading_deg, 0),
                **change,
            )
        else:
            message = format_text(
                translate(
                    "Book",
                    "The card may be off by up to {change:.1f}° ± {std:.1f}° ({tolerance}), not "
                    "yet certainly",
                ),
                std=e.table_change_std_deg,
                **change,
            )
    else:
        message = format_text(
            translate(
                "Book",
                "The book agrees with the card (B {B:+.1f}° ± {std_B:.1f}°, C {C:+.1f}° ± "
                "{std_C:.1f}° from %n check(s); the table would change by at most {change:.1f}°, "
                "{tolerance})",
                None,
                e.used,
            ),
            B=e.B_deg,
            std_B=e.std_B_deg,
            C=e.C_deg,
            std_C=e.std_C_deg,
            **change,
        )
    return BookVerdict(estimate, given, message, e.advice, e.next_heading_deg)
