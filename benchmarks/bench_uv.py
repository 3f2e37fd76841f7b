"""Every `uv run` start: `compass-cli table` against the least a `uv run` can do with numpy.

Whole processes, each the median of several runs, the baseline measured in the
same run: `uv run python -c "import numpy"` (uv's own start, the interpreter,
numpy's import) against `uv run compass-cli table resources/examples/card.json`
(the same, plus our core, reading the card and computing both tables).
Run after `uv sync --compile-bytecode`: `uv run python benchmarks/bench_uv.py`.
"""

from __future__ import annotations

from processes import against_baseline  # benchmarks/processes.py, beside this script

RUNS = 9


def main() -> None:
    table, baseline = against_baseline(
        ["uv", "run", "compass-cli", "table", "resources/examples/card.json", "--step", "10"],
        ["uv", "run", "python", "-c", "import numpy"],
        RUNS,
    )
    print(f'uv run python -c "import numpy":  {baseline:.3f} s (median of {RUNS})')
    print(f"uv run compass-cli table:         {table:.3f} s (median of {RUNS})")
    print(f"ratio: {table / baseline:.2f}  (target < 2.5)")


if __name__ == "__main__":
    main()
