"""Nothing of a run is left in the temp folder, however it ends.

The browser's work folder (``$TMPDIR/rrp-pin-<pid>-*``) holds Chromium's profile, its
pages and Chromium's own ``TMPDIR``; it goes when the browser is closed, when the run is
killed (the ``sh`` that started Chromium removes it), and at worst at the next run.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest
from temp_folder import BLANK_PAGE, dead_pid, fresh_temp_dir

from rrp_pin.outputs.browser import CHROMIUM_ENV, launch_browser, render_still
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


def test_a_still_and_a_closed_browser_leave_nothing(temp_dir, tmp_path, chromium):
    page = tmp_path / "blank.html"
    page.write_text(BLANK_PAGE, encoding="utf-8")
    render_still(page, tmp_path / "blank.png", chromium=chromium, size_px=(320, 240))
    assert (tmp_path / "blank.png").stat().st_size > 0
    browser = launch_browser(chromium, warm=True)
    time.sleep(0.5)  # the viewer tab loading
    browser.close()
    assert list(temp_dir.iterdir()) == []


def _start_run(tmp_dir: Path, out: Path, chromium: Path) -> subprocess.Popen[str]:
    """The command with the still, in its own process group, with this TMPDIR."""
    env = {**os.environ, "TMPDIR": str(tmp_dir), CHROMIUM_ENV: str(chromium)}
    return subprocess.Popen(
        [sys.executable, "-c", _WITH_CTRL_C, str(SCRIPT), "--out", str(out)],
        env=env,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,
    )


def _during_the_still(tmp_dir: Path, run: subprocess.Popen[str]) -> None:
    """Wait until the still is being rendered (its page is in the work folder)."""
    deadline = time.monotonic() + 120.0
    while not list(tmp_dir.glob("rrp-pin-*/still-*.html")):
        assert run.poll() is None, run.communicate()[1]
        assert time.monotonic() < deadline, "the run did not get to the still"
        time.sleep(0.01)


def test_a_run_leaves_nothing_in_the_temp_folder_and_sweeps_dead_runs(tmp_path, chromium):
    tmp_dir = tmp_path / "tmp"
    stale = tmp_dir / f"rrp-pin-{dead_pid()}-abcd1234" / "profile"
    stale.mkdir(parents=True)
    (stale / "Local State").write_text("{}")
    run = _start_run(tmp_dir, tmp_path / "out", chromium)
    assert run.communicate(timeout=120)[1] == ""
    assert run.returncode == 0
    assert (tmp_path / "out" / "scene.png").exists()
    assert list(tmp_dir.iterdir()) == []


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
    run = _start_run(tmp_dir, tmp_path / "out", chromium)
    _during_the_still(tmp_dir, run)  # the figures are drawn meanwhile, in a forked child
    drawing = [
        pid
        for pid in os.listdir("/proc")
        if pid.isdigit() and _parent_of(pid) == run.pid and _command_of(pid) == _command_of(run.pid)
    ]
    assert len(drawing) == 1, "no figure child"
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


_WITH_A_FORKED_CHILD = """
import multiprocessing, sys, time
from pathlib import Path
from rrp_pin.outputs.devtools import Devtools

devtools = Devtools(Path(sys.argv[1]), [])
child = multiprocessing.get_context("fork").Process(target=time.sleep, args=(60,))
child.start()
print(child.pid, devtools.work, flush=True)
time.sleep(60)
"""


def test_a_killed_run_frees_chromium_even_while_its_forked_child_runs(tmp_path):
    """The figures' child does not hold Chromium's pipe open after the run is killed."""
    fake = tmp_path / "fake-chromium"
    fake.write_text("#!/bin/sh\nexec cat <&3 >/dev/null\n")  # ends when the pipe closes
    fake.chmod(0o755)
    tmp_dir = tmp_path / "tmp"
    tmp_dir.mkdir()
    run = subprocess.Popen(
        [sys.executable, "-c", _WITH_A_FORKED_CHILD, str(fake)],
        env={**os.environ, "TMPDIR": str(tmp_dir)},
        stdout=subprocess.PIPE,
        text=True,
    )
    child, work = run.stdout.readline().split()
    try:
        assert Path(work).parent == tmp_dir
        run.kill()
        run.wait()
        assert _eventually_empty(tmp_dir, timeout_s=10.0) == []  # not after the child's 60 s
    finally:
        os.kill(int(child), signal.SIGKILL)
        run.stdout.close()
