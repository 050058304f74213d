"""A headless Chromium driven over its DevTools protocol on a pipe (``--remote-debugging-pipe``).

Chromium reads commands on its file descriptor 3 and writes replies and events on 4, as
JSON messages ended by a NUL byte. A reader thread dispatches replies to the callers that
wait for them (by ``id``) and keeps events for :meth:`Devtools.wait_event`. Started early,
the browser comes up while the caller does other work (about 0.6 s here).

Nothing of a browser outlives it in the temp folder, however the run ends. Each browser
has one work folder, ``$TMPDIR/rrp-pin-<pid>-*`` (``<pid>`` that of the process that
started it), which holds its profile, the pages it is shown and Chromium's own
``TMPDIR``. :meth:`Devtools.close` asks Chromium to close, so that it cleans up, and
removes the folder. Chromium is started by a small ``sh`` that outlives this process:
when this process dies (SIGTERM, ``kill -9``), the pipe closes, Chromium exits, and the
``sh`` removes the folder. Folders left when even that could not run (the ``sh`` killed
too, a power cut) are removed by the next browser started (:func:`remove_stale_folders`).
"""

from __future__ import annotations

import contextlib
import json
import os
import re
import secrets
import shutil
import signal
import subprocess
import tempfile
import threading
from collections.abc import Callable, Sequence
from pathlib import Path

from rrp_pin.errors import RenderError

__all__ = ["FOLDER_PREFIX", "Devtools", "remove_stale_folders"]

FOLDER_PREFIX = "rrp-pin-"
"""Start of the name of every work folder this package makes in the temp folder."""

_FOLDER = re.compile(rf"{FOLDER_PREFIX}([1-9][0-9]{{0,9}})-[A-Za-z0-9_]+")
_CLOSE_GRACE_S = 2.0
# Puts the pipe on Chromium's fds 3 and 4 (given as this sh's stdin and stdout), keeps no
# copy of them (so that Chromium and the reader see the pipe close), waits for Chromium,
# and removes the work folder if the process that started it is gone (else that process
# removes it); exits with Chromium's status.
_KEEPER = """owner=$1 work=$2
shift 2
exec 3<&0 4>&1 </dev/null >/dev/null
"$@" &
exec 3<&- 4>&-
wait $!
status=$?
kill -0 "$owner" 2>/dev/null || rm -rf -- "$work"
exit $status
"""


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


def remove_stale_folders(temp_dir: Path | None = None) -> list[Path]:
    """Remove the work folders of processes that are gone.

    Only folders named ``rrp-pin-<pid>-*`` (:data:`FOLDER_PREFIX`), owned by this user,
    whose ``<pid>`` is not a running process. Each is first renamed to a name with this
    process's pid, so that of several runs sweeping at once one removes it and the others
    leave it (and a sweep cut short is finished by the next).

    Parameters
    ----------
    temp_dir
        The folder to sweep; :func:`tempfile.gettempdir` when omitted.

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


class Devtools:
    """One Chromium process and its protocol pipe.

    Parameters
    ----------
    chromium
        The executable.
    flags
        Command-line flags (headless, no network, ...); a fresh profile is added.
    temp_dir
        Where the work folder goes (and which folder is swept of stale ones, see
        :func:`remove_stale_folders`); :func:`tempfile.gettempdir` when omitted.

    Attributes
    ----------
    work : Path
        The browser's work folder, removed by :meth:`close`: pages to show go here.

    Raises
    ------
    RenderError
        If Chromium cannot be started.
    """

    def __init__(
        self, chromium: Path, flags: Sequence[str], *, temp_dir: Path | None = None
    ) -> None:
        self.chromium = chromium
        if not (os.path.isfile(chromium) and os.access(chromium, os.X_OK)):
            raise RenderError(f"{chromium} did not run: it is not an executable file")
        remove_stale_folders(temp_dir)
        self.work = Path(tempfile.mkdtemp(prefix=f"{FOLDER_PREFIX}{os.getpid()}-", dir=temp_dir))
        (self.work / "tmp").mkdir()
        self._errors = (self.work / "stderr.txt").open("w+", encoding="utf-8")
        self._lock = threading.Condition()
        self._replies: dict[int, dict] = {}
        self._events: list[dict] = []
        self._next_id = 0
        self._closed = False  # the pipe from Chromium is closed: no more replies
        self._stopped = False  # close() was called
        self._write_lock = threading.Lock()
        command = [
            "/bin/sh",
            "-c",
            _KEEPER,
            "rrp-pin-chromium",
            str(os.getpid()),
            str(self.work),
            str(chromium),
            *flags,
            f"--user-data-dir={self.work / 'profile'}",
            "--remote-debugging-pipe",
            "about:blank",
        ]
        commands_read, commands_write = os.pipe()
        events_read, events_write = os.pipe()
        try:
            self._process = subprocess.Popen(
                command,
                stdin=commands_read,
                stdout=events_write,
                stderr=self._errors,
                env={**os.environ, "TMPDIR": str(self.work / "tmp")},
                start_new_session=True,
            )
        except OSError as error:
            os.close(commands_write)
            os.close(events_read)
            self._remove_work()
            raise RenderError(f"{chromium} did not run: {error}") from None
        finally:
            os.close(commands_read)
            os.close(events_write)
        self._out: int | None = commands_write
        self._reader = threading.Thread(
            target=self._read, args=(events_read,), name="rrp-pin-devtools", daemon=True
        )
        self._reader.start()

    def call(
        self,
        method: str,
        params: dict | None = None,
        session: str | None = None,
        timeout_s: float = 60.0,
    ) -> dict:
        """Send one command and return its ``result``.

        Raises
        ------
        RenderError
            If Chromium answers with an error, exits, or takes longer than ``timeout_s``.
        """
        ident = self._send(method, params, session)
        with self._lock:
            if not self._lock.wait_for(lambda: ident in self._replies or self._closed, timeout_s):
                raise RenderError(f"{self.chromium} took over {timeout_s:g} s ({method})")
            if ident not in self._replies:
                raise self.failure()
            reply = self._replies.pop(ident)
        if "error" in reply:
            raise RenderError(f"{self.chromium}: {method} failed: {reply['error'].get('message')}")
        return reply.get("result", {})

    def _send(self, method: str, params: dict | None, session: str | None) -> int:
        """Write one command whole (under the write lock); its id."""
        with self._lock:
            self._next_id += 1
            ident = self._next_id
        message = {"id": ident, "method": method, "params": params or {}}
        if session is not None:
            message["sessionId"] = session
        data = memoryview(json.dumps(message).encode("utf-8") + b"\0")
        with self._write_lock:
            out, sent = self._out, self._out is not None  # else stopped
            try:
                while out is not None and data:
                    data = data[os.write(out, data) :]
            except OSError:  # Chromium closed its end
                sent = False
        if not sent:
            raise self.failure()
        return ident

    def wait_event(self, matches: Callable[[dict], bool], timeout_s: float = 60.0) -> dict:
        """Wait for (and consume) the first event for which ``matches`` is true.

        Raises
        ------
        RenderError
            If Chromium exits first or none comes within ``timeout_s`` [s].
        """

        def found() -> dict | None:
            return next((e for e in self._events if matches(e)), None)

        with self._lock:
            if not self._lock.wait_for(lambda: found() is not None or self._closed, timeout_s):
                raise RenderError(f"{self.chromium} took over {timeout_s:g} s")
            event = found()
            if event is None:
                raise self.failure()
            self._events.remove(event)
            return event

    def failure(self) -> RenderError:
        """The error for a Chromium that went away: its exit status and last message."""
        if self._stopped:
            return RenderError(f"{self.chromium} was stopped before the picture was made")
        try:
            code: int | str = self._process.wait(_CLOSE_GRACE_S)
        except subprocess.TimeoutExpired:
            code = "its pipe"  # it closed the pipe but runs on
        with self._lock:  # not closed while read (see _remove_work)
            try:
                self._errors.seek(0)
                last = (self._errors.read().strip().splitlines() or ["no message"])[-1]
            except ValueError:  # closed: the browser was stopped meanwhile
                last = "stopped"
            except OSError as error:
                last = f"its messages cannot be read ({error.strerror})"
        return RenderError(f"{self.chromium} exited {code} without a picture: {last}")

    def close(self) -> None:
        """Stop Chromium and remove its work folder (profile, pages, its temp files).

        Chromium is asked to close (``Browser.close``, and the end of its command pipe),
        so that it removes what it made (it takes 0.05 s here); if it is not gone within
        2 s, or a command is stuck in the pipe as long, its process group is killed. The
        reader thread then sees the pipe close and ends. Calling it again does nothing.
        """
        if self._stopped:
            return
        self._stopped = True
        asked = self._write_lock.acquire(timeout=_CLOSE_GRACE_S)  # else a writer is stuck
        if asked:
            try:
                if self._out is not None:
                    goodbye = {"id": 0, "method": "Browser.close", "params": {}}
                    os.set_blocking(self._out, False)  # a full pipe: no wait, the kill below
                    with contextlib.suppress(OSError):
                        os.write(self._out, json.dumps(goodbye).encode("utf-8") + b"\0")
                    os.close(self._out)
                    self._out = None
            finally:
                self._write_lock.release()
        try:
            self._process.wait(_CLOSE_GRACE_S if asked else 0)
        except subprocess.TimeoutExpired:  # not reaped yet: the group id is still its own
            with contextlib.suppress(ProcessLookupError, PermissionError):
                os.killpg(self._process.pid, signal.SIGKILL)
            self._process.wait()
        with self._write_lock:  # a writer unstuck by the kill
            if self._out is not None:
                os.close(self._out)
                self._out = None
        self._reader.join(_CLOSE_GRACE_S)
        self._remove_work()

    def _remove_work(self) -> None:
        with self._lock:
            self._errors.close()
        shutil.rmtree(self.work, ignore_errors=True)

    def _read(self, fd: int) -> None:
        """Dispatch what Chromium writes until it closes the pipe; then close ``fd`` (its own)."""
        buffer = b""
        try:
            while chunk := os.read(fd, 1 << 16):
                buffer += chunk
                *messages, buffer = buffer.split(b"\0")
                with self._lock:
                    for raw in messages:
                        message = json.loads(raw)
                        if "id" in message:
                            self._replies[message["id"]] = message
                        else:
                            self._events.append(message)
                    self._lock.notify_all()
        except (OSError, ValueError):  # a broken pipe or message: as if it closed
            pass
        finally:
            os.close(fd)
            with self._lock:
                self._closed = True
                self._lock.notify_all()
