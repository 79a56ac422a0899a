"""One run, one folder: :class:`RunFolder` holds a lock on the run folder for the life of a run.

The lock is ``flock`` on the folder itself (no lock file; the kernel drops it when the process
ends, ``kill -9`` included). Holding it, a run clears the temporary files that a process killed
mid-save left behind. A folder the run made is removed again if the run fails before its first
save, so a failed start leaves no half run folder (and the next run is not pushed to ``NAME-2``),
nor a ``runs/`` folder it made for it. A sweep holds its study's folder the same way
(:class:`StudyFolder`), so two sweeps never write one study.
"""

from __future__ import annotations

import fcntl
import os
import shutil
from pathlib import Path

from traffic_dqn.config import ConfigError
from traffic_dqn.io import remove_stale_temp_files


class RunFolderInUse(ConfigError):
    """Another process is writing to the run folder."""


class RunFolder:
    """``with RunFolder(path):`` makes ``path`` if needed and locks it; see the module docstring.

    Raises :class:`RunFolderInUse` if another run holds it, and lets the ``OSError`` of a folder
    that cannot be made through (``traffic_dqn.io.os_error_message`` words it).
    """

    def __init__(self, path: str | os.PathLike) -> None:
        self.path = Path(path)
        self._fd: int | None = None
        self._made: Path | None = None  # the top folder this run made (runs/ too, if new)

    def __enter__(self) -> RunFolder:
        if not self.path.is_dir():
            self._made = self.path
            while not self._made.parent.exists():
                self._made = self._made.parent
        self.path.mkdir(parents=True, exist_ok=True)
        fd = os.open(self.path, os.O_RDONLY | os.O_DIRECTORY)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            os.close(fd)
            raise RunFolderInUse(self._in_use_message()) from None
        self._fd = fd
        remove_stale_temp_files(self.path)
        return self

    def __exit__(self, exc_type, exc, tb) -> None:
        try:
            if exc_type is not None and self._made and not self._holds_work():
                shutil.rmtree(self._made, ignore_errors=True)
        finally:
            os.close(self._fd)
            self._fd = None

    def _in_use_message(self) -> str:
        return (f"{self.path} is in use by another traffic-dqn run (it holds the folder's lock): "
                f"wait for it to end, or choose another run name (--name)")

    def _holds_work(self) -> bool:
        return (self.path / "brain.pt").exists()


class StudyFolder(RunFolder):
    """``with StudyFolder(path):`` as :class:`RunFolder`, for a sweep's study folder: a folder it
    made is removed again on failure only while no run of the study is stored in it."""

    def _in_use_message(self) -> str:
        return (f"{self.path} is in use by another traffic-dqn sweep (it holds the folder's "
                f"lock): wait for it to end, or give the study another name (--set name=NAME)")

    def _holds_work(self) -> bool:
        return self.path.is_dir() and any(self.path.iterdir())


def is_in_use(path: str | os.PathLike) -> bool:
    """Whether a run holds the lock on the folder ``path`` now."""
    try:
        fd = os.open(path, os.O_RDONLY | os.O_DIRECTORY)
    except OSError:
        return False
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        return True
    finally:
        os.close(fd)  # closing drops a lock this call took
    return False
