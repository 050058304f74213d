"""Stills of a meshcat snapshot, rendered by headless Chromium with software WebGL.

Chromium is looked up as ``$RRP_PIN_CHROMIUM``, then ``chromium``, ``chromium-browser``,
``google-chrome`` on ``PATH``. It runs with no network (every host name fails to resolve),
no GPU (SwiftShader WebGL) and a fresh profile, so a still depends on the file alone.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import tempfile
from pathlib import Path

from rrp_pin.errors import RenderError

__all__ = ["CHROMIUM_ENV", "StillJob", "find_chromium", "render_still", "start_still"]

CHROMIUM_ENV = "RRP_PIN_CHROMIUM"
"""Environment variable that names the Chromium executable to use."""

_CANDIDATES = ("chromium", "chromium-browser", "google-chrome", "google-chrome-stable")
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
# Waits for meshcat to have loaded the animation, stops it at the wanted time and hides the
# control panel; the screenshot is taken when the virtual-time budget runs out.
_STILL_SCRIPT = """<script>
(function still(tries) {{
  var animator = viewer.animator;
  if (animator.duration > 0 || tries <= 0) {{
    animator.pause();
    animator.seek({time_s!r});
    viewer.gui.domElement.style.display = "none";
    return;
  }}
  setTimeout(function () {{ still(tries - 1); }}, 20);
}})(100);
</script>
"""


def find_chromium() -> Path | None:
    """The Chromium executable to use, or ``None`` if there is none."""
    named = os.environ.get(CHROMIUM_ENV)
    if named:
        found = shutil.which(named)
        return Path(found) if found else None
    for candidate in _CANDIDATES:
        found = shutil.which(candidate)
        if found:
            return Path(found)
    return None


class StillJob:
    """A Chromium rendering a still in the background; :meth:`wait` for the picture.

    Made by :func:`start_still`. Use it as a context manager (or call :meth:`close`) so
    that Chromium is stopped and its temporary folder removed even if the caller fails.
    """

    def __init__(self, chromium: Path, page: str, png_path: Path, args: list[str]) -> None:
        self._chromium = chromium
        self._png_path = Path(png_path)
        self._work = tempfile.TemporaryDirectory(prefix="rrp-pin-chromium-")
        work = Path(self._work.name)
        still_page = work / "still.html"
        still_page.write_text(page, encoding="utf-8")
        self._shot = work / "still.png"
        command = [
            str(chromium),
            *_FLAGS,
            f"--user-data-dir={work / 'profile'}",
            *args,
            f"--screenshot={self._shot}",
            still_page.as_uri(),
        ]
        self._errors = (work / "stderr.txt").open("w+", encoding="utf-8")
        try:
            self._process: subprocess.Popen[bytes] | None = subprocess.Popen(
                command, stdout=subprocess.DEVNULL, stderr=self._errors
            )
        except OSError as error:
            self.close()
            raise RenderError(f"{chromium} did not run: {error}") from None

    def wait(self, timeout_s: float = 120.0) -> None:
        """Wait for Chromium and move the picture into place.

        Raises
        ------
        RenderError
            If Chromium fails, takes longer than ``timeout_s`` [s] or makes no picture.
        """
        if self._process is None:
            raise RenderError("the still was already collected or cancelled")
        try:
            code = self._process.wait(timeout=timeout_s)
        except subprocess.TimeoutExpired:
            self.close()
            raise RenderError(f"{self._chromium} took over {timeout_s:g} s") from None
        self._process = None
        if code != 0 or not self._shot.is_file() or self._shot.stat().st_size == 0:
            self._errors.seek(0)
            last = (self._errors.read().strip().splitlines() or ["no message"])[-1]
            self.close()
            raise RenderError(f"{self._chromium} exited {code} without a picture: {last}")
        shutil.move(self._shot, self._png_path)
        self.close()

    def close(self) -> None:
        """Stop Chromium if it still runs, and remove the temporary folder."""
        if getattr(self, "_process", None) is not None:
            self._process.kill()  # type: ignore[union-attr]
            self._process.wait()  # type: ignore[union-attr]
            self._process = None
        if hasattr(self, "_errors"):
            self._errors.close()
        self._work.cleanup()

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
    budget_ms: int = 4000,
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
    budget_ms
        Virtual time [ms] Chromium gives the page before the screenshot.
    chromium
        The executable; :func:`find_chromium` when omitted.

    Raises
    ------
    RenderError
        If there is no Chromium, the file is not a page, or Chromium does not start.
    """
    chromium = chromium or find_chromium()
    if chromium is None:
        raise RenderError(f"no Chromium found; install Debian's chromium or set {CHROMIUM_ENV}")
    page = Path(html_path).read_text(encoding="utf-8")
    if "</body>" not in page:
        raise RenderError(f"{html_path} is not an HTML page with a body")
    page = page.replace("</body>", _STILL_SCRIPT.format(time_s=float(time_s)) + "</body>", 1)
    args = [f"--window-size={size_px[0]},{size_px[1]}", f"--virtual-time-budget={budget_ms}"]
    return StillJob(chromium, page, png_path, args)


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
        Wall time [s] after which Chromium is stopped and the render fails.
    **options
        ``time_s``, ``size_px``, ``budget_ms``, ``chromium`` of :func:`start_still`.

    Raises
    ------
    RenderError
        If there is no Chromium or it does not produce the picture.
    """
    with start_still(html_path, png_path, **options) as job:  # type: ignore[arg-type]
        job.wait(timeout_s)
