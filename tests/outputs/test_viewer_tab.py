"""A still drawn into a tab that loaded meshcat's viewer beforehand is the page's still."""

import base64
import json
import re
from pathlib import Path

import rrp_pin
from rrp_pin.outputs.browser import launch_browser, start_still
from rrp_pin.outputs.meshcat_window import RecordingWindow
from rrp_pin.outputs.scene import scene_html
from rrp_pin.outputs.viewer_tab import DECODE_JS, Browser, commands_of, open_tab, synchronous_page

SIZE = (640, 480)


def test_the_commands_are_the_snapshots_own_in_order_and_run_at_once(task_analysis):
    empty = RecordingWindow().get_scene()
    assert commands_of(empty) == ""
    assert commands_of("<html><body><script>var viewer;</script></body></html>") is None
    page = scene_html(task_analysis)
    blobs = re.findall(r"octet-binary;base64,([A-Za-z0-9+/=]+)", page)
    commands = commands_of(page)
    assert re.findall(r'rrpBytes\("([A-Za-z0-9+/=]+)"\)', commands) == blobs
    assert commands.startswith(DECODE_JS)
    assert page.count('fetch("data:application/octet-binary') == len(blobs) > 50
    assert 'fetch("data:application/octet-binary' not in synchronous_page(page)
    calls = "viewer.handle_command_bytearray("
    assert synchronous_page(page).count(calls) == page.count(calls)  # one for one


def test_the_decoder_gives_pythons_bytes_with_and_without_the_browsers_own(chromium, rng):
    blobs = [base64.b64encode(rng.bytes(n)).decode() for n in (0, 1, 2, 3, 1000, 65537)]
    check = (
        "(() => {"
        + DECODE_JS
        + f"const blobs = {json.dumps(blobs)};"
        + "return JSON.stringify([Boolean(Uint8Array.fromBase64),"
        + " blobs.map((b) => Array.from(rrpBytes(b)))]); })()"
    )
    browser = launch_browser(chromium, warm=False)
    try:
        _, session = open_tab(browser.devtools, "about:blank", SIZE, load=True)
        found = {}
        for kind, before in (("own", ""), ("loop", "delete Uint8Array.fromBase64;")):
            reply = browser.devtools.call(
                "Runtime.evaluate", {"expression": f"{before}{check}"}, session
            )
            found[kind] = json.loads(reply["result"]["value"])
    finally:
        browser.close()
    expected = [list(base64.b64decode(blob)) for blob in blobs]
    assert found["own"][1] == expected  # the browser's decoder where it has one
    assert found["loop"] == [False, expected]


def test_the_warm_tab_gives_the_same_picture_as_loading_the_page(tmp_path, chromium):
    analysis = rrp_pin.analyze()
    page = tmp_path / "scene.html"
    page.write_text(scene_html(analysis), encoding="utf-8")
    browsers = {warm: launch_browser(chromium, size_px=SIZE, warm=warm) for warm in (True, False)}
    try:  # both at once
        jobs = {
            warm: start_still(page, tmp_path / f"{warm}.png", size_px=SIZE, browser=browser)
            for warm, browser in browsers.items()
        }
        for job in jobs.values():
            job.wait()
        assert browsers[True].take_tab(SIZE) is None  # the warm tab is used once
    finally:
        for browser in browsers.values():
            browser.close()
    pictures = {warm: (tmp_path / f"{warm}.png").read_bytes() for warm in browsers}
    assert pictures[True] == pictures[False]
    assert len(pictures[True]) > 10_000


class _FakeDevtools:
    """Answers every command at once, as a Chromium would, without one."""

    chromium = "fake"

    def __init__(self, work: Path) -> None:
        self.work = work

    def call(self, method: str, *_args: object, **_kwargs: object) -> dict:
        return {
            "Target.createTarget": {"targetId": "t"},
            "Target.attachToTarget": {"sessionId": "s"},
        }.get(method, {})

    def wait_event(self, *_args: object, **_kwargs: object) -> dict:
        return {}

    def close(self) -> None:
        pass


def test_the_warm_tab_is_taken_once_and_only_for_its_size(tmp_path):
    same = Browser(_FakeDevtools(tmp_path), SIZE, warm=True)
    assert same.take_tab(SIZE) == ("t", "s")
    assert same.take_tab(SIZE) is None
    other = Browser(_FakeDevtools(tmp_path), SIZE, warm=True)
    assert other.take_tab((800, 600)) is None
    cold = Browser(_FakeDevtools(tmp_path / "cold"), SIZE, warm=False)
    assert cold.take_tab(SIZE) is None
    for browser in (same, other, cold):
        browser.close()


def test_a_cold_browser_opens_its_viewer_tab_when_asked_once(tmp_path):
    browser = Browser(_FakeDevtools(tmp_path), SIZE, warm=False)
    browser.open_viewer()
    assert (tmp_path / "viewer.html").read_text().count("new MeshCat.Viewer(") == 1
    browser.open_viewer()  # already open: nothing more
    assert browser.take_tab(SIZE) == ("t", "s")
    assert browser.take_tab(SIZE) is None
    browser.close()


def test_a_browser_whose_work_folder_is_gone_opens_no_tab(tmp_path):
    """Chromium crashed, and its folder went with it: the still is drawn without the tab."""
    browser = Browser(_FakeDevtools(tmp_path / "gone"), SIZE, warm=True)
    browser.open_viewer()
    assert browser.take_tab(SIZE) is None
    browser.close()
