"""What a run shows and writes: figures, the 3D scene and its still, the report, the files.

Modules: :mod:`~rrp_pin.outputs.plots`, :mod:`~rrp_pin.outputs.envelope_map`,
:mod:`~rrp_pin.outputs.scene`, :mod:`~rrp_pin.outputs.browser` (headless Chromium),
:mod:`~rrp_pin.outputs.report` and :mod:`~rrp_pin.outputs.report_tables`,
:mod:`~rrp_pin.outputs.seed_table` (the seed's appendix), :mod:`~rrp_pin.outputs.files`
(the CSV, the staging folder), :mod:`~rrp_pin.outputs.summary` (``summary.json``) and
:mod:`~rrp_pin.outputs.artifacts` (all of them at once). Everything here reads an
:class:`rrp_pin.Analysis`; nothing here computes physics.
"""

from rrp_pin.outputs.artifacts import Written, write_artifacts
from rrp_pin.outputs.plots import make_figures
from rrp_pin.outputs.report import report_markdown
from rrp_pin.outputs.scene import Scene, make_scene, scene_html

__all__ = [
    "Scene",
    "Written",
    "make_figures",
    "make_scene",
    "report_markdown",
    "scene_html",
    "write_artifacts",
]
