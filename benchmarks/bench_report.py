"""Time to render the deviation card (and the survey report) to PDF.

Run by hand:  uv run python benchmarks/bench_report.py
"Warm" is the best of five renders in one process (matplotlib already
imported); "cold" is `compass-cli card` in a fresh process, import included.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path


def main() -> None:
    from compass_gui.core.record_json import card_to_document
    from compass_gui.store import CompassLog
    from compass_gui.survey.demo import seed_demo

    with tempfile.TemporaryDirectory() as folder:
        log = CompassLog.open(Path(folder) / "log")
        vessel = seed_demo(log)
        (compass,) = log.compasses(vessel.id)
        card = log.cards(compass.id)[0]
        document = log.issued_card(card.id)
        survey = log.survey_record(card.survey_id)
        card_json = card_to_document(document)
        log.close()

        started = time.perf_counter()
        from compass_gui.report.card import card_print, render_card
        from compass_gui.report.page import write_pdf
        from compass_gui.report.survey import render_report

        print(f"import of the report modules (matplotlib): {time.perf_counter() - started:.2f} s")
        target = Path(folder) / "card.pdf"

        def card_once() -> float:
            begin = time.perf_counter()
            write_pdf([render_card(card_print(document))], target)
            return time.perf_counter() - begin

        card_once()
        print(
            f"card to PDF, warm: best of 5 {min(card_once() for _ in range(5)):.2f} s   target < 1 s"
        )
        begin = time.perf_counter()
        pages = render_report(survey, document)
        write_pdf(pages, Path(folder) / "report.pdf")
        print(
            f"survey report ({len(pages)} pages) to PDF, warm: {time.perf_counter() - begin:.2f} s"
        )

        source = Path(folder) / "card.json"
        source.write_text(json.dumps(card_json), encoding="utf-8")
        script = os.path.join(os.path.dirname(sys.executable), "compass-cli")
        times = []
        for _ in range(3):
            begin = time.perf_counter()
            subprocess.run(
                [script, "card", str(source), "-o", str(target)], check=True, capture_output=True
            )
            times.append(time.perf_counter() - begin)
        print(f"compass-cli card, cold (process, import included): best of 3 {min(times):.2f} s")


if __name__ == "__main__":
    main()
