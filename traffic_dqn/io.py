"""Atomic file writes: a reader sees the old file or the new one, never half of either.

The temporary file of a write to ``DIR/NAME.SUFFIX`` is ``DIR/.NAME.XXXXXXXX.tmp.SUFFIX`` (eight
random characters from ``tempfile``); a process killed mid-write leaves it behind, and
:func:`remove_stale_temp_files` clears such files from a folder nobody else is writing to.
An :class:`OSError` while writing names the file that was meant to be written, not its temporary
file; :func:`os_error_message` turns one into a line for the user.
"""

from __future__ import annotations

import contextlib
import errno
import os
import re
import tempfile
from collections.abc import Iterator
from pathlib import Path

from traffic_dqn.errors import TrafficDqnError


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


@contextlib.contextmanager
def atomic_path(path: str | os.PathLike) -> Iterator[Path]:
    """Yield a temporary path beside ``path``; on success it replaces ``path`` in one step.

    On an exception the temporary file is removed and ``path`` is left as it was. The file is
    flushed to disk before the rename and gets the ordinary permissions a new file would.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    try:  # the real suffix last: writers that pick a format by extension (ffmpeg) still do
        fd, tmp = tempfile.mkstemp(prefix=f".{path.stem}.", suffix=f".tmp{path.suffix}",
                                   dir=path.parent)
    except OSError as error:  # a read-only or full folder: name the file meant, not the temp
        raise OSError(error.errno, error.strerror or str(error), str(path)) from None
    os.close(fd)
    tmp_path = Path(tmp)
    try:
        yield tmp_path
        with open(tmp_path, "rb+") as written:
            os.fsync(written.fileno())
        tmp_path.chmod(0o666 & ~_umask())  # mkstemp makes it private (0600)
        os.replace(tmp_path, path)
    except OSError as error:
        if error.filename not in (None, str(tmp_path)):
            raise
        # a full disk shows up on the temporary file (or on no file at all): name the real one
        raise OSError(error.errno, error.strerror or str(error), str(path)) from error
    finally:
        tmp_path.unlink(missing_ok=True)


_TEMP_NAME = re.compile(r"\..+\.[a-z0-9_]{8}\.tmp(\.[^.]+)?")


def remove_stale_temp_files(folder: str | os.PathLike) -> list[Path]:
    """Delete the temporary files that interrupted :func:`atomic_path` writes left in ``folder``.

    Only call it while no other process writes there (the run folder's lock): a live write's
    temporary file has the same name. Returns the files removed.
    """
    stale = [p for p in Path(folder).iterdir() if _TEMP_NAME.fullmatch(p.name) and p.is_file()]
    for path in stale:
        path.unlink(missing_ok=True)
    return stale


_OS_ERROR_FIXES = {
    errno.ENOSPC: "free some space; the files saved before are intact",
    errno.EDQUOT: "free some space; the files saved before are intact",
    errno.EROFS: "the file system is read-only: choose a writable folder ({option})",
    errno.EACCES: "no permission to write there: choose a folder you may write to",
    errno.EPERM: "no permission to write there: choose a folder you may write to",
    errno.EEXIST: "it is a file, not a folder: choose another name (--name)",
    errno.ENOTDIR: "part of that path is a file, not a folder: choose another {option}",
    errno.ENOENT: "no folder can be made there (a missing parent, or a special file system "
    "such as /proc): choose another {option}",
}


def os_error_message(error: OSError, option: str = "--runs-dir") -> str:
    """One line for the user: the path, the cause (with its errno name) and the fix (``option``:
    the command-line option that chose the path)."""
    cause = error.strerror or str(error)
    name = errno.errorcode.get(error.errno or 0)
    fix = _OS_ERROR_FIXES.get(error.errno or 0, "").format(option=option)
    return (f"{error.filename or 'a file'}: {cause}" + (f" ({name})" if name else "")
            + (f"; {fix}" if fix else ""))


class NotWritable(TrafficDqnError, OSError):
    """A file cannot be written where the user asked; the message names it and the fix."""


def check_writable(path: str | os.PathLike, option: str) -> None:
    """A :class:`NotWritable` naming ``path`` and ``option`` unless a file can be written there
    now (its nearest existing folder is probed with a temporary file, removed at once): called
    before a command does its work, so that nothing else is written first."""
    path = Path(path)
    folder = path.parent
    while not folder.exists() and folder != folder.parent:
        folder = folder.parent
    try:
        if path.is_dir():
            raise IsADirectoryError(errno.EISDIR, os.strerror(errno.EISDIR), str(path))
        fd, probe = tempfile.mkstemp(prefix=f".{path.stem}.", suffix=".tmp", dir=folder)
    except OSError as error:
        error = OSError(error.errno, error.strerror or str(error), str(path))
        raise NotWritable(f"{option} {os_error_message(error, option)}") from None
    os.close(fd)
    os.unlink(probe)


def atomic_write_text(path: str | os.PathLike, text: str) -> None:
    with atomic_path(path) as tmp:
        tmp.write_text(text)
