"""Which Chromium renders the stills, and the work folder it runs in, which nothing outlives.

Each still has one work folder, ``$TMPDIR/rrp-pin-<pid>-*`` (``<pid>`` that of the
process that started it), which holds the page, Chromium's profile, its own ``TMPDIR``
and the picture. Chromium is started by a small ``sh`` (`keeper_command`) that
outlives this process: it reports Chromium's exit status, waits until this process lets
go of the pipe it reads, and removes the folder. When this process dies (SIGTERM,
``kill -9``) that pipe closes: the ``sh`` stops Chromium and removes the folder. Folders
left when even that could not run (the ``sh`` killed too, a power cut) are removed when
the next still starts (`remove_stale_folders`).
"""

from __future__ import annotations

import os
import re
import secrets
import shutil
import tempfile
from collections.abc import Sequence
from pathlib import Path

from rrp_pin.errors import RenderError

__all__ = [
    "CHROMIUM_ENV",
    "FOLDER_PREFIX",
    "find_chromium",
    "keeper_command",
    "remove_stale_folders",
    "require_chromium",
    "work_folder",
]

CHROMIUM_ENV = "RRP_PIN_CHROMIUM"
"""Environment variable that names the Chromium executable to use."""

_CANDIDATES = (
    "chromium-headless-shell",
    "chromium",
    "chromium-browser",
    "google-chrome",
    "google-chrome-stable",
)
_NOT_FOUND = (
    "no Chromium found; install Debian's chromium-headless-shell (or chromium) "
    f"or set {CHROMIUM_ENV}"
)


def find_chromium() -> Path | None:
    """The Chromium executable to use, or ``None`` if there is none.

    ``$RRP_PIN_CHROMIUM`` (`CHROMIUM_ENV`) when it is set, a path or a name on
    ``PATH`` (``None`` if it names no executable); else the first of
    ``chromium-headless-shell``, ``chromium``, ``chromium-browser``, ``google-chrome`` on
    ``PATH``.
    """
    named = os.environ.get(CHROMIUM_ENV)
    if named:
        found = shutil.which(named)
        return Path(found) if found else None
    for candidate in _CANDIDATES:
        found = shutil.which(candidate)
        if found:
            return Path(found)
    return None


def require_chromium() -> Path:
    """`find_chromium`, or the error that says why there is none.

    Raises
    ------
    RenderError
        If there is none: naming ``$RRP_PIN_CHROMIUM`` and its value when it is set.
    """
    found, named = find_chromium(), os.environ.get(CHROMIUM_ENV)
    if found is None and named:
        raise RenderError(
            f"{CHROMIUM_ENV}={named} is not an executable file or a command on PATH; "
            "point it at a Chrome or Chromium, or unset it"
        )
    if found is None:
        raise RenderError(_NOT_FOUND)
    return found


FOLDER_PREFIX = "rrp-pin-"
"""Start of the name of every work folder this package makes in the temp folder."""

_FOLDER = re.compile(rf"{FOLDER_PREFIX}([1-9][0-9]{{0,9}})-[A-Za-z0-9_]+")
# stdin: a pipe this process holds open while it needs the folder; the sh owns the folder
# from its start, and starts Chromium once this process has written a line (the page is
# ready), or removes the folder if the pipe closes first. Chromium runs in the
# background in a process group of its own (``setsid``: Debian's chromium is a shell
# script that starts the browser as its child, and the browser starts helpers); a watcher
# kills that group if the pipe closes first (this process died, or cancelled the still).
# Once Chromium has ended, its exit status goes to stdout; then the sh waits for the pipe
# to close (the picture is taken), removes the folder (again a second later if a helper
# of Chromium was still writing into it) and exits with Chromium's status.
_KEEPER = """work=$1
shift
read -r go || { rm -rf -- "$work"; exit 1; }
if command -v setsid >/dev/null 2>&1; then set -- setsid "$@"; fi
"$@" </dev/null >/dev/null &
chromium=$!
trap '' PIPE
exec 5<&0
{ cat <&5 >/dev/null; kill -KILL -"$chromium" 2>/dev/null || kill -KILL "$chromium"; } &
watcher=$!
exec 5<&-
wait "$chromium"
status=$?
kill -KILL "$watcher" 2>/dev/null
echo "$status"
cat >/dev/null
rm -rf -- "$work" 2>/dev/null || { sleep 1; rm -rf -- "$work"; }
exit "$status"
"""


def keeper_command(work: Path, command: Sequence[str]) -> list[str]:
    """The command that runs ``command`` (Chromium) in ``work``, which it then removes.

    Its stdin must be a pipe the caller holds open while it needs ``work``, and on which
    it writes a line once Chromium may start; its stdout gets Chromium's exit status, one
    line, once Chromium has ended; its exit status is Chromium's (see above).
    """
    return ["/bin/sh", "-c", _KEEPER, "rrp-pin-chromium", str(work), *command]


def work_folder(temp_dir: Path | None = None) -> Path:
    """A new work folder ``rrp-pin-<pid>-*`` in ``temp_dir``, once stale ones are removed.

    Parameters
    ----------
    temp_dir
        Where; `tempfile.gettempdir` when omitted.

    Raises
    ------
    OSError
        If it cannot be made.
    """
    remove_stale_folders(temp_dir)
    return Path(tempfile.mkdtemp(prefix=f"{FOLDER_PREFIX}{os.getpid()}-", dir=temp_dir))


def remove_stale_folders(temp_dir: Path | None = None) -> list[Path]:
    """Remove the work folders of processes that are gone.

    Only folders named ``rrp-pin-<pid>-*`` (`FOLDER_PREFIX`), owned by this user,
    whose ``<pid>`` is not a running process. Each is first renamed to a name with this
    process's pid, so that of several runs sweeping at once one removes it and the others
    leave it (and a sweep cut short is finished by the next).

    Parameters
    ----------
    temp_dir
        The folder to sweep; `tempfile.gettempdir` when omitted.

    Returns
    -------
    list of Path
        The folders removed, by their names before the sweep.
    """
    if os.name != "posix":  # os.kill(pid, 0) is not a probe elsewhere
        return []
    folder = Path(temp_dir) if temp_dir is not None else Path(tempfile.gettempdir())
    try:
        entries = list(os.scandir(folder))
    except OSError:
        return []
    removed = []
    for entry in entries:
        match = _FOLDER.fullmatch(entry.name)
        if match is None or not _is_dead(int(match[1])):
            continue
        claimed = folder / f"{FOLDER_PREFIX}{os.getpid()}-stale{secrets.token_hex(6)}"
        try:
            if not entry.is_dir(follow_symlinks=False):
                continue
            if entry.stat(follow_symlinks=False).st_uid != os.getuid():
                continue
            os.rename(entry.path, claimed)
        except OSError:  # gone meanwhile (another run took it), or not ours to move
            continue
        shutil.rmtree(claimed, ignore_errors=True)
        removed.append(Path(entry.path))
    return removed


def _is_dead(pid: int) -> bool:
    """Whether no process has this pid (a process of another user is alive)."""
    if pid == os.getpid():
        return False
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return True
    except (OSError, OverflowError):
        return False
    return False
