"""Helpers of the tests that a run leaves nothing in the temp folder."""

from __future__ import annotations

import subprocess
import tempfile
from pathlib import Path

import pytest

BLANK_PAGE = (
    "<html><body style='background:#fff'><script>var viewer = {animator: {duration: 1,"
    " pause() {}, seek() {}}, gui: {domElement: {style: {}}}};</script></body></html>"
)
"""A page with no scene that the still's script takes for a paused meshcat viewer."""


def dead_pid() -> int:
    """The pid of a process that has ended (and been reaped)."""
    process = subprocess.Popen(["true"])
    process.wait()
    return process.pid


def fresh_temp_dir(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """An empty folder made this process's temp folder (``tempfile.gettempdir()``)."""
    folder = tmp_path / "tmp"
    folder.mkdir()
    monkeypatch.setattr(tempfile, "tempdir", str(folder))
    return folder
