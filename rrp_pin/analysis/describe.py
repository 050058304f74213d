"""An analysis in words and units: the console summary and its rich display in Jupyter.

Units shown: mm and s; efforts in N·mm for the RRP arm's revolute joints (the seed's unit),
N·m for those of other robots, N for prismatic joints. Every number is in SI inside.
"""

from __future__ import annotations

import html as html_text
import math
from collections.abc import Sequence
from typing import TYPE_CHECKING

from rrp_pin.analysis._markdown import code, inert, name, table
from rrp_pin.analysis.columns import PART_TITLES, PARTS
from rrp_pin.analysis.motion_view import view_of
from rrp_pin.analysis.rounding import ROUNDING_REL, ROUNDING_SI, round_off, rounding_tolerance

if TYPE_CHECKING:
    from rrp_pin.analysis.result import Analysis

__all__ = [
    "NO_TIME",
    "ROUNDING_REL",
    "ROUNDING_SI",
    "arm_text",
    "case_line",
    "effort_decimals",
    "effort_scale",
    "effort_symbol",
    "html",
    "markdown",
    "peak_table",
    "peak_values",
    "round_off",
    "rounding_tolerance",
    "summary",
    "verdict_line",
    "when",
]

NO_TIME = "—"
"""Shown for the time of a peak of a series that is zero everywhere."""

_SYMBOLS = {"theta1": "τ1", "theta2": "τ2", "s3": "f3"}
_PART_TITLES = {part: PART_TITLES[part] for part in PARTS}


def _titles(analysis: Analysis) -> tuple[str, ...]:
    """The parts' column titles: "tip load" for the force part when a moment acts too."""
    load = "tip load" if any(analysis.case.moment_world) else "tip force"
    return tuple(load if part == "force" else title for part, title in _PART_TITLES.items())


def effort_symbol(joint: str) -> str:
    """The report's symbol for a joint's effort (``τ1, τ2, f3``); other joints keep their name."""
    return _SYMBOLS.get(joint, joint)


def effort_decimals(unit: str) -> int:
    """Decimals for tables: 1 for N·mm (the seed's precision and one more), 3 for N·m and N."""
    return 1 if unit == "N·mm" else 3


def effort_scale(analysis: Analysis, joint: int) -> tuple[float, str]:
    """Factor from SI to the unit shown for a joint's effort, and that unit.

    N for prismatic joints; N·mm for revolute joints of the RRP arm (the seed's unit),
    N·m for those of other robots.
    """
    if analysis.prismatic[joint]:
        return (1.0, "N")
    return analysis.arm.closed_form.revolute_effort_unit


def arm_text(analysis: Analysis) -> str:
    """The arm in a few words: the RRP arm's dimensions, or a robot's name and tip frame."""
    own = analysis.arm.closed_form.summary(analysis.arm)
    if own is not None:
        return own
    arm = analysis.case.arm
    locked = f", {', '.join(arm.locked_joints)} locked" if arm.locked_joints else ""
    robot = analysis.arm
    tip = robot.tip_frame
    if arm.tip_frame is None:
        tip += " (the end of the longest chain; [robot] tip_frame picks another)"
    if robot.tip_offset is not None:
        tip += f" moved by ({', '.join(f'{1e3 * v:.4g}' for v in robot.tip_offset)}) mm"
    return f"robot {arm.name}, tip frame {tip}, {len(analysis.joint_names)} joints{locked}"


def case_line(analysis: Analysis) -> str:
    """The case in one line: arm, loads, motion (path, task, joint move or trajectory)."""
    case = analysis.case
    moment = (
        f"M = ({', '.join(f'{m:g}' for m in case.moment_world)}) N·m, "
        if any(case.moment_world)
        else ""
    )
    payload = f"payload {case.payload_mass_kg:g} kg, " if case.payload is not None else ""
    loads = (
        f"F = ({', '.join(f'{f:g}' for f in case.force_world)}) N, {moment}{payload}"
        f"g = ({', '.join(f'{g:g}' for g in case.gravity_world)}) m/s^2"
    )
    view = view_of(analysis)
    return f"{arm_text(analysis)}; {loads}; {view.summary(analysis)}; {view.sampling(analysis)}"


def peak_values(analysis: Analysis) -> list[tuple[str, list[tuple[float, str, float | None]]]]:
    """Per joint: its name and, per part, ``(value, unit, time [s])`` at the peak.

    The value is signed, in the unit shown (`effort_scale`), and exactly 0 when the
    effort is zero but for rounding (`rounding_tolerance`); the time is ``None``
    when the effort is zero everywhere (no peak, no time).
    """
    peaks = {(p.joint, p.part): p for p in analysis.peaks()}
    rows = []
    for j, joint in enumerate(analysis.joint_names):
        scale, unit = effort_scale(analysis, j)
        cells: list[tuple[float, str, float | None]] = []
        for part in _PART_TITLES:
            peak = peaks[(joint, part)]
            cells.append((scale * peak.value + 0.0, unit, None if peak.zero else peak.time_s))
        rows.append((joint, cells))
    return rows


def when(time_s: float | None, unit: str = " s") -> str:
    """A peak's time as ``0.427 s``, or `NO_TIME` for a series zero everywhere."""
    return NO_TIME if time_s is None else f"{time_s:.3f}{unit}"


def _units(analysis: Analysis) -> str:
    return ", ".join(sorted({effort_scale(analysis, j)[1] for j in range(len(analysis.prismatic))}))


def peak_table(analysis: Analysis) -> list[str]:
    """Lines of a table of peak holding efforts (signed value at the largest magnitude)."""
    width = max(8, *(len(name) + 1 for name in analysis.joint_names))
    lines = [
        f"Peak holding efforts (signed, at the largest magnitude; {_units(analysis)}):",
        f"  {'joint':<{width}}" + "".join(f"{name:>24}" for name in _titles(analysis)),
    ]
    for joint, values in peak_values(analysis):
        cells = [
            f"{v:>10.4g} {unit:<4} @ {t:5.3f} s"
            if t is not None
            else f"{v:>10.4g} {unit:<4} {'@ ' + NO_TIME:<9}"
            for v, unit, t in values
        ]
        lines.append(f"  {joint:<{width}}" + "".join(f"{cell:>24}" for cell in cells))
    return lines


def verdict_line(analysis: Analysis) -> str:
    """The quasi-static verdict in one line: the largest inertial share, the 1 % speed-up.

    Joints holding under 1 % of their effort limit are left out, as in ``summary.json``
    (`rrp_pin.analysis.quasi_static.quasi_static`), and named.
    """
    verdict = analysis.quasi_static
    shares = [
        (share, name)
        for name, share in zip(analysis.joint_names, verdict.share, strict=True)
        if math.isfinite(share)
    ]
    light = verdict.lightly_loaded
    left_out = f"; left out, under 1 % of their effort limit: {', '.join(light)}" if light else ""
    if not shares:
        if light:
            return f"Dynamics: no joint holds 1 % of its effort limit or more ({', '.join(light)})"
        return "Dynamics: no joint carries a holding effort"
    share, name = max(shares)
    k = verdict.speedup_1pct
    if not math.isfinite(k):
        faster = ""
    elif k >= 1:
        faster = f"; under 1 % up to {k:.3g}x the speed"
    else:
        faster = f"; under 1 % only at {k:.3g}x the speed or slower"
    return (
        f"Dynamics: the inertial efforts reach {100 * share:.2f} % of the holding ones "
        f"({name}){faster}{left_out}"
    )


def summary(analysis: Analysis, written: Sequence[str]) -> str:
    """The whole console summary: case line, peak table, the verdict and the files."""
    return "\n".join(
        [
            case_line(analysis),
            *peak_table(analysis),
            verdict_line(analysis),
            "Wrote " + ", ".join(written),
        ]
    )


def _cells(analysis: Analysis) -> list[tuple[str, list[str]]]:
    return [
        (joint, [f"{v:.4g} {unit} at {when(t)}" for v, unit, t in values])
        for joint, values in peak_values(analysis)
    ]


def markdown(analysis: Analysis) -> str:
    """The case and the peak efforts as Markdown (what Jupyter shows for an analysis)."""
    rows = [[code(joint), *cells] for joint, cells in _cells(analysis)]
    lines = [
        f"**Holding efforts along a straight path**: {name(case_line(analysis))}",
        "",
        f"Peak holding efforts (signed, at the largest magnitude; {_units(analysis)}):",
        "",
        *table(["joint", *_titles(analysis)], rows),
    ]
    lines += [f"- warning: {name(w)}" for w in analysis.warnings]
    return inert("\n".join(lines).rstrip() + "\n")


def html(analysis: Analysis) -> str:
    """The case and the peak efforts as an HTML fragment (for Jupyter and other viewers)."""
    esc = html_text.escape
    head = "".join(f"<th>{esc(t)}</th>" for t in ("joint", *_titles(analysis)))
    body = "".join(
        "<tr>" + f"<td><code>{esc(joint)}</code></td>"
        f"{''.join(f'<td>{esc(c)}</td>' for c in cells)}</tr>"
        for joint, cells in _cells(analysis)
    )
    warnings = "".join(f"<li>warning: {esc(w)}</li>" for w in analysis.warnings)
    return (
        "<div><p><strong>Holding efforts along a straight path</strong>: "
        f"{esc(case_line(analysis))}</p>"
        f"<p>Peak holding efforts (signed, at the largest magnitude; "
        f"{esc(_units(analysis))}):</p>"
        f"<table><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"
        + (f"<ul>{warnings}</ul>" if warnings else "")
        + "</div>"
    )
