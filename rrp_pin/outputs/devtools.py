"""A headless Chromium driven over its DevTools protocol on a pipe (``--remote-debugging-pipe``).

Chromium reads commands on its file descriptor 3 and writes replies and events on 4, as
JSON messages ended by a NUL byte. A reader thread dispatches replies to the callers that
wait for them (by ``id``) and keeps events for :meth:`Devtools.wait_event`. Started early,
the browser comes up while the caller does other work (about 0.6 s here).
"""

from __future__ import annotations

import contextlib
import fcntl
import json
import os
import signal
import subprocess
import tempfile
import threading
from collections.abc import Callable, Sequence
from pathlib import Path

from rrp_pin.errors import RenderError

__all__ = ["Devtools"]

_COMMANDS_FD = 3
_EVENTS_FD = 4


class Devtools:
    """One Chromium process and its protocol pipe.

    Parameters
    ----------
    chromium
        The executable.
    flags
        Command-line flags (headless, no network, ...); a fresh profile is added.

    Raises
    ------
    RenderError
        If Chromium cannot be started.
    """

    def __init__(self, chromium: Path, flags: Sequence[str]) -> None:
        self.chromium = chromium
        self._work = tempfile.TemporaryDirectory(
            prefix="rrp-pin-chromium-", ignore_cleanup_errors=True
        )
        self._errors = (Path(self._work.name) / "stderr.txt").open("w+", encoding="utf-8")
        commands_read, commands_write = os.pipe()
        events_read, events_write = os.pipe()

        def on_fds() -> None:  # in the child, before exec: the pipe ends on fds 3 and 4
            high = [fcntl.fcntl(fd, fcntl.F_DUPFD, 10) for fd in (commands_read, events_write)]
            os.dup2(high[0], _COMMANDS_FD)
            os.dup2(high[1], _EVENTS_FD)

        command = [
            str(chromium),
            *flags,
            f"--user-data-dir={Path(self._work.name) / 'profile'}",
            "--remote-debugging-pipe",
            "about:blank",
        ]
        try:
            self._process: subprocess.Popen[bytes] | None = subprocess.Popen(
                command,
                stdin=subprocess.DEVNULL,
                stdout=subprocess.DEVNULL,
                stderr=self._errors,
                pass_fds=(_COMMANDS_FD, _EVENTS_FD),
                preexec_fn=on_fds,
                start_new_session=True,
            )
        except OSError as error:
            self._cleanup()
            raise RenderError(f"{chromium} did not run: {error}") from None
        finally:
            os.close(commands_read)
            os.close(events_write)
        self._out = os.fdopen(commands_write, "wb", buffering=0)
        self._in = os.fdopen(events_read, "rb", buffering=0)
        self._lock = threading.Condition()
        self._replies: dict[int, dict] = {}
        self._events: list[dict] = []
        self._next_id = 0
        self._closed = False
        self._reader = threading.Thread(target=self._read, name="rrp-pin-devtools", daemon=True)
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
        with self._lock:
            self._next_id += 1
            ident = self._next_id
        message = {"id": ident, "method": method, "params": params or {}}
        if session is not None:
            message["sessionId"] = session
        try:
            self._out.write(json.dumps(message).encode("utf-8") + b"\0")
        except (BrokenPipeError, ValueError):
            raise self.failure() from None
        with self._lock:
            if not self._lock.wait_for(lambda: ident in self._replies or self._closed, timeout_s):
                raise RenderError(f"{self.chromium} took over {timeout_s:g} s ({method})")
            if ident not in self._replies:
                raise self.failure()
            reply = self._replies.pop(ident)
        if "error" in reply:
            raise RenderError(f"{self.chromium}: {method} failed: {reply['error'].get('message')}")
        return reply.get("result", {})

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
        code = self._process.wait() if self._process is not None else None
        try:
            self._errors.seek(0)
            last = (self._errors.read().strip().splitlines() or ["no message"])[-1]
        except (ValueError, OSError):  # closed meanwhile: the browser was stopped on purpose
            last = "stopped"
        return RenderError(f"{self.chromium} exited {code} without a picture: {last}")

    def close(self) -> None:
        """Stop Chromium (its whole process group, at once) and remove its profile."""
        if self._process is not None:
            if self._process.poll() is None:
                with contextlib.suppress(ProcessLookupError):
                    os.killpg(self._process.pid, signal.SIGKILL)
            self._process.wait()
            self._process = None
        for stream in ("_out", "_in"):
            if hasattr(self, stream):
                getattr(self, stream).close()
        self._cleanup()

    def _cleanup(self) -> None:
        self._errors.close()
        self._work.cleanup()

    def _read(self) -> None:
        buffer = b""
        while True:
            try:
                chunk = self._in.read(1 << 16)
            except (OSError, ValueError):
                chunk = b""
            if not chunk:
                break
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
        with self._lock:
            self._closed = True
            self._lock.notify_all()
