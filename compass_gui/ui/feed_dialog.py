"""Tools → Heading feed…: where the ship's NMEA comes from, and what is coming in now.

The source (off, UDP port, serial port and baud) is kept in the log's
settings; Apply or OK starts the feed on it at once. The live values show
each value's age, so a gyro that went quiet is seen before a reading is taken.

Nothing here imports QtNetwork or pynmeagps at the top: the window imports
this module to start the feed after its first paint, and the feed's module
(which brings them) is imported only then.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import TYPE_CHECKING

from PySide6.QtCore import QCoreApplication, QEvent, QObject, Qt, QTimer
from PySide6.QtGui import QHideEvent, QShowEvent
from PySide6.QtWidgets import (
    QAbstractButton,
    QCheckBox,
    QComboBox,
    QDialog,
    QDialogButtonBox,
    QFormLayout,
    QGroupBox,
    QLabel,
    QLineEdit,
    QSpinBox,
    QVBoxLayout,
    QWidget,
)

from compass_gui.core.angles import format_deviation, format_heading
from compass_gui.core.errors import error_text
from compass_gui.core.i18n import format_text
from compass_gui.core.position import format_position, format_utc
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
from compass_gui.survey.workspace import StoreError

if TYPE_CHECKING:
    from compass_gui.core.nmea import HeadingFix
    from compass_gui.survey.workspace import Workspace
    from compass_gui.ui.nmea_feed import HeadingFeed

__all__ = ["FeedDialog", "show_feed_dialog", "start_feed_after_first_paint"]


def _age(received: float, now: float) -> str:
    age = max(now - received, 0.0)
    if age < 60:
        return format_text(QCoreApplication.translate("FeedDialog", "{age:.1f} s ago"), age=age)
    return format_text(
        QCoreApplication.translate("FeedDialog", "{minutes:.0f} min ago"), minutes=age / 60
    )


class FeedDialog(QDialog):
    """The feed's source, its live values and its status."""

    def __init__(
        self, workspace: Workspace, feed: HeadingFeed, parent: QWidget | None = None
    ) -> None:
        super().__init__(parent)
        self.workspace = workspace
        self.feed = feed
        self.setWindowTitle(self.tr("Heading feed"))

        self.source = QComboBox()
        for text, code in (
            (self.tr("Off"), "off"),
            (self.tr("UDP (the bridge network)"), "udp"),
            (self.tr("Serial port"), "serial"),
        ):
            self.source.addItem(text, code)
        self.udp_port = QSpinBox()
        self.udp_port.setRange(1, 65535)
        self.udp_address = QLineEdit()
        self.udp_address.setToolTip(
            self.tr("0.0.0.0 listens on every network; 239.192.0.x joins an IEC 61162-450 group")
        )
        self.serial_port = QComboBox()
        self.serial_port.setEditable(True)  # a port not listed (a pty, a USB adapter) is typed
        self.serial_port.addItems(_serial_ports())
        self.baud = QComboBox()
        for rate in FEED_SERIAL_BAUD.choices:
            self.baud.addItem(str(rate), rate)

        self.source.setCurrentIndex(max(self.source.findData(workspace.setting(FEED_SOURCE)), 0))
        self.udp_port.setValue(workspace.setting(FEED_UDP_PORT))
        self.udp_address.setText(workspace.setting(FEED_UDP_ADDRESS))
        self.serial_port.setCurrentText(workspace.setting(FEED_SERIAL_PORT))
        self.baud.setCurrentIndex(max(self.baud.findData(workspace.setting(FEED_SERIAL_BAUD)), 0))

        form = QFormLayout()
        form.addRow(self.tr("&Source:"), self.source)
        form.addRow(self.tr("UDP &port:"), self.udp_port)
        form.addRow(self.tr("Listen on &address:"), self.udp_address)
        form.addRow(self.tr("Serial p&ort:"), self.serial_port)
        form.addRow(self.tr("&Baud rate:"), self.baud)
        self.source.currentIndexChanged.connect(self._enable)

        live = QGroupBox(self.tr("Coming in now"))
        values = QFormLayout(live)
        self.true_heading = self._value()
        self.magnetic_heading = self._value()
        self.position = self._value()
        self.utc = self._value()
        values.addRow(self.tr("True heading (gyro, satellite compass):"), self.true_heading)
        values.addRow(self.tr("Magnetic heading (transmitting compass):"), self.magnetic_heading)
        values.addRow(self.tr("Position:"), self.position)
        values.addRow(self.tr("UTC:"), self.utc)
        self.status = self._value()
        self.status.setWordWrap(True)
        self.status.setText(feed.status_text)
        feed.status.connect(self.status.setText)
        values.addRow(self.tr("Status:"), self.status)

        # sending the corrected heading: off unless ticked, and said plainly what it is
        send = QGroupBox(self.tr("Send the corrected heading (for an ECDIS or autopilot)"))
        sending = QFormLayout(send)
        self.send = QCheckBox(
            self.tr(
                "Send a true heading (HDT, talker HC) computed from the magnetic compass's "
                "HDG through the card shown — for when the gyro fails"
            )
        )
        self.send.setChecked(bool(workspace.setting(FEED_SEND)))
        self.send_address = QLineEdit(workspace.setting(FEED_SEND_ADDRESS))
        self.send_port = QSpinBox()
        self.send_port.setRange(1, 65535)
        self.send_port.setValue(workspace.setting(FEED_SEND_PORT))
        self.send_status = self._value()
        self.send_status.setWordWrap(True)
        sending.addRow(self.send)
        sending.addRow(self.tr("To a&ddress:"), self.send_address)
        sending.addRow(self.tr("UDP port to se&nd to:"), self.send_port)
        sending.addRow(self.tr("Sending:"), self.send_status)
        self.send.toggled.connect(self._enable)

        self.message = self._value()
        self.message.setWordWrap(True)
        self.buttons = QDialogButtonBox(
            QDialogButtonBox.StandardButton.Ok
            | QDialogButtonBox.StandardButton.Apply
            | QDialogButtonBox.StandardButton.Close
        )
        self.buttons.accepted.connect(self._ok)
        self.buttons.rejected.connect(self.reject)
        self.buttons.clicked.connect(self._clicked)

        layout = QVBoxLayout(self)
        layout.addLayout(form)
        layout.addWidget(live)
        layout.addWidget(send)
        layout.addWidget(self.message)
        layout.addWidget(self.buttons)

        self._timer = QTimer(self)
        self._timer.setInterval(250)  # the ages tick; a gyro's HDT comes 1–10 times a second
        self._timer.timeout.connect(self.refresh)
        self._enable()
        self.refresh()

    def _value(self) -> QLabel:
        label = QLabel("—")
        label.setTextFormat(Qt.TextFormat.PlainText)  # a status may quote what came in
        label.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        return label

    def _enable(self) -> None:
        code = self.source.currentData()
        for field in (self.udp_port, self.udp_address):
            field.setEnabled(code == "udp")
        for combo in (self.serial_port, self.baud):
            combo.setEnabled(code == "serial")
        for field in (self.send_address, self.send_port):
            field.setEnabled(self.send.isChecked())

    def showEvent(self, event: QShowEvent) -> None:  # noqa: N802 - Qt's name
        super().showEvent(event)
        self.source.setFocus(Qt.FocusReason.ActiveWindowFocusReason)  # the first field
        self._timer.start()

    def hideEvent(self, event: QHideEvent) -> None:  # noqa: N802 - Qt's name
        self._timer.stop()
        super().hideEvent(event)

    # --- the live values ------------------------------------------------------------------

    def refresh(self) -> None:
        now = time.monotonic()
        self.true_heading.setText(self._heading_text(self.feed.last_heading("true"), now))
        self.magnetic_heading.setText(self._heading_text(self.feed.last_heading("magnetic"), now))
        position = self.feed.last_position()
        if position is None:
            self.position.setText("—")
        else:
            used = self.feed.latest_position() is not None
            self.position.setText(
                f"{format_position(position.position)}  ({position.sentence}, "
                f"{_age(position.received, now)}{'' if used else self._too_old()})"
            )
        clock = self.feed.latest_time()
        self.utc.setText("—" if clock is None else f"{format_utc(clock.utc)}  ({clock.sentence})")

    def _too_old(self) -> str:
        return self.tr(" — too old to use")

    def _heading_text(self, fix: HeadingFix | None, now: float) -> str:
        if fix is None:
            return "—"
        used = self.feed.latest_heading(fix.kind) is not None
        extra = ""
        if fix.deviation_deg is not None:
            extra += format_text(
                self.tr("; deviation {value}"),
                value=format_deviation(fix.deviation_deg, style="letter"),
            )
        if fix.variation_deg is not None:
            extra += format_text(
                self.tr("; variation {value}"),
                value=format_deviation(fix.variation_deg, style="letter"),
            )
        return (
            f"{format_heading(fix.heading_deg)}  ({fix.talker}{fix.sentence}, "
            f"{_age(fix.received, now)}{extra}{'' if used else self._too_old()})"
        )

    # --- applying -------------------------------------------------------------------------

    def problem(self) -> str:
        """What is wrong with the source chosen, or ''."""
        code = self.source.currentData()
        if code == "serial" and not self.serial_port.currentText().strip():
            return self.tr("Give the serial port, like /dev/ttyUSB0 or COM3.")
        if code == "udp" and not _is_address(self.udp_address.text().strip()):
            return format_text(
                self.tr("{address!r} is not an IP address; 0.0.0.0 listens on every network."),
                address=self.udp_address.text(),
            )
        if self.send.isChecked() and not _is_address(self.send_address.text().strip()):
            return format_text(
                self.tr("{address!r} is not an IP address to send the heading to."),
                address=self.send_address.text(),
            )
        return ""

    def apply(self) -> bool:
        """Keep the source in the log and start the feed on it; False (and why) if it cannot."""
        problem = self.problem()
        self.message.setText(problem)
        if problem:
            return False
        from compass_gui.ui.nmea_feed import start_source

        source = str(self.source.currentData())
        port, address = self.udp_port.value(), self.udp_address.text().strip() or "0.0.0.0"
        if not _is_address(address):  # only checked for UDP: the one kept stays, not this
            address = self.workspace.setting(FEED_UDP_ADDRESS)
        serial_port, baud = self.serial_port.currentText().strip(), int(self.baud.currentData())
        try:
            self.workspace.set_setting(FEED_SOURCE, source)
            self.workspace.set_setting(FEED_UDP_PORT, port)
            self.workspace.set_setting(FEED_UDP_ADDRESS, address)
            self.workspace.set_setting(FEED_SERIAL_PORT, serial_port)
            self.workspace.set_setting(FEED_SERIAL_BAUD, baud)
            self.workspace.set_setting(FEED_SEND, int(self.send.isChecked()))
            self.workspace.set_setting(FEED_SEND_ADDRESS, self.send_address.text().strip())
            self.workspace.set_setting(FEED_SEND_PORT, self.send_port.value())
        except (ValueError, StoreError) as error:
            # the feed starts all the same; only the next start-up will not know
            self.message.setText(
                format_text(self.tr("Not kept in the log: {why}"), why=error_text(error))
            )
        start_source(self.feed, source, port, address, serial_port, baud)
        self._apply_sending()
        self.refresh()
        return True

    def _apply_sending(self) -> None:
        from compass_gui.ui.nmea_feed import existing_sender, shared_sender

        if not self.send.isChecked():
            sender = existing_sender()
            if sender is not None:
                sender.stop()
            return
        sender = shared_sender()
        window = self.parent()
        context = getattr(window, "context", None)  # the card shown in the main window
        if context is not None:
            label = format_text(
                self.tr("card {number} of {date}"),
                number=context.number,
                date=context.card.issued.isoformat(),
            )
            sender.set_card(context.model, label)
        if not getattr(self, "_listening_to_sender", False):
            sender.status.connect(self.send_status.setText)
            self._listening_to_sender = True
        sender.start(self.send_address.text().strip(), self.send_port.value())
        self.send_status.setText(sender.status_text)

    def _ok(self) -> None:
        if self.apply():
            self.accept()

    def _clicked(self, button: QAbstractButton) -> None:
        if self.buttons.buttonRole(button) == QDialogButtonBox.ButtonRole.ApplyRole:
            self.apply()


def _is_address(text: str) -> bool:
    """A whole IPv4 address (four numbers) or an IPv6 one.

    Not QHostAddress: it takes the old short forms too, so "192.168.1", typed
    half-way, would be 192.168.0.1 — another machine, without a word.
    """
    parts = text.split(".")
    if len(parts) == 4 and all(p.isdigit() and int(p) <= 255 for p in parts):
        return True
    return ":" in text and all(c in "0123456789abcdefABCDEF:." for c in text)  # IPv6


def _serial_ports() -> list[str]:
    """The serial ports the system lists (a USB adapter, COM3); empty if it cannot say."""
    try:
        from serial.tools.list_ports import comports  # type: ignore[import-untyped]

        return sorted(port.device for port in comports())
    except Exception:  # noqa: BLE001 - a port list is a convenience; typing the port still works
        return []


def show_feed_dialog(window: QWidget, workspace: Workspace) -> FeedDialog:
    """The feed's dialog beside the window (one at a time; left open while a swing goes on)."""
    from compass_gui.ui.nmea_feed import shared_feed

    dialog = window.findChild(FeedDialog)
    if dialog is None:
        dialog = FeedDialog(workspace, shared_feed(), window)
    if dialog.isVisible():  # open behind the window: brought to the front
        dialog.raise_()
        dialog.activateWindow()
    dialog.show()
    return dialog


class _AfterFirstPaint(QObject):
    def __init__(self, window: QWidget, run: Callable[[], None]) -> None:
        super().__init__(window)
        self._run = run

    def eventFilter(self, watched: QObject, event: QEvent) -> bool:  # noqa: N802 - Qt's name
        if event.type() == QEvent.Type.Paint:
            watched.removeEventFilter(self)
            QTimer.singleShot(0, self, self._start)
        return False

    def _start(self) -> None:
        self._run()
        self.deleteLater()


def start_feed_after_first_paint(window: QWidget, workspace: Workspace) -> None:
    """Start the feed as the log's settings say once the window is on the screen."""

    def start() -> None:
        from compass_gui.ui.nmea_feed import apply_settings  # QtNetwork, pynmeagps: now

        apply_settings(workspace)

    window.installEventFilter(_AfterFirstPaint(window, start))
