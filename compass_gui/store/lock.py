"""One compass-gui per compass log: an advisory lock the operating system drops when the process ends.

On POSIX the lock is a BSD ``flock`` on the database file itself, so deleting
some file beside it cannot let a second program in (a lock file could be
deleted while held, and the next program would lock a new one). ``flock``
locks do not interact with the ``fcntl`` byte-range locks SQLite takes on
Linux; but closing *any* descriptor of the database file drops every
``fcntl`` lock the process holds on it, so the lock's descriptor is opened
before SQLite connects and closed only after the connection is closed, and a
second open in the same process is refused without opening the file at all.

On Windows an open file cannot be deleted, so the lock stays a separate file
locked with ``msvcrt``. A crash or a flat battery never leaves a stale lock.
"""

from __future__ import annotations

import errno
import os
import sys
from pathlib import Path

from compass_gui.core.i18n import QT_TRANSLATE_NOOP
from compass_gui.store.messages import Translatable

__all__ = ["LOCK_NAME", "LogLock", "LogLockedError"]

LOCK_NAME = "compass-log.lock"  # beside the database, Windows only

# (device, inode) of every database file this process holds: a second open in this
# process is refused before it opens (and then closes) another descriptor of the file.
_HELD: set[tuple[int, int]] = set()


class LogLockedError(Translatable, RuntimeError):
    """Another program has this compass log open."""

    def __init__(self, template: str, /, **values: object) -> None:
        super().__init__(self._words(template, values))


def _refused(folder: Path) -> LogLockedError:
    return LogLockedError(
        QT_TRANSLATE_NOOP(
            "InputError",
            "the compass log in {folder} is open in another compass-gui; "
            "close that one first (two programs writing one log could lose readings)",
        ),
        folder=folder,
    )


class LogLock:
    """An exclusive, non-blocking lock on the compass log ``database``, held until :meth:`release`."""

    def __init__(self, database: Path) -> None:
        self.database = Path(database)
        self.path = self.database.with_name(LOCK_NAME) if sys.platform == "win32" else self.database
        self._fd: int | None = None
        self._key: tuple[int, int] | None = None

    @property
    def held(self) -> bool:
        return self._fd is not None

    def acquire(self) -> None:
        """Take the lock; LogLockedError if another program (or this one) has the log.

        On POSIX this creates the (empty) database file if there is none yet;
        OSError if the folder does not allow it.
        """
        fd, key = self._take()
        self._fd, self._key = fd, key

    def relock(self) -> None:
        """Lock the file now at the database's path (a new one), then let go of the old one.

        For a damaged log that was set aside: the old descriptor still locks the
        renamed file; the new log must be locked before anyone else can take it.
        Close every SQLite connection to the old file first.
        """
        if sys.platform == "win32":
            return  # the lock file did not move
        old_fd, old_key = self._fd, self._key
        self._fd, self._key = self._take()
        if old_fd is not None:
            os.close(old_fd)
        if old_key is not None:
            _HELD.discard(old_key)

    def release(self) -> None:
        """Let go; on POSIX only after the SQLite connection to the log has been closed."""
        if self._fd is not None:
            os.close(self._fd)  # closing the descriptor drops the lock
            self._fd = None
        if self._key is not None:
            _HELD.discard(self._key)
            self._key = None

    def _take(self) -> tuple[int, tuple[int, int] | None]:
        if sys.platform == "win32":
            return self._take_windows(), None
        import fcntl

        try:
            known = os.stat(self.path)
        except FileNotFoundError:
            pass
        else:
            if (known.st_dev, known.st_ino) in _HELD:
                raise _refused(self.database.parent)
        flags = os.O_CLOEXEC
        try:
            fd = os.open(self.path, os.O_RDWR | os.O_CREAT | flags, 0o666)
        except OSError as error:
            if (
                error.errno not in (errno.EROFS, errno.EACCES, errno.EPERM)
                or not self.path.exists()
            ):
                raise
            # a read-only log: the open refuses it afterwards, with the reason
            fd = os.open(self.path, os.O_RDONLY | flags)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            os.close(fd)  # nobody in this process has the file open through SQLite yet
            raise _refused(self.database.parent) from None
        status = os.fstat(fd)
        key = (status.st_dev, status.st_ino)
        _HELD.add(key)
        return fd, key

    def _take_windows(self) -> int:
        import msvcrt

        fd = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o666)
        try:
            os.lseek(fd, 0, os.SEEK_SET)
            msvcrt.locking(fd, msvcrt.LK_NBLCK, 1)  # type: ignore[attr-defined]
        except OSError:
            os.close(fd)
            raise _refused(self.database.parent) from None
        os.ftruncate(fd, 0)
        os.write(fd, f"{os.getpid()}\n".encode())
        return fd
