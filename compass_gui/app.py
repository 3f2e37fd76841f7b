"""compass-gui: the desktop application's entry point.

``compass-gui [--data-dir PATH] [--lang CODE] [--check]``. ``--lang ru`` (or
``pl``, ``en``) shows the program in that language for this start, whatever
the setting says. With ``--check`` the full
application starts on its data folder, and as soon as the main window has
been shown and painted it prints the start-up time and exits 0 (non-zero
with the reason if anything failed). With ``COMPASS_GUI_CHECK_PLOTS=1`` in
the environment it also says whether pyqtgraph had been imported at the first
paint, and exits only once the plots (built after the first paint) exist.
"""

from __future__ import annotations

import time

_STARTED = time.perf_counter()  # before any heavy import

import argparse  # noqa: E402
import os  # noqa: E402
import sys  # noqa: E402
from collections.abc import Sequence  # noqa: E402
from pathlib import Path  # noqa: E402
from typing import TYPE_CHECKING  # noqa: E402

if TYPE_CHECKING:
    from PySide6.QtGui import QIcon

    from compass_gui.ui.main_window import MainWindow

APP_NAME = "compass-gui"
# with --check: say whether pyqtgraph was imported at the first paint, wait for the plots
CHECK_PLOTS = "COMPASS_GUI_CHECK_PLOTS"
ORGANISATION = "compass_gui"


def _process_age() -> float:
    """Seconds since this process started (from /proc where it exists)."""
    try:
        with open("/proc/self/stat", encoding="ascii") as stat:
            start_ticks = int(stat.read().rsplit(")", 1)[1].split()[19])
        with open("/proc/uptime", encoding="ascii") as uptime:
            up = float(uptime.read().split()[0])
        return max(up - start_ticks / os.sysconf("SC_CLK_TCK"), time.perf_counter() - _STARTED)
    except (OSError, ValueError, IndexError):
        return time.perf_counter() - _STARTED


def _parse(argv: Sequence[str] | None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(
        prog=APP_NAME, description="Magnetic compass deviation: the compass log, cards and wizards."
    )
    parser.add_argument(
        "--data-dir",
        type=Path,
        help="folder of the compass log (default: the platform's data folder)",
    )
    parser.add_argument(
        "--lang",
        choices=("en", "ru", "pl"),
        help="the language for this start (default: the setting, else the system's)",
    )
    parser.add_argument(
        "--check",
        action="store_true",
        help="start, wait until the window is painted, print the start-up time, exit",
    )
    return parser.parse_args(argv)


def _headless() -> bool:
    return sys.platform.startswith("linux") and not (
        os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")
    )


def main(argv: Sequence[str] | None = None) -> int:
    args = _parse(argv)
    if _headless() and "QT_QPA_PLATFORM" not in os.environ:
        if not args.check:
            print(
                f"{APP_NAME}: no display (DISPLAY is not set); run it on a desktop, or use compass-cli",
                file=sys.stderr,
            )
            return 2
        os.environ["QT_QPA_PLATFORM"] = "offscreen"

    from PySide6.QtCore import QEvent, QObject, QStandardPaths, QTimer
    from PySide6.QtWidgets import QApplication, QMessageBox

    existing = QApplication.instance()
    app = existing if isinstance(existing, QApplication) else QApplication([sys.argv[0]])
    app.setOrganizationName(ORGANISATION)
    app.setApplicationName(APP_NAME)
    app.setDesktopFileName(APP_NAME)  # Wayland matches the window to compass-gui.desktop
    app.setWindowIcon(application_icon())
    app.setStyle("Fusion")

    folder = args.data_dir or Path(
        QStandardPaths.writableLocation(QStandardPaths.StandardLocation.AppDataLocation)
    )
    try:
        window = build_window(folder, language=args.lang)
    except Exception as error:  # the reason, in words, instead of a traceback
        message = f"{APP_NAME}: {_why_not_started(folder, error)}"
        print(message, file=sys.stderr)
        if not args.check:
            QMessageBox.critical(None, "Compass deviation", message)
        return 1

    if args.check:
        plots = bool(os.environ.get(CHECK_PLOTS))

        class PaintWatch(QObject):
            def eventFilter(self, watched: QObject, event: QEvent) -> bool:  # noqa: N802 - Qt's name
                if event.type() == QEvent.Type.Paint and not getattr(self, "seen", False):
                    self.seen = True
                    if plots:
                        loaded = "pyqtgraph" in sys.modules
                        print(f"{APP_NAME}: pyqtgraph at the first paint: {loaded}")
                    QTimer.singleShot(0, finish)
                return False

        def finish() -> None:
            from compass_gui.ui.language import current_language, loaded_catalogues

            print(f"{APP_NAME}: main window painted in {_process_age():.2f} s")
            catalogues = ", ".join(loaded_catalogues()) or "none"
            print(f"{APP_NAME}: language {current_language()} (translations: {catalogues})")
            if plots:
                wait_for_plots()
                return
            window.close()
            app.quit()

        def wait_for_plots() -> None:
            from compass_gui.ui.lazy_plot import LazyPlot

            if not all(slot.built for slot in window.findChildren(LazyPlot)):
                QTimer.singleShot(10, wait_for_plots)
                return
            _, curve = window.card_view.plot_widget().curve.getData()
            print(
                f"{APP_NAME}: plots built in {_process_age():.2f} s;"
                f" card curve of {0 if curve is None else len(curve)} points"
            )
            window.close()
            app.quit()

        watch = PaintWatch()
        window.installEventFilter(watch)
        QTimer.singleShot(
            20000,
            lambda: (
                print(f"{APP_NAME}: the window was not painted within 20 s", file=sys.stderr),
                app.exit(1),
            ),
        )
    window.show()
    if not args.check:
        QTimer.singleShot(0, lambda: start_notices(window))
    code = app.exec()
    if args.check:
        for notice in start_notices_text(window):
            print(f"{APP_NAME}: {notice}", file=sys.stderr)
    from compass_gui.ui.language import latest_window

    latest_window(window).workspace.log.close()
    return code


def application_icon() -> QIcon:
    """The compass rose of packaging/icon, in every size shipped with the package."""
    from PySide6.QtGui import QIcon

    icon = QIcon()
    folder = Path(__file__).resolve().parent / "resources" / "icons"
    for size in (16, 32, 48, 64, 128, 256):
        path = folder / f"{APP_NAME}-{size}.png"
        if path.is_file():
            icon.addFile(str(path))
    return icon


def _why_not_started(folder: Path, error: Exception) -> str:
    """The reason the log did not open, in one line; the log's own errors already name the file."""
    from compass_gui.store import LogError, LogLockedError

    if isinstance(error, LogError | LogLockedError):
        return str(error)
    return f"cannot open the compass log in {folder}: {error}"


def start_notices_text(window: MainWindow) -> list[str]:
    """What the user must hear about the start: a damaged log set aside, a backup that failed.

    Waits for the backup at start to end.
    """
    workspace = window.workspace
    notices = []
    if not workspace.start_backup_done(wait=120.0):
        notices.append("The backup at start has not ended within two minutes.")
    if workspace.recovery is not None:
        notices.append(workspace.recovery.describe())
    if workspace.start_backup_problem:
        notices.append(workspace.start_backup_problem)
    return notices


def start_notices(window: MainWindow) -> None:
    """Once the window is shown: after damage, offer the backup; a failed backup in the status bar.

    The backup at start runs on its own thread while the window is built and
    shown; its failure is told when it ends.
    """
    from PySide6.QtCore import QTimer

    from compass_gui.ui.backup_dialog import offer_restore_after_damage

    workspace = window.workspace

    def tell_backup() -> None:
        if not workspace.start_backup_done():
            QTimer.singleShot(50, window, tell_backup)
        elif workspace.start_backup_problem:
            window.statusBar().showMessage(workspace.start_backup_problem, 60000)

    tell_backup()
    if workspace.recovery is not None:
        offer_restore_after_damage(window)


def build_window(folder: Path, *, language: str | None = None) -> MainWindow:
    """Open the log (seeding the demonstration on a new one) and build the main window.

    The window is in ``language`` if given, else in the language set in the
    log's settings, else in the system's.
    """
    from compass_gui.core.settings import LANGUAGE, PALETTE
    from compass_gui.survey.workspace import open_workspace
    from compass_gui.ui.language import current_language, install_language, resolve_language

    # before the log opens: a new log's demonstration vessel is written in this language
    install_language(resolve_language("", language))
    workspace = open_workspace(folder, wait_for_backup=False)
    try:
        chosen = resolve_language(workspace.log.setting(LANGUAGE), language)
        if chosen != current_language():
            install_language(chosen)
        from compass_gui.ui.main_window import MainWindow
        from compass_gui.ui.palettes import PaletteManager

        palettes = PaletteManager(workspace.log.setting(PALETTE))
        return MainWindow(workspace, palettes)
    except Exception:
        workspace.log.close()
        raise


def run() -> None:
    """The ``compass-gui`` command: :func:`main`, then out without tearing down what is left.

    By the time main returns the log is closed (every write on disk, a backup
    running at start waited for) and nothing else of ours holds data; the
    interpreter's and Qt's teardown of thousands of objects only made the user
    wait (0.1 s) after the window had gone.
    """
    code = main()
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(code)


if __name__ == "__main__":
    run()
