"""The figures drawn and saved in a forked process, while this one writes everything else.

matplotlib is pure CPU work for one core; on Linux the figures go to a child made with
``fork`` (it shares the analysis without copying it, and imports matplotlib itself), so
that the scene's still, the equations and the tables use the other core meanwhile. Where
``fork`` is not available they are drawn in this process when the job starts.

Pinocchio's parallel RNEA (OpenMP) does not survive a fork, so everything the figures
read that the analysis computes on first use is computed here, before the fork; and a
child that does not answer within a time limit is stopped and reported.

Ctrl-C reaches the child too (it is in the terminal's process group): the child then
ends at once and silently, as a plain program would, and leaves the message to this
process, which cancels the job.
"""

from __future__ import annotations

import contextlib
import multiprocessing
import signal
import sys
import traceback
from pathlib import Path
from typing import TYPE_CHECKING

from rrp_pin.outputs.plots import write_figures
from rrp_pin.result import Analysis

if TYPE_CHECKING:
    from multiprocessing.connection import Connection

__all__ = ["FigureJob", "start_figures"]


def _draw(analysis: Analysis, folder: Path, sender: Connection) -> None:
    signal.signal(signal.SIGINT, signal.SIG_DFL)  # Ctrl-C: end, no traceback (see above)
    signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT})  # blocked over the fork
    try:
        write_figures(analysis, folder)
        message = ""
    except Exception as error:  # sent to the parent, which raises it
        last = traceback.extract_tb(error.__traceback__)[-1]
        message = f"{type(error).__name__}: {error} ({Path(last.filename).name}:{last.lineno})"
    with contextlib.suppress(OSError):  # the parent is gone: nobody to tell
        sender.send(message)
    sender.close()


def _compute_first(analysis: Analysis) -> None:
    """Evaluate the analysis's lazy results the figures read (Pinocchio runs them)."""
    for part in (analysis, analysis.fine):
        if part is not None:
            _ = part.dynamic, part.joint_velocity, part.total
    _ = analysis.capacity, analysis.quasi_static


class FigureJob:
    """Figures being drawn into a folder; :meth:`wait` until they are all saved."""

    def __init__(self, analysis: Analysis, folder: Path, *, fork: bool) -> None:
        self._process = None
        self._error = ""
        if not fork:
            write_figures(analysis, folder)
            return
        _compute_first(analysis)
        context = multiprocessing.get_context("fork")
        self._receiver, sender = context.Pipe(duplex=False)
        self._process = context.Process(target=_draw, args=(analysis, folder, sender))
        # A Ctrl-C during the fork waits until the child has its own handling of it.
        blocked = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
        try:
            self._process.start()
        finally:
            signal.pthread_sigmask(signal.SIG_SETMASK, blocked)
            sender.close()

    def wait(self, timeout_s: float = 300.0) -> None:
        """Wait for the figures.

        Raises
        ------
        RuntimeError
            If drawing them failed (the child's error, in one line) or took over
            ``timeout_s`` [s].
        """
        if self._process is None:
            return
        if not self._receiver.poll(timeout_s):
            self.cancel()
            raise RuntimeError(f"the figures took over {timeout_s:g} s")
        try:
            self._error = self._receiver.recv()
        except EOFError:
            self._error = "the process drawing them ended without a word"
        self._process.join()
        self._receiver.close()
        code, self._process = self._process.exitcode, None
        if code is not None and code < 0:  # SIGINT (Ctrl-C), SIGTERM, SIGKILL...
            self._error = f"the process drawing them was stopped by {signal.Signals(-code).name}"
        if self._error or code != 0:
            raise RuntimeError(f"the figures failed: {self._error or f'exit status {code}'}")

    def cancel(self) -> None:
        """Stop the drawing (when the run fails elsewhere)."""
        if self._process is not None:
            self._process.terminate()
            self._process.join()
            self._receiver.close()
            self._process = None


def start_figures(analysis: Analysis, folder: Path) -> FigureJob:
    """Start drawing the figures of ``analysis`` into ``folder`` (forked on Linux)."""
    return FigureJob(analysis, Path(folder), fork=sys.platform.startswith("linux"))
