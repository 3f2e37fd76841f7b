"""Time to render the deviation card (and the survey report) to PDF.

Run by hand:  uv run python benchmarks/bench_report.py
"Warm" is the best of five renders in one process (matplotlib already
imported). "Cold" is `compass-cli card resources/examples/card.json -o …` in a
fresh process, imports included, against a baseline measured in the same run:
a fresh `python -c "import matplotlib.pyplot"` — what any program that draws
with matplotlib pays before it draws anything. The two are run alternately,
``COLD_RUNS`` times each, and the medians compared; the target is a ratio ≤ 1.5.
``uv run python benchmarks/bench_report.py cold`` runs only that comparison.
"""

from __future__ import annotations

import json
import os
import sys
import tempfile
import time
from pathlib import Path

from processes import against_baseline  # benchmarks/processes.py, beside this script

COLD_RUNS = 9
COLD_TARGET = 1.5
ROOT = Path(__file__).resolve().parent.parent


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
        cold(source, "the demonstration card")
    cold(ROOT / "resources" / "examples" / "card.json", "resources/examples/card.json")


def cold(source: Path, name: str) -> float:
    """Median cold `compass-cli card` over median cold `import matplotlib.pyplot`, same run."""
    script = os.path.join(os.path.dirname(sys.executable), "compass-cli")
    with tempfile.TemporaryDirectory() as folder:
        card = [script, "card", str(source), "-o", str(Path(folder) / "card.pdf")]
        baseline = [sys.executable, "-c", "import matplotlib.pyplot"]
        mine, base = against_baseline(card, baseline, COLD_RUNS)
    ratio = mine / base
    print(
        f"compass-cli card {name}, cold (process): median of {COLD_RUNS} {mine:.3f} s; "
        f'python -c "import matplotlib.pyplot" {base:.3f} s; ratio {ratio:.2f}   '
        f"target ≤ {COLD_TARGET:g}: {'met' if ratio <= COLD_TARGET else 'MISSED'}"
    )
    return ratio


if __name__ == "__main__":
    if sys.argv[1:] == ["cold"]:
        cold(ROOT / "resources" / "examples" / "card.json", "resources/examples/card.json")
    else:
        main()
