"""The command line run for a test: in a new process, in this one, or with fds 1 and 2 captured."""

from __future__ import annotations

import contextlib
import csv
import io
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = ROOT / "scripts" / "analyze.py"


def run_process(*args: str, cwd: Path) -> subprocess.CompletedProcess[str]:
    """``python scripts/analyze.py ARGS`` in a new interpreter, as a user runs it."""
    return subprocess.run(
        [sys.executable, str(SCRIPT), *args], cwd=cwd, capture_output=True, text=True, timeout=120
    )


def run(*args: str, cwd: Path) -> subprocess.CompletedProcess[str]:
    """The same command through its entry point in this process (what the script calls)."""
    from rrp_pin import cli

    stdout, stderr = io.StringIO(), io.StringIO()
    with (
        contextlib.chdir(cwd),
        contextlib.redirect_stdout(stdout),
        contextlib.redirect_stderr(stderr),
    ):
        status = cli.main(list(args), prog="analyze.py")
    return subprocess.CompletedProcess(args, status, stdout.getvalue(), stderr.getvalue())


def run_fds(capfd: pytest.CaptureFixture[str], *args: str, cwd: Path):
    """The command in this process, with what reaches file descriptors 1 and 2 captured.

    Unlike `run`, this captures what C++ libraries (urdfdom, Pinocchio, hpp-fcl) write to
    the process's stdout and stderr directly, as a new process's pipes would: a test of "one
    line and nothing else" sees their lines too.
    """
    import ctypes

    from rrp_pin import cli

    capfd.readouterr()  # what came before is not this run's
    with contextlib.chdir(cwd):
        status = cli.main(list(args), prog="analyze.py")
    ctypes.CDLL(None).fflush(None)  # C stdio buffers, as a process's exit flushes them
    captured = capfd.readouterr()
    return subprocess.CompletedProcess(args, status, captured.out, captured.err)


def read_csv(path: Path) -> dict[str, np.ndarray]:
    with path.open() as stream:
        rows = list(csv.DictReader(stream))
    return {
        key: np.array([r[key] if key.endswith("_joint") else float(r[key]) for r in rows])
        for key in rows[0]
    }


def not_about_inertia(stderr: str) -> str:
    """Stderr without the quasi-static verdict's warnings (tested on their own)."""
    return "".join(
        line for line in stderr.splitlines(keepends=True) if "inertial effort" not in line
    )
