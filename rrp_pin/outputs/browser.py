"""Stills of a meshcat snapshot, rendered by headless Chromium with software WebGL.

Chromium is looked up as ``$RRP_PIN_CHROMIUM``, then ``chromium-headless-shell``,
``chromium``, ``chromium-browser``, ``google-chrome`` on ``PATH``
(:func:`~rrp_pin.outputs.chromium.find_chromium`). The headless shell
(Debian's ``chromium-headless-shell``) draws the same pixels and starts on a sixth of
the full browser's CPU time (0.25 s against 1.6 s here), which on two cores is time
the figures get. It runs with no network (every host name fails to resolve),
no GPU (SwiftShader WebGL) and a fresh profile, so a still depends on the file alone. It
is driven over its DevTools pipe (:mod:`rrp_pin.outputs.devtools`): :func:`launch_browser`
starts it early, so that it is up by the time the scene is written; a still is taken once
the page says its animation is paused at the wanted time and two frames are drawn. The
pages and the profile live in the browser's work folder, which nothing outlives
(:mod:`rrp_pin.outputs.chromium`).
"""

from __future__ import annotations

import base64
import threading
import uuid
from pathlib import Path

from rrp_pin.errors import RenderError
from rrp_pin.outputs.chromium import CHROMIUM_ENV, find_chromium, require_chromium
from rrp_pin.outputs.devtools import Devtools
from rrp_pin.outputs.viewer_tab import Browser, commands_of, open_tab, synchronous_page

__all__ = [
    "CHROMIUM_ENV",
    "Browser",
    "StillJob",
    "find_chromium",
    "launch_browser",
    "render_still",
    "start_still",
]

_FLAGS = (
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--use-angle=swiftshader",
    "--enable-unsafe-swiftshader",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--disable-extensions",
    "--no-first-run",
    "--hide-scrollbars",
    "--host-resolver-rules=MAP * ~NOTFOUND",
)
_READY = "rrp-pin still ready"
# Waits for meshcat to have loaded the animation, stops it at the wanted time, hides the
# control panel and says so on the console; the screenshot follows two frames later.
_STILL_JS = """
(function still(tries) {{
  var animator = viewer.animator;
  if (animator.duration > 0 || tries <= 0) {{
    animator.pause();
    animator.seek({time_s!r});
    viewer.gui.domElement.style.display = "none";
    console.log({ready!r});
    return;
  }}
  setTimeout(function () {{ still(tries - 1); }}, 20);
}})(100);
"""
_TWO_FRAMES = "new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))"


def launch_browser(
    chromium: Path | None = None, *, size_px: tuple[int, int] = (1000, 750), warm: bool = True
) -> Browser:
    """Start headless Chromium in the background, for :func:`start_still`.

    Parameters
    ----------
    chromium
        The executable; :func:`find_chromium` when omitted.
    size_px
        The size of the stills to come [px].
    warm
        Open a tab with meshcat's viewer loaded, for the first still of that size.

    Raises
    ------
    RenderError
        If there is no Chromium or it does not start.
    """
    return Browser(Devtools(chromium or require_chromium(), _FLAGS), size_px, warm=warm)


class StillJob:
    """A still being rendered in the background; :meth:`wait` for the picture.

    Made by :func:`start_still`. Use it as a context manager (or call :meth:`close`) so
    that a browser it started is stopped and its files removed even if the caller fails.
    Its page is written into the browser's work folder.
    """

    def __init__(
        self,
        browser: Browser,
        page: str,
        time_s: float,
        png_path: Path,
        size_px: tuple[int, int],
        *,
        owns_browser: bool,
    ) -> None:
        self._browser = browser
        self._owns_browser = owns_browser
        self._png_path = Path(png_path)
        self._still_js = _STILL_JS.format(time_s=float(time_s), ready=_READY)
        self._commands = commands_of(page)
        self._page = browser.devtools.work / f"still-{uuid.uuid4().hex}.html"
        still = "<script>" + self._still_js + "</script>"
        page = synchronous_page(page, self._commands).replace("</body>", still + "</body>", 1)
        try:
            self._page.write_text(page, encoding="utf-8")
        except OSError as error:
            self.close()
            raise RenderError(f"cannot write the page for the still: {error}") from None
        self._size_px = size_px
        self._picture: bytes | None = None
        self._error: RenderError | None = None
        self._thread: threading.Thread | None = threading.Thread(
            target=self._render, name="rrp-pin-still", daemon=True
        )
        self._thread.start()

    def _render(self) -> None:
        devtools = self._browser.devtools
        try:
            tab = self._browser.take_tab(self._size_px) if self._commands is not None else None
            if tab is None:
                tab = open_tab(devtools, self._page.as_uri(), self._size_px, load=False)
            else:  # the viewer is loaded: draw the scene into it
                script = self._commands + self._still_js
                devtools.call("Runtime.evaluate", {"expression": script}, tab[1])
            target, session = tab
            devtools.wait_event(
                lambda e: (
                    e.get("sessionId") == session
                    and e.get("method") == "Runtime.consoleAPICalled"
                    and e.get("params", {}).get("args", [])[:1]
                    == [{"type": "string", "value": _READY}]
                )
            )
            devtools.call(
                "Runtime.evaluate", {"expression": _TWO_FRAMES, "awaitPromise": True}, session
            )
            shot = devtools.call("Page.captureScreenshot", {"format": "png"}, session)
            self._picture = base64.b64decode(shot["data"])
            devtools.call("Target.closeTarget", {"targetId": target})
        except RenderError as error:
            self._error = error

    def wait(self, timeout_s: float = 120.0) -> None:
        """Wait for the picture and write it to its place.

        Raises
        ------
        RenderError
            If Chromium fails, takes longer than ``timeout_s`` [s] or makes no picture.
        """
        if self._thread is None:
            raise RenderError("the still was already collected or cancelled")
        self._thread.join(timeout_s)
        if self._thread.is_alive():
            self.close()
            raise RenderError(f"{self._browser.chromium} took over {timeout_s:g} s")
        self._thread = None
        try:
            if self._error is not None:
                raise self._error
            if not self._picture:
                raise RenderError(f"{self._browser.chromium} made no picture")
            self._png_path.write_bytes(self._picture)
        finally:
            self.close()

    def close(self) -> None:
        """Stop a browser this job started, and remove the job's page."""
        if self._owns_browser:
            self._browser.close()
            self._owns_browser = False
        self._thread = None
        self._page.unlink(missing_ok=True)

    def __enter__(self) -> StillJob:
        return self

    def __exit__(self, *_: object) -> None:
        self.close()


def start_still(
    html_path: Path,
    png_path: Path,
    *,
    time_s: float = 0.0,
    size_px: tuple[int, int] = (1000, 750),
    browser: Browser | None = None,
    chromium: Path | None = None,
) -> StillJob:
    """Start rendering the meshcat page ``html_path`` at animation time ``time_s``.

    Parameters
    ----------
    html_path
        A meshcat static snapshot (``scene.html``).
    png_path
        Where the PNG goes once :meth:`StillJob.wait` returns.
    time_s
        Animation time [s] of the still; the animation is paused there.
    size_px
        Width and height of the picture [px].
    browser
        A browser from :func:`launch_browser`, left running; a new one (stopped with the
        job) when omitted.
    chromium
        The executable of a new browser; :func:`find_chromium` when omitted.

    Raises
    ------
    RenderError
        If there is no Chromium, the file is not a page, or Chromium does not start.
    """
    owns = browser is None
    if owns:
        chromium = chromium or require_chromium()
    page = Path(html_path).read_text(encoding="utf-8")
    if "</body>" not in page:
        raise RenderError(f"{html_path} is not an HTML page with a body")
    browser = browser or launch_browser(chromium, size_px=size_px, warm=False)
    return StillJob(browser, page, time_s, png_path, size_px, owns_browser=owns)


def render_still(
    html_path: Path,
    png_path: Path,
    *,
    timeout_s: float = 120.0,
    **options: object,
) -> None:
    """Render a still and wait for it: :func:`start_still` then :meth:`StillJob.wait`.

    Parameters
    ----------
    html_path, png_path
        As for :func:`start_still`.
    timeout_s
        Wall time [s] after which the render fails.
    **options
        ``time_s``, ``size_px``, ``browser``, ``chromium`` of :func:`start_still`.

    Raises
    ------
    RenderError
        If there is no Chromium or it does not produce the picture.
    """
    with start_still(html_path, png_path, **options) as job:  # type: ignore[arg-type]
        job.wait(timeout_s)
