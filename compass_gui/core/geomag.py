"""The earth's magnetic field at a place and date: the World Magnetic Model WMM-2025, offline.

The WMM (NOAA NCEI and the British Geological Survey) is a degree-12
spherical-harmonic model of the main field: Gauss coefficients gₙᵐ, hₙᵐ at
the epoch 2025.0 and their yearly change, so at a decimal year t

    gₙᵐ(t) = gₙᵐ(2025.0) + (t − 2025.0)·ġₙᵐ        (likewise hₙᵐ)

and the field is −∇V of the potential

    V(r, θ, λ) = a Σₙ₌₁¹² (a/r)ⁿ⁺¹ Σₘ₌₀ⁿ (gₙᵐ cos mλ + hₙᵐ sin mλ) Pₙᵐ(cos θ)

(Schmidt semi-normalised Legendre functions, a = 6371.2 km), evaluated at
the geocentric point of the geodetic position on the WGS 84 ellipsoid and
turned back to the geodetic north, east and down components X, Y, Z. From
them (the WMM2025 report, eqs. 19):

    H = √(X² + Y²)     F = √(H² + Z²)     D = atan2(Y, X)     I = atan2(Z, H)

The arithmetic is pygeomag's, a line-by-line Python port of NCEI's legacy C
code, with the WMM-2025 coefficients chosen explicitly (pygeomag's default
follows whatever model its release ships). The tests hold it to NCEI's
published test values.

Declination D is the variation of the chart, **easterly positive** (as the
deviation); inclination I (dip) and Z are positive downwards, so I > 0 and
Z > 0 in the northern magnetic hemisphere.

>>> from compass_gui.core.position import Position
>>> field = earth_field(Position(53.43, 14.55), 2026.95)
>>> f"{field.declination_deg:.2f}° E, dip {field.inclination_deg:.2f}°, H {field.h_nt:.0f} nT"
'5.62° E, dip 68.85°, H 18187 nT'
"""

from __future__ import annotations

import datetime as dt
import functools
import math
import threading
from dataclasses import dataclass
from typing import Any

from compass_gui.core.errors import InputError
from compass_gui.core.i18n import QT_TRANSLATE_NOOP, format_text, translate
from compass_gui.core.position import Position

__all__ = ["EarthField", "decimal_year", "earth_field"]

_MODEL = "WMM-2025"
_VALID_FROM = 2025.0  # the model's epoch: it is undefined before it, fitted to data up to 2024
_VALID_UNTIL = 2030.0  # the forecast's end: WMM-2030 replaces it
# The rest of the program takes dates in 1900–2100 (parse_utc); a decimal year runs to the end of 2100.
_EARLIEST_YEAR = 1900.0
_END_YEAR = 2101.0
# The model's own range of heights (km above the WGS 84 ellipsoid), as NCEI states it.
_LOWEST_KM = -1.0
_HIGHEST_KM = 850.0
# NCEI's zones around the magnetic poles, by the horizontal intensity (nT).
_BLACKOUT_NT = 2000.0
_CAUTION_NT = 6000.0
# The WMM2025 error model (report, Table 5): σ_D = √(0.26² + (5417/H)²) degrees, H in nT.
_SIGMA_D_FLOOR_DEG = 0.26
_SIGMA_D_H_NT = 5417.0
_DATE = QT_TRANSLATE_NOOP("InputField", "date")
_HEIGHT = QT_TRANSLATE_NOOP("InputField", "height")
_OUTSIDE_YEARS = QT_TRANSLATE_NOOP("InputError", "{date} is outside 1900–2100")


@dataclass(frozen=True)
class EarthField:
    """The main field of the earth at one place and time, by the WMM.

    - ``declination_deg``: D, the variation: the angle from true north to the
      horizontal field, **easterly positive**, −180 … 180°.
    - ``inclination_deg``: I, the dip: the angle of the field below the
      horizontal, downwards positive, −90 … 90°.
    - ``h_nt``: H = F cos I, the horizontal intensity in nanotesla (what
      directs the compass needle; what a deflector's shore reading measures).
    - ``z_nt``: Z = F sin I, the vertical intensity in nT, downwards positive.
    - ``f_nt``: F = √(H² + Z²), the total intensity in nT.
    - ``declination_sigma_deg``: the model's 1 σ uncertainty of D, by the
      WMM2025 error model σ_D = √(0.26² + (5417/H)²)° (H in nT). It is the
      model's error against the real field within 2025.0–2030.0, crustal
      anomalies and disturbances included; outside those years it is only a
      lower bound. Capped at 180° (no declination at all) where H → 0.
    - ``model``: the model's name and epoch, ``"WMM-2025"``.
    - ``warnings``: in words, for the person at the compass: the blackout or
      caution zone near a magnetic pole, a date outside the model's years.
    - ``position``, ``decimal_year``, ``height_km``: where and when.
    """

    declination_deg: float
    inclination_deg: float
    h_nt: float
    z_nt: float
    f_nt: float
    declination_sigma_deg: float
    model: str
    warnings: tuple[str, ...]
    position: Position
    decimal_year: float
    height_km: float


def decimal_year(when: dt.date | dt.datetime) -> float:
    """The date as a decimal year, the WMM's time: ``year + elapsed / length of that year``.

    A date counts from its midnight (day of the year − 1 over 365 or 366, as
    NCEI's software does); a datetime to the second, in UTC (an aware one is
    converted, a naive one is taken as UTC). Dates outside 1900–2100 are
    refused, as everywhere in the program.

    >>> decimal_year(dt.date(2025, 1, 1)), decimal_year(dt.date(2028, 7, 2))
    (2025.0, 2028.5)
    """
    if isinstance(when, dt.datetime):
        if not int(_EARLIEST_YEAR) <= when.year < int(_END_YEAR):  # before astimezone can overflow
            raise InputError(_DATE, _OUTSIDE_YEARS, date=str(when))
        moment = when.astimezone(dt.UTC).replace(tzinfo=None) if when.tzinfo else when
    elif isinstance(when, dt.date):
        moment = dt.datetime(when.year, when.month, when.day)
    else:
        raise InputError(
            _DATE,
            QT_TRANSLATE_NOOP("InputError", "expected a date like 2026-12-14, got {value!r}"),
            value=when,
        )
    if not int(_EARLIEST_YEAR) <= moment.year < int(_END_YEAR):
        raise InputError(_DATE, _OUTSIDE_YEARS, date=str(when))
    start = dt.datetime(moment.year, 1, 1)
    # The length of that year: 365 or 366 days (2100 is not a leap year; the next January exists).
    length = dt.datetime(moment.year + 1, 1, 1) - start
    return moment.year + (moment - start) / length


class _Model:
    """One GeoMag with the WMM-2025 coefficients, shared by the process.

    pygeomag's ``calculate`` keeps its Legendre functions in the instance
    (NCEI's C code reuses the normalisation array as scratch), so two threads
    must not run it at once: a lock keeps the GUI's worker threads apart.
    """

    def __init__(self) -> None:
        # Imported here, not at the top: the core's import stays numpy-only and fast for the
        # commands that never need the field (pygeomag's import is most of the first call's time).
        from pygeomag import GeoMag  # type: ignore[import-untyped]
        from pygeomag.wmm.wmm_2025 import WMM_2025  # type: ignore[import-untyped]

        # The coefficients by name, never pygeomag's default: a later pygeomag's default is a
        # later model, and the tests' published values are WMM-2025's.
        self._geomag: Any = GeoMag(coefficients_data=WMM_2025)
        if self._geomag.model != _MODEL or self._geomag.life_span != (_VALID_FROM, _VALID_UNTIL):
            raise RuntimeError(
                f"pygeomag's WMM_2025 data is {self._geomag.model} {self._geomag.life_span}, "
                f"not {_MODEL} ({_VALID_FROM}, {_VALID_UNTIL})"
            )
        self._lock = threading.Lock()

    def calculate(self, lat_deg: float, lon_deg: float, height_km: float, year: float) -> Any:
        with self._lock:
            # Outside the model's years the coefficients are extrapolated linearly (the caller
            # warns); the zones are flagged in the result rather than raised.
            return self._geomag.calculate(
                glat=lat_deg,
                glon=lon_deg,
                alt=height_km,
                time=year,
                allow_date_outside_lifespan=True,
                raise_in_warning_zone=False,
            )


@functools.cache
def _model() -> _Model:
    """The process's one model: the coefficients are loaded and normalised once."""
    return _Model()


def _year_of(when: object) -> float:
    if isinstance(when, dt.date):  # a datetime is a date too
        return decimal_year(when)
    if isinstance(when, bool) or not isinstance(when, int | float):
        raise InputError(
            _DATE,
            QT_TRANSLATE_NOOP(
                "InputError",
                "expected a date, a time or a decimal year like 2026.95, got {value!r}",
            ),
            value=when,
        )
    year = float(when)
    if not (math.isfinite(year) and _EARLIEST_YEAR <= year < _END_YEAR):
        raise InputError(
            QT_TRANSLATE_NOOP("InputField", "year"),
            QT_TRANSLATE_NOOP(
                "InputError", "{value!r} is not a decimal year in 1900–2100, like 2026.95"
            ),
            value=when,
        )
    return year


def _height_of(height_km: object) -> float:
    if isinstance(height_km, bool) or not isinstance(height_km, int | float):
        raise InputError(
            _HEIGHT,
            QT_TRANSLATE_NOOP("InputError", "expected a height in km like 0.0, got {value!r}"),
            value=height_km,
        )
    height = float(height_km)
    if not (math.isfinite(height) and _LOWEST_KM <= height <= _HIGHEST_KM):
        raise InputError(
            _HEIGHT,
            QT_TRANSLATE_NOOP(
                "InputError",
                "{value!r} km is outside the model's heights, −1 km to 850 km above the "
                "ellipsoid; a ship is at 0",
            ),
            value=height_km,
        )
    return height


def _check_position(position: object) -> Position:
    if not isinstance(position, Position):
        raise InputError(
            QT_TRANSLATE_NOOP("InputField", "position"),
            QT_TRANSLATE_NOOP("InputError", "expected a Position, got {value!r}"),
            value=position,
        )
    # A Position checks itself when made; checked again because nothing non-finite may reach
    # pygeomag (its arithmetic carries a NaN through to the result rather than refusing it).
    Position(position.lat_deg, position.lon_deg)
    return position


def _declination_sigma(h_nt: float) -> float:
    """σ_D = √(0.26² + (5417/H)²) degrees (WMM2025 report, Table 5), capped at 180°."""
    if h_nt <= _SIGMA_D_H_NT / 180.0:
        return 180.0
    return min(180.0, math.hypot(_SIGMA_D_FLOOR_DEG, _SIGMA_D_H_NT / h_nt))


def _span(years: float) -> str:
    """``2.5 years`` or, under a year, ``12 days`` (a date just past the end is not "0.0 years")."""
    if years >= 1.0:
        return format_text(translate("Geomag", "{years:.1f} years"), years=years)
    days = max(1, round(years * 365.25))
    return translate("Geomag", "%n day(s)", None, days)


def _warnings(year: float, h_nt: float, blackout: bool, caution: bool, sigma: float) -> list[str]:
    warnings = []
    if blackout:
        warnings.append(
            format_text(
                translate(
                    "Geomag",
                    "H is {h:.0f} nT, under {limit:.0f} nT: the blackout zone around the magnetic "
                    "pole; the compass is unreliable here; the model's declination is not to be "
                    "trusted",
                ),
                h=h_nt,
                limit=_BLACKOUT_NT,
            )
        )
    elif caution:
        warnings.append(
            format_text(
                translate(
                    "Geomag",
                    "H is {h:.0f} nT, under {limit:.0f} nT: the caution zone around the magnetic "
                    "pole; the compass is sluggish and the model's declination uncertain "
                    "(± {sigma:.1f}°); check it against observations",
                ),
                h=h_nt,
                limit=_CAUTION_NT,
                sigma=sigma,
            )
        )
    years = {"model": _MODEL, "start": _VALID_FROM, "end": _VALID_UNTIL, "year": year}
    if year < _VALID_FROM:
        warnings.append(
            format_text(
                translate(
                    "Geomag",
                    "{year:.2f} is {span} before {model} begins (it is valid {start:.1f}–"
                    "{end:.1f}): its change with time is run backwards and the values may be off "
                    "by degrees; take the variation from a chart or a model of that date",
                ),
                span=_span(_VALID_FROM - year),
                **years,
            )
        )
    elif year > _VALID_UNTIL:
        warnings.append(
            format_text(
                translate(
                    "Geomag",
                    "{year:.2f} is {span} after {model} ends (it is valid {start:.1f}–{end:.1f}): "
                    "its change with time is extrapolated and the error grows every year; use the "
                    "model that replaces it",
                ),
                span=_span(year - _VALID_UNTIL),
                **years,
            )
        )
    return warnings


def earth_field(
    position: Position, when: dt.date | dt.datetime | float, height_km: float = 0.0
) -> EarthField:
    """The WMM-2025 field at ``position`` (geodetic, WGS 84) on a date or decimal year.

    ``when`` is a date, a datetime (UTC; see :func:`decimal_year`) or a
    decimal year (``2026.95``). ``height_km`` is the height above the WGS 84
    ellipsoid in km, −1 … 850; a ship's compass is at 0 (the geoid lies within
    about 0.1 km of the ellipsoid, a change of 2–3 nT, far below the model's
    σ of about 140 nT).

    Within 2025.0–2030.0 the values are the model's; before or after, the
    coefficients' yearly change is extrapolated, with a warning that says by
    how many years. Dates outside 1900–2100, heights outside −1 … 850 km and
    anything not finite are refused with an :class:`InputError` naming the
    input (``"date"``, ``"year"``, ``"height"``, ``"position"``).
    """
    position = _check_position(position)
    year = _year_of(when)
    height = _height_of(height_km)
    result = _model().calculate(position.lat_deg, position.lon_deg, height, year)
    h_nt, z_nt, f_nt = float(result.h), float(result.z), float(result.f)
    sigma = _declination_sigma(h_nt)
    return EarthField(
        declination_deg=float(result.d) + 0.0,
        inclination_deg=float(result.i) + 0.0,
        h_nt=h_nt,
        z_nt=z_nt + 0.0,
        f_nt=f_nt,
        declination_sigma_deg=sigma,
        model=_MODEL,
        warnings=tuple(
            _warnings(
                year, h_nt, bool(result.in_blackout_zone), bool(result.in_caution_zone), sigma
            )
        ),
        position=position,
        decimal_year=year,
        height_km=height,
    )
