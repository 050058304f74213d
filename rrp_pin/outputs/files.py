"""Result files: the reactions table, and an output folder replaced as a whole, under a lock.

A run writes a complete new folder beside the output folder (``.rrp-<key>.stage-<pid>``,
a short name, so that an output folder's name may have all of 255 bytes), then swaps it in
with one atomic exchange of the two folders (Linux ``renameat2(RENAME_EXCHANGE)``; where
that is missing, two renames of whole folders, the old one first), then removes the old
folder's files. All of it happens under an OS file lock beside the output folder
(``.rrp-<key>.lock``, :func:`fcntl.flock`): a second run into the same folder waits, and
says so. Under the lock, a run first finishes what a killed run left: a folder moved aside
but not yet replaced is put back, and staging and old folders are removed.

Nothing a run did not write is deleted: an existing output folder is replaced only when it
is empty, or when every entry in it is a file that an earlier run listed in its
``summary.json`` (or one of the names a run writes); otherwise the run stops with one line
before touching anything.
"""

from __future__ import annotations

import contextlib
import errno
import hashlib
import json
import os
import shutil
import signal
import stat
import sys
import threading
import time
from collections.abc import Callable, Collection, Iterator
from pathlib import Path
from typing import TYPE_CHECKING

from rrp_pin.errors import InvalidValueError

try:
    import fcntl
except ImportError:  # Windows: no lock between runs, the rest as elsewhere
    fcntl = None

if TYPE_CHECKING:
    import numpy as np

    from rrp_pin.result import Analysis

__all__ = [
    "LOCK_WAIT_S",
    "MANIFEST",
    "InterruptedAfterWriting",
    "check_output_path",
    "staged_output",
    "write_reactions_csv",
]

MANIFEST = "summary.json"
"""The file of a run's output folder whose ``"files"`` lists what the run wrote."""

LOCK_WAIT_S = 300.0
"""How long a run waits for another run writing into the same output folder [s]."""

_CHUNK_ROWS = 8192  # rows turned into text at a time: bounded memory for long runs
_FORMULA_STARTS = ("=", "+", "-", "@", "\t", "\r")  # OWASP's list for CSV injection
_AT_FDCWD = -100
_RENAME_EXCHANGE = 2


def _texts(values: np.ndarray) -> list[str]:
    """One column's cells: floats in full precision (``repr``), integers and names as such."""
    if values.dtype.kind in "iu":
        return [str(v) for v in values.tolist()]
    if values.dtype.kind in "US":
        return [_quoted(str(v)) for v in values.tolist()]
    return [repr(v) for v in values.astype(float).tolist()]


def _quoted(text: str) -> str:
    """A text cell as the ``csv`` module writes it, defused for spreadsheets.

    A cell that a spreadsheet would take for a formula (it starts with ``=``, ``+``,
    ``-``, ``@``, a tab or a carriage return) gets a leading ``'``, as OWASP advises
    against CSV injection; numbers are not text cells and never get one. Then the cell is
    quoted only when it has to be.
    """
    if text.startswith(_FORMULA_STARTS):
        text = "'" + text
    if any(c in text for c in ',"\r\n'):
        return '"' + text.replace('"', '""') + '"'
    return text


def write_reactions_csv(analysis: Analysis, path: Path) -> None:
    """Write ``reactions.csv``: a header row, then one row a sample, floats in full precision.

    The columns are :meth:`rrp_pin.Analysis.columns`; integers (the ``segment`` column)
    are written as integers. The text is what :mod:`csv` would write, column by column
    (a million rows in seconds), except that a text cell (a header, a joint's name) that a
    spreadsheet would run as a formula starts with ``'`` (OWASP's advice on CSV injection).
    """
    import numpy as np

    columns = [(header, np.asarray(values)) for header, values in analysis.columns()]
    with path.open("w", newline="", encoding="utf-8") as stream:
        stream.write(",".join(_quoted(header) for header, _ in columns) + "\n")
        for start in range(0, len(analysis.t_s), _CHUNK_ROWS):
            cells = [_texts(values[start : start + _CHUNK_ROWS]) for _, values in columns]
            stream.write("".join(",".join(row) + "\n" for row in zip(*cells, strict=True)))


class InterruptedAfterWriting(KeyboardInterrupt):
    """Ctrl-C (or SIGTERM) arrived while the new output folder was being swapped in.

    The swap was finished first, so the folder holds this run's complete results.

    Parameters
    ----------
    out_dir
        The output folder, as given.
    """

    def __init__(self, out_dir: Path) -> None:
        self.out_dir = out_dir
        super().__init__(f"interrupted after {out_dir} was written")


def _bad_out(out_dir: Path, expected: str, reason: str) -> InvalidValueError:
    return InvalidValueError("--out", str(out_dir), expected, reason)


_WRITABLE = "a folder that can be created and written to"


def _name_max(folder: Path) -> int:
    try:
        return os.pathconf(folder, "PC_NAME_MAX")
    except (OSError, ValueError):
        return 255


def check_output_path(out_dir: Path | str) -> Path:
    """Check that ``out_dir`` can be an output folder, without writing anything.

    Parameters
    ----------
    out_dir
        The output folder as given (``--out``); it may be missing, or a symbolic link to a
        folder (whose target is then the folder written).

    Returns
    -------
    Path
        The absolute folder that will be written, symbolic links resolved.

    Raises
    ------
    InvalidValueError
        If it is a file, under a file, a symbolic link loop or a link to nothing, if its
        name is longer than the file system allows, or if it (or, when missing, the
        folder it would be made in) cannot be written to.
    """
    out_dir = Path(out_dir)
    path = Path(os.path.abspath(out_dir))
    size, name_max = len(os.fsencode(path.name)), _name_max(_first_existing(path.parent))
    if size > name_max:
        reason = f"its name has {size} bytes, and a name has at most {name_max}"
        raise _bad_out(out_dir, _WRITABLE, reason)
    try:
        info = os.lstat(path)
    except FileNotFoundError:
        info = None
    except OSError as error:
        raise _parent_error(out_dir, path, error) from None
    if info is not None and stat.S_ISLNK(info.st_mode):
        link = os.readlink(path)
        try:
            info = os.stat(path)
        except FileNotFoundError:
            raise _bad_out(
                out_dir, _WRITABLE, f"it is a symbolic link to {link}, which does not exist"
            ) from None
        except OSError as error:
            if error.errno == errno.ELOOP:
                reason = f"it is a symbolic link loop ({path} -> {link})"
                raise _bad_out(out_dir, _WRITABLE, reason) from None
            raise _parent_error(out_dir, path, error) from None
        path = Path(os.path.realpath(path))
    if info is not None and os.path.ismount(path):
        raise _bad_out(out_dir, "a folder that is not a mount point", "give one inside it")
    if info is not None and not stat.S_ISDIR(info.st_mode):
        raise _bad_out(out_dir, "a folder", "this is a file")
    for folder in path.parents if info is None else ():
        if os.path.islink(folder) and not os.path.exists(folder):
            reason = f"{folder} is a symbolic link to {os.readlink(folder)}, which does not exist"
            raise _bad_out(out_dir, _WRITABLE, reason)
    parent = Path(os.path.realpath(path.parent))
    target = parent / path.name
    if path.name in ("", ".", ".."):  # "/" or a path ending in ".."
        raise _bad_out(out_dir, "a folder with a name", "not a file system root")
    existing = _first_existing(parent)
    for folder in (existing, target) if info is not None else (existing,):
        if not os.access(folder, os.R_OK | os.W_OK | os.X_OK):
            raise _bad_out(out_dir, _WRITABLE, f"{folder} is not writable")
    return target


def _first_existing(folder: Path) -> Path:
    """The folder, or its nearest ancestor that is a folder (a file under it cannot be)."""
    return next(p for p in (folder, *folder.parents) if os.path.isdir(p))


def _parent_error(out_dir: Path, path: Path, error: OSError) -> InvalidValueError:
    """The error for a path whose parent chain cannot be followed."""
    files = [p for p in path.parents if _is_file(p)]
    if files:
        reason = f"{files[-1]} is a file"
    elif error.errno == errno.ELOOP:
        reason = "a folder on its path is a symbolic link loop"
    else:
        reason = error.strerror or str(error)
    return _bad_out(out_dir, _WRITABLE, reason)


def _is_file(path: Path) -> bool:
    try:
        return not stat.S_ISDIR(os.stat(path).st_mode)
    except OSError:
        return False


def _key(name: str) -> str:
    """A short key of the output folder's name for the lock and staging names beside it."""
    return ".rrp-" + hashlib.sha256(os.fsencode(name)).hexdigest()[:12]


def _after(step: str) -> None:
    """Called after each step of the swap (the tests kill the process here)."""


def _lock_holder(fd: int) -> str:
    with contextlib.suppress(OSError):
        text = os.pread(fd, 32, 0).decode("ascii", "replace").strip()
        if text.isdigit():
            return f" (process {text})"
    return ""


def _open_lock(path: Path) -> int:
    try:
        return os.open(path, os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o666)
    except PermissionError:  # someone else's lock file: a read-only descriptor locks too
        return os.open(path, os.O_RDONLY | os.O_CLOEXEC)


def _is_same_file(fd: int, path: Path) -> bool:
    """Whether ``path`` still names the file open at ``fd`` (a finished run unlinks it)."""
    try:
        named = os.stat(path)
    except FileNotFoundError:
        return False
    held = os.fstat(fd)
    return (named.st_dev, named.st_ino) == (held.st_dev, held.st_ino)


@contextlib.contextmanager
def _locked(lock: Path, out_dir: Path, wait_s: float, say: Callable[[str], None]) -> Iterator[None]:
    """Hold the output folder's lock; wait up to ``wait_s`` for another run to let it go."""
    deadline = time.monotonic() + wait_s
    told = False
    while True:
        try:
            fd = _open_lock(lock)
        except OSError as error:  # e.g. a read-only file system, which root cannot write either
            raise _bad_out(out_dir, _WRITABLE, f"{lock.parent}: {error.strerror}") from None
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
                break
        except BaseException:
            os.close(fd)
            raise
        os.close(fd)  # the lock file was removed by the run that held it: lock the new one
    try:
        with contextlib.suppress(OSError):
            os.ftruncate(fd, 0)
            os.pwrite(fd, f"{os.getpid()}\n".encode(), 0)
        yield
    finally:
        with contextlib.suppress(OSError):
            os.unlink(lock)  # while still holding it: a waiting run then locks a new file
        os.close(fd)


def _not_ours(out_dir: Path, reason: str) -> InvalidValueError:
    return _bad_out(
        out_dir,
        "a new or empty folder, or the output folder of an earlier run",
        f"{reason}; move it out of the folder or choose another --out",
    )


def _manifest(folder: Path) -> set[str] | None:
    """The names the run that wrote ``folder`` listed in its ``summary.json``, if any."""
    path = folder / MANIFEST
    try:
        if not stat.S_ISREG(os.lstat(path).st_mode):
            return None
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    files = data.get("files") if isinstance(data, dict) else None
    if not isinstance(files, list) or not all(isinstance(name, str) for name in files):
        return None
    return {name for name in files if name and "/" not in name and name not in (".", "..")}


def _previous_outputs(target: Path, out_dir: Path, known: Collection[str]) -> list[str] | None:
    """What a new run may remove from ``target``: ``None`` when missing, else its files.

    The files come in the order to remove them, ``summary.json`` last (the next run reads
    it to finish a removal that was cut short).

    Raises
    ------
    InvalidValueError
        If ``target`` holds anything not written by an earlier run (a folder, a link, a
        file that run did not list), or is not empty and has no ``summary.json``.
    """
    try:
        entries = sorted(os.listdir(target))
    except FileNotFoundError:
        return None
    if not entries:
        return []
    listed = _manifest(target)
    if listed is None and MANIFEST in entries:
        raise _not_ours(out_dir, f"its {MANIFEST} is not one that a run of rrp-pin wrote")
    if listed is None:
        more = f" and {len(entries) - 1} more" if len(entries) > 1 else ""
        raise _not_ours(out_dir, f"it holds {entries[0]}{more} but no {MANIFEST} of a run")
    allowed = listed | set(known) | {MANIFEST}
    for name in entries:
        mode = os.lstat(target / name).st_mode
        if name not in allowed:
            raise _not_ours(out_dir, f"it holds {name}, which no run of rrp-pin wrote")
        if stat.S_ISDIR(mode):
            raise _not_ours(out_dir, f"its {name} is a folder, which no run of rrp-pin wrote")
        if not stat.S_ISREG(mode):
            raise _not_ours(out_dir, f"its {name} is a link, which no run of rrp-pin wrote")
    return sorted(entries, key=lambda name: name == MANIFEST)


def _remove_outputs(folder: Path, names: Collection[str]) -> bool:
    """Remove ``names`` (plain files) from ``folder``, then the folder if that empties it.

    Returns whether the folder is gone; one that holds anything else is kept.
    """
    for name in names:
        with contextlib.suppress(FileNotFoundError, IsADirectoryError, PermissionError):
            os.unlink(folder / name)
        _after(f"removed {name}")
    try:
        os.rmdir(folder)
    except FileNotFoundError:
        return True
    except OSError:
        return False
    _after("removed the old folder")
    return True


def _exchange(first: Path, second: Path) -> bool:
    """Swap two folders in one atomic step; ``False`` where the system cannot."""
    if not sys.platform.startswith("linux"):
        return False
    import ctypes

    libc = ctypes.CDLL(None, use_errno=True)
    if not hasattr(libc, "renameat2"):
        return False
    done = libc.renameat2(
        _AT_FDCWD, os.fsencode(first), _AT_FDCWD, os.fsencode(second), _RENAME_EXCHANGE
    )
    if done == 0:
        return True
    code = ctypes.get_errno()
    if code in (errno.EINVAL, errno.ENOSYS, errno.ENOTSUP):  # this file system cannot
        return False
    raise OSError(code, os.strerror(code), str(second))


@contextlib.contextmanager
def _signals_held() -> Iterator[list[int]]:
    """Hold Ctrl-C and SIGTERM while the folders are swapped; list what arrived."""
    arrived: list[int] = []
    if threading.current_thread() is not threading.main_thread():
        yield arrived
        return
    previous = {}
    for number in (signal.SIGINT, signal.SIGTERM):
        handler = signal.getsignal(number)
        if callable(handler):  # a Python handler (Ctrl-C's, or the command line's SIGTERM)
            previous[number] = signal.signal(number, lambda n, _: arrived.append(n))
    try:
        yield arrived
    finally:
        for number, handler in previous.items():
            signal.signal(number, handler)


def _recover(
    parent: Path, target: Path, known: Collection[str], say: Callable[[str], None]
) -> None:
    """Finish what a killed run left beside ``target`` (the caller holds the lock).

    A folder moved aside whose replacement never came is put back; staging folders are
    removed; old folders lose the files their run listed, and go when that empties them.
    Staging folders of rrp-pin before the lock (``.<name>.staging-XXXXXXXX``) go too.
    """
    key = _key(target.name)
    legacy = f".{target.name}.staging-"
    stages, olds = [], []
    with os.scandir(parent) as entries:
        for entry in entries:
            if not entry.is_dir(follow_symlinks=False):
                continue
            if entry.name.startswith(key + ".stage-") or (
                entry.name.startswith(legacy) and len(entry.name) == len(legacy) + 8
            ):
                stages.append(Path(entry.path))
            elif entry.name.startswith(key + ".old-"):
                olds.append(Path(entry.path))
    if olds and not os.path.lexists(target):
        os.rename(olds.pop(0), target)  # killed between the two renames: the old one back
    for stage in stages:
        shutil.rmtree(stage, ignore_errors=True)
    for old in olds:
        names = [*sorted(((_manifest(old) or set()) | set(known)) - {MANIFEST}), MANIFEST]
        if not _remove_outputs(old, names):
            say(f"note: kept {old}: it holds files no run of rrp-pin wrote")


@contextlib.contextmanager
def staged_output(
    out_dir: Path | str,
    *,
    known: Collection[str] = (),
    wait_s: float = LOCK_WAIT_S,
    say: Callable[[str], None] | None = None,
) -> Iterator[Path]:
    """Give a new folder to write into; on success, make it the output folder as a whole.

    Under the output folder's lock: what killed runs left beside it is cleaned up, the
    existing folder is checked (before anything is written), a staging folder is made
    beside it, and, once the body is done, swapped in for the old folder, whose files are
    then removed. If the body raises, or the process is killed at any point, the output
    folder is either wholly the old one or wholly the new one.

    Parameters
    ----------
    out_dir
        The output folder. Missing, empty, or a folder an earlier run wrote (every entry a
        file listed in its ``summary.json``, or named in ``known``); missing parents are
        created.
    known
        Names of files a run may write that may be in an earlier run's folder without being
        in its ``summary.json`` (rrp-pin before 23 kept files of runs before it).
    wait_s
        How long to wait for another run writing into the same folder [s].
    say
        Where a one-line note goes (waiting for another run); stderr when omitted.

    Yields
    ------
    Path
        The staging folder, empty, with the permissions the umask gives.

    Raises
    ------
    InvalidValueError
        If ``out_dir`` cannot be an output folder (:func:`check_output_path`), holds
        anything no run wrote, or another run keeps writing into it for ``wait_s``.
    InterruptedAfterWriting
        If Ctrl-C (or SIGTERM, when it has a Python handler) came during the swap, which
        was finished first.
    """
    out_dir = Path(out_dir)
    say = say or (lambda line: print(line, file=sys.stderr))
    target = check_output_path(out_dir)
    parent = target.parent
    try:
        parent.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise _bad_out(out_dir, _WRITABLE, error.strerror or str(error)) from None
    key = _key(target.name)
    with _locked(parent / f"{key}.lock", out_dir, wait_s, say):
        _after("locked")
        _recover(parent, target, known, say)
        _after("recovered")
        previous = _previous_outputs(target, out_dir, known)
        staging = parent / f"{key}.stage-{os.getpid()}"
        os.mkdir(staging)  # 0o777 less the umask, as the folder should be
        swapping = False
        try:
            yield staging
            _after("staged")
            with _signals_held() as arrived:
                previous = _previous_outputs(target, out_dir, known)  # the user may have meddled
                swapping = True
                _swap(staging, target, previous, parent / f"{key}.old-{os.getpid()}", say)
            if arrived:
                raise InterruptedAfterWriting(out_dir)
        finally:
            if not swapping:
                shutil.rmtree(staging, ignore_errors=True)


def _swap(
    staging: Path,
    target: Path,
    previous: list[str] | None,
    old: Path,
    say: Callable[[str], None],
) -> None:
    """Put ``staging`` in the place of ``target``; remove what was there.

    If the first move fails, nothing has moved, and ``staging`` is removed.
    """
    try:
        if previous is None:
            os.rename(staging, target)
        else:
            exchanged = _exchange(staging, target)
            if not exchanged:
                os.rename(target, old)
    except BaseException:
        shutil.rmtree(staging, ignore_errors=True)
        raise
    if previous is None:
        _after("renamed")
        return
    if exchanged:
        _after("exchanged")
        os.rename(staging, old)  # the old folder, under the name the next run finishes
        _after("renamed the old folder")
    else:
        _after("moved the old folder aside")
        try:
            os.rename(staging, target)
        except BaseException:
            os.rename(old, target)
            shutil.rmtree(staging, ignore_errors=True)
            raise
        _after("moved the new folder in")
    if not _remove_outputs(old, previous):
        say(f"note: kept {old}: it holds files no run of rrp-pin wrote")
