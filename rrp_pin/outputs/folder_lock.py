"""The lock beside an output folder: one run at a time writes into it, the others wait.

The lock is `fcntl.flock` on ``.rrp-<key>.lock`` beside the folder, always on a file
the run created (``O_EXCL``, never through a symbolic link): a lock file a killed run left
is locked, then removed, and a new one made, so only a file this run created ever gets
its process id. A second run waits (and says so once), up to a limit, then stops with one
line. On systems without `fcntl` (Windows) there is no lock between runs.
"""

from __future__ import annotations

import contextlib
import errno
import os
import stat
import time
from collections.abc import Callable, Iterator
from pathlib import Path

from rrp_pin.errors import InvalidValueError

try:
    import fcntl
except ImportError:  # Windows: no lock between runs
    fcntl = None

__all__ = ["NO_BLOCK", "NO_FOLLOW", "locked"]

NO_FOLLOW = getattr(os, "O_NOFOLLOW", 0) | getattr(os, "O_CLOEXEC", 0)
"""Flags of an open that never follows a symbolic link and is not inherited."""
NO_BLOCK = getattr(os, "O_NONBLOCK", 0)
"""The flag that keeps an open of a FIFO planted at a path from hanging."""
_PID_BYTES = 32  # a lock file holds a process id and a newline, nothing more


def _bad_out(out_dir: Path, expected: str, reason: str) -> InvalidValueError:
    return InvalidValueError("--out", str(out_dir), expected, reason)


def _lock_holder(fd: int) -> str:
    with contextlib.suppress(OSError):
        text = os.pread(fd, _PID_BYTES, 0).decode("ascii", "replace").strip()
        if text.isdigit():
            return f" (process {text})"
    return ""


def _bad_lock(out_dir: Path, lock: Path, reason: str) -> InvalidValueError:
    return _bad_out(out_dir, "a folder whose lock file rrp-pin can use", f"{lock} {reason}")


def _open_lock(lock: Path, out_dir: Path) -> tuple[int, bool] | None:
    """Open the lock file: ``(descriptor, created)``, or ``None`` if it just went away.

    A new one is created (never through a symbolic link). An existing one is opened
    read-only, which locks as well, and only if it is a plain file of this user with one
    name and nothing in it but a process id: a lock file a killed run left. It is never
    written to.

    Raises
    ------
    InvalidValueError
        If the lock path is anything else (a link, a folder, someone else's file, a file
        with content), or cannot be created.
    """
    try:
        return os.open(lock, os.O_RDWR | os.O_CREAT | os.O_EXCL | NO_FOLLOW, 0o666), True
    except FileExistsError:
        pass
    except OSError as error:  # e.g. a read-only file system, which root cannot write either
        raise _bad_out(
            out_dir,
            "a folder that can be created and written to",
            f"{lock.parent}: {error.strerror}",
        ) from None
    try:
        fd = os.open(lock, os.O_RDONLY | NO_FOLLOW | NO_BLOCK)
    except FileNotFoundError:
        return None
    except OSError as error:
        if error.errno == errno.ELOOP or os.path.islink(lock):
            raise _bad_lock(out_dir, lock, "is a symbolic link; remove it") from None
        raise _bad_lock(out_dir, lock, f"cannot be opened ({error.strerror})") from None
    try:
        info = os.fstat(fd)
        if not stat.S_ISREG(info.st_mode):
            raise _bad_lock(out_dir, lock, "is not a plain file; remove it")
        if hasattr(os, "geteuid") and info.st_uid != os.geteuid():
            reason = f"belongs to another user (uid {info.st_uid}); choose another --out"
            raise _bad_lock(out_dir, lock, reason)
        if info.st_nlink != 1:
            raise _bad_lock(out_dir, lock, "has other names (hard links); remove it")
        text = os.pread(fd, _PID_BYTES + 1, 0)
        if len(text) > _PID_BYTES or not (text.strip() == b"" or text.strip().isdigit()):
            raise _bad_lock(out_dir, lock, "holds more than a process id; remove it")
    except BaseException:
        os.close(fd)
        raise
    return fd, False


def _is_same_file(fd: int, path: Path) -> bool:
    """Whether ``path`` still names the file open at ``fd`` (a finished run unlinks it)."""
    try:
        named = os.lstat(path)
    except FileNotFoundError:
        return False
    held = os.fstat(fd)
    return (named.st_dev, named.st_ino) == (held.st_dev, held.st_ino)


@contextlib.contextmanager
def locked(lock: Path, out_dir: Path, wait_s: float, say: Callable[[str], None]) -> Iterator[None]:
    """Hold the output folder's lock; wait up to ``wait_s`` for another run to let it go.

    The lock is always held on a file this run created, and only that file gets this
    run's process id: a lock file a killed run left is locked, then removed, and a new
    one made (a run waiting on the old one sees it gone and comes to the new one).
    """
    deadline = time.monotonic() + wait_s
    told = False
    while True:
        opened = _open_lock(lock, out_dir)
        if opened is None:
            continue
        fd, created = opened
        try:
            while True:
                try:
                    if fcntl is not None:
                        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
                    break
                except BlockingIOError:
                    holder = _lock_holder(fd)
                    if time.monotonic() >= deadline:
                        raise _bad_out(
                            out_dir,
                            "a folder no other run is writing into",
                            f"another rrp-pin run{holder} has been writing into it for over "
                            f"{wait_s:g} s; let it finish or choose another --out",
                        ) from None
                    if not told:
                        say(f"note: waiting for another rrp-pin run{holder} writing into {out_dir}")
                        told = True
                    time.sleep(0.05)
            if _is_same_file(fd, lock):
                if created:
                    break
                os.unlink(lock)  # a killed run's: gone while locked, as at the end of a run
        except BaseException:
            os.close(fd)
            raise
        os.close(fd)  # the lock file was removed by the run that held it: lock the new one
    try:
        with contextlib.suppress(OSError):
            os.pwrite(fd, f"{os.getpid()}\n".encode(), 0)  # a file this run created
        yield
    finally:
        with contextlib.suppress(OSError):
            if _is_same_file(fd, lock):
                os.unlink(lock)  # while still holding it: a waiting run then locks a new file
        os.close(fd)
