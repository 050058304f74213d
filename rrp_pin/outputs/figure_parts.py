"""What every time-series figure shares: its axes stacked over time, and the switch marks.

Used by `rrp_pin.outputs.plots` and `rrp_pin.outputs.motion_plots`. A figure's
set-up (its axes and, at the first drawing, their ticks) costs about a quarter of its
drawing time, so `Figures` can hand out a figure already drawn and saved, emptied,
instead of a new one: the pictures are the same to the byte (the tests check it).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from rrp_pin.analysis.result import Analysis

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

__all__ = [
    "MAX_PLOTTED",
    "MAX_SEGMENT_LABELS",
    "Figures",
    "mark_switch_times",
    "new_figure",
    "plotted",
]

MAX_PLOTTED = 4000
"""A long run's figures draw at most about this many samples (the table has them all)."""


def new_figure(rows: int) -> tuple[Figure, list[Axes]]:
    """A figure of ``rows`` axes stacked over one time axis, with fixed margins."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    height = 2.3 * rows + 1.0
    figure = Figure(figsize=(8.0, height), dpi=110)
    FigureCanvasAgg(figure)
    # Fixed margins [in] instead of a layout engine: half the drawing time, same look.
    figure.subplots_adjust(
        left=0.95 / 8.0, right=1 - 0.2 / 8.0, bottom=0.55 / height, top=1 - 0.62 / height
    )
    axes = figure.subplots(rows, 1, sharex=True, squeeze=False, gridspec_kw={"hspace": 0.08})[:, 0]
    return figure, list(axes)


def _emptied(axes: list[Axes]) -> None:
    """Axes as `new_figure` makes them: no artists, autoscaled, the colours restarted.

    Every kind of artist the figures add goes (lines, texts and annotations, spans,
    collections, images, the legend), and the labels and title are blanked at their
    default sizes; the byte-for-byte tests of ``tests/outputs/test_figure_parts.py``
    hold this to what a new figure draws.
    """
    from matplotlib import rcParams

    for ax in axes:
        for artist in (*ax.lines, *ax.texts, *ax.patches, *ax.collections, *ax.images):
            artist.remove()
        if ax.legend_ is not None:
            ax.legend_.remove()
        ax.relim()
        ax.set_autoscale_on(True)
        ax.set_prop_cycle(None)
        for label in (ax.xaxis.label, ax.yaxis.label):
            label.set_text("")
            label.set_fontsize(rcParams["axes.labelsize"])
        ax.set_title("")


class Figures:
    """Where each figure's stacked axes come from (`new_figure`).

    Parameters
    ----------
    reuse
        Hand out the last figure of the same number of rows, emptied, instead of a new
        one. That figure is then no longer the one handed out before: use it only where
        each figure is saved before the next is made.
    """

    def __init__(self, *, reuse: bool = False) -> None:
        self._reuse = reuse
        self._made: dict[int, tuple[Figure, list[Axes]]] = {}

    def new(self, rows: int) -> tuple[Figure, list[Axes]]:
        """A figure of ``rows`` axes stacked over one time axis."""
        if self._reuse and rows in self._made:
            figure, axes = self._made[rows]
            _emptied(axes)
            return figure, axes
        self._made[rows] = new_figure(rows)
        return self._made[rows]


MAX_SEGMENT_LABELS = 20
"""A task of more segments than this leaves them unlabelled: the labels would overlap."""


def mark_switch_times(axes: list[Axes], analysis: Analysis) -> None:
    """Dashed lines at each segment's t1 and t2; for a task, solid lines at its boundaries.

    Each kind of mark is one collection per axes (``gid`` ``"switch"``, ``"boundary"``,
    ``"rest"``): a task of hundreds of segments draws as fast as one segment.
    """
    task = analysis.task
    single = len(task.segments) == 1
    switches, boundaries = [], []
    for segment in task.segments:
        start, t1, t2, end = segment.switch_times_s
        switches += [t1] if segment.profile.is_triangular else [t1, t2]
        boundaries += [start, end] if task.dwell_s > 0 else [start]
    rests = [(segment.end_s, task.dwell_s) for segment in task.segments[:-1]]
    for ax in axes:
        _vertical_lines(ax, switches, gid="switch", color="0.45", linestyle="--", linewidth=0.9)
        if not single:
            _vertical_lines(ax, boundaries, gid="boundary", color="0.2", linewidth=1.0)
        if not single and task.dwell_s > 0:
            ax.broken_barh(
                rests, (0.0, 1.0), transform=ax.get_xaxis_transform(), color="0.93", zorder=0
            ).set_gid("rest")
        ax.grid(True, color="0.9")
    top = axes[0]
    if single:
        profile = task.segments[0].profile
        labels = [(profile.t1_s, "t1")]
        if not profile.is_triangular:
            labels.append((profile.t2_s, "t2"))
        for t, name in labels:
            left = t > 0.75 * profile.duration_s  # keep a label near the end inside the axes
            top.annotate(
                f"{name} = {t:.3f} s",
                xy=(t, 1.0),
                xycoords=("data", "axes fraction"),
                xytext=(-3 if left else 3, -12),
                textcoords="offset points",
                horizontalalignment="right" if left else "left",
                fontsize=8,
                color="0.3",
            )
    elif len(task.segments) <= MAX_SEGMENT_LABELS:
        for segment in task.segments:
            top.annotate(
                f"segment {segment.number}",
                xy=(0.5 * (segment.start_s + segment.end_s), 1.0),
                xycoords=("data", "axes fraction"),
                xytext=(0, -12),
                textcoords="offset points",
                horizontalalignment="center",
                fontsize=8,
                color="0.2",
            )
    axes[-1].set_xlabel("time t (s)")
    axes[-1].set_xlim(task.start_s, task.start_s + task.duration_s)


def _vertical_lines(ax: Axes, times_s: list[float], *, gid: str, **style: object) -> None:
    """Lines across the whole height of ``ax`` at ``times_s``, as one collection."""
    from matplotlib.collections import LineCollection

    lines = LineCollection(
        [[(t, 0.0), (t, 1.0)] for t in times_s], transform=ax.get_xaxis_transform(), **style
    )
    lines.set_gid(gid)
    ax.add_collection(lines, autolim=False)


def plotted(analysis: Analysis, limit: int = MAX_PLOTTED) -> NDArray[np.int64]:
    """The samples a figure draws: all of them, or for a long run a few thousand.

    Over ``limit`` samples: ``limit`` evenly spread ones, plus every switch time's sample
    and every peak's, so that no peak or jump is lost.
    """
    count = len(analysis.t_s)
    if count <= limit:
        return np.arange(count)
    spread = np.round(np.linspace(0, count - 1, limit)).astype(np.int64)
    telling = analysis.telling_samples(("total", "dynamic", "gravity", "force"))
    return np.unique(np.concatenate([spread, telling]))
