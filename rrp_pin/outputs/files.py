"""The output folder, replaced as a whole under a lock, and what ``--out`` may name.

A run writes a complete new folder beside the output folder (``.rrp-<key>.stage-<pid>``,
a short name, so that an output folder's name may have all of 255 bytes), then swaps it in
with one atomic exchange of the two folders (Linux ``renameat2(RENAME_EXCHANGE)``; where
that is missing, two renames of whole folders, the old one first, recorded beforehand in
``.rrp-<key>.swap``), then removes the old folder's files. All of it happens under an OS
file lock beside the output folder (``.rrp-<key>.lock``,
`rrp_pin.outputs.folder_lock.locked`): a second run into the same folder waits, and
says so. Under the lock, a run first finishes what a killed run left: the old folder that
the journal records as moved aside, if its replacement never came, is put back (no other
folder ever is), and staging and old folders are removed.

Nothing a run did not write is deleted: an existing output folder is replaced only when it
is empty, or when every entry in it is a file that an earlier run listed in its
``summary.json`` (or one of the names a run writes); otherwise the run stops with one line
before touching anything (`check_output_folder` tells so up front, reading only).
A run does not replace the folder the user works in: the current working folder and its
parents are refused.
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
from collections.abc import Callable, Collection, Iterator
from pathlib import Path
from typing import TYPE_CHECKING

from rrp_pin.errors import InvalidValueError
from rrp_pin.outputs.folder_lock import NO_BLOCK, NO_FOLLOW, locked

if TYPE_CHECKING:
    pass

__all__ = [
    "LOCK_WAIT_S",
    "MANIFEST",
    "MANIFEST_MAX_BYTES",
    "InterruptedAfterWriting",
    "check_output_folder",
    "check_output_path",
    "staged_output",
]

MANIFEST = "summary.json"
"""The file of a run's output folder whose ``"files"`` lists what the run wrote."""

LOCK_WAIT_S = 300.0
"""How long a run waits for another run writing into the same output folder [s]."""

_AT_FDCWD = -100
_RENAME_EXCHANGE = 2


class InterruptedAfterWriting(KeyboardInterrupt):
    """Ctrl-C arrived while the new output folder was being swapped in.

    The swap was finished first, so the folder holds this run's complete results. SIGTERM
    is held the same way only when the program installed a Python handler for it; the
    command line installs none, and needs none: SIGTERM then ends the process at once, and
    the swap is atomic (a kill at any step leaves the old or the new folder whole, and the
    next run finishes what was left).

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
_BELOW = "a folder below the current one"


def _name_max(folder: Path) -> int:
    try:
        return os.pathconf(folder, "PC_NAME_MAX")
    except (OSError, ValueError):
        return 255


def check_output_path(out_dir: Path | str) -> Path:
    """Check that ``out_dir`` can be an output folder, without writing anything.

    What the folder holds is not looked at here (`check_output_folder` does that).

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
        name is longer than the file system allows, if it is the current working folder or
        one of its parents (replacing it would pull the folder from under the user's
        shell), or if it (or, when missing, the folder it would be made in) cannot be
        written to.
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
    if _holds_cwd(target):
        raise _bad_out(out_dir, _BELOW, "choose a folder below the current one, e.g. --out out")
    existing = _first_existing(parent)
    for folder in (existing, target) if info is not None else (existing,):
        if not os.access(folder, os.R_OK | os.W_OK | os.X_OK):
            raise _bad_out(out_dir, _WRITABLE, f"{folder} is not writable")
    return target


def _holds_cwd(target: Path) -> bool:
    """Whether ``target`` (resolved) is the current working folder or one of its parents."""
    try:
        cwd = Path(os.path.realpath(os.getcwd()))
    except OSError:  # the working folder was removed: nothing to pull from under it
        return False
    return target == cwd or target in cwd.parents


def check_output_folder(out_dir: Path | str, *, known: Collection[str] = ()) -> Path:
    """Check, reading only, that a run may replace what ``out_dir`` holds.

    The rule of `staged_output`'s swap, so that a run can stop in one line before a
    long analysis rather than after it: the folder is missing, empty, or an earlier run's
    (every entry a plain file listed in its ``summary.json`` or named in ``known``).
    Where a killed run left the folder moved aside, that folder is checked, since the
    next run puts it back first.

    Parameters
    ----------
    out_dir
        The output folder as given (``--out``).
    known
        As for `staged_output`.

    Returns
    -------
    Path
        The absolute folder that will be written (`check_output_path`).

    Raises
    ------
    InvalidValueError
        If `check_output_path` refuses ``out_dir``, or it holds anything no run wrote.
    """
    out_dir = Path(out_dir)
    target = check_output_path(out_dir)
    folder = target
    if not os.path.lexists(target):
        inflight = _in_flight(target.parent, target)
        folder = inflight if inflight is not None else target
    _previous_outputs(folder, out_dir, known)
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


def _not_ours(out_dir: Path, reason: str) -> InvalidValueError:
    return _bad_out(
        out_dir,
        "a new or empty folder, or the output folder of an earlier run",
        f"{reason}; move it out of the folder or choose another --out",
    )


MANIFEST_MAX_BYTES = 1 << 20
"""The largest ``summary.json`` taken for a run's: a larger one is no run's [bytes]."""


def _read_small(path: Path, limit: int) -> bytes | None:
    """The bytes of the plain file ``path`` (no link followed), if it has at most ``limit``."""
    try:
        fd = os.open(path, os.O_RDONLY | NO_FOLLOW | NO_BLOCK)
    except OSError:
        return None
    try:
        info = os.fstat(fd)
        if not stat.S_ISREG(info.st_mode) or info.st_size > limit:
            return None
        with os.fdopen(os.dup(fd), "rb") as stream:
            data = stream.read(limit + 1)
    except OSError:
        return None
    finally:
        os.close(fd)
    return data if len(data) <= limit else None


def _manifest(folder: Path) -> set[str] | None:
    """The names the run that wrote ``folder`` listed in its ``summary.json``, if any.

    ``None`` when it is missing, not a plain file, larger than `MANIFEST_MAX_BYTES`,
    or not a JSON object whose ``"files"`` is a list of names.
    """
    data = _read_small(folder / MANIFEST, MANIFEST_MAX_BYTES)
    if data is None:
        return None
    try:
        data = json.loads(data.decode("utf-8"))
    except (ValueError, RecursionError):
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


def _remove_outputs(folder: Path, names: Collection[str]) -> str | None:
    """Remove ``names`` (plain files) from ``folder``, then the folder if that empties it.

    Returns ``None`` when the folder is gone, else why it was kept, one line: a file that
    could not be removed (and the system's reason), or what else it holds.
    """
    failed = ""
    for name in names:
        if failed and name == MANIFEST:  # kept, so that the next run can finish the removal
            continue
        try:
            os.unlink(folder / name)
        except (FileNotFoundError, IsADirectoryError):
            pass
        except OSError as error:  # PermissionError, EROFS, EBUSY...
            failed = failed or f"its {name} could not be removed ({error.strerror})"
        _after(f"removed {name}")
    try:
        os.rmdir(folder)
    except FileNotFoundError:
        return None
    except OSError as error:
        if failed:
            return failed
        try:
            left = sorted(os.listdir(folder))
        except OSError:
            left = []
        if not left:
            return f"it could not be removed ({error.strerror})"
        more = f" and {len(left) - 1} more" if len(left) > 1 else ""
        return f"it holds {left[0]}{more}, which no run of rrp-pin wrote"
    _after("removed the old folder")
    return None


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
    """Hold Ctrl-C (and SIGTERM, if it has a Python handler) during the swap; list arrivals.

    Only signals with a Python handler can be held: Ctrl-C's default one, and SIGTERM's
    where a program installed one (the command line does not; the swap is atomic anyway).
    """
    arrived: list[int] = []
    if threading.current_thread() is not threading.main_thread():
        yield arrived
        return
    previous = {}
    for number in (signal.SIGINT, signal.SIGTERM):
        handler = signal.getsignal(number)
        if callable(handler):  # a Python handler: Ctrl-C's, or one the program installed
            previous[number] = signal.signal(number, lambda n, _: arrived.append(n))
    try:
        yield arrived
    finally:
        for number, handler in previous.items():
            signal.signal(number, handler)


def _journal(parent: Path, target: Path) -> Path:
    """The file that names the old folder moved aside while the new one is not yet in."""
    return parent / f"{_key(target.name)}.swap"


def _journal_entry(journal: Path, key: str) -> tuple[str, str] | None:
    """The old folder and the staging folder a swap in flight recorded, if any (read only)."""
    data = _read_small(journal, 4096)
    lines = (data or b"").decode("utf-8", "replace").splitlines()
    if len(lines) != 2:
        return None
    old, stage = lines
    for name, kind in ((old, ".old-"), (stage, ".stage-")):
        if not (name.startswith(key + kind) and name[len(key + kind) :].isdigit()):
            return None
    return old, stage


def _is_folder(path: Path) -> bool:
    try:
        return stat.S_ISDIR(os.lstat(path).st_mode)
    except OSError:
        return False


def _in_flight(parent: Path, target: Path) -> Path | None:
    """The old folder to put back in ``target``'s place, if a killed swap left one.

    Only the one the swap recorded, and only while its new folder had not come in yet
    (its staging folder is still there): an output folder missing otherwise was removed
    by the user, and stays so.
    """
    entry = _journal_entry(_journal(parent, target), _key(target.name))
    if entry is None:
        return None
    old, stage = (parent / name for name in entry)
    return old if _is_folder(old) and _is_folder(stage) else None


def _record(journal: Path, old: Path, staging: Path) -> None:
    """Write the journal of a swap by two renames (before the first), on disk."""
    fd = os.open(journal, os.O_WRONLY | os.O_CREAT | os.O_EXCL | NO_FOLLOW, 0o666)
    try:
        os.write(fd, f"{old.name}\n{staging.name}\n".encode())
        os.fsync(fd)
    finally:
        os.close(fd)


def _forget(journal: Path) -> None:
    with contextlib.suppress(FileNotFoundError):
        os.unlink(journal)


def _only_ours(folder: Path, known: Collection[str]) -> list[str] | None:
    """The entries of ``folder`` if all are plain files named as rrp-pin names its files."""
    ours = {*known, MANIFEST}
    try:
        entries = os.listdir(folder)
        if all(n in ours and stat.S_ISREG(os.lstat(folder / n).st_mode) for n in entries):
            return entries
    except OSError:
        pass
    return None


def _recover(
    parent: Path,
    target: Path,
    out_dir: Path,
    known: Collection[str],
    say: Callable[[str], None],
) -> None:
    """Finish what a killed run left beside ``target`` (the caller holds the lock).

    The old folder a swap recorded as moved aside is put back if its replacement never
    came (no other folder is ever put back); staging folders are removed; old folders
    lose the files their run listed, and go when that empties them. A staging folder of
    rrp-pin before the lock (``.<name>.staging-XXXXXXXX``) goes only if it holds nothing
    but plain files named as rrp-pin's (``known``, ``summary.json``); any other is
    someone's own, and is left as it is.

    Raises
    ------
    InvalidValueError
        If the journal's path is taken by something that is not a file.
    """
    key = _key(target.name)
    journal = _journal(parent, target)
    if os.path.lexists(journal):
        if _is_folder(journal):
            reason = f"{journal} is a folder, which rrp-pin did not make; remove it"
            raise _bad_out(out_dir, "a folder whose swap journal rrp-pin can use", reason)
        inflight = _in_flight(parent, target)
        if inflight is not None and not os.path.lexists(target):
            os.rename(inflight, target)  # killed between the two renames: the old one back
        _forget(journal)
    legacy = f".{target.name}.staging-"
    stages, legacies, olds = [], [], []
    with os.scandir(parent) as entries:
        for entry in entries:
            if not entry.is_dir(follow_symlinks=False):
                continue
            if entry.name.startswith(key + ".stage-"):
                stages.append(Path(entry.path))
            elif entry.name.startswith(legacy) and len(entry.name) == len(legacy) + 8:
                legacies.append(Path(entry.path))
            elif entry.name.startswith(key + ".old-"):
                olds.append(Path(entry.path))
    for stage in stages:
        shutil.rmtree(stage, ignore_errors=True)
    for folder in legacies:
        names = _only_ours(folder, known)
        if names is not None:
            _remove_outputs(folder, names)
    for old in sorted(olds):
        names = [*sorted(((_manifest(old) or set()) | set(known)) - {MANIFEST}), MANIFEST]
        kept = _remove_outputs(old, names)
        if kept is not None:
            say(f"note: kept {old}: {kept}")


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
        If ``out_dir`` cannot be an output folder (`check_output_path`), holds
        anything no run wrote (`check_output_folder`), its lock file is not one
        rrp-pin can use (a link, someone else's, a file with content), or another run keeps
        writing into it for ``wait_s``.
    InterruptedAfterWriting
        If Ctrl-C (or SIGTERM, when the program gave it a Python handler; the command line
        does not) came during the swap, which was finished first.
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
    with locked(parent / f"{key}.lock", out_dir, wait_s, say):
        _after("locked")
        _recover(parent, target, out_dir, known, say)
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
                old = parent / f"{key}.old-{os.getpid()}"
                _swap(staging, target, previous, old, _journal(parent, target), say)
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
    journal: Path,
    say: Callable[[str], None],
) -> None:
    """Put ``staging`` in the place of ``target``; remove what was there.

    Where the folders cannot be exchanged in one step, ``journal`` names the old folder
    and ``staging`` before the first of the two renames, and goes once the new folder is
    in: a killed run's old folder is put back only from it. If the first move fails,
    nothing has moved, and ``staging`` is removed.
    """
    recorded = False
    try:
        if previous is None:
            os.rename(staging, target)
        else:
            exchanged = _exchange(staging, target)
            if not exchanged:
                _record(journal, old, staging)
                recorded = True
                _after("recorded the old folder")
                os.rename(target, old)
    except BaseException:
        if recorded:
            _forget(journal)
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
            os.rename(old, target)  # if this fails too, the journal puts it back next time
            _forget(journal)
            shutil.rmtree(staging, ignore_errors=True)
            raise
        _forget(journal)
        _after("moved the new folder in")
    kept = _remove_outputs(old, previous)
    if kept is not None:
        say(f"note: kept {old}: {kept}")
