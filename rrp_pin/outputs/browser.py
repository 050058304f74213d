"""Stills of a meshcat snapshot: one headless Chromium subprocess (``--screenshot``) a still.

Chromium is looked up as ``$RRP_PIN_CHROMIUM``, then ``chromium-headless-shell``,
``chromium``, ``chromium-browser``, ``google-chrome`` on ``PATH``
(`find_chromium`). The headless shell (Debian's
``chromium-headless-shell``) draws the same pixels and starts on a sixth of the full
browser's CPU time. It runs with no network (every host name fails to resolve), no GPU
(SwiftShader WebGL) and a fresh profile, so a still depends on the file alone.

meshcat's snapshot decodes its drawing commands with ``fetch`` of data URLs, so they land
one by one, after the page has loaded, and a screenshot taken at the load would miss
them. The page Chromium is shown is the snapshot rewritten (`synchronous_page`): the
commands are decoded and handed to the viewer in order while the page loads, then the
animation is paused at the still's time and the control panel hidden, all before the load
event at which ``--screenshot`` draws the picture.

`start_still` starts Chromium and returns at once, so that it renders on the other
core while the caller draws the figures; `StillJob.wait` collects the picture. The
page, the profile, Chromium's own ``TMPDIR`` and the picture live in a work folder that
nothing outlives (`rrp_pin.outputs.chromium`).
"""

from __future__ import annotations

import contextlib
import os
import re
import select
import shutil
import signal
import subprocess
from pathlib import Path

from rrp_pin.errors import RenderError
from rrp_pin.outputs.chromium import CHROMIUM_ENV, find_chromium, keeper_command, require_chromium
from rrp_pin.outputs.chromium import work_folder as _work_folder

__all__ = [
    "CHROMIUM_ENV",
    "DECODE_JS",
    "StillJob",
    "commands_of",
    "find_chromium",
    "render_still",
    "start_still",
    "still_page",
    "synchronous_page",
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
_GRACE_S = 5.0
_VIEWER = 'var viewer = new MeshCat.Viewer(document.getElementById("meshcat-pane"));'
# Runs after the drawing commands, as the page loads: the animation stopped at the wanted
# time, the control panel hidden; the screenshot is drawn at the load event that follows.
_STILL_JS = """(function () {{
  var animator = viewer.animator;
  animator.pause();
  animator.seek({time_s!r});
  viewer.gui.domElement.style.display = "none";
}})();
"""

DECODE_JS = """var rrpBytes = Uint8Array.fromBase64 ? (s) => Uint8Array.fromBase64(s) : (s) => {
  const text = atob(s), bytes = new Uint8Array(text.length);
  for (let i = 0; i < text.length; i++) bytes[i] = text.charCodeAt(i);
  return bytes;
};
"""
"""JavaScript that defines ``rrpBytes(base64)``: the bytes, by the browser's own decoder
where it has one (a robot's meshes decode in 2 ms instead of 190 ms by a callback per
byte), else by a plain loop."""


def _commands_span(page: str) -> tuple[int, int] | None:
    """Where the drawing commands of a meshcat snapshot are: after the viewer is made."""
    start = page.find(_VIEWER)
    end = page.find("</script>", start) if start >= 0 else -1
    return (start + len(_VIEWER), end) if end >= 0 else None


def commands_of(page: str) -> str | None:
    """The drawing commands of a meshcat snapshot, as JavaScript that runs them in order.

    Each command is decoded (`DECODE_JS`) and handed to the viewer at once, in the
    page's order. None if the page is not laid out as meshcat writes its snapshots; ``""``
    if it has no commands.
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


def synchronous_page(page: str) -> str:
    """``page`` with its drawing commands run in order as the page loads (see above)."""
    span = _commands_span(page)
    if span is None:
        return page
    start, end = span
    return page[:start] + "\n" + (commands_of(page) or "") + page[end:]


def still_page(page: str, time_s: float = 0.0) -> str:
    """The page Chromium screenshots: ``page`` drawn as it loads, paused at ``time_s`` [s].

    Raises
    ------
    RenderError
        If ``page`` has no ``</body>``.
    """
    if "</body>" not in page:
        raise RenderError("the page to render is not an HTML page with a body")
    still = "<script>" + _STILL_JS.format(time_s=float(time_s)) + "</script>"
    return synchronous_page(page).replace("</body>", still + "</body>", 1)


class StillJob:
    """A still being rendered by a Chromium subprocess; `wait` for the picture.

    Made by `start_still`. Use it as a context manager (or call `close`) so
    that Chromium is stopped and its work folder removed even if the caller fails.

    Chromium runs under a small ``sh`` (`keeper_command`),
    started before the page is written into the work folder, that starts Chromium once
    told to, reports its exit status on its stdout, then waits for this process to let go
    (close the pipe it reads) before it removes the work folder; if this process dies,
    the pipe closes, and the ``sh`` stops Chromium and removes the folder.

    Parameters
    ----------
    page
        The page to show, as `still_page` made it.
    png_path
        Where the picture goes once `wait` returns.
    size_px
        Width and height of the picture [px].
    chromium
        The executable.

    Raises
    ------
    RenderError
        If Chromium is not an executable file, the work folder cannot be made or written,
        or Chromium cannot be started.
    """

    def __init__(self, page: str, png_path: Path, size_px: tuple[int, int], chromium: Path) -> None:
        self.chromium = Path(chromium)
        self._png_path = Path(png_path)
        self._process: subprocess.Popen[bytes] | None = None
        self._hold: int | None = None
        if not (os.path.isfile(chromium) and os.access(chromium, os.X_OK)):
            raise RenderError(f"{chromium} did not run: it is not an executable file")
        try:
            self.work = _work_folder()
        except OSError as error:
            raise RenderError(f"no work folder for {chromium}: {error}") from None
        try:
            self._start(page, size_px)
        except BaseException:
            self.close()
            raise

    def _start(self, page: str, size_px: tuple[int, int]) -> None:
        html, self._picture = self.work / "still.html", self.work / "still.png"
        self._errors = self.work / "stderr.txt"
        width, height = size_px
        command = [
            str(self.chromium),
            *_FLAGS,
            f"--user-data-dir={self.work / 'profile'}",
            f"--window-size={width},{height}",
            f"--screenshot={self._picture}",
            html.as_uri(),
        ]
        hold_read, self._hold = os.pipe()
        try:  # the sh owns the folder from here on, even if this process is killed
            with self._errors.open("wb") as errors:
                self._process = subprocess.Popen(
                    keeper_command(self.work, command),
                    stdin=hold_read,
                    stdout=subprocess.PIPE,
                    stderr=errors,
                    env={**os.environ, "TMPDIR": str(self.work / "tmp")},
                    start_new_session=True,  # Ctrl-C is this process's to handle (see close)
                )
        except OSError as error:
            raise RenderError(f"{self.chromium} did not run: {error}") from None
        finally:
            os.close(hold_read)
        try:
            (self.work / "tmp").mkdir()
            html.write_text(page, encoding="utf-8")
        except OSError as error:
            raise RenderError(f"cannot write the page for the still: {error}") from None
        try:
            os.write(self._hold, b"go\n")  # Chromium starts
        except OSError as error:
            raise RenderError(f"{self.chromium} did not run: {error}") from None

    def wait(self, timeout_s: float = 120.0) -> None:
        """Wait for the picture and write it to its place.

        Raises
        ------
        RenderError
            If Chromium fails, takes longer than ``timeout_s`` [s] or makes no picture.
        """
        if self._process is None:
            raise RenderError("the still was already collected or cancelled")
        try:
            status = self._status(self._process, timeout_s)
            if status != "0":
                raise RenderError(
                    f"{self.chromium} exited {status} without a picture: {self._last_message()}"
                )
            try:
                picture = self._picture.read_bytes()
            except OSError:
                picture = b""
            if not picture:
                raise RenderError(f"{self.chromium} made no picture: {self._last_message()}")
            self._png_path.write_bytes(picture)
        finally:
            self.close()

    def _status(self, process: subprocess.Popen[bytes], timeout_s: float) -> str:
        """Chromium's exit status, as the ``sh`` reports it once Chromium has ended."""
        out = process.stdout
        if out is None:  # started with stdout=PIPE: never, but the type allows it
            raise RenderError(f"{self.chromium} has no status pipe")
        if not select.select([out], [], [], timeout_s)[0]:
            raise RenderError(f"{self.chromium} took over {timeout_s:g} s")
        return out.readline().decode("ascii", "replace").strip() or "(killed)"

    def _last_message(self) -> str:
        try:
            lines = self._errors.read_text(encoding="utf-8", errors="replace").splitlines()
        except OSError as error:
            return f"its messages cannot be read ({error.strerror})"
        lines = [line for line in lines if line.strip()]
        return lines[-1].strip() if lines else "no message"

    def close(self) -> None:
        """Stop Chromium if it still runs, and remove the work folder. Again: nothing."""
        process, self._process = self._process, None
        if self._hold is not None:
            os.close(self._hold)  # the sh removes the folder and ends
            self._hold = None
        if process is not None:
            try:
                process.wait(_GRACE_S)
            except subprocess.TimeoutExpired:  # Chromium still runs: the whole group goes
                with contextlib.suppress(ProcessLookupError, PermissionError):
                    os.killpg(process.pid, signal.SIGKILL)
                process.wait()
            if process.stdout is not None:
                process.stdout.close()
        if hasattr(self, "work"):
            shutil.rmtree(self.work, ignore_errors=True)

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
    chromium: Path | None = None,
) -> StillJob:
    """Start rendering the meshcat page ``html_path`` at animation time ``time_s``.

    Parameters
    ----------
    html_path
        A meshcat static snapshot (``scene.html``).
    png_path
        Where the PNG goes once `StillJob.wait` returns.
    time_s
        Animation time [s] of the still; the animation is paused there.
    size_px
        Width and height of the picture [px].
    chromium
        The executable; `find_chromium` when omitted.

    Raises
    ------
    RenderError
        If there is no Chromium, the file is not a page, or Chromium does not start.
    """
    chromium = chromium or require_chromium()
    page = Path(html_path).read_text(encoding="utf-8")
    if "</body>" not in page:
        raise RenderError(f"{html_path} is not an HTML page with a body")
    return StillJob(still_page(page, time_s), png_path, size_px, chromium)


def render_still(
    html_path: Path,
    png_path: Path,
    *,
    timeout_s: float = 120.0,
    **options: object,
) -> None:
    """Render a still and wait for it: `start_still` then `StillJob.wait`.

    Parameters
    ----------
    html_path, png_path
        As for `start_still`.
    timeout_s
        Wall time [s] after which the render fails.
    **options
        ``time_s``, ``size_px``, ``chromium`` of `start_still`.

    Raises
    ------
    RenderError
        If there is no Chromium or it does not produce the picture.
    """
    with start_still(html_path, png_path, **options) as job:  # type: ignore[arg-type]
        job.wait(timeout_s)
