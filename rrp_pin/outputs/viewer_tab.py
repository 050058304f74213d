"""A Chromium tab that has meshcat's viewer loaded before there is a scene to show.

Most of a still's time goes to the page, not the scene: parsing meshcat's 700 kB of
JavaScript and starting WebGL in software. A :class:`Browser` from
:func:`rrp_pin.outputs.browser.launch_browser` therefore opens a tab on meshcat's empty
snapshot (its own HTML, from :class:`~rrp_pin.outputs.meshcat_window.RecordingWindow`) as
soon as Chromium is up, while the analysis runs; the still then sends the scene's drawing
commands into that tab instead of loading the whole page.
"""

from __future__ import annotations

import re
import threading

from rrp_pin.errors import RenderError
from rrp_pin.outputs.devtools import Devtools

__all__ = ["DECODE_JS", "Browser", "Tab", "commands_of", "open_tab", "synchronous_page"]

Tab = tuple[str, str]
"""A tab's DevTools target id and session id."""

_VIEWER = 'var viewer = new MeshCat.Viewer(document.getElementById("meshcat-pane"));'


def _commands_span(page: str) -> tuple[int, int] | None:
    """Where the drawing commands of a meshcat snapshot are: after the viewer is made."""
    start = page.find(_VIEWER)
    end = page.find("</script>", start) if start >= 0 else -1
    return (start + len(_VIEWER), end) if end >= 0 else None


DECODE_JS = """var rrpBytes = Uint8Array.fromBase64 ? (s) => Uint8Array.fromBase64(s) : (s) => {
  const text = atob(s), bytes = new Uint8Array(text.length);
  for (let i = 0; i < text.length; i++) bytes[i] = text.charCodeAt(i);
  return bytes;
};
"""
"""JavaScript that defines ``rrpBytes(base64)``: the bytes, by the browser's own decoder
where it has one (a robot's meshes decode in 2 ms instead of 190 ms by a callback per
byte), else by a plain loop."""


def commands_of(page: str) -> str | None:
    """The drawing commands of a meshcat snapshot, as JavaScript that runs them in order.

    meshcat's snapshot decodes each command with ``fetch`` of a data URL, so the commands
    land one by one, later, in any order, and a still may be taken before the last. Here
    each is decoded (:data:`DECODE_JS`) and handed to the viewer at once, in the page's
    order. None if the page is not laid out as meshcat writes its snapshots; ``""`` if it
    has no commands.
    """
    span = _commands_span(page)
    if span is None:
        return None
    blobs = re.findall(
        r"data:application/octet-binary;base64,([A-Za-z0-9+/=]+)", page[slice(*span)]
    )
    if not blobs:
        return ""
    calls = (f'viewer.handle_command_bytearray(rrpBytes("{blob}"));\n' for blob in blobs)
    return DECODE_JS + "".join(calls)


def synchronous_page(page: str, commands: str | None = None) -> str:
    """``page`` with its drawing commands run in order as the page loads (see above).

    ``commands`` is ``commands_of(page)`` when the caller has it already.
    """
    span = _commands_span(page)
    if span is None:
        return page
    start, end = span
    if commands is None:
        commands = commands_of(page) or ""
    return page[:start] + "\n" + commands + page[end:]


def open_tab(devtools: Devtools, url: str, size_px: tuple[int, int], *, load: bool) -> Tab:
    """Open a foreground tab of ``size_px`` on ``url``, waiting for its load if ``load``.

    Raises
    ------
    RenderError
        If Chromium fails.
    """
    target = devtools.call("Target.createTarget", {"url": "about:blank"})["targetId"]
    session = devtools.call("Target.attachToTarget", {"targetId": target, "flatten": True})[
        "sessionId"
    ]
    devtools.call("Target.activateTarget", {"targetId": target})
    width, height = size_px
    metrics = {"width": width, "height": height, "deviceScaleFactor": 1, "mobile": False}
    devtools.call("Emulation.setDeviceMetricsOverride", metrics, session)
    devtools.call("Runtime.enable", None, session)
    devtools.call("Page.enable", None, session)
    devtools.call("Page.navigate", {"url": url}, session)
    if load:
        devtools.wait_event(
            lambda e: e.get("sessionId") == session and e.get("method") == "Page.loadEventFired"
        )
    return target, session


class Browser:
    """A headless Chromium, and a tab with meshcat's viewer loaded for the next still.

    Parameters
    ----------
    devtools
        The running Chromium; the viewer's page goes into its work folder.
    size_px
        The size of the tab [px], that of the still.
    warm
        Whether to open the viewer tab (in the background, now); else
        :meth:`open_viewer` opens it later.
    """

    def __init__(self, devtools: Devtools, size_px: tuple[int, int], *, warm: bool) -> None:
        self.devtools = devtools
        self.chromium = devtools.chromium
        self.size_px = size_px
        self._tab: Tab | None = None
        self._opened = False
        self._page = devtools.work / "viewer.html"
        self._thread = threading.Thread(target=self._open, name="rrp-pin-viewer", daemon=True)
        if warm:
            self.open_viewer()

    def open_viewer(self) -> None:
        """Open the tab with meshcat's viewer, in the background (once; later calls do nothing).

        Chromium can be started first and the tab opened once the caller has imported
        what it needs: the page is made from meshcat's files, here, because importing
        meshcat in the thread while the main thread imports it too deadlocks Python's
        module locks.
        """
        if self._opened:
            return
        self._opened = True
        from rrp_pin.outputs.meshcat_window import RecordingWindow

        try:
            self._page.write_text(RecordingWindow().get_scene(), encoding="utf-8")
        except OSError:  # the work folder is gone with a Chromium that crashed: no tab
            return
        self._thread.start()

    def _open(self) -> None:  # no imports here (see above)
        try:
            self._tab = open_tab(self.devtools, self._page.as_uri(), self.size_px, load=True)
        except (RenderError, OSError, RuntimeError):
            self._tab = None

    def take_tab(self, size_px: tuple[int, int], timeout_s: float = 60.0) -> Tab | None:
        """The loaded viewer tab, once, if it is of ``size_px`` and ready within the time."""
        if not self._thread.is_alive() and self._tab is None:
            return None
        self._thread.join(timeout_s)
        tab, self._tab = self._tab, None
        return tab if size_px == self.size_px else None

    def close(self) -> None:
        """Stop Chromium and remove its work folder, the viewer page with it."""
        self.devtools.close()
        if self._thread.is_alive():
            self._thread.join(5.0)
