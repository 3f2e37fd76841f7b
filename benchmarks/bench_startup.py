"""Start-up time of compass-gui: `compass-gui --check`, ten times, on a prepared data folder.

Run by hand:  uv run python benchmarks/bench_startup.py
--check prints the time from the start of the process (read from /proc) until
the main window has been shown and painted; the first run creates the log
and the demonstration vessel and is reported apart.
"""

from __future__ import annotations

import os
import re
import statistics
import subprocess
import sys
import tempfile


def run(folder: str) -> float:
    env = {**os.environ}
    if not (env.get("DISPLAY") or env.get("WAYLAND_DISPLAY")):
        env["QT_QPA_PLATFORM"] = "offscreen"
    done = subprocess.run(
        [sys.executable, "-m", "compass_gui.app", "--check", "--data-dir", folder],
        capture_output=True,
        text=True,
        check=True,
        env=env,
    )
    match = re.search(r"painted in ([0-9.]+) s", done.stdout)
    if match is None:
        raise SystemExit(f"unexpected output: {done.stdout!r} {done.stderr!r}")
    return float(match.group(1))


def main() -> None:
    with tempfile.TemporaryDirectory() as folder:
        first = run(folder)
        times = [run(folder) for _ in range(10)]
    print(f"first start (creates the log and the demo): {first:.2f} s")
    print(
        f"later starts, 10 runs: best {min(times):.2f} s, median {statistics.median(times):.2f} s, worst {max(times):.2f} s"
    )
    print("target: < 1.5 s")


if __name__ == "__main__":
    main()
