"""Compass error from a celestial body: the true azimuth of the sun, Polaris or a star.

The true azimuth Z of a body, for the observed UTC and the position, is the
*time azimuth*: it comes from the body's place (ephem's ephemeris, offline)
and the spherical triangle pole–zenith–body,

    tan Z = sin LHA / (cos LHA · sin φ − tan δ · cos φ)      (measured from north, clockwise),

which ephem solves with precession, nutation, aberration and the star's proper
motion. Then (DOMAIN.md; easterly positive)

    compass error ΔK = Z − compass bearing,     deviation δ = ΔK − variation.

Near rising and setting the sun's *amplitude* (its true bearing from east or
west) is shown beside the time azimuth:

    sin A = sin δ / cos φ,   Z = 090° − A (rising) or 270° + A (setting), A north +,

but it holds only with the sun's centre on the celestial horizon (true
altitude 0°). With the centre on the visible horizon it errs about 0.4° at 30°
latitude, about 1° at 50° and up to 2° at 60°, so the time azimuth is what the
deviation is computed from, always.

>>> import datetime as dt
>>> spa = body_azimuth("sun", dt.datetime(2003, 10, 17, 19, 30, 30, tzinfo=dt.UTC),
...                    Position(39.742476, -105.1786))
>>> round(spa.azimuth_deg, 2)  # NREL's SPA report, example A.5: 194.340241°
194.34
>>> compass_error(spa, compass_bearing_deg=192.0, variation_deg=8.5)  # doctest: +ELLIPSIS
(2.34..., -6.15...)
"""

from __future__ import annotations

import datetime as dt
import math
import re
from dataclasses import dataclass
from typing import Any

from compass_gui.core.angles import wrap180, wrap360
from compass_gui.core.errors import InputError
from compass_gui.core.i18n import QT_TRANSLATE_NOOP, format_text, number, translate
from compass_gui.core.position import Position, format_position, format_utc

__all__ = [
    "ALTITUDE_HIGH_DEG",
    "ALTITUDE_LIMIT_DEG",
    "AMPLITUDE_ALTITUDE_DEG",
    "BODIES",
    "STARS",
    "BodyAzimuth",
    "body_azimuth",
    "compass_error",
    "resolve_body",
]

# The 57 navigational stars of the Nautical Almanac, in the almanac's numbering (1–57), with
# ephem's name where it spells it otherwise (ephem.stars.STAR_NUMBER_NAME lists the same 57).
_NAVIGATIONAL: tuple[tuple[str, str], ...] = (
    ("Alpheratz", "Alpheratz"),
    ("Ankaa", "Ankaa"),
    ("Schedar", "Schedar"),
    ("Diphda", "Diphda"),
    ("Achernar", "Achernar"),
    ("Hamal", "Hamal"),
    ("Acamar", "Acamar"),
    ("Menkar", "Menkar"),
    ("Mirfak", "Mirfak"),
    ("Aldebaran", "Aldebaran"),
    ("Rigel", "Rigel"),
    ("Capella", "Capella"),
    ("Bellatrix", "Bellatrix"),
    ("Elnath", "Elnath"),
    ("Alnilam", "Alnilam"),
    ("Betelgeuse", "Betelgeuse"),
    ("Canopus", "Canopus"),
    ("Sirius", "Sirius"),
    ("Adhara", "Adhara"),
    ("Procyon", "Procyon"),
    ("Pollux", "Pollux"),
    ("Avior", "Avior"),
    ("Suhail", "Suhail"),
    ("Miaplacidus", "Miaplacidus"),
    ("Alphard", "Alphard"),
    ("Regulus", "Regulus"),
    ("Dubhe", "Dubhe"),
    ("Denebola", "Denebola"),
    ("Gienah", "Gienah"),  # γ Corvi (ephem's "Gienah" is γ Corvi too, not ε Cygni)
    ("Acrux", "Acrux"),
    ("Gacrux", "Gacrux"),
    ("Alioth", "Alioth"),
    ("Spica", "Spica"),
    ("Alkaid", "Alkaid"),
    ("Hadar", "Hadar"),
    ("Menkent", "Menkent"),
    ("Arcturus", "Arcturus"),
    ("Rigil Kentaurus", "Rigil Kentaurus"),
    ("Zubenelgenubi", "Zubenelgenubi"),
    ("Kochab", "Kochab"),
    ("Alphecca", "Alphecca"),
    ("Antares", "Antares"),
    ("Atria", "Atria"),
    ("Sabik", "Sabik"),
    ("Shaula", "Shaula"),
    ("Rasalhague", "Rasalhague"),
    ("Eltanin", "Eltanin"),
    ("Kaus Australis", "Kaus Australis"),
    ("Vega", "Vega"),
    ("Nunki", "Nunki"),
    ("Altair", "Altair"),
    ("Peacock", "Peacock"),
    ("Deneb", "Deneb"),
    ("Enif", "Enif"),
    ("Al Na'ir", "Alnair"),
    ("Fomalhaut", "Fomalhaut"),
    ("Markab", "Markab"),
)
STARS: tuple[str, ...] = tuple(almanac for almanac, _ in _NAVIGATIONAL)
BODIES: tuple[str, ...] = ("sun", "polaris", *STARS)
_EPHEM_NAME = {"polaris": "Polaris", **dict(_NAVIGATIONAL)}

# Other spellings people (and ephem's catalogue) use for the same bodies.
_SYNONYMS = {
    "Formalhaut": "Fomalhaut",  # ephem's STAR_NUMBER_NAME spells star 56 so
    "Agena": "Hadar",
    "Alcaid": "Alkaid",
    "Etamin": "Eltanin",
    "Adara": "Adhara",
    "Gienah Corvi": "Gienah",
    "Rigil Kent": "Rigil Kentaurus",  # the almanac's daily pages abbreviate it so
    "Alpha Centauri": "Rigil Kentaurus",
    "Alnair": "Al Na'ir",
    "North Star": "polaris",
    "Pole Star": "polaris",
}


def _key(name: str) -> str:
    """Letters only, lower case: "Al Na'ir", "al nair", "ALNAIR" and "Al Na’ir" are one key."""
    return re.sub(r"[^a-z]", "", name.lower())


_BY_KEY: dict[str, str] = {_key(body): body for body in BODIES}
_BY_KEY.update({_key(other): body for other, body in _SYNONYMS.items()})

# The centre's apparent altitude below which a body is refused. A body is seen down to the
# visible horizon, which lies below the celestial horizon by the dip (1.76′·√eye-height in
# metres: 0.1° at 10 m, 0.3° at 100 m); the sun's centre is a semi-diameter (0.27°) lower
# still when its upper limb touches the horizon. So at rising or setting the centre stands at
# about −0.4° (−0.6° from the highest bridge) in the standard refraction. −1° leaves room for
# the refraction near the horizon, which varies by a few tenths with the weather; below it
# nothing can be seen, and a bearing there is a wrong time, date, position or body.
ALTITUDE_LIMIT_DEG = -1.0
# Above this the azimuth changes fast and the bearing is hard to take: the azimuth circle's
# tilt i errs by about i·tan h (0.5° of tilt at 60°: 0.9°), and the body is hard to sight.
ALTITUDE_HIGH_DEG = 60.0
# The amplitude is shown (beside the time azimuth) when the sun's centre is this low or lower:
# the observations called amplitudes are taken with the sun on or just above the horizon.
AMPLITUDE_ALTITUDE_DEG = 2.0
# The clock's error that the timing note prices, and the price that is worth a warning.
_CLOCK_SECONDS = 10.0
_CLOCK_WARN_DEG = 0.1
# The rate of the azimuth from its change over ±this (ephem keeps azimuths as 32-bit floats,
# 1.4e-5°: over ±5 s that is 1.4e-6°/s, well below anything the clock's note shows).
_RATE_STEP_S = 5.0
# Within this of a geographic pole a position's error turns the meridian by any angle.
_POLE_LIMIT_DEG = 89.99
# A compass error this large is not a compass's (as the reductions refuse such a deviation).
_PLAUSIBLE_DEG = 90.0
# ephem's dates are days from 1899-12-31 12:00 UT (Dublin Julian Date).
_EPHEM_EPOCH = dt.datetime(1899, 12, 31, 12, 0, tzinfo=dt.UTC)
# The standard atmosphere for the refraction in the apparent altitude: 1010 mbar, 15 °C.
_PRESSURE_MBAR = 1010.0
_TEMPERATURE_C = 15.0


@dataclass(frozen=True)
class BodyAzimuth:
    """The true (time) azimuth of a body for one time and position, with what to know about it.

    ``azimuth_deg`` is from north, clockwise, 0 ≤ Z < 360; ``altitude_deg`` the apparent
    altitude of the centre (refraction for 1010 mbar and 15 °C included, above the celestial
    horizon); ``rate_deg_per_s`` dZ/dt now (positive: the azimuth increases);
    ``amplitude_deg`` the sun's true azimuth by sin A = sin δ / cos φ, given only near the
    horizon, to be shown beside the time azimuth, never instead of it.
    """

    body: str
    when: dt.datetime
    position: Position
    azimuth_deg: float
    altitude_deg: float
    rate_deg_per_s: float
    amplitude_deg: float | None
    warnings: tuple[str, ...]

    def clock_error_cost_deg(self, seconds: float = _CLOCK_SECONDS) -> float:
        """What ``seconds`` of error in the time cost in azimuth here: |dZ/dt| · Δt."""
        return abs(self.rate_deg_per_s) * abs(seconds)

    @property
    def timing_note(self) -> str:
        """How exact the time must be, in words: "10 s of clock error cost 0.03° here; …"."""
        cost = self.clock_error_cost_deg()
        per_minute = abs(self.rate_deg_per_s) * 60.0
        values = {"seconds": _CLOCK_SECONDS, "cost": _small(cost), "rate": _small(per_minute)}
        if abs(self.rate_deg_per_s) > 0.0:
            seconds = _CLOCK_WARN_DEG / abs(self.rate_deg_per_s)
            return format_text(
                translate(
                    "Celestial",
                    "{seconds:g} s of clock error cost {cost} here (the azimuth moves {rate} a "
                    "minute); for {limit:g}° the time must be right to {duration}",
                ),
                limit=_CLOCK_WARN_DEG,
                duration=_duration(seconds),
                **values,
            )
        return format_text(
            translate(
                "Celestial",
                "{seconds:g} s of clock error cost {cost} here (the azimuth moves {rate} a minute)",
            ),
            **values,
        )


def _small(value_deg: float) -> str:
    """0.03°, 0.004°, or "less than 0.001°": two significant places are what a note needs."""
    if value_deg < 0.001:
        return format_text(translate("Celestial", "less than {least:.3f}°"), least=0.001)
    if value_deg < 0.01:
        return f"{number(value_deg, '.3f')}°"
    return f"{number(value_deg, '.2f')}°"


def _duration(seconds: float) -> str:
    if seconds >= 3600.0:
        return format_text(translate("Celestial", "{hours:.0f} h"), hours=seconds / 3600.0)
    if seconds >= 120.0:
        return format_text(translate("Celestial", "{minutes:.0f} min"), minutes=seconds / 60.0)
    if seconds >= 10.0:
        return format_text(translate("Celestial", "{seconds:.0f} s"), seconds=seconds)
    return format_text(translate("Celestial", "{seconds:.1f} s"), seconds=seconds)


def resolve_body(name: str) -> str:
    """The body's name as in :data:`BODIES`, from any case and spelling (ephem's too).

    >>> resolve_body("SUN"), resolve_body("alnair"), resolve_body("rigil kent.")
    ('sun', "Al Na'ir", 'Rigil Kentaurus')
    """
    if not isinstance(name, str) or not _key(name):
        raise InputError(
            _BODY,
            QT_TRANSLATE_NOOP(
                "InputError",
                "expected the name of a body, got {name!r}; accepted: {bodies} (any case; "
                "ephem's spellings too)",
            ),
            name=name,
            bodies=_ACCEPTED,
        )
    body = _BY_KEY.get(_key(name))
    if body is None:
        raise InputError(
            _BODY,
            QT_TRANSLATE_NOOP(
                "InputError",
                "{name!r} is not a body this program knows; accepted: {bodies} (any case; "
                "ephem's spellings too)",
            ),
            name=name,
            bodies=_ACCEPTED,
        )
    return body


_BODY = QT_TRANSLATE_NOOP("InputField", "body")
_TIME = QT_TRANSLATE_NOOP("InputField", "time")
_COMPASS_BEARING = QT_TRANSLATE_NOOP("InputField", "compass bearing")
_VARIATION = QT_TRANSLATE_NOOP("InputField", "variation")
_ACCEPTED = ", ".join(BODIES)


def _checked_time(when: object) -> dt.datetime:
    if not isinstance(when, dt.datetime):
        raise InputError(
            _TIME,
            QT_TRANSLATE_NOOP("InputError", "expected a date and time in UTC, got {value!r}"),
            value=when,
        )
    if when.tzinfo is None or when.utcoffset() is None:
        # a local time taken for UTC is an hour or more off: 15° of hour angle an hour
        raise InputError(
            _TIME,
            QT_TRANSLATE_NOOP("InputError", "{time} has no zone; give the time in UTC"),
            time=when.isoformat(),
        )
    utc = when.astimezone(dt.UTC)
    if not 1900 <= utc.year <= 2100:
        raise InputError(
            _TIME,
            QT_TRANSLATE_NOOP("InputError", "{time} is outside 1900–2100"),
            time=utc.isoformat(),
        )
    return utc


def _observer(position: Position, when: dt.datetime) -> Any:
    """An ephem observer at sea level at the position, for the UTC, in the standard atmosphere."""
    import ephem  # type: ignore[import-untyped]  # imported here: the core loads numpy alone

    observer = ephem.Observer()
    observer.lat = math.radians(position.lat_deg)
    observer.lon = math.radians(position.lon_deg)
    observer.elevation = 0.0  # the bridge's height changes the azimuth by nothing to speak of
    observer.pressure = _PRESSURE_MBAR
    observer.temp = _TEMPERATURE_C
    observer.date = (when - _EPHEM_EPOCH).total_seconds() / 86400.0
    return observer


def _ephem_body(body: str) -> Any:
    import ephem

    return ephem.Sun() if body == "sun" else ephem.star(_EPHEM_NAME[body])


def _azimuth_at(body: str, position: Position, when: dt.datetime) -> float:
    target = _ephem_body(body)
    target.compute(_observer(position, when))
    return math.degrees(float(target.az))


def _amplitude(dec_deg: float, lat_deg: float, hour_angle_deg: float) -> float | None:
    """The sun's true azimuth by its amplitude: sin A = sin δ / cos φ; None if it never sets.

    Z = 090° − A rising (east of the meridian), 270° + A setting, with A north positive.
    """
    cos_lat = math.cos(math.radians(lat_deg))
    ratio = math.sin(math.radians(dec_deg)) / cos_lat if cos_lat > 1e-12 else math.inf
    if abs(ratio) > 1.0:
        return None  # the sun does not cross the horizon today: polar day or night
    amplitude = math.degrees(math.asin(ratio))
    setting = 0.0 < wrap360(hour_angle_deg) < 180.0  # west of the meridian
    return wrap360(270.0 + amplitude if setting else 90.0 - amplitude)


def body_azimuth(body: str, when: dt.datetime, position: Position) -> BodyAzimuth:
    """The true (time) azimuth of ``body`` seen from ``position`` at ``when`` (UTC).

    ephem gives the apparent topocentric azimuth and altitude (refraction for 1010 mbar,
    15 °C). A body whose centre is below :data:`ALTITUDE_LIMIT_DEG` is refused
    (InputError): it cannot be seen. Above :data:`ALTITUDE_HIGH_DEG` it is warned. The rate
    dZ/dt is the central difference over ±5 s. For the sun near the horizon the amplitude
    (sin A = sin δ / cos φ, δ the apparent geocentric declination) is given beside.
    """
    name = resolve_body(body)
    utc = _checked_time(when)
    if not isinstance(position, Position):
        raise InputError(
            QT_TRANSLATE_NOOP("InputField", "position"),
            QT_TRANSLATE_NOOP("InputError", "expected a Position, got {value!r}"),
            value=position,
        )
    if abs(position.lat_deg) > _POLE_LIMIT_DEG:
        raise InputError(
            QT_TRANSLATE_NOOP("InputField", "latitude"),
            QT_TRANSLATE_NOOP(
                "InputError",
                "{value:g}° is at a geographic pole, where every direction is south or north: "
                "there is no true azimuth to take",
            ),
            value=position.lat_deg,
        )
    observer = _observer(position, utc)
    target = _ephem_body(name)
    target.compute(observer)
    azimuth = wrap360(math.degrees(float(target.az)))
    altitude = math.degrees(float(target.alt))
    sun = name == "sun"
    what = "Polaris" if name == "polaris" else name  # a star's name, as the almanac writes it
    if altitude < ALTITUDE_LIMIT_DEG:
        raise InputError(
            _BODY,
            QT_TRANSLATE_NOOP(
                "InputError",
                "the sun is below the horizon from {position} at {time} (its centre at "
                "{altitude:.1f}°; a bearing needs it above {limit:g}°): check the time (UTC, not "
                "the ship's time), the date, the position and the body",
            )
            if sun
            else QT_TRANSLATE_NOOP(
                "InputError",
                "{body} is below the horizon from {position} at {time} (its centre at "
                "{altitude:.1f}°; a bearing needs it above {limit:g}°): check the time (UTC, not "
                "the ship's time), the date, the position and the body",
            ),
            body=what,
            position=format_position(position),
            time=format_utc(utc),
            altitude=altitude,
            limit=ALTITUDE_LIMIT_DEG,
        )
    before = _azimuth_at(name, position, utc - dt.timedelta(seconds=_RATE_STEP_S))
    after = _azimuth_at(name, position, utc + dt.timedelta(seconds=_RATE_STEP_S))
    rate = wrap180(after - before) / (2.0 * _RATE_STEP_S)
    warnings: list[str] = []
    if altitude > ALTITUDE_HIGH_DEG:
        high = (
            translate(
                "Celestial",
                "the sun is {altitude:.1f}° high (above {limit:g}°): its azimuth changes fast "
                "({rate:.2f}° a minute) and a bearing this high is hard to take (a tilt of the "
                "azimuth circle errs by about its tilt × tan of the altitude); take it lower if "
                "you can",
            )
            if sun
            else translate(
                "Celestial",
                "{body} is {altitude:.1f}° high (above {limit:g}°): its azimuth changes fast "
                "({rate:.2f}° a minute) and a bearing this high is hard to take (a tilt of the "
                "azimuth circle errs by about its tilt × tan of the altitude); take it lower if "
                "you can",
            )
        )
        warnings.append(
            format_text(
                high, body=what, altitude=altitude, limit=ALTITUDE_HIGH_DEG, rate=abs(rate) * 60.0
            )
        )
    cost = abs(rate) * _CLOCK_SECONDS
    if cost > _CLOCK_WARN_DEG:
        warnings.append(
            format_text(
                translate(
                    "Celestial",
                    "the azimuth changes fast: {seconds:g} s of clock error cost {cost:.2f}° "
                    "here; take the time to the second",
                ),
                seconds=_CLOCK_SECONDS,
                cost=cost,
            )
        )
    amplitude: float | None = None
    if name == "sun" and altitude <= AMPLITUDE_ALTITUDE_DEG:
        hour_angle = math.degrees(float(observer.sidereal_time()) - float(target.g_ra))
        amplitude = _amplitude(math.degrees(float(target.g_dec)), position.lat_deg, hour_angle)
        if amplitude is None:
            warnings.append(
                translate("Celestial", "the sun neither rises nor sets here today: no amplitude")
            )
        else:
            warnings.append(
                format_text(
                    translate(
                        "Celestial",
                        "the amplitude gives {amplitude:05.1f}°, {offset:+.1f}° from the time "
                        "azimuth: sin A = sin δ / cos φ holds only with the sun's centre on the "
                        "celestial horizon; with its centre on the visible horizon it errs about "
                        "0.4° at 30° latitude, 1° at 50°, up to 2° at 60°. Use the time azimuth",
                    ),
                    amplitude=amplitude,
                    offset=wrap180(amplitude - azimuth),
                )
            )
    if not sun:
        the_sun = _ephem_body("sun")
        the_sun.compute(observer)
        sun_altitude = math.degrees(float(the_sun.alt))
        if sun_altitude > 0.0:
            warnings.append(
                format_text(
                    translate(
                        "Celestial",
                        "the sun is up ({altitude:.0f}° high): {body} can hardly be seen now; "
                        "check the time (UTC) and the body",
                    ),
                    altitude=sun_altitude,
                    body=what,
                )
            )
    return BodyAzimuth(
        body=name,
        when=utc,
        position=position,
        azimuth_deg=azimuth,
        altitude_deg=altitude,
        rate_deg_per_s=rate + 0.0,
        amplitude_deg=amplitude,
        warnings=tuple(warnings),
    )


def _finite(value: object, field: str) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise InputError(
            field,
            QT_TRANSLATE_NOOP("InputError", "expected a finite number, got {value!r}"),
            value=value,
        )
    return float(value)


def compass_error(
    azimuth: BodyAzimuth, compass_bearing_deg: float, variation_deg: float
) -> tuple[float, float]:
    """(compass error, deviation), both easterly positive, in (−180°, 180°].

    ΔK = true azimuth − compass bearing (true = compass + ΔK), and since ΔK = δ + d
    (DOMAIN.md), δ = ΔK − variation: the same δ = (true − variation) − compass bearing as a
    leading line's (:func:`compass_gui.core.reductions.from_celestial`).
    """
    if not isinstance(azimuth, BodyAzimuth):
        raise InputError(
            QT_TRANSLATE_NOOP("InputField", "azimuth"),
            QT_TRANSLATE_NOOP("InputError", "expected a BodyAzimuth, got {value!r}"),
            value=azimuth,
        )
    bearing = _finite(compass_bearing_deg, _COMPASS_BEARING)
    if not 0.0 <= bearing <= 360.0:
        raise InputError(
            _COMPASS_BEARING,
            QT_TRANSLATE_NOOP("InputError", "{value:g}° is outside 0–360"),
            value=bearing,
        )
    variation = _finite(variation_deg, _VARIATION)
    if abs(variation) > 180.0:
        raise InputError(
            _VARIATION,
            QT_TRANSLATE_NOOP("InputError", "{value:g}° is beyond ±180°"),
            value=variation,
        )
    error = wrap180(azimuth.azimuth_deg - wrap360(bearing))
    deviation = wrap180(error - variation)
    if abs(deviation) > _PLAUSIBLE_DEG:
        raise InputError(
            _COMPASS_BEARING,
            QT_TRANSLATE_NOOP(
                "InputError",
                "{bearing:g}° against a true azimuth of {azimuth:.1f}° gives a deviation of "
                "{deviation:+.1f}°, which no compass has; check the bearing, the body, the time "
                "and the sign of the variation",
            ),
            bearing=bearing,
            azimuth=azimuth.azimuth_deg,
            deviation=deviation,
        )
    return error + 0.0, deviation + 0.0
