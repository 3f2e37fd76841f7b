"""SIGKILL a user entering surveys at random moments; the compass log must hold what it acknowledged.

Issue 8 ("Done when"): the driver (:mod:`tests.faults.scripted_survey`) types
surveys through the flows for ever and says ``ACK`` once an observation is
recorded and ``CARD`` once a card is made. This test kills it with SIGKILL —
during the first start (the demonstration being seeded), while resuming,
while entering, inside ``finish()`` — then opens the log afresh and checks:

1. ``PRAGMA integrity_check`` is ``ok``;
2. every acknowledged observation is in the log (survey, phase, heading,
   deviation, forces), after every later kill too;
3. no survey has two cards, no open survey has a card, every finished survey
   has its card, every ``CARD`` printed is in the log;
4. the demonstration vessel is there exactly once (none only while the log
   is still new, i.e. the first start never committed);
5. the next start is clean: it resumes the open survey on the page it was on
   and makes progress (it acknowledges again).

The kills are planned by a seeded generator, so the verdict does not depend
on the run; where exactly a kill lands does (it is counted and printed).
"""

from __future__ import annotations

import os
import random
import signal
import sqlite3
import subprocess
import sys
import threading
import time
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import IO

import pytest

from compass_gui.store.log import DATABASE_NAME, CompassLog

ROOT = Path(__file__).resolve().parents[2]
DRIVER = "tests.faults.scripted_survey"
TRIGGER_TIMEOUT_S = 30.0  # a driver that has not acknowledged by then is stuck
OPEN_WINDOW_S = 0.08  # READY → OPEN on a new folder: 0.05–0.1 s here (the demonstration seeded)
START_WINDOW_S = 0.015  # READY → first SURVEY line on an existing log: ~0.01 s (open, resume)
ENTERING_DELAY_S = 1.2  # after the first ACK: a few surveys' worth of typing
FINISH_WINDOW_S = 0.012  # finish() takes 3–10 ms: kills land before, inside and after its commit

Key = tuple[str, float | None, float | None, tuple[float, ...]]


# --- one driver process ------------------------------------------------------------------


class Driver:
    """The driver on a folder, its stdout read line by line as it comes (time-stamped)."""

    def __init__(self, folder: Path, seed: int, stderr_path: Path) -> None:
        self.stderr_path = stderr_path
        self._stderr: IO[str] = open(stderr_path, "w", encoding="utf-8")  # noqa: SIM115 - closed in reap()
        self.lines: list[tuple[float, str]] = []
        self.eof = False
        self._changed = threading.Condition()
        self.proc = subprocess.Popen(
            [sys.executable, "-m", DRIVER, str(folder), str(seed)],
            cwd=ROOT,
            stdout=subprocess.PIPE,
            stderr=self._stderr,
            text=True,
            encoding="utf-8",
            bufsize=1,
        )
        self.spawned = time.monotonic()
        self._reader = threading.Thread(target=self._read, daemon=True)
        self._reader.start()

    def _read(self) -> None:
        assert self.proc.stdout is not None
        for line in self.proc.stdout:
            with self._changed:
                self.lines.append((time.monotonic(), line.rstrip("\n")))
                self._changed.notify_all()
        with self._changed:
            self.eof = True
            self._changed.notify_all()

    def wait_line(self, prefix: str, count: int = 1, timeout: float = TRIGGER_TIMEOUT_S) -> float:
        """When the ``count``-th line starting with ``prefix`` arrived; RuntimeError if it never does."""
        deadline = time.monotonic() + timeout
        with self._changed:
            while True:
                found = [t for t, line in self.lines if line.startswith(prefix)]
                if len(found) >= count:
                    return found[count - 1]
                if self.eof:
                    raise RuntimeError(f"the driver ended before {prefix!r} #{count}")
                left = deadline - time.monotonic()
                if left <= 0:
                    raise RuntimeError(f"no {prefix!r} #{count} within {timeout:.0f} s")
                self._changed.wait(left)

    def kill_at(self, moment: float) -> None:
        time.sleep(max(0.0, moment - time.monotonic()))
        self.reap()

    def reap(self) -> int:
        """SIGKILL the process if it still runs; wait for it and for the rest of its output."""
        if self.proc.poll() is None:
            os.kill(self.proc.pid, signal.SIGKILL)
        code = self.proc.wait()
        self._reader.join()
        assert self.proc.stdout is not None
        self.proc.stdout.close()
        self._stderr.close()
        return code

    def texts(self) -> list[str]:
        return [line for _, line in self.lines]

    def tail(self, n: int = 8) -> str:
        out = "\n".join(self.texts()[-n:]) or "(nothing)"
        err = self.stderr_path.read_text(encoding="utf-8").strip().splitlines()[-15:]
        return f"last stdout lines:\n{out}\nstderr:\n" + ("\n".join(err) or "(nothing)")


# --- what the log must hold ----------------------------------------------------------------


@dataclass
class Folder:
    """A data folder and everything its drivers have acknowledged so far."""

    path: Path
    seed: int
    opened: bool = False  # some driver printed OPEN: the first start committed
    acks: Counter[tuple[int, Key]] = field(default_factory=Counter)
    cards: set[tuple[int, int]] = field(default_factory=set)
    open_survey: tuple[int, str] | None = None  # (id, page) open after the last kill


def _number(text: str) -> float | None:
    return None if text == "-" else round(float(text), 4)


def read_protocol(lines: list[str], folder: Folder) -> None:
    """Take the ACK and CARD lines of one run into the folder's record."""
    survey = None
    for line in lines:
        words = line.split()
        if words[0] == "OPEN":
            folder.opened = True
        elif words[0] == "SURVEY":
            survey = int(words[1])
        elif words[0] == "ACK":
            assert survey is not None, f"ACK before any SURVEY: {line}"
            forces = (
                () if words[4] == "-" else tuple(round(float(f), 4) for f in words[4].split(","))
            )
            folder.acks[survey, (words[1], _number(words[2]), _number(words[3]), forces)] += 1
        elif words[0] == "CARD":
            folder.cards.add((int(words[1]), int(words[2])))


@dataclass
class Check:
    problems: list[str]
    acks_checked: int = 0
    where: str = ""  # the open survey's kind and page after the kill


def check_log(folder: Folder) -> Check:
    """Open the log afresh, as the next start would, and check what it holds."""
    path = folder.path / DATABASE_NAME
    if not path.exists():
        return Check([] if not folder.opened else ["the log file is gone"], where="no log yet")
    with CompassLog.open(folder.path) as log:  # first, as the next start would find the files
        recovery = getattr(log, "recovery", None)  # a log found damaged is set aside
        problems = [] if recovery is None else [f"the log was set aside as damaged: {recovery}"]
        raw = sqlite3.connect(path)
        try:
            integrity = [row[0] for row in raw.execute("PRAGMA integrity_check")]
        finally:
            raw.close()
        if integrity != ["ok"]:
            problems.append(f"integrity_check: {integrity}")
        vessels = log.vessels()
        demos = [v for v in vessels if v.demo]
        if log.is_new:
            if vessels:
                problems.append(f"the log is still new but holds {len(vessels)} vessel(s)")
            if folder.opened:
                problems.append("a driver opened the workspace, yet the log is still new")
            return Check(problems, where="log still new")
        if len(demos) != 1:
            problems.append(f"{len(demos)} demonstration vessels, not 1")
        surveys, cards = [], []
        for vessel in vessels:
            for compass in log.compasses(vessel.id):  # type: ignore[arg-type]
                surveys += log.surveys(compass.id)  # type: ignore[arg-type]
                cards += log.cards(compass.id)  # type: ignore[arg-type]
        if demos:
            compass = log.compasses(demos[0].id)[0]  # type: ignore[arg-type]
            current = log.current_card(compass.id)  # type: ignore[arg-type]
            if current is None or current.lam is None:
                problems.append("the demonstration compass has no card with λ")
        by_survey = Counter(card.survey_id for card in cards)
        status = {s.id: s.status for s in surveys}
        for survey in surveys:
            count = by_survey[survey.id]
            if count > 1:
                problems.append(f"survey {survey.id} ({survey.kind}) has {count} cards")
            if survey.status == "open" and count:
                problems.append(f"open survey {survey.id} ({survey.kind}) has a card")
            if survey.status == "finished" and not count:
                problems.append(f"finished survey {survey.id} ({survey.kind}) has no card")
        card_ids = {card.id: card.survey_id for card in cards}
        for card_id, survey_id in sorted(folder.cards):
            if card_ids.get(card_id) != survey_id:
                problems.append(
                    f"CARD {card_id} {survey_id} was printed; the log has {card_ids.get(card_id)!r}"
                )
            elif status.get(survey_id) != "finished":
                problems.append(
                    f"CARD {card_id}: its survey {survey_id} is {status.get(survey_id)}"
                )
        acked: dict[int, Counter[Key]] = {}
        for (survey_id, key), count in folder.acks.items():
            acked.setdefault(survey_id, Counter())[key] = count
        checked = 0
        for survey_id, wanted in sorted(acked.items()):
            stored = Counter(
                (
                    o.phase,
                    None if o.compass_deg is None else round(o.compass_deg, 4),
                    None if o.deviation_deg is None else round(o.deviation_deg, 4),
                    tuple(round(f, 4) for f in o.forces),
                )
                for o in log.observations(survey_id, include_withdrawn=True)
            )
            for key, count in wanted.items():
                checked += count
                if stored[key] < count:
                    problems.append(
                        f"survey {survey_id}: ACK {key} printed {count}×, in the log {stored[key]}×"
                    )
        still_open = [s for s in surveys if s.status == "open"]
        if len(still_open) > 1:
            problems.append(f"{len(still_open)} surveys open: {[s.id for s in still_open]}")
        folder.open_survey = None
        where = "between surveys"
        if still_open:
            survey = still_open[0]
            page = str(survey.state.get("page", "start"))
            folder.open_survey = (survey.id, page)  # type: ignore[assignment]
            where = f"{survey.kind}/{page}"
        return Check(problems, checked, where)


# --- the campaign ------------------------------------------------------------------------


@dataclass
class Stats:
    kills: int = 0
    phases: Counter[str] = field(default_factory=Counter)
    modes: Counter[str] = field(default_factory=Counter)
    mode_seconds: Counter[str] = field(default_factory=Counter)
    where: Counter[str] = field(default_factory=Counter)
    outcomes: Counter[str] = field(default_factory=Counter)
    acks_checked: int = 0
    acks: int = 0
    cards: int = 0
    folders: int = 0
    seconds: float = 0.0

    def report(self) -> str:
        def show(counter: Counter[str]) -> str:
            return ", ".join(f"{k} {v}" for k, v in sorted(counter.items()))

        return (
            f"{self.kills} kills in {self.seconds:.1f} s on {self.folders} folders\n"
            f"  phase (from the last stdout line): {show(self.phases)}\n"
            f"  planned: {show(self.modes)}\n"
            f"  seconds by mode: {', '.join(f'{k} {v:.1f}' for k, v in sorted(self.mode_seconds.items()))}\n"
            f"  outcomes: {show(self.outcomes)}\n"
            f"  where (open survey after the kill): {show(self.where)}\n"
            f"  ACKs: {self.acks} acknowledged, {self.acks_checked} checks against the log; "
            f"CARDs: {self.cards}"
        )


def plan(rng: random.Random, kills: int) -> list[tuple[str, str]]:
    """(folder, mode) for each kill: one long-lived folder and some fresh ones (first starts).

    Every episode ends with a kill that waits for progress, so each restart
    after an early kill is proved to go on. The first episodes cover every mode.
    """
    episodes = [
        [("fresh 1", "first"), ("fresh 1", "entering")],
        [("main", "entering"), ("main", "restart"), ("main", "finishing")],
    ]
    fresh = 1
    while sum(len(e) for e in episodes) < kills:
        r = rng.random()
        if r < 0.2:
            fresh += 1
            name = f"fresh {fresh}"
            firsts = [(name, "first")] * (2 if rng.random() < 0.3 else 1)
            episodes.append([*firsts, (name, rng.choice(["entering", "finishing"]))])
        elif r < 0.3:
            episodes.append([("main", "restart"), ("main", "entering")])
        elif r < 0.5:
            episodes.append([("main", "finishing")])
        else:
            episodes.append([("main", "entering")])
    return [kill for episode in episodes for kill in episode]


def phase_of(lines: list[str], folder_was_opened: bool) -> str:
    last = lines[-1].split()[0] if lines else "READY"
    if last == "READY":
        return "restart" if folder_was_opened else "first start"
    if last == "OPEN":
        return "restart"
    return "finishing" if last == "FINISH" else "entering"


def kill_once(driver: Driver, mode: str, rng: random.Random) -> None:
    """Kill the driver at a moment chosen for the mode (RuntimeError if it never gets there)."""
    if mode == "first":
        if rng.random() < 0.15:  # now and then during the imports, before anything is written
            driver.kill_at(driver.spawned + rng.uniform(0.0, 0.3))
            return
        driver.kill_at(driver.wait_line("READY") + rng.uniform(0.0, OPEN_WINDOW_S))
    elif mode == "restart":
        driver.kill_at(driver.wait_line("READY") + rng.uniform(0.0, START_WINDOW_S))
    elif mode == "entering":
        driver.kill_at(driver.wait_line("ACK") + rng.uniform(0.05, ENTERING_DELAY_S))
    elif mode == "finishing":
        driver.wait_line("ACK")
        driver.kill_at(driver.wait_line("FINISH") + rng.uniform(0.0, FINISH_WINDOW_S))
    else:
        raise ValueError(mode)


def run_campaign(tmp_path: Path, seed: int, kills: int) -> Stats:
    """Plan the kills, run them one after another, check after each; fail on the first defect."""
    rng = random.Random(seed)
    stats = Stats()
    folders: dict[str, Folder] = {}
    began = time.monotonic()
    driver: Driver | None = None

    def tally() -> Stats:
        stats.seconds = time.monotonic() - began
        stats.folders = len(folders)
        stats.acks = sum(sum(f.acks.values()) for f in folders.values())
        stats.cards = sum(len(f.cards) for f in folders.values())
        return stats

    def fail(message: str, driver: Driver) -> AssertionError:
        return AssertionError(f"{message}\n{driver.tail()}\n\n{tally().report()}")

    try:
        for number, (name, mode) in enumerate(plan(rng, kills), 1):
            if name not in folders:
                folders[name] = Folder(tmp_path / name.replace(" ", "-"), rng.randrange(2**31))
            folder = folders[name]
            was_opened, resumable = folder.opened, folder.open_survey
            spawned = time.monotonic()
            driver = Driver(folder.path, folder.seed, tmp_path / f"stderr-{number}.txt")
            failure = ""
            try:
                kill_once(driver, mode, rng)
            except RuntimeError as error:
                failure = str(error)
            code = driver.reap()
            lines = driver.texts()
            context = f"kill {number} (seed {seed}, folder {name!r}, driver seed {folder.seed}, mode {mode})"
            if failure or code != -signal.SIGKILL:
                reason = failure or f"exit {code}"
                raise fail(f"{context}: the driver did not run until killed ({reason})", driver)
            read_protocol(lines, folder)
            stats.kills += 1
            stats.modes[mode] += 1
            phase = phase_of(lines, was_opened)
            stats.phases[phase] += 1
            surveys = [line.split() for line in lines if line.startswith("SURVEY")]
            if resumable is not None and surveys:
                first = surveys[0]
                if first[1:2] + first[3:5] != [str(resumable[0]), "resumed", resumable[1]]:
                    raise fail(
                        f"{context}: survey {resumable[0]} was open on page {resumable[1]!r}; "
                        f"the restart said {' '.join(first)!r}",
                        driver,
                    )
            check = check_log(folder)
            stats.mode_seconds[mode] += time.monotonic() - spawned
            stats.acks_checked += check.acks_checked
            stats.where[check.where] += 1
            if phase == "first start":
                stats.outcomes["first start: " + check.where] += 1
            finishing = [line for line in lines if line.startswith("FINISH")]
            if mode == "finishing" and finishing:
                survey_id = int(finishing[0].split()[1])
                done = folder.open_survey is None or folder.open_survey[0] != survey_id
                stats.outcomes["finish: " + ("committed" if done else "rolled back")] += 1
            if check.problems:
                raise fail(f"{context}, phase {phase}: " + "; ".join(check.problems), driver)
    finally:
        if driver is not None:
            driver.reap()
    return tally()


def test_sigkill_while_entering_surveys(tmp_path: Path) -> None:
    """The default run: 22 kills, 14–30 s on the shared 2-core machine (one process start ~0.3 s)."""
    stats = run_campaign(tmp_path, seed=8, kills=22)
    print("\n" + stats.report())
    assert stats.kills >= 22


@pytest.mark.slow
@pytest.mark.timeout(1200)  # 200 kills: about 150 s, slower on a loaded machine
def test_sigkill_many_times(tmp_path: Path) -> None:
    """The long run: 200 kills, about 3½ minutes."""
    stats = run_campaign(tmp_path, seed=80, kills=200)
    print("\n" + stats.report())
    assert stats.kills >= 200
