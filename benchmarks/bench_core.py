"""Timings of the calculation core and of compass-cli's cold start.

Run by hand (not part of the tests):  uv run python benchmarks/bench_core.py
Each in-process figure is the best of several repeats of a timed loop
(timeit), so it shows what the code costs, not what else the machine was doing.

The Monte Carlo from the command line is measured as whole processes against
a baseline measured in the same run, alternately, and the medians of
``PROCESS_RUNS`` runs of each are compared:

* ``compass-cli errors resources/examples/errors.json --step 15
  --monte-carlo 1000000 --seed 1`` (24 headings, 10⁶ trials);
* the baseline (:data:`BASELINE`): a fresh ``python`` that imports numpy,
  draws the same 4 × 10⁶ normal variates from the same generator in the same
  chunks of 250,000 trials, and does one multiply-add per trial per heading
  (y = a_k·x + b, elementwise into a reused buffer, 24 times per chunk: ufuncs,
  not a BLAS dot, whose thread pool on a busy 2-core machine made the
  baseline slower than it need be) — the least numpy work a Monte Carlo of
  10⁶ trials on 24 headings needs. It computes nothing useful, imports nothing
  of ours, parses nothing and prints nothing.

The target is a ratio (median CLI / median baseline) ≤ 2.5.
``uv run python benchmarks/bench_core.py monte-carlo`` runs only that comparison.
"""

from __future__ import annotations

import json
import os
import platform
import shutil
import subprocess
import sys
import tempfile
import time
import timeit
from collections.abc import Callable

import numpy as np
from processes import against_baseline  # benchmarks/processes.py, beside this script

from compass_gui.core import (
    DeviationModel,
    InstrumentErrors,
    Observation,
    Ship,
    fit_lambda,
    fit_swing,
    monte_carlo_update_errors,
    single_heading_update,
)

TARGETS = {"table": 1e-3, "fit": 2e-3, "monte carlo": 1.0, "cli": 0.3, "mc ratio": 2.5}
PROCESS_RUNS = 7
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BASELINE = """
import numpy as np
trials, headings, chunk = 1_000_000, 24, 250_000
rng = np.random.default_rng(1)
weights = np.linspace(-1.0, 1.0, headings)
buffer = np.empty(chunk)
done = 0
while done < trials:
    count = min(chunk, trials - done)
    noise = rng.standard_normal((4, count))
    out = buffer[:count]
    for k in range(headings):  # y = a·x + b: one multiply-add per trial per heading
        np.multiply(noise[0], weights[k], out=out)
        out += noise[1]
    done += count
"""


def best(function: Callable[[], object], repeat: int = 7, number: int | None = None) -> float:
    """Best time of one call, in seconds."""
    timer = timeit.Timer(function)
    if number is None:
        number, _ = timer.autorange()
    return min(timer.repeat(repeat=repeat, number=number)) / number


def report(name: str, seconds: float, target: float | None = None) -> None:
    shown = f"{seconds * 1e3:9.3f} ms"
    verdict = (
        ""
        if target is None
        else f"   target < {target * 1e3:g} ms: {'met' if seconds < target else 'MISSED'}"
    )
    print(f"{name:<46}{shown}{verdict}")


def main() -> None:
    print(
        f"{platform.processor() or platform.machine()}, {os.cpu_count()} cores, Python {platform.python_version()}, numpy {np.__version__}"
    )
    rng = np.random.default_rng(1)
    ship = Ship.random(rng, compensated=False)
    card = ship.coefficients()
    model = DeviationModel(card)
    headings = np.arange(0.0, 360.0, 1.0)

    report(
        "table by compass heading, 360 rows",
        best(lambda: DeviationModel(card).table_by_compass(headings)),
        TARGETS["table"],
    )
    report("table by magnetic heading, 360 rows", best(lambda: model.table_by_magnetic(headings)))

    swing = ship.readings_by_compass(
        np.arange(0.0, 360.0, 15.0), deviation_noise_deg=0.3, force_noise_rel=0.005, rng=rng
    )
    observations = [
        Observation(float(c), float(d), float(f))
        for c, d, f in zip(swing.compass_deg, swing.deviation_deg, swing.force, strict=True)
    ]
    report("fit, 24 headings, deviations", best(lambda: fit_swing(observations)), TARGETS["fit"])
    report(
        "fit, 24 headings, deviations + forces (λ)",
        best(lambda: fit_swing(observations, swing.shore_force)),
    )
    eight = observations[::3]
    report(
        "λ fit, 8 headings, with the card", best(lambda: fit_lambda(eight, swing.shore_force, card))
    )
    report(
        "λ fit, 8 headings, joint with deviations",
        best(lambda: fit_lambda(eight, swing.shore_force)),
    )
    report(
        "single-heading update",
        best(
            lambda: single_heading_update(
                card, ship.lam, 63.0, 2.0, float(swing.force[4]), swing.shore_force
            )
        ),
    )
    errors = InstrumentErrors()
    report(
        "Monte Carlo, 10⁶ trials, one heading",
        best(
            lambda: monte_carlo_update_errors(
                np.array([45.0]), errors, 1_000_000, coefficients=card, rng=rng
            ),
            repeat=3,
            number=1,
        ),
        TARGETS["monte carlo"],
    )
    report(
        "Monte Carlo, 10⁶ trials on each of 24 headings",
        best(
            lambda: monte_carlo_update_errors(
                np.arange(0.0, 360.0, 15.0), errors, 1_000_000, rng=rng
            ),
            repeat=3,
            number=1,
        ),
    )
    cli_cold_start()
    cli_monte_carlo()


def cli_monte_carlo() -> None:
    """`compass-cli errors … --monte-carlo 1000000` against the baseline, whole processes."""
    script = _cli_script()
    example = os.path.join(ROOT, "resources", "examples", "errors.json")
    cli = [script, "errors", example, "--step", "15", "--monte-carlo", "1000000", "--seed", "1"]
    baseline = [sys.executable, "-c", BASELINE]
    mine, base = against_baseline(cli, baseline, PROCESS_RUNS)
    ratio = mine / base
    print(
        f"compass-cli errors, 24 headings × 10⁶ trials (process): median of {PROCESS_RUNS} "
        f"{mine * 1e3:.0f} ms; baseline (numpy, same draws, one multiply-add per trial per "
        f"heading) {base * 1e3:.0f} ms; ratio {ratio:.2f}   target ≤ {TARGETS['mc ratio']:g}: "
        f"{'met' if ratio <= TARGETS['mc ratio'] else 'MISSED'}"
    )


def _cli_script() -> str:
    return shutil.which("compass-cli") or os.path.join(
        os.path.dirname(sys.executable), "compass-cli"
    )


def cli_cold_start() -> None:
    """Wall time of `compass-cli table card.json` in a fresh process, best of 10."""
    script = _cli_script()
    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, "card.json")
        with open(path, "w", encoding="utf-8") as handle:
            json.dump(
                {
                    "coefficients": {"A": 0.2, "B": 1.8, "C": -2.4, "D": 1.0, "E": 0.3},
                    "lambda": 0.88,
                },
                handle,
            )
        times = []
        for _ in range(10):
            start = time.perf_counter()
            subprocess.run([script, "table", path], check=True, capture_output=True)
            times.append(time.perf_counter() - start)
    report("compass-cli table, cold start (process)", min(times), TARGETS["cli"])


if __name__ == "__main__":
    if sys.argv[1:] == ["monte-carlo"]:  # only the process comparison
        cli_monte_carlo()
    else:
        main()
