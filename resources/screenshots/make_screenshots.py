"""Screenshots of the running application for the README.

    uv run python resources/screenshots/make_screenshots.py

Starts compass-gui on a fresh temporary compass log (so the demonstration
vessel is there), drives it like a user, and saves PNGs beside this script.
Runs offscreen when there is no display; under Xvfb it uses the X server.

    uv run python resources/screenshots/make_screenshots.py --main-only

makes only the main window's (not the printed pages and the wizards), and

    uv run python resources/screenshots/make_screenshots.py --languages

only those in Russian and Polish (the main window, the update wizard, the printed card).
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


def printed_pages(window, folder: Path) -> list[Path]:  # type: ignore[no-untyped-def]
    """The card, the first page of the survey report and the error plot, as PDF pages turned into PNG."""
    import shutil
    import subprocess

    import numpy as np

    from compass_gui.core import InstrumentErrors, monte_carlo_update_errors
    from compass_gui.report.card import card_print, render_card
    from compass_gui.report.figures import error_figure
    from compass_gui.report.page import write_pdf
    from compass_gui.report.survey import render_report

    if shutil.which("pdftoppm") is None:
        print("pdftoppm not found (apt-get install poppler-utils): printed pages skipped")
        return []
    workspace = window.workspace
    log = workspace.log
    compass = [c for v in log.vessels() if v.demo for c in log.compasses(v.id)][0]
    first, update = log.cards(compass.id)[:2]
    card_doc = workspace.card_context(first.id)
    pdfs = {
        "printed-card": [render_card(card_print(card_doc))],
        "printed-update-card": [render_card(card_print(workspace.card_context(update.id)))],
        "printed-report": render_report(workspace.survey_record(first.survey_id), card_doc)[:1],
        "printed-error-plot": [
            error_figure(
                InstrumentErrors(),
                first.coefficients,
                monte_carlo_update_errors(
                    np.arange(0.0, 360.0, 15.0),
                    InstrumentErrors(),
                    200_000,
                    coefficients=first.coefficients,
                    rng=np.random.default_rng(1),
                ),
                title="Accuracy of a single-heading update — Demonstration vessel",
            )
        ],
    }
    shots = []
    for name, pages in pdfs.items():
        pdf = folder / f"{name}.pdf"
        write_pdf(pages, pdf)
        subprocess.run(
            ["pdftoppm", "-r", "100", "-png", "-singlefile", str(pdf), str(HERE / name)], check=True
        )
        shots.append(HERE / f"{name}.png")
    return shots


def storm_update(  # type: ignore[no-untyped-def]
    log, observer: str = "Second officer", place: str = "Leading line 070°, outer port"
):
    """The single-heading update of the demonstration compass after a storm, at its observation."""
    import math

    import numpy as np

    from compass_gui.survey.demo import demo_ship
    from compass_gui.survey.entries import ObservationEntry
    from compass_gui.survey.update import UpdateFlow

    demo_compass = [c for v in log.vessels() if v.demo for c in log.compasses(v.id)][0]
    ship = demo_ship()
    storm = ship.with_correctors(
        dP=math.radians(1.9) * ship.lam * ship.H, dQ=math.radians(-1.3) * ship.lam * ship.H
    )
    reading = storm.readings_by_compass(np.array([63.0]))
    flow = UpdateFlow.start(log, demo_compass.id)
    flow.set_field("observer", observer)
    flow.set_field("place", place)
    flow.leave("start")
    flow.set_field("shore_readings", f"{reading.shore_force:.1f} {reading.shore_force + 0.1:.1f}")
    flow.leave("shore")
    bearing = 70.0 - 2.5 - float(reading.deviation_deg[0])
    flow.set_entry(
        "update",
        ObservationEntry(
            "transit",
            {
                "compass": "063",
                "true_bearing": "070.0",
                "variation": "2.5E",
                "compass_bearing": f"{bearing:.1f}",
                "readings": f"{reading.force[0]:.1f} {reading.force[0] + 0.1:.1f}",
            },
        ),
    )
    return flow


def wizard_screenshots(window) -> list[Path]:  # type: ignore[no-untyped-def]
    """Key pages of the three wizards, filled with readings of a simulated ship."""
    import math

    import numpy as np

    from compass_gui.core import Ship
    from compass_gui.core.records import Compass, MagnetSet, Vessel
    from compass_gui.survey.demo import demo_ship
    from compass_gui.survey.entries import ObservationEntry
    from compass_gui.survey.full import AIRY_SEQUENCE, CHECKLIST, FullCompensationFlow
    from compass_gui.survey.shielding_flow import LambdaFlow
    from compass_gui.ui.wizards import WIZARDS

    log = window.workspace.log
    shots: list[Path] = []
    demo_compass = [c for v in log.vessels() if v.demo for c in log.compasses(v.id)][0]

    def grab(flow, name: str) -> None:  # type: ignore[no-untyped-def]
        wizard = WIZARDS[flow.KIND](flow, window.palettes, window)
        wizard.show()
        settle(250)
        path = HERE / f"{name}.png"
        wizard.grab().save(str(path))
        shots.append(path)
        wizard.close()
        settle(50)

    # the single-heading update on the demonstration compass, after a storm
    flow = storm_update(log)
    grab(flow, "wizard-update-observation")
    flow.leave("observation")
    grab(flow, "wizard-update-result")
    flow.leave("result")
    grab(flow, "wizard-update-adjust")
    flow.abandon()

    # full compensation of a new compass: Airy's sequence under way, then the fit
    vessel = log.add_vessel(Vessel("MV Example Trader", "9074729", "SXYZ"))
    compass = log.add_compass(Compass(vessel.id, "standard", "Example", "E-165", "4711"))
    lam_h = (1 + (-0.12 - 0.2) / 2) * 18.0
    ship = Ship(
        a=-0.12,
        b=0.005,
        c=0.02,
        d=0.008,
        e=-0.2,
        f=-0.012,
        P=math.radians(8.0) * lam_h - 0.9,
        Q=math.radians(-6.0) * lam_h + 0.54,
        H=18.0,
        Z=45.0,
        deflector_scale=2.0,
    )
    full = FullCompensationFlow.start(log, compass.id)
    full.set_field("observer", "A. Adjuster")
    full.leave("start")
    for key, _ in CHECKLIST:
        full.tick(key)
    full.leave("checklist")
    for index, step in enumerate(AIRY_SEQUENCE[:3]):
        r = ship.readings_by_magnetic(np.array([step.magnetic_deg]))
        full.set_entry(
            "airy",
            ObservationEntry(
                "direct",
                {"compass": f"{r.compass_deg[0]:.1f}", "deviation": f"{r.deviation_deg[0]:.1f}"},
            ),
        )
        instruction = full.observe_airy()
        if index == 2:
            break
        wanted = step.magnetic_deg - instruction.target_compass_deg
        ship = ship.turn_corrector_until(
            step.coefficient, step.magnetic_deg, (wanted + 180) % 360 - 180
        )
        key = "c_magnets" if step.coefficient == "C" else "b_magnets"
        full.confirm_airy(
            {key: MagnetSet(2, "10 cm", "tray 3", instruction.advice.strengthen).as_dict()}
        )
    grab(full, "wizard-full-airy")
    for step in AIRY_SEQUENCE[2:]:
        if full.pending_instruction() is None:
            r = ship.readings_by_magnetic(np.array([step.magnetic_deg]))
            full.set_entry(
                "airy",
                ObservationEntry(
                    "direct",
                    {
                        "compass": f"{r.compass_deg[0]:.1f}",
                        "deviation": f"{r.deviation_deg[0]:.1f}",
                    },
                ),
            )
            full.observe_airy()
        instruction = full.pending_instruction()
        wanted = step.magnetic_deg - instruction.target_compass_deg
        ship = ship.turn_corrector_until(
            step.coefficient, step.magnetic_deg, (wanted + 180) % 360 - 180
        )
        key = {"B": "b_magnets", "C": "c_magnets", "D": "spheres"}[step.coefficient]
        full.confirm_airy(
            {
                key: "2 × 12 cm, 30 cm"
                if key == "spheres"
                else MagnetSet(2, "10 cm", "tray 3", instruction.advice.strengthen).as_dict()
            }
        )
    full.leave("airy")
    full.set_field("shore_entry", f"{ship.shore_force():.1f}")
    full.leave("shore")
    rng = np.random.default_rng(7)
    for heading in (0, 45, 90, 135, 180, 225, 270, 315, 20, 200):
        r = ship.readings_by_compass(
            np.array([float(heading)]), deviation_noise_deg=0.15, force_noise_rel=0.002, rng=rng
        )
        full.set_entry(
            "swing",
            ObservationEntry(
                "direct",
                {
                    "compass": f"{heading:03d}",
                    "deviation": f"{r.deviation_deg[0]:.1f}",
                    "readings": f"{r.force[0]:.1f}",
                },
            ),
        )
        full.add_swing()
    grab(full, "wizard-full-swing")
    full.leave("swing")
    grab(full, "wizard-full-fit")
    full.abandon()

    # λ from the deflector on the demonstration compass
    ship = demo_ship()
    lam_flow = LambdaFlow.start(log, demo_compass.id)
    lam_flow.set_field("observer", "Chief officer")
    lam_flow.leave("start")
    for reading_value in (
        ship.shore_force() * 1.001,
        ship.shore_force() * 0.998,
        ship.shore_force(),
    ):
        lam_flow.set_field("shore_entry", f"{reading_value:.1f}")
        lam_flow.add_shore()
    lam_flow.leave("shore")
    r = ship.readings_by_compass(np.arange(0.0, 360.0, 45.0), force_noise_rel=0.002, rng=rng)
    for k in range(8):
        lam_flow.set_entry(
            "ship",
            ObservationEntry(
                "direct", {"compass": f"{r.compass_deg[k]:03.0f}", "readings": f"{r.force[k]:.1f}"}
            ),
        )
        lam_flow.add_ship()
    lam_flow.leave("ship")
    grab(lam_flow, "wizard-lambda-result")
    lam_flow.abandon()
    return shots


def wait_for_plots(window) -> None:  # type: ignore[no-untyped-def]
    """Until every plot of the window is built (they are built after the first paint)."""
    from compass_gui.ui.lazy_plot import LazyPlot

    for _ in range(100):
        if all(slot.built for slot in window.findChildren(LazyPlot)):
            return
        settle(50)


def small_screen(window, shoot) -> None:  # type: ignore[no-untyped-def]
    """The window at 1280 × 720 (a 1366 × 768 laptop, 1920 × 1080 at 150 %), day and night."""
    window.resize(1280, 720)
    wait_for_plots(window)
    window.tabs.setCurrentWidget(window.card_view)
    window.refresh(_cards(window)[0])  # the newest: a single-heading update
    shoot("main-1280-day")
    window.set_palette("night")
    shoot("main-1280-night")
    window.set_palette("day")
    window.resize(1400, 860)


def manual_screenshot(window) -> Path:  # type: ignore[no-untyped-def]
    """The manual, opened as F1 opens it, at the single-heading update."""
    from compass_gui.ui.manual import show_manual

    manual = show_manual(window, "update")
    manual.resize(900, 700)
    settle(300)
    manual = show_manual(window, "update")  # scrolled again at its final size
    settle()
    path = HERE / "manual.png"
    manual.grab().save(str(path))
    manual.close()
    return path


def book_screenshots(window, shoot) -> None:  # type: ignore[no-untyped-def]
    """The compass error book of the demonstration compass after B moved 2.5°, and its verdict."""
    import datetime as dt
    import math

    from compass_gui.core.position import Position
    from compass_gui.core.records import CompassCheck

    window.resize(1280, 720)
    window.refresh(_cards(window)[0])  # the card in force
    context = window.context
    compass_id = context.compass.key
    start = dt.datetime.now(dt.UTC).replace(minute=0, second=0, microsecond=0)
    sources = ("celestial", "gyro", "gnss", "transit", "gyro", "gyro", "direct")
    for k, heading in enumerate((12.0, 58.0, 97.0, 143.0, 188.0, 233.0, 281.0)):
        deviation, _ = context.model.deviation_by_compass(heading)
        moved = 2.5 * math.sin(math.radians(heading))  # B moved since the card
        window.workspace.add_check(
            CompassCheck(
                compass_id,
                start - dt.timedelta(hours=4 * (7 - k)),
                heading,
                round(float(deviation) + moved, 1),
                source=sources[k],
                position=Position(54.4 + 0.1 * k, 18.7 + 0.2 * k),
                observer="Second officer (demo)",
            )
        )
    window.tabs.setCurrentWidget(window.book_view)
    window.book_view.reload()
    window.book_view.book_changed.emit()  # as a check recorded in the tab tells the window
    wait_for_plots(window)
    shoot("book-day")
    window.tabs.setCurrentWidget(window.card_view)
    window.refresh(_cards(window)[0])
    wait_for_plots(window)
    shoot("card-book-verdict")
    window.tabs.setCurrentWidget(window.history_view)
    shoot("history-book")
    window.tabs.setCurrentWidget(window.card_view)
    window.resize(1400, 860)


# who observed where, as an officer would type it in that language
PEOPLE = {
    "ru": ("Второй помощник", "Створ 070°, внешний рейд"),
    "pl": ("II oficer", "Nabieżnik 070°, port zewnętrzny"),
}


def language_screenshots(code: str) -> list[Path]:
    """The main window and the update wizard at 1280 × 720, and the printed card, in ``code``."""
    import shutil
    import subprocess

    from compass_gui.report.card import card_print, render_card
    from compass_gui.report.page import write_pdf
    from compass_gui.ui.wizards import WIZARDS

    shots = []
    with tempfile.TemporaryDirectory() as folder:
        window = build_window(Path(folder), language=code)
        window.resize(1280, 720)
        window.show()
        settle(300)
        wait_for_plots(window)
        window.refresh(_cards(window)[0])  # the card in force: a single-heading update
        settle()
        path = HERE / f"lang-{code}-main.png"
        window.grab().save(str(path))
        shots.append(path)

        flow = storm_update(window.workspace.log, *PEOPLE[code])
        flow.leave("observation")
        wizard = WIZARDS[flow.KIND](flow, window.palettes, window)
        wizard.resize(1280, 720)
        wizard.show()
        settle(300)
        path = HERE / f"lang-{code}-wizard-update.png"
        wizard.grab().save(str(path))
        shots.append(path)
        wizard.close()
        flow.abandon()

        if shutil.which("pdftoppm") is not None:
            log = window.workspace.log
            compass = [c for v in log.vessels() if v.demo for c in log.compasses(v.id)][0]
            card = log.cards(compass.id)[0]
            pdf = Path(folder) / "card.pdf"
            write_pdf([render_card(card_print(window.workspace.card_context(card.id)))], pdf)
            name = f"lang-{code}-printed-card"
            subprocess.run(
                ["pdftoppm", "-r", "100", "-png", "-singlefile", str(pdf), str(HERE / name)],
                check=True,
            )
            shots.append(HERE / f"{name}.png")
        window.close()
        window.workspace.log.close()
    return shots


def _cards(window) -> list:  # type: ignore[no-untyped-def]
    return [data for _, data in window.navigator.items() if data.kind == "card"]


def main() -> int:
    main_only = "--main-only" in sys.argv[1:]
    app = QApplication.instance() or QApplication(sys.argv[:1])
    app.setStyle("Fusion")
    if "--languages" in sys.argv[1:]:
        for path in [*language_screenshots("ru"), *language_screenshots("pl")]:
            print(path.relative_to(HERE.parent.parent))
        return 0
    with tempfile.TemporaryDirectory() as folder:
        window = build_window(Path(folder))
        window.resize(1400, 860)
        window.show()
        settle(300)
        wait_for_plots(window)
        shots = []

        def shoot(name: str) -> None:
            settle()
            path = HERE / f"{name}.png"
            window.grab().save(str(path))
            shots.append(path)

        # the full compensation card: the swing's points and residuals on the curve
        first_card = _cards(window)[-1]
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
        small_screen(window, shoot)
        shots.append(manual_screenshot(window))
        book_screenshots(window, shoot)
        if not main_only:
            shots += printed_pages(window, Path(folder))
            shots += wizard_screenshots(window)
            shots += language_screenshots("ru") + language_screenshots("pl")
        window.close()
        window.workspace.log.close()
    for path in shots:
        print(path.relative_to(HERE.parent.parent))
    return 0


if __name__ == "__main__":
    sys.exit(main())
