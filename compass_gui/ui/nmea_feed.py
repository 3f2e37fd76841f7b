"""The ship's heading feed: NMEA 0183 from the bridge network (UDP) or a serial line.

One :class:`HeadingFeed` per application (:func:`shared_feed`) listens and
keeps the latest heading of each kind, the position and the time; a wizard
asks :meth:`HeadingFeed.latest_heading` when the user takes a reading, and
gets None for a value older than :data:`compass_gui.core.nmea.STALE_S`.

Imported only when the feed is wanted (the window starts without QtNetwork
and pynmeagps when it is off). UDP is a QUdpSocket in the GUI thread, bound
shared, so that the ECDIS's or another program's listener on the same PC
keeps working; serial is pyserial in a worker thread (QtSerialPort is not in
PySide6-Essentials), its bytes handed to the GUI thread by a queued signal.
"""

from __future__ import annotations

import datetime as dt
import threading
import time
from typing import TYPE_CHECKING, Literal

from PySide6.QtCore import QCoreApplication, QObject, Qt, QTimer, Signal, Slot
from PySide6.QtNetwork import QAbstractSocket, QHostAddress, QUdpSocket

from compass_gui.core import nmea
from compass_gui.core.errors import InputError, error_text
from compass_gui.core.i18n import format_text
from compass_gui.core.nmea import HeadingFix, NmeaError, PositionFix, TimeFix
from compass_gui.core.settings import (
    FEED_SEND,
    FEED_SEND_ADDRESS,
    FEED_SEND_PORT,
    FEED_SERIAL_BAUD,
    FEED_SERIAL_PORT,
    FEED_SOURCE,
    FEED_UDP_ADDRESS,
    FEED_UDP_PORT,
)

if TYPE_CHECKING:
    from compass_gui.core.model import DeviationModel
    from compass_gui.survey.workspace import Workspace

__all__ = [
    "NO_DATA_S",
    "HeadingFeed",
    "HeadingSender",
    "apply_settings",
    "existing_sender",
    "shared_feed",
    "shared_sender",
    "start_source",
]

NO_DATA_S = 5.0  # silent this long, the status says so
_REPEAT_S = 1.0  # the same problem is not reported again within this
_LONGEST_LINE = 4096  # bytes without a line end: noise (a wrong baud rate), not NMEA


class HeadingFeed(QObject):
    """Listens to one source at a time; emits each fix, and its state in words."""

    heading = Signal(object)  # HeadingFix
    position = Signal(object)  # PositionFix
    clock = Signal(object)  # TimeFix, from ZDA or RMC
    status = Signal(str)
    _serial_data = Signal(int, bytes)  # from the worker thread: (its generation, bytes)
    _serial_state = Signal(int, str)  # from the worker thread: (its generation, why it stopped)

    def __init__(self, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self._socket: QUdpSocket | None = None
        self._stop_reading: threading.Event | None = None
        self._reader: threading.Thread | None = None
        self._generation = 0  # a stopped reader's bytes still queued are dropped by this
        self._source = ""
        self._headings: dict[str, HeadingFix] = {}
        self._position: PositionFix | None = None
        self._time: TimeFix | None = None
        self._started = 0.0
        self._last_data: float | None = None
        self._silence_reported = 0.0
        self._seen: set[str] = set()
        self._last_problem = ("", 0.0)
        self.status_text = self.tr("heading feed off")
        self.problems = 0
        # explicitly queued: the worker thread emits, the slots run in the GUI thread
        self._serial_data.connect(self._on_serial_data, Qt.ConnectionType.QueuedConnection)
        self._serial_state.connect(self._on_serial_state, Qt.ConnectionType.QueuedConnection)
        self._watchdog = QTimer(self)
        self._watchdog.setInterval(1000)
        self._watchdog.timeout.connect(self._check_silence)

    # --- sources ---------------------------------------------------------------------------

    @property
    def source(self) -> str:
        """The source in words ("UDP 10110", "serial /dev/ttyUSB0 at 4800 baud"); "" when off."""
        return self._source

    @property
    def running(self) -> bool:
        return bool(self._source)

    def start_udp(self, port: int = 10110, address: str = "0.0.0.0") -> bool:
        """Listen for datagrams on ``port`` (shared with other listeners); False if it cannot.

        ``address`` is the interface's address, or an IEC 61162-450 multicast
        group (239.192.0.x), which is joined.
        """
        self.stop()
        host = QHostAddress(address)
        if host.isNull() or not 1 <= port <= 65535:
            self._say(
                format_text(
                    self.tr("cannot listen: {address} port {port} is not an address and port"),
                    address=address,
                    port=port,
                )
            )
            return False
        group = host if host.isMulticast() else None
        socket = QUdpSocket(self)
        mode = QAbstractSocket.BindFlag.ShareAddress | QAbstractSocket.BindFlag.ReuseAddressHint
        bound_to = QHostAddress(QHostAddress.SpecialAddress.AnyIPv4) if group else host
        if not socket.bind(bound_to, port, mode):
            self._say(
                format_text(
                    self.tr("cannot listen on UDP {port}: {why}"),
                    port=port,
                    why=socket.errorString(),
                )
            )
            socket.deleteLater()
            return False
        if group is not None and not socket.joinMulticastGroup(group):
            self._say(
                format_text(
                    self.tr("cannot join the multicast group {group}: {why}"),
                    group=address,
                    why=socket.errorString(),
                )
            )
            socket.deleteLater()
            return False
        socket.readyRead.connect(self._read_udp)
        self._socket = socket
        self._begin(f"UDP {port}" + (f" ({address})" if address not in ("0.0.0.0", "") else ""))
        return True

    def start_serial(self, port: str, baud: int = 4800) -> None:
        """Read ``port`` at ``baud`` in a worker thread; the status says if it cannot be opened."""
        self.stop()
        stop = threading.Event()
        generation = self._generation
        reader = threading.Thread(
            target=self._read_serial,
            args=(generation, port, baud, stop),
            name=f"nmea-serial-{port}",
            daemon=True,  # a serial read never holds the application open
        )
        self._stop_reading, self._reader = stop, reader
        self._begin(format_text(self.tr("serial {port} at {baud} baud"), port=port, baud=baud))
        reader.start()

    def stop(self) -> None:
        """Stop listening; the values kept become stale by themselves."""
        self._generation += 1
        if self._socket is not None:
            self._socket.close()
            self._socket.deleteLater()
            self._socket = None
        if self._stop_reading is not None and self._reader is not None:
            self._stop_reading.set()
            self._reader.join(timeout=2.0)  # it looks at the event at least every 0.2 s
        self._stop_reading = self._reader = None
        self._watchdog.stop()
        if self._source:
            self._source = ""
            self._say(self.tr("heading feed off"))

    # --- the latest values -------------------------------------------------------------------

    def latest_heading(self, kind: Literal["true", "magnetic"]) -> HeadingFix | None:
        """The latest heading of this kind, None if there is none younger than STALE_S."""
        fix = self._headings.get(kind)
        return fix if fix is not None and nmea.fresh(fix, time.monotonic()) else None

    def latest_position(self) -> PositionFix | None:
        """The latest position, None if there is none younger than STALE_S."""
        fix = self._position
        return fix if fix is not None and nmea.fresh(fix, time.monotonic()) else None

    def latest_time(self) -> TimeFix | None:
        """The latest UTC from ZDA or RMC, None if there is none younger than STALE_S."""
        fix = self._time
        return fix if fix is not None and nmea.fresh(fix, time.monotonic()) else None

    def last_heading(self, kind: Literal["true", "magnetic"]) -> HeadingFix | None:
        """The last heading of this kind however old (to show its age; never to use)."""
        return self._headings.get(kind)

    def last_position(self) -> PositionFix | None:
        """The last position however old (to show its age; never to use)."""
        return self._position

    def take(self, data: bytes, origin: str) -> None:
        """Read a datagram's or a serial chunk's sentences (public for a test or a replay)."""
        now = time.monotonic()
        self._last_data = now
        for line in nmea.split_datagram(data):
            try:
                fix = nmea.parse_sentence(line, now)
            except NmeaError as error:
                self._problem(error, origin)
                continue
            if fix is None:
                continue
            if isinstance(fix, HeadingFix):
                if fix.kind == "true" and fix.talker == nmea.COMPUTED_TALKER:
                    # a true heading computed from a magnetic compass (perhaps our own, sent
                    # back): never a gyro's, never the reference a deviation is found from
                    self._receiving(
                        format_text(
                            self.tr("{sentence} (computed, not used)"),
                            sentence=fix.talker + fix.sentence,
                        )
                    )
                    continue
                self._headings[fix.kind] = fix
                self._receiving(fix.talker + fix.sentence)
                self.heading.emit(fix)
            elif isinstance(fix, PositionFix):
                self._position = fix
                self._receiving(fix.sentence)
                self.position.emit(fix)
                if fix.utc is not None:
                    self._time = TimeFix(fix.utc, fix.received, fix.sentence)
                    self.clock.emit(self._time)
            else:
                self._time = fix
                self._receiving(fix.sentence)
                self.clock.emit(fix)

    # --- inside ------------------------------------------------------------------------------

    def _begin(self, source: str) -> None:
        self._source = source
        self._started = time.monotonic()
        self._last_data = None
        self._silence_reported = 0.0
        self._seen = set()
        self._watchdog.start()
        self._say(format_text(self.tr("listening on {source}"), source=source))

    def _say(self, text: str) -> None:
        self.status_text = text
        self.status.emit(text)

    def _receiving(self, sentence: str) -> None:
        """Say what is coming in when it starts, when a new sentence joins, or after a silence."""
        if sentence in self._seen and not self._silence_reported:
            return
        self._seen.add(sentence)
        self._silence_reported = 0.0
        self._say(
            format_text(
                self.tr("receiving {sentences} on {source}"),
                sentences=", ".join(sorted(self._seen)),
                source=self._source,
            )
        )

    def _problem(self, error: NmeaError, origin: str) -> None:
        self.problems += 1
        text = format_text(
            self.tr("{why} — {sentence} from {origin}"),
            why=error.translated_message(),
            sentence=error.sentence,
            origin=origin,
        )
        now = time.monotonic()
        last, when = self._last_problem
        if text == last and now - when < _REPEAT_S:
            return  # a gyro's ten sentences a second, all damaged, are one message
        self._last_problem = (text, now)
        self._say(text)

    def _check_silence(self) -> None:
        if not self._source:
            return
        now = time.monotonic()
        silent = now - (self._last_data if self._last_data is not None else self._started)
        # said at 5 s, 10 s, 15 s …: often enough to see, not a message a second
        step = NO_DATA_S * int(silent // NO_DATA_S)
        if step >= NO_DATA_S and step > self._silence_reported:
            self._silence_reported = step
            self._say(
                format_text(
                    self.tr("no data for {seconds:.0f} s on {source}"),
                    seconds=step,
                    source=self._source,
                )
            )

    @Slot()
    def _read_udp(self) -> None:
        socket = self._socket
        while socket is not None and socket.hasPendingDatagrams():
            datagram = socket.receiveDatagram()
            self.take(bytes(datagram.data().data()), datagram.senderAddress().toString())

    @Slot(int, bytes)
    def _on_serial_data(self, generation: int, data: bytes) -> None:
        if generation == self._generation:
            self.take(data, self._source)

    @Slot(int, str)
    def _on_serial_state(self, generation: int, text: str) -> None:
        if generation == self._generation:
            self._watchdog.stop()  # the reason stays on screen, not "no data" over it
            self._say(text)

    def _read_serial(self, generation: int, port: str, baud: int, stop: threading.Event) -> None:
        """The worker thread: lines from the port, handed over whole; never touches a widget."""
        import serial  # type: ignore[import-untyped]  # pyserial, only when a port is read

        try:
            link = serial.Serial(port, baud, timeout=0.2)
        except (serial.SerialException, ValueError, OSError) as error:
            self._serial_state.emit(
                generation,
                format_text(
                    self.tr("cannot open the serial port {port}: {why}"),
                    port=port,
                    why=error_text(error),
                ),
            )
            return
        pending = b""
        with link:
            while not stop.is_set():
                try:
                    chunk = link.read(link.in_waiting or 1)  # waits at most its 0.2 s timeout
                except (serial.SerialException, OSError) as error:
                    self._serial_state.emit(
                        generation,
                        format_text(
                            self.tr("the serial port {port} failed: {why}"),
                            port=port,
                            why=error_text(error),
                        ),
                    )
                    return
                if not chunk:
                    continue
                pending += chunk
                end = pending.rfind(b"\n")
                if end >= 0:
                    self._serial_data.emit(generation, pending[: end + 1])
                    pending = pending[end + 1 :]
                elif len(pending) > _LONGEST_LINE:
                    self._serial_data.emit(generation, pending)  # refused there, said in words
                    pending = b""


class HeadingSender(QObject):
    """Sends the true heading computed from the magnetic compass through the card (HDT, talker HC).

    For an ECDIS or an autopilot when the gyro fails; off unless switched on
    (Tools → Heading feed…). Each fresh HDG from the feed becomes one HDT
    datagram: T = C + δ(C) + variation (:func:`compass_gui.core.nmea.true_from_compass`),
    δ from the card shown in the window, the variation from HDG itself or
    else from the World Magnetic Model at the feed's position. Without a
    card, a variation or an HDG, nothing is sent and :attr:`status` says why.
    """

    status = Signal(str)

    def __init__(self, feed: HeadingFeed, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self.feed = feed
        self.socket: QUdpSocket | None = None
        self.address = QHostAddress("127.0.0.1")
        self.port = 10111
        self.model: DeviationModel | None = None
        self.card_label = ""
        self.sent = 0
        self.last_sentence = ""
        self.status_text = ""
        feed.heading.connect(self._heading)

    @property
    def running(self) -> bool:
        return self.socket is not None

    def set_card(self, model: DeviationModel | None, label: str = "") -> None:
        """The card the deviation is taken from (the card shown); None: nothing is sent."""
        self.model, self.card_label = model, label

    def start(self, address: str, port: int) -> bool:
        host = QHostAddress(address)
        if host.isNull():
            self._say(
                format_text(
                    self.tr("cannot send: {address!r} is not an IP address"), address=address
                )
            )
            return False
        self.stop()
        self.address, self.port = host, port
        self.socket = QUdpSocket(self)
        self._say(
            format_text(
                self.tr("sending HDT to {address}:{port}, from HDG through the card"),
                address=address,
                port=port,
            )
        )
        return True

    def stop(self) -> None:
        if self.socket is not None:
            self.socket.close()
            self.socket.deleteLater()
            self.socket = None
            self._say(self.tr("not sending"))

    def _say(self, text: str) -> None:
        if text != self.status_text:
            self.status_text = text
            self.status.emit(text)

    @Slot(object)
    def _heading(self, fix: HeadingFix) -> None:
        if self.socket is None or fix.kind != "magnetic":
            return
        if self.model is None:
            self._say(
                self.tr("not sending: no card is shown in the window (select the compass's card)")
            )
            return
        try:
            variation = None if fix.variation_deg is not None else self._model_variation()
            heading = nmea.true_from_compass(fix, self.model, variation)
        except InputError as error:  # an HDM, no variation anywhere, a position outside the model
            self._say(format_text(self.tr("not sending: {reason}"), reason=error_text(error)))
            return
        sentence = nmea.hdt_sentence(heading, nmea.COMPUTED_TALKER)
        self.socket.writeDatagram(sentence.encode("ascii"), self.address, self.port)
        self.sent += 1
        self.last_sentence = sentence.strip()
        self._say(
            format_text(
                self.tr("sent {sentence} (card: {card})"),
                sentence=self.last_sentence,
                card=self.card_label or self.tr("the card shown"),
            )
        )

    def _model_variation(self) -> float | None:
        """The World Magnetic Model's declination at the feed's position and date, if it has one."""
        fix = self.feed.latest_position()
        if fix is None:
            return None
        from compass_gui.core.geomag import earth_field  # pygeomag: only when sending

        when = fix.utc or dt.datetime.now(dt.UTC)
        return earth_field(fix.position, when).declination_deg


_shared: HeadingFeed | None = None
_sender: HeadingSender | None = None


def shared_feed() -> HeadingFeed:
    """The application's one feed (made on first use, a child of the application)."""
    global _shared
    if _shared is None:
        application = QCoreApplication.instance()
        _shared = HeadingFeed(application)
        if application is not None:  # the serial worker is stopped before Qt goes away
            application.aboutToQuit.connect(_shared.stop)
    return _shared


def shared_sender() -> HeadingSender:
    """The application's one sender of the corrected heading (made on first use, not sending)."""
    global _sender
    if _sender is None:
        feed = shared_feed()
        _sender = HeadingSender(feed, feed)
    return _sender


def existing_sender() -> HeadingSender | None:
    """The sender if one was made (the window tells it the card shown; it makes none itself)."""
    return _sender


def start_source(
    feed: HeadingFeed, source: str, udp_port: int, udp_address: str, serial_port: str, baud: int
) -> None:
    """Start ``feed`` on ``source`` ("off", "udp" or "serial") with these details."""
    if source == "udp":
        feed.start_udp(udp_port, udp_address)
    elif source == "serial" and serial_port:
        feed.start_serial(serial_port, baud)
    else:
        feed.stop()


def apply_settings(workspace: Workspace, feed: HeadingFeed | None = None) -> HeadingFeed:
    """Start (or stop) ``feed`` — the shared one by default — as the log's settings say."""
    feed = feed or shared_feed()
    start_source(
        feed,
        workspace.setting(FEED_SOURCE),
        workspace.setting(FEED_UDP_PORT),
        workspace.setting(FEED_UDP_ADDRESS),
        workspace.setting(FEED_SERIAL_PORT),
        workspace.setting(FEED_SERIAL_BAUD),
    )
    if workspace.setting(FEED_SEND):
        shared_sender().start(
            workspace.setting(FEED_SEND_ADDRESS), workspace.setting(FEED_SEND_PORT)
        )
    elif _sender is not None:
        _sender.stop()
    return feed
