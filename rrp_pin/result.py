"""The result of an analysis: samples, holding efforts, sizing, and the table of them all.

An :class:`Analysis` is what :func:`rrp_pin.analyze` returns. It checks itself
(:meth:`Analysis.check`), gives the ``reactions.csv`` table as columns
(:meth:`Analysis.columns`) or as a pandas DataFrame (:meth:`Analysis.to_dataframe`), and
shows its case and peaks in Jupyter (Markdown and HTML).
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from rrp_pin import describe
from rrp_pin.case import Case
from rrp_pin.design.limit_warnings import effort_warnings, velocity_warnings
from rrp_pin.design.sizing import Sizing, size_actuators
from rrp_pin.errors import MissingExtraError, ResultCheckError
from rrp_pin.model.arm import Arm
from rrp_pin.model.robot import Robot
from rrp_pin.motion.joint_rates import joint_velocities
from rrp_pin.motion.task import Task

if TYPE_CHECKING:
    import pandas

__all__ = ["PARTS", "Analysis", "Column", "Peak"]

Array = NDArray[np.float64]
Column = tuple[str, np.ndarray]
"""A table column: its header and its values, one per sample."""

PARTS = ("gravity", "force", "total")
"""The parts of the holding efforts, in table order."""


@dataclass(frozen=True)
class Peak:
    """The largest magnitude of one effort series and when it occurs.

    Attributes
    ----------
    joint
        Joint name.
    part
        ``"gravity"``, ``"force"`` or ``"total"``.
    value
        The signed effort at the peak [N·m or N].
    time_s
        When it occurs [s] (the first time, if several).
    """

    joint: str
    part: str
    value: float
    time_s: float


@dataclass(frozen=True, eq=False)
class Analysis:
    """Samples of one case: times, joints, tip points and holding efforts.

    Attributes
    ----------
    case
        The analysed case.
    arm
        The arm or robot it was analysed with.
    task
        The tip's straight moves and their profiles, defaults resolved (one segment
        unless the case has via points).
    joint_names
        Names of the joints, in column order.
    prismatic
        For each joint, whether it is prismatic (efforts in N, values in m).
    t_s
        Sample times [s], shape ``(N,)``.
    q
        Joint values [rad or m], shape ``(N, n)``.
    p_m
        Tip points [m], world frame, shape ``(N, 3)``.
    gravity
        Holding efforts against gravity [N·m or N], shape ``(N, n)``.
    force
        Holding efforts against the tip force [N·m or N], shape ``(N, n)``.
    path_warnings
        One-line warnings about the path that do not stop the analysis (a segment near
        the theta1 axis); :attr:`warnings` adds those about the joints' limits.
    """

    case: Case
    arm: Arm | Robot = field(repr=False)
    task: Task
    joint_names: tuple[str, ...]
    prismatic: tuple[bool, ...]
    t_s: Array
    q: Array
    p_m: Array
    gravity: Array
    force: Array
    path_warnings: tuple[str, ...] = ()

    @property
    def total(self) -> Array:
        """Holding efforts against gravity and the tip force together [N·m or N]."""
        return self.gravity + self.force

    @property
    def path_s_m(self) -> Array:
        """Distance along the task's path at each sample [m], from its start."""
        return self.task.distance(self.t_s)

    @property
    def segment(self) -> NDArray[np.int64]:
        """The segment each sample belongs to, 1 for the first (:class:`~rrp_pin.Task`)."""
        return self.task.segment_index(self.t_s) + 1

    @property
    def is_rrp(self) -> bool:
        """Whether the analysed arm is the RRP arm (the seed's units and tables apply)."""
        return isinstance(self.arm, Arm)

    @functools.cached_property
    def joint_velocity(self) -> Array:
        """Joint velocities [rad/s or m/s] at the samples, ``J qd = v_tip``, ``(N, n)``."""
        return joint_velocities(self.arm, self.q, self.task.velocity_world(self.t_s))

    @functools.cached_property
    def warnings(self) -> tuple[str, ...]:
        """Every one-line warning: the path's, then joints over a velocity or effort limit."""
        skip = ("theta1",) if self.is_rrp else ()  # its speed: the theta1 axis warning
        limits = np.asarray(self.arm.model.velocityLimit, dtype=float)
        return (
            *self.path_warnings,
            *velocity_warnings(
                self.joint_names, self.prismatic, self.t_s, self.joint_velocity, limits, skip=skip
            ),
            *effort_warnings(self.joint_names, self.t_s, self.sizing.utilisation),
        )

    @functools.cached_property
    def sizing(self) -> Sizing:
        """Actuator sizing along the path (:func:`rrp_pin.size_actuators`)."""
        return size_actuators(self)

    def peaks(self) -> list[Peak]:
        """Peak magnitude of every joint's gravity, force and total effort."""
        out = []
        for part in PARTS:
            series = getattr(self, part)
            for j, name in enumerate(self.joint_names):
                i = int(np.argmax(np.abs(series[:, j])))
                out.append(Peak(name, part, float(series[i, j]), float(self.t_s[i])))
        return out

    def check(self, *, position_tol_m: float = 1e-9, time_tol_s: float = 1e-9) -> None:
        """Check the samples against each other; raise :class:`ResultCheckError` if not.

        Checks that the joints put the tip on the sampled points (Pinocchio's forward
        kinematics of the model), that the points lie on the task's segments at the
        profile's distance, that the times increase from 0 to T and include every
        segment's start, t1, t2 and end, and that the sizing is consistent
        (:meth:`rrp_pin.Sizing.check`).

        Parameters
        ----------
        position_tol_m
            Tolerance on tip positions [m].
        time_tol_s
            Tolerance on sample times [s].
        """
        fk_error = float(np.max(np.abs(self.arm.fk(self.q) - self.p_m)))
        if fk_error > position_tol_m:
            raise ResultCheckError("forward kinematics of q against p", fk_error, position_tol_m)
        path_error = float(np.max(np.abs(self.task.point(self.t_s) - self.p_m)))
        if path_error > position_tol_m:
            raise ResultCheckError("tip points against the path", path_error, position_tol_m)
        t = self.t_s
        gaps = [float(np.min(np.abs(t - s))) for s in self.task.switch_times_s]
        time_error = max([abs(float(t[0])), abs(float(t[-1] - self.task.duration_s)), *gaps])
        if time_error > time_tol_s or np.any(np.diff(t) <= 0):
            raise ResultCheckError(
                "sample times (0, every segment's start, t1, t2 and end, T, increasing)",
                time_error,
                time_tol_s,
            )
        self.sizing.check()

    def columns(self) -> list[Column]:
        """The columns of ``reactions.csv`` as ``(header, values)`` pairs, in order.

        ``t_s``, one ``<joint>_rad`` or ``<joint>_m`` per joint, ``x_m, y_m, z_m``, then
        ``gravity_``, ``force_`` and ``total_<joint>_Nm`` (revolute) or ``_N``
        (prismatic), then the profile: ``path_s_m`` (along the whole task),
        ``speed_mps``, ``accel_mps2`` (along the current segment), ``segment`` (1 for the
        first), then
        the sizing: ``utilisation_<joint>``, ``worst_utilisation_<joint>`` (worst
        tip-force direction), ``payload_capacity_kg``, ``margin`` and ``limiting_joint``
        (a name).
        """
        names, prismatic = self.joint_names, self.prismatic
        columns: list[Column] = [("t_s", self.t_s)]
        for j, name in enumerate(names):
            columns.append((f"{name}_{'m' if prismatic[j] else 'rad'}", self.q[:, j]))
        columns += [(f"{axis}_m", self.p_m[:, k]) for k, axis in enumerate("xyz")]
        for part in PARTS:
            values = getattr(self, part)
            for j, name in enumerate(names):
                columns.append((f"{part}_{name}_{'N' if prismatic[j] else 'Nm'}", values[:, j]))
        task, t, sizing = self.task, self.t_s, self.sizing
        columns += [
            ("path_s_m", task.distance(t)),
            ("speed_mps", task.velocity(t)),
            ("accel_mps2", task.acceleration(t)),
            ("segment", self.segment),
        ]
        for part in ("utilisation", "worst_utilisation"):
            values = getattr(sizing, part)
            columns += [(f"{part}_{name}", values[:, j]) for j, name in enumerate(names)]
        return [
            *columns,
            ("payload_capacity_kg", sizing.payload_kg),
            ("margin", sizing.margin),
            ("limiting_joint", np.array([*names, ""])[sizing.limiting_joint]),
        ]

    def to_dataframe(self) -> pandas.DataFrame:
        """The ``reactions.csv`` table as a pandas DataFrame: same columns, same values.

        Raises
        ------
        MissingExtraError
            If pandas is not installed (``pip install rrp-pin[notebook]``).
        """
        try:
            import pandas
        except ImportError:
            raise MissingExtraError("pandas", "notebook", "Analysis.to_dataframe") from None
        return pandas.DataFrame(dict(self.columns()))

    def _repr_markdown_(self) -> str:
        return describe.markdown(self)

    def _repr_html_(self) -> str:
        return describe.html(self)
