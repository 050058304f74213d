"""``summary.json``: the case, the joints, the peak efforts and the files, for programs.

One JSON object (CONTRACT's schema): ``"case"`` (the inputs in SI, in the config's tables,
so that the file's case can be run again), ``"joints"`` (names in column order),
``"peaks"`` (``{part: {joint: {"value", "time_s"}}}``, the signed value at the largest
magnitude and its first time), ``"files"`` (the names written), ``"effort_limits"``
(per joint, in use for the sizing; ``null`` for none) and ``"task"`` (its duration, the
rest at each via point and its segments: end points, length and times).
"""

from __future__ import annotations

import json
import math
from collections.abc import Sequence

from rrp_pin.config import case_as_config
from rrp_pin.motion.task import Task
from rrp_pin.result import PARTS, Analysis

__all__ = ["SUMMARY_JSON", "summary_data", "summary_json", "task_data"]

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
        "case": case_as_config(analysis.case, analysis.task),
        "joints": list(analysis.joint_names),
        "peaks": peaks,
        "files": list(files),
        "effort_limits": {
            name: float(limit) if math.isfinite(limit) else None
            for name, limit in zip(analysis.joint_names, limits, strict=True)
        },
        "task": task_data(analysis.task),
    }


def task_data(task: Task) -> dict[str, object]:
    """The task as JSON-ready data: duration [s], rest [s], length [m] and its segments.

    Each segment has its ``number`` (1 for the first), ``from_m`` and ``to_m`` [m],
    ``length_m``, the task times [s] ``start_s``, ``t1_s``, ``t2_s`` and ``end_s``,
    ``duration_s`` and ``peak_speed_mps``.
    """
    segments = []
    for segment in task.segments:
        start, t1, t2, end = segment.switch_times_s
        segments.append(
            {
                "number": segment.number,
                "from_m": segment.path.start_m.tolist(),
                "to_m": segment.path.end_m.tolist(),
                "length_m": segment.path.length_m,
                "start_s": start,
                "t1_s": t1,
                "t2_s": t2,
                "end_s": end,
                "duration_s": segment.profile.duration_s,
                "peak_speed_mps": segment.profile.v_peak_mps,
            }
        )
    return {
        "duration_s": task.duration_s,
        "dwell_s": task.dwell_s,
        "length_m": task.length_m,
        "segments": segments,
    }


def summary_json(analysis: Analysis, files: Sequence[str]) -> str:
    """The ``summary.json`` text: :func:`summary_data`, indented, floats in full precision."""
    return json.dumps(summary_data(analysis, files), indent=2, allow_nan=False) + "\n"
