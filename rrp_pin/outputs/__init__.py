"""What a run shows and writes: figures, the 3D scene and its still, the report, the files.

Modules: `plots`, `envelope_map`,
`scene`, `browser` (headless Chromium),
`report` and `report_tables`,
`seed_table` (the seed's appendix), `files`
(the CSV, the staging folder), `summary` (``summary.json``) and
`artifacts` (all of them at once). Everything here reads an
[`rrp_pin.Analysis`][]; nothing here computes physics.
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
