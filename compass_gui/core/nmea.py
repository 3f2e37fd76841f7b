"""The ship's own NMEA 0183 sentences: heading, position and time, checked.

A reading is taken from the bridge's instruments instead of copied by hand:
the gyro's or the satellite compass's true heading (HDT, THS), a transmitting
magnetic compass's heading (HDG, HDM), the GNSS position (RMC, GGA) and time
(ZDA). Sentences come one at a time from a serial line or as UDP datagrams,
plain or with the IEC 61162-450 ``UdPbC`` header and tag blocks.

:func:`parse_sentence` gives a fix, ``None`` for a sentence not used here, or
raises :class:`NmeaError` naming the sentence and why it cannot be used: a
bad or missing checksum, a malformed field, or a sentence whose own status
says its data are not valid (THS mode V, RMC status V, GGA quality 0, an
empty heading). Void data are an error, not ``None``, so the feed can say
"the gyro reports its heading invalid" instead of going quiet.

pynmeagps splits the sentence, checks the checksum and decodes the fields;
it is imported when the first sentence is parsed, so importing this module
costs nothing (the window starts without it when the feed is off).

>>> fix = parse_sentence(b"$HEHDT,274.5,T*2B\\r\\n", received=100.0)
>>> fix.kind, fix.heading_deg, fix.talker, fix.sentence
('true', 274.5, 'HE', 'HDT')
>>> fresh(fix, now=102.0), fresh(fix, now=104.0)
(True, False)
"""

from __future__ import annotations

import datetime as dt
import math
from dataclasses import dataclass
from typing import Any, Literal

from compass_gui.core.errors import InputError
from compass_gui.core.i18n import QT_TRANSLATE_NOOP
from compass_gui.core.model import DeviationModel
from compass_gui.core.position import Position

__all__ = [
    "COMPUTED_TALKER",
    "HEADER_61162_450",
    "STALE_S",
    "HeadingFix",
    "NmeaError",
    "PositionFix",
    "TimeFix",
    "checksum",
    "fresh",
    "hdt_sentence",
    "parse_sentence",
    "split_datagram",
    "true_from_compass",
]

STALE_S = 3.0
"""Older than this (seconds), a value is not used: a gyro sends HDT several times a second."""

HEADER_61162_450 = b"UdPbC\x00"
"""The header of an IEC 61162-450 datagram (a bridge network's multicast)."""

_HEADINGS = {"HDT": "true", "THS": "true", "HDG": "magnetic", "HDM": "magnetic"}
_USED = frozenset(_HEADINGS) | {"RMC", "GGA", "ZDA"}
# THS mode: A autonomous, E estimated (the satellite compass coasting on its rate gyro),
# S simulator; refused: V invalid, M manual input (typed in, not measured)
_THS_MODES = frozenset("AES")
_LONGEST = 1000  # far beyond NMEA's 82 characters: longer is noise, not a sentence
_NMEA = QT_TRANSLATE_NOOP("InputField", "NMEA")  # the field of what is not yet a sentence
# Why a THS heading is refused, by its mode ({mode}: the letter sent)
_THS_REFUSED = {
    "V": QT_TRANSLATE_NOOP("InputError", "the heading is invalid (mode {mode})"),
    "M": QT_TRANSLATE_NOOP(
        "InputError", "the heading is typed in by hand, not measured (mode {mode})"
    ),
    "": QT_TRANSLATE_NOOP("InputError", "the heading is unknown (mode empty)"),
}
_THS_UNKNOWN = QT_TRANSLATE_NOOP("InputError", "the heading is unknown (mode {mode})")
# A coordinate refused: (its field empty, its minutes beyond 60 ({raw}: the field), no hemisphere)
_COORDINATE_REFUSED = {
    "latitude": (
        QT_TRANSLATE_NOOP("InputError", "no latitude (its field is empty or not ddmm.mm)"),
        QT_TRANSLATE_NOOP("InputError", "latitude {raw!r}: the minutes are not below 60"),
        QT_TRANSLATE_NOOP("InputError", "latitude without N or S"),
    ),
    "longitude": (
        QT_TRANSLATE_NOOP("InputError", "no longitude (its field is empty or not ddmm.mm)"),
        QT_TRANSLATE_NOOP("InputError", "longitude {raw!r}: the minutes are not below 60"),
        QT_TRANSLATE_NOOP("InputError", "longitude without E or W"),
    ),
}


@dataclass(frozen=True)
class HeadingFix:
    """A heading the ship's instruments sent.

    ``true`` from HDT or THS (a gyro or a satellite compass); ``magnetic`` from
    HDG or HDM (a transmitting magnetic compass). HDG's heading is the
    magnetic *sensor* heading, i.e. the compass heading before deviation;
    its deviation and variation fields, if sent, are kept (easterly +).
    """

    kind: Literal["true", "magnetic"]
    heading_deg: float
    received: float  # time.monotonic() when it came
    talker: str  # "HE", "GP", "HC", …
    sentence: str  # "HDT", "THS", "HDG", "HDM"
    deviation_deg: float | None = None
    variation_deg: float | None = None


@dataclass(frozen=True)
class PositionFix:
    """A GNSS position (RMC or GGA); ``utc`` from RMC's date and time, None from GGA (no date)."""

    position: Position
    utc: dt.datetime | None
    received: float
    sentence: str


@dataclass(frozen=True)
class TimeFix:
    """The UTC date and time from ZDA (time only: it carries no position)."""

    utc: dt.datetime
    received: float
    sentence: str


class NmeaError(InputError):
    """A sentence that cannot be used: ``field`` is its address (``HEHDT``), the message says why.

    ``NmeaError(sentence, template, **values)``, the template marked with
    ``QT_TRANSLATE_NOOP("InputError", ...)`` as every InputError's.
    """

    def __init__(self, sentence: str, template: str, /, **values: object) -> None:
        super().__init__(sentence, template, **values)
        self.cause: InputError | None = None

    @classmethod
    def because(cls, sentence: str, error: InputError) -> NmeaError:
        """The sentence refused for ``error`` (a value another check refused), its text as the message."""
        made = cls(sentence, "{reason}", reason=str(error))
        made.cause = error
        return made

    @property
    def sentence(self) -> str:
        return self.field

    def translated_message(self) -> str:
        if self.cause is not None:
            return self.cause.translated()
        return super().translated_message()


def fresh(fix: HeadingFix | PositionFix | TimeFix, now: float) -> bool:
    """Whether ``fix`` is recent enough to use at ``now`` (both time.monotonic())."""
    return now - fix.received <= STALE_S  # STALE_S read now: a test may shorten it


def checksum(body: str) -> str:
    """The two hex digits of a sentence's checksum: XOR of everything between ``$`` and ``*``."""
    value = 0
    for char in body:
        value ^= ord(char)
    return f"{value:02X}"


def hdt_sentence(heading_deg: float, talker: str = "HC") -> str:
    """An HDT sentence (with CR LF) for a true heading, e.g. one computed from the magnetic compass."""
    if not math.isfinite(heading_deg):
        raise InputError(
            QT_TRANSLATE_NOOP("InputField", "heading"),
            QT_TRANSLATE_NOOP("InputError", "{value!r} is not a number"),
            value=heading_deg,
        )
    body = f"{talker}HDT,{heading_deg % 360.0:.1f},T"
    return f"${body}*{checksum(body)}\r\n"


# The talker of a heading computed from a magnetic compass (ours, or another program's like it).
COMPUTED_TALKER = "HC"


def true_from_compass(
    fix: HeadingFix, model: DeviationModel, variation_deg: float | None = None
) -> float:
    """The true heading from a transmitting magnetic compass through the card.

    T = C + δ(C) + variation, with C the compass (sensor) heading of an HDG
    sentence and δ(C) the card's exact deviation at it (eqs. 1, 4 solved by
    compass heading, :meth:`DeviationModel.deviation_by_compass`). HDG's own
    deviation field is not used — the card is what was adjusted and checked;
    HDM is refused: it says "magnetic", i.e. already corrected by the
    compass itself, and would be corrected twice. The variation is HDG's own
    if it sends one, else ``variation_deg``; with neither, InputError.

    >>> from compass_gui.core.coefficients import ExactCoefficients
    >>> model = DeviationModel(ExactCoefficients(0.0, 0.0, 0.0, 0.0, 0.0))
    >>> true_from_compass(HeadingFix("magnetic", 90.0, 0.0, "HC", "HDG"), model, 5.0)
    95.0
    """
    if fix.kind != "magnetic" or fix.sentence != "HDG":
        raise InputError(
            QT_TRANSLATE_NOOP("InputField", "heading"),
            QT_TRANSLATE_NOOP(
                "InputError",
                "{sentence} is not a magnetic compass's own heading (HDG): "
                "only that is corrected through the card",
            ),
            sentence=f"{fix.talker}{fix.sentence}",
        )
    variation = fix.variation_deg if fix.variation_deg is not None else variation_deg
    if variation is None or not math.isfinite(variation):
        raise InputError(
            QT_TRANSLATE_NOOP("InputField", "variation"),
            QT_TRANSLATE_NOOP(
                "InputError",
                "no variation: the compass sends none and none is known for the ship's position",
            ),
        )
    deviation, _ = model.deviation_by_compass(fix.heading_deg)
    return (fix.heading_deg + float(deviation) + variation) % 360.0


def split_datagram(data: bytes) -> list[bytes]:
    """The sentences of one UDP datagram or serial chunk: without the 450 header, one per line."""
    if data.startswith(HEADER_61162_450):
        data = data[len(HEADER_61162_450) :]
    lines = (line.strip(b"\r\n\t \x00") for line in data.split(b"\n"))
    return [line for line in lines if line]


def _text(data: bytes | str) -> str:
    """The sentence as text, without the 450 header and any tag block (``\\s:GP0001*5A\\``)."""
    if isinstance(data, bytes):
        if data.startswith(HEADER_61162_450):
            data = data[len(HEADER_61162_450) :]
        try:
            text = data.decode("ascii")
        except UnicodeDecodeError:
            raise NmeaError(
                _NMEA,
                QT_TRANSLATE_NOOP(
                    "InputError", "not text (bytes that are not ASCII): wrong baud rate?"
                ),
            ) from None
    else:
        text = data.removeprefix(HEADER_61162_450.decode("ascii"))
        if not text.isascii():
            raise NmeaError(
                _NMEA, QT_TRANSLATE_NOOP("InputError", "not ASCII text: wrong baud rate?")
            )
    text = text.strip("\r\n\t \x00")
    while text.startswith("\\"):  # tag blocks: their time and source are not used here
        end = text.find("\\", 1)
        if end < 0:
            raise NmeaError(
                _NMEA, QT_TRANSLATE_NOOP("InputError", "a tag block (\\…\\) without its end")
            )
        text = text[end + 1 :].lstrip()
    return text


def parse_sentence(data: bytes | str, received: float) -> HeadingFix | PositionFix | TimeFix | None:
    """One sentence as a fix; None for sentences not used here; NmeaError if it cannot be used.

    ``received`` is time.monotonic() when it came. Used: HDT, THS, HDG, HDM,
    RMC, GGA, ZDA from any talker; others (GSV, VTG, AIS's ``!AIVDM``,
    proprietary ``$P…``) give None without being checked.
    """
    text = _text(data)
    if not text or text.startswith("!"):
        return None  # an empty line, or AIS and other encapsulated data
    if not text.startswith("$"):
        raise NmeaError(
            _NMEA,
            QT_TRANSLATE_NOOP("InputError", "not an NMEA sentence (no $ at the start): {text}"),
            text=_shown(text),
        )
    if len(text) > _LONGEST:
        raise NmeaError(
            _NMEA,
            QT_TRANSLATE_NOOP("InputError", "{length} characters: far too long for a sentence"),
            length=len(text),
        )
    address = text[1:].split(",", 1)[0].split("*", 1)[0]
    if len(address) != 5 or address.startswith("P") or not address.isalnum():
        return None  # proprietary or not a standard address: nothing of ours
    talker, sentence = address[:2], address[2:]
    if sentence not in _USED:
        return None
    if "*" not in text:
        raise NmeaError(
            address,
            QT_TRANSLATE_NOOP(
                "InputError", "no checksum (*hh at the end): the sentence may be cut"
            ),
        )
    message = _decode(text, address)
    fields = text[1:].split("*", 1)[0].split(",")[1:]
    try:
        if sentence in _HEADINGS:
            return _heading(message, talker, sentence, address, received)
        if sentence == "ZDA":
            return _zda(message, address, received)
        return _position(message, fields, sentence, address, received)
    except NmeaError:
        raise
    except InputError as error:  # Position refused the numbers
        raise NmeaError.because(address, error) from None


def _shown(text: str) -> str:
    return repr(text if len(text) <= 40 else text[:40] + "…")


def _decode(text: str, address: str) -> Any:
    """pynmeagps's message: checksum checked, fields decoded."""
    from pynmeagps import (  # type: ignore[import-untyped]  # imported when first needed
        NMEAMessageError,
        NMEAParseError,
        NMEAReader,
        NMEATypeError,
    )
    from pynmeagps.nmeatypes_core import VALCKSUM  # type: ignore[import-untyped]

    try:
        message = NMEAReader.parse(text.encode("ascii"), validate=VALCKSUM)
    except NMEAParseError:
        sent = text.rsplit("*", 1)[1].strip()
        body = text[1:].split("*", 1)[0]
        raise NmeaError(
            address,
            QT_TRANSLATE_NOOP(
                "InputError", "bad checksum *{sent} (should be *{right}): the data are damaged"
            ),
            sent=sent,
            right=checksum(body),
        ) from None
    except (NMEATypeError, NMEAMessageError, ValueError, TypeError, IndexError) as error:
        # NMEATypeError: a field that is not of its type ("27x.5" for a heading)
        raise NmeaError(
            address, QT_TRANSLATE_NOOP("InputError", "malformed: {error}"), error=str(error)
        ) from None
    if message is None:
        raise NmeaError(address, QT_TRANSLATE_NOOP("InputError", "malformed sentence"))
    return message


def _number(message: Any, name: str) -> float | None:
    value = getattr(message, name, "")
    if isinstance(value, float | int) and not isinstance(value, bool):
        return float(value) if math.isfinite(value) else None
    return None


def _heading_value(message: Any, name: str, address: str) -> float:
    value = _number(message, name)
    if value is None:
        raise NmeaError(
            address,
            QT_TRANSLATE_NOOP(
                "InputError", "no heading (its field is empty): the instrument has none to give"
            ),
        )
    if not 0.0 <= value <= 360.0:
        raise NmeaError(
            address,
            QT_TRANSLATE_NOOP("InputError", "heading {value:g} is not between 0 and 360"),
            value=value,
        )
    return value % 360.0 + 0.0


def _signed(message: Any, name: str, hemisphere: str) -> float | None:
    """A deviation or variation with its E/W letter, easterly +; None if absent or not readable."""
    value = _number(message, name)
    letter = getattr(message, hemisphere, "")
    if value is None or value < 0.0 or value > 180.0 or letter not in ("E", "W"):
        return None
    return value if letter == "E" else -value


def _heading(message: Any, talker: str, sentence: str, address: str, received: float) -> HeadingFix:
    if sentence == "HDT":
        unit = getattr(message, "headingTu", "")
        if unit not in ("T", ""):
            raise NmeaError(
                address,
                QT_TRANSLATE_NOOP("InputError", "unit {unit!r}: an HDT heading is true (T)"),
                unit=unit,
            )
        heading = _heading_value(message, "headingT", address)
        return HeadingFix("true", heading, received, talker, sentence)
    if sentence == "THS":
        mode = getattr(message, "mi", "")
        if mode not in _THS_MODES:
            raise NmeaError(address, _THS_REFUSED.get(mode, _THS_UNKNOWN), mode=mode)
        heading = _heading_value(message, "headt", address)
        return HeadingFix("true", heading, received, talker, sentence)
    if sentence == "HDM":
        unit = getattr(message, "headingMag", "")
        if unit not in ("M", ""):
            raise NmeaError(
                address,
                QT_TRANSLATE_NOOP("InputError", "unit {unit!r}: an HDM heading is magnetic (M)"),
                unit=unit,
            )
        heading = _heading_value(message, "headingM", address)
        return HeadingFix("magnetic", heading, received, talker, sentence)
    heading = _heading_value(message, "headingM", address)  # HDG: the sensor's own heading
    return HeadingFix(
        "magnetic",
        heading,
        received,
        talker,
        sentence,
        deviation_deg=_signed(message, "deviation", "deviationEW"),
        variation_deg=_signed(message, "variation", "variationEW"),
    )


def _coordinate(value: Any, raw: str, letter: Any, letters: str, what: str, address: str) -> float:
    empty, minutes, hemisphere = _COORDINATE_REFUSED[what]
    if not isinstance(value, float):
        raise NmeaError(address, empty)
    dot = raw.find(".")
    if dot >= 2 and not 0.0 <= float(raw[dot - 2 :]) < 60.0:
        raise NmeaError(address, minutes, raw=raw)
    if letter not in letters:
        raise NmeaError(address, hemisphere)
    return -abs(value) if letter in "SW" else abs(value)  # pynmeagps may have signed it


def _position(
    message: Any, fields: list[str], sentence: str, address: str, received: float
) -> PositionFix:
    if sentence == "RMC":
        status = getattr(message, "status", "")
        if status != "A":
            if not status:
                raise NmeaError(
                    address,
                    QT_TRANSLATE_NOOP("InputError", "no valid position (status empty, not A)"),
                )
            raise NmeaError(
                address,
                QT_TRANSLATE_NOOP("InputError", "no valid position (status {status}, not A)"),
                status=status,
            )
        if getattr(message, "posMode", "") == "N" or getattr(message, "navStatus", "") == "V":
            raise NmeaError(
                address,
                QT_TRANSLATE_NOOP("InputError", "no valid position (the receiver says: no fix)"),
            )
        at = 2  # the latitude's field
    else:
        quality = getattr(message, "quality", "")
        if not isinstance(quality, int) or quality == 0:
            if not quality:
                raise NmeaError(
                    address,
                    QT_TRANSLATE_NOOP("InputError", "no valid position (fix quality empty)"),
                )
            raise NmeaError(
                address,
                QT_TRANSLATE_NOOP("InputError", "no valid position (fix quality {quality})"),
                quality=quality,
            )
        at = 1
    raw = fields + ["", "", "", "", ""]
    lat = _coordinate(message.lat, raw[at], message.NS, "NS", "latitude", address)
    lon = _coordinate(message.lon, raw[at + 2], message.EW, "EW", "longitude", address)
    utc = None
    if sentence == "RMC":
        day, clock = getattr(message, "date", ""), getattr(message, "time", "")
        if isinstance(day, dt.date) and isinstance(clock, dt.time):
            utc = dt.datetime.combine(day, clock, tzinfo=dt.UTC)
    return PositionFix(Position(lat, lon), utc, received, sentence)


def _zda(message: Any, address: str, received: float) -> TimeFix:
    clock = getattr(message, "time", "")
    year: Any = getattr(message, "year", "")
    month: Any = getattr(message, "month", "")
    date: Any = getattr(message, "day", "")
    if not (isinstance(clock, dt.time) and all(isinstance(p, int) for p in (year, month, date))):
        raise NmeaError(
            address, QT_TRANSLATE_NOOP("InputError", "no date and time (a field is empty)")
        )
    try:
        day = dt.date(year, month, date)
    except (ValueError, OverflowError) as error:
        raise NmeaError(
            address, QT_TRANSLATE_NOOP("InputError", "not a real date: {error}"), error=str(error)
        ) from None
    if not 1980 <= day.year <= 2100:
        raise NmeaError(
            address,
            QT_TRANSLATE_NOOP("InputError", "the year {year} cannot be today's"),
            year=day.year,
        )
    return TimeFix(dt.datetime.combine(day, clock, tzinfo=dt.UTC), received, "ZDA")
