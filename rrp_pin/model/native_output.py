"""What C++ libraries print on the terminal, caught at the file-descriptor level.

urdfdom (inside Pinocchio) writes its parse errors straight to file descriptors 1 and 2,
past Python's ``sys.stdout``: ``contextlib.redirect_stderr`` cannot stop them. While
:func:`captured` is active both descriptors point to a temporary file, whose text is
handed back so that its detail can go into the one line the user sees.
"""

from __future__ import annotations

import contextlib
import os
import re
import sys
import tempfile
from collections.abc import Iterator

__all__ = ["Captured", "captured"]


class Captured:
    """The text written to descriptors 1 and 2 while :func:`captured` was active."""

    def __init__(self) -> None:
        self.text = ""

    def first_error(self) -> str:
        """Urdfdom's first ``Error:`` message, without its source location ("" if none)."""
        match = re.search(r"Error:\s*(.+?)\s*(?:\n\s*at line \d+ in \S+)?\s*(?:\n|$)", self.text)
        return match.group(1).strip() if match else ""


@contextlib.contextmanager
def captured() -> Iterator[Captured]:
    """Send what native code writes to stdout and stderr into a :class:`Captured`."""
    result = Captured()
    for stream in (sys.stdout, sys.stderr):
        with contextlib.suppress(AttributeError, ValueError):
            stream.flush()
    saved = [os.dup(1), os.dup(2)]
    with tempfile.TemporaryFile(mode="w+b") as sink:
        try:
            os.dup2(sink.fileno(), 1)
            os.dup2(sink.fileno(), 2)
            yield result
        finally:
            os.dup2(saved[0], 1)
            os.dup2(saved[1], 2)
            for fd in saved:
                os.close(fd)
            sink.seek(0)
            result.text = sink.read().decode("utf-8", errors="replace")
