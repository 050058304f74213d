"""What a run shows and writes: figures, the 3D scene and its still, the report, the files.

Modules: :mod:`~rrp_pin.outputs.plots`, :mod:`~rrp_pin.outputs.envelope_map`,
:mod:`~rrp_pin.outputs.scene`, :mod:`~rrp_pin.outputs.browser` (headless Chromium),
:mod:`~rrp_pin.outputs.report` and :mod:`~rrp_pin.outputs.report_tables`,
:mod:`~rrp_pin.outputs.seed_table` (the seed's appendix), :mod:`~rrp_pin.outputs.files`
(the CSV, the staging folder), :mod:`~rrp_pin.outputs.summary` (``summary.json``) and
:mod:`~rrp_pin.outputs.artifacts` (all of them at once). Everything here reads an
:class:`rrp_pin.Analysis`; nothing here computes physics.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from rrp_pin._lazy import lazy_exports

if TYPE_CHECKING:
    from rrp_pin.outputs.artifacts import Written, write_artifacts
    from rrp_pin.outputs.plots import make_figures
    from rrp_pin.outputs.report import report_markdown
    from rrp_pin.outputs.scene import Scene, make_scene, scene_html

_EXPORTS = {
    "Scene": "rrp_pin.outputs.scene",
    "Written": "rrp_pin.outputs.artifacts",
    "make_figures": "rrp_pin.outputs.plots",
    "make_scene": "rrp_pin.outputs.scene",
    "report_markdown": "rrp_pin.outputs.report",
    "scene_html": "rrp_pin.outputs.scene",
    "write_artifacts": "rrp_pin.outputs.artifacts",
}
"""Where each exported name lives; imported on first use, so that a module of this
package (the browser, started first by the command) can be imported alone."""

__all__ = [
    "Scene",
    "Written",
    "make_figures",
    "make_scene",
    "report_markdown",
    "scene_html",
    "write_artifacts",
]


__getattr__ = lazy_exports(__name__, _EXPORTS, globals())
