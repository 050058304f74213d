"""``summary.json``: the case, the joints, the peak efforts and the files, for programs.

One JSON object (CONTRACT's schema): ``"case"`` (the inputs in SI, in the config's tables,
so that the file's case can be run again), ``"joints"`` (names in column order),
``"peaks"`` (``{part: {joint: {"value", "time_s"}}}``, the signed value at the largest
magnitude and its first time), ``"files"`` (the names written), and ``"effort_limits"``
(per joint, in use for the sizing; ``null`` for none).
"""

from __future__ import annotations

import json
import math
from collections.abc import Sequence

from rrp_pin.config import case_as_config
from rrp_pin.result import PARTS, Analysis

__all__ = ["SUMMARY_JSON", "summary_data", "summary_json"]

SUMMARY_JSON = "summary.json"
"""File name of the summary in the output folder."""


def summary_data(analysis: Analysis, files: Sequence[str]) -> dict[str, object]:
    """The summary as a JSON-ready dict.

    Parameters
    ----------
    analysis
        The analysed case.
    files
        Names of the files written into the output folder.
    """
    peaks: dict[str, dict[str, dict[str, float]]] = {part: {} for part in PARTS}
    for peak in analysis.peaks():
        peaks[peak.part][peak.joint] = {"value": peak.value, "time_s": peak.time_s}
    limits = analysis.sizing.effort_limits
    return {
        "case": case_as_config(analysis.case, analysis.path),
        "joints": list(analysis.joint_names),
        "peaks": peaks,
        "files": list(files),
        "effort_limits": {
            name: float(limit) if math.isfinite(limit) else None
            for name, limit in zip(analysis.joint_names, limits, strict=True)
        },
    }


def summary_json(analysis: Analysis, files: Sequence[str]) -> str:
    """The ``summary.json`` text: :func:`summary_data`, indented, floats in full precision."""
    return json.dumps(summary_data(analysis, files), indent=2, allow_nan=False) + "\n"
