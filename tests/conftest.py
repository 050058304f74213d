"""Shared fixtures."""

from __future__ import annotations

import contextlib
import dataclasses
import fcntl
import io
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, settings
from prerequisites import require

import rrp_pin

# Property tests: no per-example deadline (the first example builds models), the same
# examples on every run (derandomize), and fixtures shared across examples on purpose.
settings.register_profile(
    "rrp",
    deadline=None,
    derandomize=True,
    suppress_health_check=[HealthCheck.function_scoped_fixture],
)
settings.load_profile("rrp")


@pytest.fixture(scope="session")
def seed_arm() -> rrp_pin.Arm:
    """The seed's arm (a2 = 0)."""
    return rrp_pin.build_arm()


@pytest.fixture(scope="session")
def seed_analysis() -> rrp_pin.Analysis:
    """The seed case analysed (shared: an Analysis is frozen, its results computed once)."""
    return rrp_pin.analyze()


@pytest.fixture(scope="session")
def offset_arm() -> rrp_pin.Arm:
    """An arm with a link 2 of 40 mm (report fig. 1.2a) and other dimensions than the seed's."""
    return rrp_pin.build_arm(d1=0.2, s3_max=0.3, a2=0.04, m1=2.0, m2=1.5, m3=4.0)


@pytest.fixture(scope="session")
def rrp_equations(seed_arm: rrp_pin.Arm) -> rrp_pin.Equations:
    """The seed arm's equations with the moment part, simplified."""
    return rrp_pin.equations(seed_arm, moment=True)


@pytest.fixture(params=["seed", "offset"])
def arm(
    request: pytest.FixtureRequest, seed_arm: rrp_pin.Arm, offset_arm: rrp_pin.Arm
) -> rrp_pin.Arm:
    """Each of the two arms in turn."""
    return seed_arm if request.param == "seed" else offset_arm


@pytest.fixture
def rng() -> np.random.Generator:
    """A seeded random generator, so that random loops repeat."""
    return np.random.default_rng(20261214)


TASK_CONFIG = Path(__file__).resolve().parents[1] / "docs" / "examples" / "task.toml"
"""A task of the seed's arm: two via points, 0.5 s rest at each."""


@pytest.fixture(scope="session")
def task_analysis() -> rrp_pin.Analysis:
    """The example task (``docs/examples/task.toml``) analysed."""
    return rrp_pin.analyze(TASK_CONFIG)


RUN_STDOUT = "stdout.txt"
"""The name of the file beside a session run's output folder that holds its standard output."""


def _command_run(out: Path, args: list[str]) -> None:
    """The command line in this process into ``out``; its standard output kept beside it.

    The console text goes to ``out.parent / RUN_STDOUT`` (outside the folder: the run's
    files are only its own), so that tests of the console (the recorded outputs) read the
    same run as the tests of its files.
    """
    from rrp_pin.cli import main

    stdout = io.StringIO()
    with contextlib.redirect_stdout(stdout):
        status = main([*args, "--out", str(out)])
    (out.parent / RUN_STDOUT).write_text(stdout.getvalue(), encoding="utf-8")
    if status != 0:
        pytest.fail(f"the run {args} failed with exit status {status}")


def _made_once(tmp_path_factory: pytest.TempPathFactory, name: str, make) -> Path:
    """A folder that ``make(folder)`` fills, made once per session; its path.

    Under pytest-xdist the workers of a session share the parent of their temp folders: the
    first worker to ask makes it there (under a lock; the others wait for it) and every
    worker reads that one. Tests only read these folders.
    """
    if not os.environ.get("PYTEST_XDIST_WORKER"):
        folder = tmp_path_factory.mktemp(name)
        make(folder)
        return folder
    folder = tmp_path_factory.getbasetemp().parent / f"session-run-{name}"
    folder.mkdir(exist_ok=True)
    made, done = folder / "made", folder / "done"
    with (folder / "lock").open("w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if not done.exists():
            shutil.rmtree(made, ignore_errors=True)  # a failed run's, if any
            made.mkdir()
            make(made)
            done.write_text("")
    return made


def _session_run(tmp_path_factory: pytest.TempPathFactory, name: str, args: list[str]) -> Path:
    """The output folder of the command line's run with ``args``, made once per session."""
    return _made_once(tmp_path_factory, name, lambda folder: _command_run(folder / "out", args)) / (
        "out"
    )


@pytest.fixture(scope="session")
def task_out(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The output folder of the command line's run of the example task (no still).

    Its standard output is in ``task_out.parent / RUN_STDOUT``.
    """
    return _session_run(tmp_path_factory, "task", ["--config", str(TASK_CONFIG), "--no-still"])


@pytest.fixture(scope="session")
def seed_out(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The output folder of the command line's seed run (no still), made once.

    Its standard output is in ``seed_out.parent / RUN_STDOUT``.
    """
    return _session_run(tmp_path_factory, "seed", ["--no-still"])


@pytest.fixture(scope="session")
def ur5_out(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The output folder of the command line's run of ``docs/examples/ur5.toml``.

    Without the still and the figures; its standard output is in ``ur5_out.parent /
    RUN_STDOUT``.
    """
    config = EXAMPLES / "ur5.toml"
    return _session_run(tmp_path_factory, "ur5", ["--config", str(config), *NO_PICTURES])


@pytest.fixture(scope="session")
def panda_out(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The same for ``docs/examples/panda.toml`` (no still, no figures)."""
    config = EXAMPLES / "panda.toml"
    return _session_run(tmp_path_factory, "panda", ["--config", str(config), *NO_PICTURES])


EXAMPLES = TASK_CONFIG.parent
NO_PICTURES = ("--no-still", "--no-figures")
SCRIPT = Path(__file__).resolve().parents[1] / "scripts" / "analyze.py"


@dataclasses.dataclass(frozen=True)
class ScriptRun:
    """A run of ``python scripts/analyze.py --timings`` in a new process, as a user runs it.

    The seed case with every output (the still by the Chromium it finds, the figures), in
    its own working folder ``cwd`` (the output folder is ``cwd / "out"``) and with its own
    empty temp folder ``tmp_dir`` (``TMPDIR``), where a dead run's work folder
    ``stale`` was left before it started.
    """

    result: subprocess.CompletedProcess[str]
    cwd: Path
    tmp_dir: Path
    stale: Path


@pytest.fixture(scope="session")
def script_run(tmp_path_factory: pytest.TempPathFactory, chromium: Path) -> ScriptRun:
    """The one real run of the seed case, still and all, by the script in a new process.

    Shared by the tests of its outputs and console (tests/test_cli.py) and of what it leaves
    in the temp folder (tests/outputs/test_leftovers.py): under pytest-xdist the first
    worker makes it (`_made_once`). Tests only read it.
    """
    from temp_folder import dead_pid

    def make(folder: Path) -> None:
        cwd, tmp_dir = folder / "work", folder / "tmp"
        cwd.mkdir()
        stale = tmp_dir / f"rrp-pin-{dead_pid()}-abcd1234"
        (stale / "profile").mkdir(parents=True)
        (stale / "profile" / "Local State").write_text("{}")
        (folder / "stale").write_text(str(stale))
        result = subprocess.run(
            [sys.executable, str(SCRIPT), "--timings"],
            cwd=cwd,
            env={**os.environ, "TMPDIR": str(tmp_dir)},
            capture_output=True,
            text=True,
            timeout=120,
        )
        (folder / "result.json").write_text(
            json.dumps([result.returncode, result.stdout, result.stderr])
        )

    folder = _made_once(tmp_path_factory, "script", make)
    status, stdout, stderr = json.loads((folder / "result.json").read_text())
    result = subprocess.CompletedProcess([sys.executable, str(SCRIPT), "--timings"], status)
    result.stdout, result.stderr = stdout, stderr
    stale = Path((folder / "stale").read_text())
    return ScriptRun(result, folder / "work", folder / "tmp", stale)


@pytest.fixture(scope="session")
def chromium() -> Path:
    """The Chromium that renders stills; required in CI (.ci/run installs it)."""
    from rrp_pin.outputs.browser import find_chromium

    found = find_chromium()
    require(found is not None, "Chromium (Debian package chromium) for the browser tests")
    assert found is not None
    return found
