"""Screenshots of the running application for the README.

    uv run python resources/screenshots/make_screenshots.py

Starts compass-gui on a fresh temporary compass log (so the demonstration
vessel is there), drives it like a user, and saves PNGs beside this script.
Runs offscreen when there is no display; under Xvfb it uses the X server.
"""

from __future__ import annotations

import os
import sys
import tempfile
from pathlib import Path

if not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
    os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")

from PySide6.QtCore import QEventLoop, QTimer  # noqa: E402
from PySide6.QtWidgets import QApplication  # noqa: E402

from compass_gui.app import build_window  # noqa: E402

HERE = Path(__file__).resolve().parent


def settle(milliseconds: int = 150) -> None:
    loop = QEventLoop()
    QTimer.singleShot(milliseconds, loop.quit)
    loop.exec()


def main() -> int:
    app = QApplication.instance() or QApplication(sys.argv[:1])
    app.setStyle("Fusion")
    with tempfile.TemporaryDirectory() as folder:
        window = build_window(Path(folder))
        window.resize(1400, 860)
        window.show()
        settle(300)
        shots = []

        def shoot(name: str) -> None:
            settle()
            path = HERE / f"{name}.png"
            window.grab().save(str(path))
            shots.append(path)

        # the full compensation card: the swing's points and residuals on the curve
        first_card = [data for _, data in window.navigator.items() if data.kind == "card"][-1]
        window.refresh(first_card)
        shoot("main-day")
        window.set_palette("night")
        shoot("main-night")
        window.set_palette("dusk")
        shoot("main-dusk")
        window.set_palette("day")
        window.refresh()
        window.tabs.setCurrentWidget(window.history_view)
        shoot("history-day")
        window.tabs.setCurrentWidget(window.accuracy_view)
        loop = QEventLoop()
        window.accuracy_view.run_monte_carlo(on_finished=loop.quit)
        loop.exec()
        shoot("accuracy-day")
        window.tabs.setCurrentWidget(window.card_view)
        window.close()
        window.workspace.log.close()
    for path in shots:
        print(path.relative_to(HERE.parent.parent))
    return 0


if __name__ == "__main__":
    sys.exit(main())
