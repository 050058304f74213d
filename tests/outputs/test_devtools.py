"""The DevTools pipe: Chromium's folders, and no thread race when a browser is stopped."""

from __future__ import annotations

import os
import random
import sys
import threading
import time
from pathlib import Path

import pytest
from temp_folder import BLANK_PAGE, dead_pid, fresh_temp_dir

from rrp_pin.errors import RenderError
from rrp_pin.outputs.browser import render_still, start_still
from rrp_pin.outputs.devtools import Devtools


@pytest.fixture
def temp_dir(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """A fresh, empty temp folder for this process."""
    return fresh_temp_dir(tmp_path, monkeypatch)


@pytest.fixture
def raised(monkeypatch: pytest.MonkeyPatch) -> list[str]:
    """The exceptions that end any thread during the test (none should)."""
    caught: list[str] = []
    monkeypatch.setattr(
        threading, "excepthook", lambda hook: caught.append(f"{hook.thread}: {hook.exc_value!r}")
    )
    return caught


def _fake(tmp_path: Path, body: str) -> Path:
    fake = tmp_path / "fake-chromium"
    fake.write_text(f"#!/bin/sh\n{body}\n")
    fake.chmod(0o755)
    return fake


def _our_threads(timeout_s: float = 10.0) -> list[str]:
    """The package's threads still running after ``timeout_s`` [s] (none, once all stop)."""
    deadline = time.monotonic() + timeout_s
    while True:
        names = [t.name for t in threading.enumerate() if t.name.startswith("rrp-pin-")]
        if not names or time.monotonic() > deadline:
            return names
        time.sleep(0.05)


def test_chromium_gets_its_temp_folder_and_profile_in_the_work_folder(temp_dir, tmp_path):
    seen = tmp_path / "seen.txt"
    fake = _fake(tmp_path, f'echo "$TMPDIR" "$@" > {seen}\necho "gone" >&2\nexit 5')
    stale = temp_dir / f"rrp-pin-{dead_pid()}-old"
    stale.mkdir()
    devtools = Devtools(fake, ["--headless"])
    assert not stale.exists()  # swept when the browser started
    work = devtools.work
    assert work.parent == temp_dir
    assert work.name.startswith(f"rrp-pin-{os.getpid()}-")
    with pytest.raises(RenderError, match=r"fake-chromium exited 5 without a picture: gone$"):
        devtools.call("Browser.getVersion")
    chromium_tmp, *args = seen.read_text().split()
    assert chromium_tmp == str(work / "tmp")
    assert f"--user-data-dir={work / 'profile'}" in args
    assert not work.exists()  # removed once Chromium ended, by the sh that started it
    devtools.close()
    devtools.close()  # again: nothing
    assert list(temp_dir.iterdir()) == []
    with pytest.raises(RenderError, match=r"fake-chromium was stopped before the picture"):
        devtools.call("Browser.getVersion")


def test_stills_in_a_loop_under_load_raise_in_no_thread(temp_dir, tmp_path, chromium, raised):
    """Stills made and stills cut short, while another thread takes the CPU."""
    done = threading.Event()

    def burn() -> None:
        while not done.is_set():
            sum(i * i for i in range(20_000))

    burner = threading.Thread(target=burn)
    switch = sys.getswitchinterval()
    sys.setswitchinterval(1e-4)  # threads take turns 50 times as often: more interleavings
    burner.start()
    page = tmp_path / "blank.html"
    page.write_text(BLANK_PAGE, encoding="utf-8")
    pause = random.Random(23).uniform
    try:
        for i in range(8):
            png = tmp_path / f"{i}.png"
            if i % 2:
                render_still(page, png, chromium=chromium, size_px=(200, 150))
                assert png.stat().st_size > 0
            else:  # stopped while it starts, loads or draws
                job = start_still(page, png, chromium=chromium, size_px=(200, 150))
                time.sleep(pause(0.0, 0.4))
                job.close()
    finally:
        done.set()
        burner.join()
        sys.setswitchinterval(switch)
    assert _our_threads() == []
    assert raised == []
    assert list(temp_dir.iterdir()) == []


def test_a_writer_stuck_on_a_browser_that_does_not_read_is_freed_by_close(
    temp_dir, tmp_path, raised
):
    devtools = Devtools(_fake(tmp_path, "exec sleep 60"), [])
    failed: list[BaseException] = []

    def write_a_lot() -> None:  # more than the pipe holds: blocks until Chromium reads
        try:
            devtools.call("Runtime.evaluate", {"expression": "x" * 4_000_000})
        except RenderError as error:
            failed.append(error)

    writer = threading.Thread(target=write_a_lot, name="rrp-pin-test-writer")
    writer.start()
    time.sleep(0.2)
    started = time.monotonic()
    devtools.close()
    assert time.monotonic() - started < 5.0  # asked, then killed after 2 s
    writer.join(5.0)
    assert not writer.is_alive()
    assert [str(e) for e in failed] == [
        f"cannot render the scene still: {tmp_path / 'fake-chromium'} was stopped before the "
        "picture was made"
    ]
    assert _our_threads() == []
    assert raised == []
    assert list(temp_dir.iterdir()) == []


def test_a_temp_folder_that_cannot_be_written_is_a_render_error(tmp_path, chromium):
    blocked = tmp_path / "a-file"
    blocked.write_text("not a folder")
    with pytest.raises(RenderError, match=r"^cannot render the scene still: no work folder for "):
        Devtools(chromium, [], temp_dir=blocked)
