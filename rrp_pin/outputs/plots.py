"""The report's figures as matplotlib figures (Agg, no screen), in the report's units.

Figures 2.2-2.4 of the seed (efforts under the tip force), 2.5 (under gravity), the totals,
3.2 (the motion profile), then the holding against the dynamic efforts and the joint speeds
against their limits. Efforts are in N·mm for the RRP arm's revolute joints (N·m
for other robots) and N for prismatic ones, lengths in mm, times in s. Every plotted
series carries a ``gid`` (e.g. ``"force/theta2"``, ``"profile/velocity"``) so that tests
can find it and compare its data with the table.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from rrp_pin.analysis.describe import ROUNDING_SI, effort_scale, effort_symbol
from rrp_pin.analysis.motion_view import view_of
from rrp_pin.analysis.result import Analysis
from rrp_pin.outputs.figure_parts import Figures, mark_switch_times, plotted
from rrp_pin.outputs.motion_plots import capacity_figure, dynamics_figure, speeds_figure
from rrp_pin.outputs.seed_table import SEED_COLUMNS, is_seed_case, load_appendix

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

__all__ = [
    "FIGURES",
    "PLOT_FILES",
    "FigureSpec",
    "make_figures",
    "save_figures",
    "write_figures",
]


@dataclass(frozen=True)
class FigureSpec:
    """One figure of an analysis: its file in the output folder, its caption in the report."""

    file: str
    caption: str


FIGURES = {
    "force": FigureSpec(
        "force_efforts.png",
        "Holding efforts under the tip force only (the report's figs. 2.2-2.4).",
    ),
    "gravity": FigureSpec("gravity_efforts.png", "Holding efforts under gravity only (fig. 2.5)."),
    "total": FigureSpec(
        "total_efforts.png", "Holding efforts under gravity and the tip force together."
    ),
    "profile": FigureSpec(
        "motion_profile.png",
        "The motion profile: acceleration, velocity and displacement (fig. 3.2).",
    ),
    "dynamics": FigureSpec(
        "dynamic_efforts.png",
        "Holding (quasi-static) against dynamic efforts, total + M qdd + C qd.",
    ),
    "speeds": FigureSpec(
        "joint_speeds.png", "Joint speeds along the motion against their URDF velocity limits."
    ),
    "capacity": FigureSpec(
        "force_capability.png",
        "Force capability: the largest tip force held, along F and in every direction.",
    ),
}
"""Every figure, in the report's order: the registry the files, the report and the
builders (`make_figures`) follow."""

PLOT_FILES = {key: spec.file for key, spec in FIGURES.items()}
"""File name of each figure in the output folder."""

_CONVENTION = "holding efforts: what each actuator applies to keep the arm at rest"
_MAX_MARKED_SAMPLES = 60  # more samples than this are drawn as a plain line


def _effort_figure(
    analysis: Analysis, part: str, joints: list[int], title: str, figures: Figures
) -> Figure:
    series = getattr(analysis, part)
    figure, axes = figures.new(len(joints))
    rows = plotted(analysis)
    marker = "o" if len(analysis.t_s) <= _MAX_MARKED_SAMPLES else None
    for ax, j in zip(axes, joints, strict=True):
        name = analysis.joint_names[j]
        scale, unit = effort_scale(analysis, j)
        line = ax.plot(
            analysis.t_s[rows],
            scale * series[rows, j],
            marker=marker,
            markersize=3,
            label="rrp-pin",
        )[0]
        line.set_gid(f"{part}/{name}")
        ax.set_ylabel(f"{effort_symbol(name)} ({unit})")
        if np.max(np.abs(series[:, j])) < ROUNDING_SI:  # zero but for rounding: show it flat
            ax.set_ylim(-1.0, 1.0)
    if part in ("gravity", "force") and is_seed_case(analysis):
        _overlay_seed(analysis, part, dict(zip(joints, axes, strict=True)))
    mark_switch_times(axes, analysis)
    figure.suptitle(title, fontsize=10)
    return figure


def _overlay_seed(analysis: Analysis, part: str, axes: dict[int, Axes]) -> None:
    """The report's printed values, in the holding sign, on the seed case's figures."""
    times, table = load_appendix()
    for column in SEED_COLUMNS:
        if column.part != part or column.joint not in axes:
            continue
        ax = axes[column.joint]
        holding = column.sign * table[column.name]  # the gravity columns carry the other sign
        label = "report, appendix A.1" + (" (sign flipped: E1)" if column.sign < 0 else "")
        marks = ax.plot(times, holding, "x", color="tab:red", markersize=5, label=label)[0]
        marks.set_gid(f"seed/{part}/{analysis.joint_names[column.joint]}")
        ax.legend(fontsize=8, loc="best")


def _vector_text(values: tuple[float, float, float], unit: str) -> str:
    return "(" + ", ".join(f"{v:g}" for v in values) + f") {unit}"


def _profile_figure(analysis: Analysis, figures: Figures) -> Figure:
    profile = view_of(analysis).profile(analysis)
    figure, axes = figures.new(3)
    rows = (
        ("acceleration", profile.acceleration, "a (mm/s²)"),
        ("velocity", profile.velocity, "v (mm/s)"),
        ("displacement", profile.distance, "s (mm)"),
    )
    size = 3 if len(analysis.t_s) <= _MAX_MARKED_SAMPLES else 1
    t = analysis.t_s[plotted(analysis)]
    for ax, (name, function, label) in zip(axes, rows, strict=True):
        curve = ax.plot(profile.times_s, 1e3 * function(profile.times_s), linewidth=1.4)[0]
        curve.set_gid(f"profile/{name}")
        dots = ax.plot(t, 1e3 * function(t), "o", markersize=size)[0]
        dots.set_gid(f"profile/{name}/samples")
        ax.set_ylabel(label)
    mark_switch_times(axes, analysis)
    figure.suptitle(f"{profile.title}\n{profile.limits}", fontsize=10)
    return figure


_Builder = Callable[[Figures], "Figure"]


def _builders(analysis: Analysis, zero_tol: float) -> dict[str, _Builder]:
    """How to draw each figure of `FIGURES`, in its order."""
    case = analysis.case
    everyone = list(range(len(analysis.joint_names)))
    loaded = [j for j in everyone if np.max(np.abs(analysis.gravity[:, j])) > zero_tol]
    idle = [effort_symbol(analysis.joint_names[j]) for j in everyone if j not in loaded]
    gravity_title = f"Under gravity g = {_vector_text(case.gravity_world, 'm/s²')} only"
    if idle:
        gravity_title += f" ({', '.join(idle)} = 0 throughout)"
    force_title = (
        f"Under the tip force F = {_vector_text(case.force_world, 'N')} only\n{_CONVENTION} (−Jᵀ F)"
    )
    total_title = f"Under gravity and the tip force together\n{_CONVENTION} (dV/dq − Jᵀ F)"
    return {
        "force": lambda f: _effort_figure(analysis, "force", everyone, force_title, f),
        "gravity": lambda f: _effort_figure(
            analysis, "gravity", loaded or everyone, f"{gravity_title}\n{_CONVENTION} (dV/dq)", f
        ),
        "total": lambda f: _effort_figure(analysis, "total", everyone, total_title, f),
        "profile": lambda f: _profile_figure(analysis, f),
        "dynamics": lambda f: dynamics_figure(analysis, f),
        "speeds": lambda f: speeds_figure(analysis, f),
        "capacity": lambda f: capacity_figure(analysis, f),
    }


def make_figures(analysis: Analysis, *, zero_tol: float = 1e-12) -> dict[str, Figure]:
    """Build the seven figures of an analysis.

    Parameters
    ----------
    analysis
        The analysed case.
    zero_tol
        A joint whose gravity effort never exceeds this [N·m or N] is left out of the
        gravity figure (the report leaves out τ1, which gravity along the θ1 axis never
        loads); the figure's title says so.

    Returns
    -------
    dict
        ``"force"``, ``"gravity"``, ``"total"``, ``"profile"``, ``"dynamics"``,
        ``"speeds"`` and ``"capacity"`` figures.
    """
    figures = Figures()
    builders = _builders(analysis, zero_tol)
    return {key: builders[key](figures) for key in FIGURES}


def _save(figure: Figure, path: Path) -> None:
    options = {"metadata": {"Software": None}, "pil_kwargs": {"compress_level": 1}}
    figure.savefig(path, format="png", **options)


def save_figures(figures: dict[str, Figure], folder: Path) -> dict[str, Path]:
    """Save each figure as PNG under its `PLOT_FILES` name; return the paths."""
    out = {}
    for key, figure in figures.items():
        out[key] = Path(folder) / PLOT_FILES[key]
        _save(figure, out[key])
    return out


def write_figures(analysis: Analysis, folder: Path, *, zero_tol: float = 1e-12) -> dict[str, Path]:
    """Draw and save the figures of ``make_figures`` one by one; return the paths.

    The same files as ``save_figures(make_figures(analysis), folder)``, in about three
    quarters of the time: each figure reuses the axes of the last one saved with as many
    rows (`Figures`).
    """
    figures = Figures(reuse=True)
    builders = _builders(analysis, zero_tol)
    out = {}
    for key, spec in FIGURES.items():
        out[key] = Path(folder) / spec.file
        _save(builders[key](figures), out[key])
    return out
