"""Nothing of a run is left in the temp folder, however it ends.

A still's work folder (``$TMPDIR/rrp-pin-<pid>-*``) holds Chromium's profile, its page,
its picture and Chromium's own ``TMPDIR``; it goes when the still is collected or closed,
when the run is killed (the ``sh`` that started Chromium stops it and removes the folder),
and at worst at the next run.
"""

from __future__ import annotations

import os
import random
import signal
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

import pytest
from temp_folder import BLANK_PAGE, dead_pid, fresh_temp_dir

from rrp_pin.errors import RenderError
from rrp_pin.outputs.browser import CHROMIUM_ENV, render_still, start_still
from rrp_pin.outputs.chromium import remove_stale_folders

SCRIPT = Path(__file__).resolve().parents[2] / "scripts" / "analyze.py"
# Starts the command with Ctrl-C handled as in a terminal (a test runner may ignore it).
_WITH_CTRL_C = (
    "import os, signal, sys; signal.signal(signal.SIGINT, signal.SIG_DFL); "
    "os.execv(sys.executable, [sys.executable, *sys.argv[1:]])"
)


def _eventually_empty(folder: Path, timeout_s: float = 15.0) -> list[str]:
    """What is left in ``folder`` once it is empty or ``timeout_s`` [s] has passed."""
    deadline = time.monotonic() + timeout_s
    while (left := sorted(os.listdir(folder))) and time.monotonic() < deadline:
        time.sleep(0.05)
    return left


@pytest.fixture
def temp_dir(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """A fresh, empty temp folder for this process."""
    return fresh_temp_dir(tmp_path, monkeypatch)


def test_only_our_folders_of_dead_processes_are_removed(tmp_path):
    dead, alive = dead_pid(), os.getppid()
    stale = [tmp_path / f"rrp-pin-{dead}-abc_123", tmp_path / f"rrp-pin-{dead}-x"]
    kept = [
        tmp_path / f"rrp-pin-{os.getpid()}-mine",  # this process's
        tmp_path / f"rrp-pin-{alive}-running",  # a live run's
        tmp_path / "rrp-pin-chromium-k2j4h5g6",  # no pid in the name
        tmp_path / f"other-{dead}-x",  # not our prefix
        tmp_path / f"rrp-pin-{dead}",  # not our pattern
    ]
    for folder in stale + kept:
        (folder / "profile").mkdir(parents=True)
        (folder / "profile" / "file").write_text("x")
    (tmp_path / f"rrp-pin-{dead}-file").write_text("a file, not a folder")
    target = tmp_path / "elsewhere"
    target.mkdir()
    (tmp_path / f"rrp-pin-{dead}-link").symlink_to(target, target_is_directory=True)
    assert sorted(remove_stale_folders(tmp_path)) == sorted(stale)
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(
        [*(p.name for p in kept), f"rrp-pin-{dead}-file", f"rrp-pin-{dead}-link", "elsewhere"]
    )
    assert all((p / "profile" / "file").exists() for p in kept)


def test_runs_sweeping_at_once_remove_each_stale_folder_once(tmp_path):
    dead = dead_pid()
    stale = {tmp_path / f"rrp-pin-{dead}-n{i}" for i in range(200)}
    for folder in stale:
        (folder / "tmp").mkdir(parents=True)
    found: list[list[Path]] = []
    start = threading.Barrier(4)

    def sweep() -> None:
        start.wait()
        found.append(remove_stale_folders(tmp_path))

    sweepers = [threading.Thread(target=sweep) for _ in range(4)]
    for thread in sweepers:
        thread.start()
    for thread in sweepers:
        thread.join()
    removed = [path for paths in found for path in paths]
    assert sorted(removed) == sorted(stale)  # each once, by one sweeper
    assert list(tmp_path.iterdir()) == []


def _fake(tmp_path: Path, body: str) -> Path:
    fake = tmp_path / "fake-chromium"
    fake.write_text(f"#!/bin/sh\n{body}\n")
    fake.chmod(0o755)
    return fake


def test_stills_made_and_stills_cut_short_leave_nothing(temp_dir, tmp_path, chromium):
    page = tmp_path / "blank.html"
    page.write_text(BLANK_PAGE, encoding="utf-8")
    render_still(page, tmp_path / "blank.png", chromium=chromium, size_px=(320, 240))
    assert (tmp_path / "blank.png").stat().st_size > 0
    assert list(temp_dir.iterdir()) == []
    pause = random.Random(23).uniform
    for i in range(3):  # stopped while Chromium starts, loads or draws
        job = start_still(page, tmp_path / f"{i}.png", chromium=chromium, size_px=(200, 150))
        time.sleep(pause(0.0, 0.6))
        job.close()
        assert list(temp_dir.iterdir()) == []  # at once: close waits for it
        assert not (tmp_path / f"{i}.png").exists()


def test_chromium_gets_its_temp_folder_and_profile_in_the_work_folder(temp_dir, tmp_path):
    seen = tmp_path / "seen.txt"
    fake = _fake(tmp_path, f'echo "$TMPDIR" "$@" > {seen}\necho "gone" >&2\nexit 5')
    stale = temp_dir / f"rrp-pin-{dead_pid()}-old"
    stale.mkdir()
    page = tmp_path / "blank.html"
    page.write_text(BLANK_PAGE, encoding="utf-8")
    job = start_still(page, tmp_path / "x.png", chromium=fake)
    assert not stale.exists()  # swept when the still started
    (work,) = temp_dir.iterdir()
    assert work.name.startswith(f"rrp-pin-{os.getpid()}-")
    with pytest.raises(RenderError, match=r"fake-chromium exited 5 without a picture: gone$"):
        job.wait()
    chromium_tmp, *args = seen.read_text().split()
    assert chromium_tmp == str(work / "tmp")
    assert f"--user-data-dir={work / 'profile'}" in args
    assert f"--screenshot={work / 'still.png'}" in args
    assert args[-1] == (work / "still.html").as_uri()
    job.close()  # again: nothing
    assert list(temp_dir.iterdir()) == []
    with pytest.raises(RenderError, match="already collected or cancelled"):
        job.wait()


def test_a_temp_folder_that_cannot_be_written_is_a_render_error(tmp_path, monkeypatch):
    blocked = tmp_path / "a-file"
    blocked.write_text("not a folder")
    monkeypatch.setattr(tempfile, "tempdir", str(blocked))
    page = tmp_path / "blank.html"
    page.write_text(BLANK_PAGE, encoding="utf-8")
    fake = _fake(tmp_path, "exit 0")
    with pytest.raises(RenderError, match=r"^cannot render the scene still: no work folder for "):
        start_still(page, tmp_path / "x.png", chromium=fake)


def _start_run(
    tmp_dir: Path, out: Path, chromium: Path, *, figures: bool = False
) -> subprocess.Popen[str]:
    """The command with the still, in its own process group, with this TMPDIR.

    Without the figures (``--no-figures``) unless ``figures``: they are drawn in the run's
    own process and leave nothing in the temp folder, the still's Chromium does.
    """
    env = {**os.environ, "TMPDIR": str(tmp_dir), CHROMIUM_ENV: str(chromium)}
    options = [] if figures else ["--no-figures"]
    return subprocess.Popen(
        [sys.executable, "-c", _WITH_CTRL_C, str(SCRIPT), "--out", str(out), *options],
        env=env,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,
    )


def _during_the_still(tmp_dir: Path, run: subprocess.Popen[str]) -> None:
    """Wait until the still is being rendered (its page is in the work folder)."""
    deadline = time.monotonic() + 120.0
    while not list(tmp_dir.glob("rrp-pin-*/still.html")):
        assert run.poll() is None, run.communicate()[1]
        assert time.monotonic() < deadline, "the run did not get to the still"
        time.sleep(0.01)


def test_a_run_leaves_nothing_in_the_temp_folder_and_sweeps_dead_runs(script_run):
    """The seed run with the still and the figures, in a new process (conftest's `script_run`).

    Its ``TMPDIR`` held a dead run's work folder (a profile in it) when it started; the same
    run's outputs and console are checked in tests/test_cli.py.
    """
    assert script_run.stale.parent == script_run.tmp_dir  # swept: the folder is empty
    result = script_run.result
    assert result.returncode == 0, result.stderr
    (timings,) = result.stderr.splitlines(keepends=True)  # nothing but --timings' line
    assert timings.startswith("timings: ")
    assert (script_run.cwd / "out" / "scene.png").exists()
    assert list(script_run.tmp_dir.iterdir()) == []


@pytest.mark.parametrize("how", [signal.SIGTERM, signal.SIGKILL], ids=["SIGTERM", "kill -9"])
def test_a_run_killed_during_the_still_leaves_nothing_in_the_temp_folder(tmp_path, chromium, how):
    tmp_dir = tmp_path / "tmp"
    tmp_dir.mkdir()
    run = _start_run(tmp_dir, tmp_path / "out", chromium)
    _during_the_still(tmp_dir, run)
    run.send_signal(how)
    run.communicate(timeout=60)
    assert run.returncode == -how
    assert _eventually_empty(tmp_dir) == []


def test_ctrl_c_during_the_figures_says_so_in_one_line(tmp_path, chromium):
    tmp_dir = tmp_path / "tmp"
    tmp_dir.mkdir()
    run = _start_run(tmp_dir, tmp_path / "out", chromium, figures=True)
    _during_the_still(tmp_dir, run)  # the figures are drawn next, in the run's own process
    forked = [
        pid
        for pid in os.listdir("/proc")
        if pid.isdigit() and _parent_of(pid) == run.pid and _command_of(pid) == _command_of(run.pid)
    ]
    assert forked == [], "a forked child"
    os.killpg(run.pid, signal.SIGINT)  # what Ctrl-C in a terminal does
    stderr = run.communicate(timeout=60)[1]
    assert stderr.startswith("interrupted")
    assert stderr.count("\n") == 1, stderr
    assert run.returncode == 1
    assert _eventually_empty(tmp_dir) == []


def _parent_of(pid: str) -> int | None:
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return None
    return int(stat.rsplit(")", 1)[1].split()[1])


def _command_of(pid: str | int) -> bytes:
    try:
        return Path(f"/proc/{pid}/cmdline").read_bytes()
    except OSError:
        return b""


_HOLDING_A_STILL = """
import sys, time
from pathlib import Path
from rrp_pin.outputs.browser import start_still

job = start_still(Path(sys.argv[2]), Path(sys.argv[3]), chromium=Path(sys.argv[1]))
print(job.work, flush=True)
time.sleep(60)
"""


@pytest.mark.parametrize("how", [signal.SIGTERM, signal.SIGKILL], ids=["SIGTERM", "kill -9"])
def test_a_killed_run_stops_its_chromium_at_once(tmp_path, how):
    """A Chromium that would run on for a minute is stopped, and its folder removed."""
    fake = _fake(tmp_path, f"echo $$ > {tmp_path / 'pid'}\nexec sleep 60")
    page = tmp_path / "blank.html"
    page.write_text(BLANK_PAGE, encoding="utf-8")
    tmp_dir = tmp_path / "tmp"
    tmp_dir.mkdir()
    run = subprocess.Popen(
        [sys.executable, "-c", _HOLDING_A_STILL, str(fake), str(page), str(tmp_path / "x.png")],
        env={**os.environ, "TMPDIR": str(tmp_dir)},
        stdout=subprocess.PIPE,
        text=True,
    )
    try:
        work = Path(run.stdout.readline().strip())
        assert work.parent == tmp_dir
        deadline = time.monotonic() + 10.0
        while not (tmp_path / "pid").exists():
            assert time.monotonic() < deadline, "the fake Chromium did not start"
            time.sleep(0.01)
        run.send_signal(how)
        run.wait()
        assert _eventually_empty(tmp_dir, timeout_s=10.0) == []  # not after the fake's 60 s
        chromium = int((tmp_path / "pid").read_text())
        deadline = time.monotonic() + 5.0
        while _command_of(chromium) and time.monotonic() < deadline:
            time.sleep(0.05)
        assert not _command_of(chromium), "Chromium runs on"
    finally:
        run.kill()
        run.stdout.close()
