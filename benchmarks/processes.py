"""Timing whole processes against a baseline in the same run: alternately, medians."""

from __future__ import annotations

import statistics
import subprocess
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def wall(command: list[str]) -> float:
    """Seconds one run of ``command`` takes, start to exit."""
    begin = time.perf_counter()
    subprocess.run(command, check=True, capture_output=True, cwd=ROOT)
    return time.perf_counter() - begin


def against_baseline(ours: list[str], baseline: list[str], runs: int) -> tuple[float, float]:
    """Median seconds of ``ours`` and of ``baseline``, run in turn (after one warm-up each)."""
    wall(baseline), wall(ours)  # the file cache warm for both
    mine, theirs = [], []
    for _ in range(runs):
        theirs.append(wall(baseline))
        mine.append(wall(ours))
    return statistics.median(mine), statistics.median(theirs)
