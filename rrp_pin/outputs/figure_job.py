"""The figures drawn and saved in a forked process, while this one writes everything else.

matplotlib is pure CPU work for one core; on Linux the figures go to a child made with
``fork`` (it shares the analysis without copying it, and imports matplotlib itself), so
that the scene's still, the equations and the tables use the other core meanwhile. Where
``fork`` is not available they are drawn in this process when the job starts.

Pinocchio's parallel RNEA (OpenMP) does not survive a fork, so everything the figures
read that the analysis computes on first use is computed here, before the fork; and a
child that does not answer within a time limit is stopped and reported.
"""

from __future__ import annotations

import multiprocessing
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
    try:
        write_figures(analysis, folder)
        sender.send("")
    except Exception as error:  # sent to the parent, which raises it
        last = traceback.extract_tb(error.__traceback__)[-1]
        sender.send(f"{type(error).__name__}: {error} ({Path(last.filename).name}:{last.lineno})")
    finally:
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
        self._process.start()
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
