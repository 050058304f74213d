"""A headless Chromium driven over its DevTools protocol on a pipe (``--remote-debugging-pipe``).

Chromium reads commands on its file descriptor 3 and writes replies and events on 4, as
JSON messages ended by a NUL byte. A reader thread dispatches replies to the callers that
wait for them (by ``id``) and keeps events for :meth:`Devtools.wait_event`. Started early,
the browser comes up while the caller does other work (about 0.6 s here).

Nothing of a browser outlives it in the temp folder, however the run ends: it runs in a
work folder of its own (:mod:`rrp_pin.outputs.chromium`), removed when it is closed or
this process dies.
"""

from __future__ import annotations

import contextlib
import json
import os
import shutil
import signal
import subprocess
import threading
import weakref
from collections.abc import Callable, Sequence
from pathlib import Path

from rrp_pin.errors import RenderError
from rrp_pin.outputs.chromium import keeper_command, work_folder

__all__ = ["Devtools"]

_CLOSE_GRACE_S = 2.0
_OPEN: weakref.WeakSet[Devtools] = weakref.WeakSet()


def _drop_pipes_in_child() -> None:
    """In a forked child (the figures): let go of every browser's pipe.

    Else the child would hold the end Chromium reads, and a Chromium whose run is killed
    would not see its pipe close until the child ends. An fd is closed only if it is still
    that pipe (its number may have been reused since).
    """
    for devtools in list(_OPEN):
        devtools._stopped, devtools._out = True, None
        for fd, pipe in devtools._pipes.items():
            with contextlib.suppress(OSError):
                if (os.fstat(fd).st_dev, os.fstat(fd).st_ino) == pipe:
                    os.close(fd)
    _OPEN.clear()


if hasattr(os, "register_at_fork"):  # POSIX
    os.register_at_fork(after_in_child=_drop_pipes_in_child)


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
        :func:`~rrp_pin.outputs.chromium.remove_stale_folders`); the temp folder when
        omitted.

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
        try:
            self.work = work_folder(temp_dir)
            (self.work / "tmp").mkdir()
            self._errors = (self.work / "stderr.txt").open("w+", encoding="utf-8")
        except OSError as error:
            if hasattr(self, "work"):
                shutil.rmtree(self.work, ignore_errors=True)
            raise RenderError(f"no work folder for {chromium}: {error}") from None
        self._lock = threading.Condition()
        self._replies: dict[int, dict] = {}
        self._events: list[dict] = []
        self._next_id = 0
        self._closed = False  # the pipe from Chromium is closed: no more replies
        self._stopped = False  # close() was called
        self._write_lock = threading.Lock()
        command = [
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
                keeper_command(self.work, command),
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
        self._pipes = {
            fd: (os.fstat(fd).st_dev, os.fstat(fd).st_ino) for fd in (commands_write, events_read)
        }
        self._reader = threading.Thread(
            target=self._read, args=(events_read,), name="rrp-pin-devtools", daemon=True
        )
        self._reader.start()
        _OPEN.add(self)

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
        _OPEN.discard(self)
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
