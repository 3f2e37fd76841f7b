"""Every `uv run` start: `compass-cli table` against the least a `uv run` can do with numpy.

Whole processes, each the median of several runs, the baseline measured in the
same run: `uv run python -c "import numpy"` (uv's own start, the interpreter,
numpy's import) against `uv run compass-cli table resources/examples/card.json`
(the same, plus our core, reading the card and computing both tables).
Run after `uv sync --compile-bytecode`: `uv run python benchmarks/bench_uv.py`.
"""

from __future__ import annotations

import statistics
import subprocess
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
RUNS = 9


def _median_seconds(command: list[str]) -> float:
    times = []
    for _ in range(RUNS):
        start = time.perf_counter()
        subprocess.run(command, cwd=ROOT, check=True, capture_output=True)
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main() -> None:
    baseline = _median_seconds(["uv", "run", "python", "-c", "import numpy"])
    table = _median_seconds(
        ["uv", "run", "compass-cli", "table", "resources/examples/card.json", "--step", "10"]
    )
    print(f'uv run python -c "import numpy":  {baseline:.3f} s (median of {RUNS})')
    print(f"uv run compass-cli table:         {table:.3f} s (median of {RUNS})")
    print(f"ratio: {table / baseline:.2f}  (target < 2.5)")


if __name__ == "__main__":
    main()
