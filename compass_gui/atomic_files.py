"""Writing a file whole or not at all, with the permissions a plain ``open()`` would give it.

Used by the printing (PDFs) and the workspace (JSON exports): the file is
written beside its target, flushed to disk and moved into place, so a failure
(a full disk, a killed process) leaves the old file or none, never half of
one. ``mkstemp`` makes files 0600; the written file instead gets the mode of
the file it replaces, or 0o666 less the umask for a new one. Standard library
only: every layer may use it.
"""

from __future__ import annotations

import os
import stat
import tempfile
import threading
from collections.abc import Callable
from pathlib import Path

__all__ = ["file_mode_for", "write_atomically"]

_UMASK_LOCK = threading.Lock()


def write_atomically(target: Path | str, write: Callable[[Path], object]) -> None:
    """Call ``write(temporary)`` for a file beside ``target``, then put it in ``target``'s place."""
    target = Path(target)
    handle, name = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=target.parent)
    os.close(handle)
    temporary = Path(name)
    try:
        write(temporary)
        descriptor = os.open(temporary, os.O_RDONLY)
        try:
            os.fsync(descriptor)  # on disk before it takes the target's place
        finally:
            os.close(descriptor)
        os.chmod(temporary, file_mode_for(target))  # mkstemp made it 0600
        os.replace(temporary, target)
    except BaseException:
        temporary.unlink(missing_ok=True)
        raise


def file_mode_for(target: Path) -> int:
    """The permissions a written file gets: the replaced file's, or what ``open()`` would give."""
    try:
        return stat.S_IMODE(os.stat(target).st_mode)
    except FileNotFoundError:
        return 0o666 & ~_umask()


def _umask() -> int:
    """The process's umask, read without changing it where the system allows (Linux ≥ 4.7).

    Elsewhere it can only be read by setting it: briefly to 0o077, so that a
    file another thread creates meanwhile is private rather than too open.
    """
    mask = _umask_from_proc()
    if mask is not None:
        return mask
    with _UMASK_LOCK:
        mask = os.umask(0o077)
        os.umask(mask)
    return mask


def _umask_from_proc() -> int | None:
    try:
        with open("/proc/self/status", encoding="ascii") as status:
            for line in status:
                if line.startswith("Umask:"):
                    return int(line.split()[1], 8)
    except (OSError, ValueError):
        pass
    return None
