"""Work off the GUI thread through one small wrapper.

``TaskRunner.run(label, work, on_done)`` runs ``work(progress)`` in the
thread pool; ``progress(fraction)`` may be called from it. The rule: no UI
calls inside ``work`` — it gets plain values and returns plain values; the
callbacks run on the GUI thread.
"""

from __future__ import annotations

import traceback
from collections.abc import Callable
from typing import Any

from PySide6.QtCore import QObject, QRunnable, QThreadPool, Signal, Slot

from compass_gui.core.errors import CompassError, error_text

__all__ = ["TaskRunner"]

Work = Callable[[Callable[[float], None]], Any]


class _Signals(QObject):
    done = Signal(object)
    failed = Signal(str)
    progress = Signal(float)


class _Job(QRunnable):
    def __init__(self, work: Work, signals: _Signals) -> None:
        super().__init__()
        self.work = work
        self.signals = signals

    @Slot()
    def run(self) -> None:
        try:
            result = self.work(self.signals.progress.emit)
        except CompassError as error:  # bad input: the user is told, no traceback
            self.signals.failed.emit(error_text(error))
        except Exception as error:  # reported to the user, not lost in a thread
            traceback.print_exc()
            self.signals.failed.emit(error_text(error) or error.__class__.__name__)
        else:
            self.signals.done.emit(result)


class TaskRunner(QObject):
    """Runs background work and tells the window when it is busy and how far along."""

    busy_changed = Signal(bool, str)  # busy, what is being done
    progress = Signal(float)

    def __init__(self, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self._pool = QThreadPool.globalInstance()
        self._running: set[_Signals] = set()

    @property
    def busy(self) -> bool:
        return bool(self._running)

    def run(
        self,
        label: str,
        work: Work,
        on_done: Callable[[Any], object],
        on_failed: Callable[[str], None] | None = None,
    ) -> None:
        signals = _Signals()
        self._running.add(signals)

        def finished() -> None:
            self._running.discard(signals)
            if not self._running:
                self.busy_changed.emit(False, "")

        def done(result: Any) -> None:
            finished()
            on_done(result)

        def failed(message: str) -> None:
            finished()
            if on_failed is not None:
                on_failed(message)

        signals.done.connect(done)
        signals.failed.connect(failed)
        signals.progress.connect(self.progress)
        self.busy_changed.emit(True, label)
        self._pool.start(_Job(work, signals))

    def wait(self, msecs: int = 30000) -> bool:
        """Wait for the pool to finish (tests and shutdown)."""
        return self._pool.waitForDone(msecs)
