"""A load case: the arm, the loads, the path and the motion limits; the seed's by default."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike

from rrp_pin._validate import as_positive, as_rest_time, as_vector, check_metres
from rrp_pin.errors import InvalidValueError
from rrp_pin.model.params import ArmParams
from rrp_pin.model.robot import RobotSpec
from rrp_pin.motion.task import Task

__all__ = ["SEED_MOVE_M", "Case", "seed_case"]

SEED_MOVE_M: tuple[float, float, float] = tuple(
    float(c) for c in 0.03125 * np.array([-1.0, -1.0, -2.0]) / math.sqrt(6.0)
)
"""The seed's move [m]: 31.25 mm along (-1, -1, -2)/sqrt(6), from home."""

Vector = tuple[float, float, float]


def _vector(name: str, value: object) -> Vector:
    x, y, z = as_vector(name, value)  # type: ignore[arg-type]
    return (float(x), float(y), float(z))


@dataclass(frozen=True)
class Case:
    """Everything one analysis needs; every field defaults to the seed case.

    Attributes
    ----------
    arm
        Dimensions and masses of the RRP arm, or another robot (:class:`RobotSpec`).
    force_world
        Force [N] applied to the arm at the tip, world axes.
    gravity_world
        Gravity acceleration [m/s^2], world axes.
    moment_world
        Moment [N·m] applied to the arm's tip link, world axes (with the force, a wrench
        at the tip).
    start_m
        Path start [m]; ``None`` is the arm's home tip position.
    end_m
        Path end [m]; ``None`` is the start moved by the seed's move :data:`SEED_MOVE_M`.
    via_m
        Points [m] the tip runs through, stopping at each, between start and end; the
        path is then a task of several straight moves (:class:`~rrp_pin.motion.task.Task`).
    v_max_mps, a_max_mps2
        Speed [m/s] and acceleration [m/s^2] limits of the tip along each move.
    rate_hz
        Sampling rate [Hz].
    dwell_s
        Rest [s] at each via point.
    effort_limits
        Effort limit of each joint [N·m or N] for actuator sizing; ``None`` takes the
        URDF's.
    """

    arm: ArmParams | RobotSpec = field(default_factory=ArmParams)
    force_world: Vector = (15.0, -20.0, 15.0)
    gravity_world: Vector = (0.0, 0.0, -9.81)
    moment_world: Vector = (0.0, 0.0, 0.0)
    start_m: Vector | None = None
    end_m: Vector | None = None
    via_m: tuple[Vector, ...] = ()
    v_max_mps: float = 0.016
    a_max_mps2: float = 0.0375
    rate_hz: float = 10.0
    dwell_s: float = 0.0
    effort_limits: tuple[float, ...] | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "force_world", _vector("force", self.force_world))
        object.__setattr__(self, "gravity_world", _vector("gravity", self.gravity_world))
        object.__setattr__(self, "moment_world", _vector("moment", self.moment_world))
        for name in ("start_m", "end_m"):
            value = getattr(self, name)
            if value is not None:
                object.__setattr__(self, name, _vector(name[:-2], value))
        via = tuple(_vector(f"via[{i}]", p) for i, p in enumerate(self.via_m))
        object.__setattr__(self, "via_m", via)
        for name, unit in (("v_max_mps", "v_max"), ("a_max_mps2", "a_max"), ("rate_hz", "rate")):
            object.__setattr__(self, name, as_positive(unit, getattr(self, name)))
        object.__setattr__(self, "dwell_s", as_rest_time("dwell", self.dwell_s))
        for name in ("start_m", "end_m"):
            if getattr(self, name) is not None:
                check_metres(name[:-2], getattr(self, name))
        for i, point in enumerate(via):
            check_metres(f"via[{i}]", point)
        if self.effort_limits is not None:
            limits = tuple(as_positive("effort", v) for v in self.effort_limits)
            object.__setattr__(self, "effort_limits", limits)
        if isinstance(self.arm, ArmParams) or self.start_m is not None:
            self.task()  # refuses a segment of no length, or too many samples

    def task(self, home_tip_m: ArrayLike | None = None) -> Task:
        """The tip's task: straight moves from the start through the via points to the end.

        Parameters
        ----------
        home_tip_m
            The tip position [m] a missing start defaults to; the RRP arm's home tip when
            omitted (a robot's start configuration has to be solved for it).

        Raises
        ------
        InvalidValueError
            Named ``end`` or ``via[i]`` for a point equal to the one before it, ``rate``
            for a rate that gives too many samples, ``start`` when no start is known.
        """
        if self.start_m is not None:
            start = np.array(self.start_m)
        elif home_tip_m is not None:
            start = np.asarray(home_tip_m, dtype=float)
        elif isinstance(self.arm, ArmParams):
            start = np.array(self.arm.home_tip)
        else:
            raise InvalidValueError("start", None, "a start point, or the robot's start tip")
        end = np.array(self.end_m) if self.end_m is not None else start + SEED_MOVE_M
        points = np.vstack([start, *(np.array(p) for p in self.via_m), end])
        task = Task.through(points, self.v_max_mps, self.a_max_mps2, dwell_s=self.dwell_s)
        task.sample_count(self.rate_hz)  # refuses too many samples
        return task


def seed_case() -> Case:
    """The report's case (CONTRACT's seed case)."""
    return Case()
