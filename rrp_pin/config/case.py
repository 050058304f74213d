"""A load case: the arm, the loads, the motion and its limits; the seed's by default.

The motion is one of three kinds (``kind``): straight tip moves through via points
(``"line"``, the default: a [`Task`][rrp_pin.Task]), straight moves in joint space from the
robot's start configuration (``"joint"``: a
[`JointMove`][rrp_pin.motion.joint_move.JointMove]) or a recorded or planned trajectory
(``"trajectory"``: a [`Trajectory`][rrp_pin.motion.trajectory.Trajectory], from a CSV file
or from arrays).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike, NDArray

from rrp_pin import _validate as v
from rrp_pin._validate import (
    as_finite,
    as_positive,
    as_rest_time,
    as_vector,
    check_metres,
    check_range,
)
from rrp_pin.errors import InvalidValueError
from rrp_pin.motion.joint_move import JointMove
from rrp_pin.motion.task import MAX_VIA_POINTS, Task
from rrp_pin.robot.payload import Payload
from rrp_pin.robot.robot import RobotDescription, RobotSpec
from rrp_pin.rrp.arm import ArmParams

__all__ = [
    "JOINT_RAMP_S",
    "JOINT_SPEED_SHARE",
    "KINDS",
    "SEED_FORCE_N",
    "SEED_MOVE_M",
    "Case",
    "seed_case",
]

KINDS = ("line", "joint", "trajectory")
"""The kinds of motion a case may have."""

JOINT_SPEED_SHARE = 0.5
"""A joint move's default ``qd_max``: this share of each joint's URDF velocity limit."""

JOINT_RAMP_S = 0.5
"""A joint move's default ``qdd_max``: the default ``qd_max`` reached in this time [s]."""

_TIP_PATH_KEYS = (("start_m", "start"), ("end_m", "end"), ("move_m", "move"), ("via_m", "via"))
_JOINT_KEYS = (("q_end", "q_end"), ("via_q", "via_q"), ("qd_max", "qd_max"), ("qdd_max", "qdd_max"))

SEED_MOVE_M: tuple[float, float, float] = tuple(
    float(c) for c in 0.03125 * np.array([-1.0, -1.0, -2.0]) / math.sqrt(6.0)
)
"""The seed's move [m]: 31.25 mm along (-1, -1, -2)/sqrt(6), from home."""

SEED_FORCE_N: tuple[float, float, float] = (15.0, -20.0, 15.0)
"""The seed's tip force [N], world axes: the RRP arm's default."""

Vector = tuple[float, float, float]
Array = NDArray[np.float64]


def _vector(name: str, value: object) -> Vector:
    x, y, z = as_vector(name, value)  # type: ignore[arg-type]
    return (float(x), float(y), float(z))


def _joint_limit(name: str, value: object) -> float | tuple[float, ...] | None:
    """A joint move's limit: ``None``, one positive number, or one per joint."""
    if value is None:
        return None
    if isinstance(value, str | bytes) or not hasattr(value, "__len__"):
        return as_positive(name, value)
    return tuple(as_positive(f"{name}[{j}]", v) for j, v in enumerate(value))  # type: ignore[arg-type]


def _joint_points(name: str, value: object) -> tuple[tuple[float, ...], ...]:
    """``via_q`` as a tuple of joint points, at most `MAX_VIA_POINTS` of them."""
    if isinstance(value, str | bytes) or not hasattr(value, "__len__"):
        raise InvalidValueError(name, value, "a sequence of joint points [rad or m]")
    if len(value) > MAX_VIA_POINTS:  # type: ignore[arg-type]
        raise InvalidValueError(
            name,
            f"{len(value)} points",
            f"at most {MAX_VIA_POINTS} via points",  # type: ignore[arg-type]
        )
    return tuple(_joint_values(f"{name}[{i}]", p) for i, p in enumerate(value))  # type: ignore[arg-type]


def _joint_values(name: str, value: object) -> tuple[float, ...]:
    """Joint values [rad or m], each finite and at most `rrp_pin._validate.MAX_JOINT_VALUE`."""
    if isinstance(value, str | bytes) or not hasattr(value, "__len__") or not len(value):  # type: ignore[arg-type]
        raise InvalidValueError(name, value, "a list of joint values [rad or m], one per joint")
    values = tuple(as_finite(f"{name}[{j}]", x) for j, x in enumerate(value))  # type: ignore[arg-type]
    check_range(name, values, most=v.MAX_JOINT_VALUE, unit="rad or m")
    return values


def _points(name: str, value: object) -> tuple[Vector, ...]:
    """``via_m`` as a tuple of points, at most `MAX_VIA_POINTS` of them."""
    if isinstance(value, str | bytes) or not hasattr(value, "__len__"):
        raise InvalidValueError(name, value, "a sequence of points (x, y, z) [m]")
    if len(value) > MAX_VIA_POINTS:  # type: ignore[arg-type]
        raise InvalidValueError(
            name,
            value,
            f"at most {MAX_VIA_POINTS} via points",
            f"it has {len(value)}: split the task into several runs",  # type: ignore[arg-type]
        )
    return tuple(_vector(f"{name}[{i}]", p) for i, p in enumerate(value))  # type: ignore[arg-type]


@dataclass(frozen=True)
class Case:
    """Everything one analysis needs; with the RRP arm, every field defaults to the seed case.

    A robot ([`RobotSpec`][rrp_pin.RobotSpec] as ``arm``) takes no value of the seed case's load and
    path: its force defaults to zero (gravity alone), and it needs ``end_m`` or
    ``move_m`` (not both). Every number is checked when the case is made, and refused
    with an [`InvalidValueError`][rrp_pin.InvalidValueError] that names it: NaN and infinity,
    and numbers beyond the bounds of `rrp_pin._validate`, none of which normal use
    comes near:

    - lengths and coordinates up to 10 m in size (larger ones read as millimetres);
    - masses up to 1e5 kg, force and moment components up to 1e6 N and N·m, gravity
      components up to 1e3 m/s^2, each 0 or at least 1e-30 in size;
    - ``v_max`` in [1e-6, 100] m/s, ``a_max`` in [1e-6, 1e4] m/s^2, ``rate`` at least
      1e-6 Hz, ``dwell`` up to 1e6 s, effort limits in [1e-6, 1e9] N·m or N, start joint
      values up to 1e3 rad or m;
    - at most `MAX_VIA_POINTS` (1000) via points and 10^6
      grid samples (``rate`` times the task's duration; the switch times come on top).

    NumPy numbers are taken wherever Python numbers are.

    Attributes
    ----------
    arm
        Dimensions and masses of the RRP arm ([`ArmParams`][rrp_pin.ArmParams]), or another robot
        ([`RobotSpec`][rrp_pin.RobotSpec]).
    force_world
        Force [N] applied to the arm at the tip, world axes; ``None`` is the seed's
        `SEED_FORCE_N` for the RRP arm and zero for a robot.
    gravity_world
        Gravity acceleration [m/s^2], world axes.
    moment_world
        Moment [N·m] applied to the arm's tip link, world axes (with the force, a wrench
        at the tip).
    start_m
        Path start [m]; ``None`` is the arm's home tip position (a robot's tip at its
        start configuration).
    end_m
        Path end [m]; ``None`` is the start moved by ``move_m``, or for the RRP arm
        without ``move_m`` by the seed's move `SEED_MOVE_M`.
    via_m
        Points [m] the tip runs through, stopping at each, between start and end; the
        path is then a task of several straight moves ([`Task`][rrp_pin.Task]).
    v_max_mps, a_max_mps2
        Speed [m/s] and acceleration [m/s^2] limits of the tip along each move.
    rate_hz
        Sampling rate [Hz].
    dwell_s
        Rest [s] at each via point.
    effort_limits
        Effort limit of each joint [N·m or N] for actuator sizing; ``None`` takes the
        URDF's.
    move_m
        The path's end relative to its start [m], world axes, instead of ``end_m``.
    orientation
        ``"hold"``: the tip frame keeps its orientation at the start configuration along
        the path (a robot of 6 or more driven joints; the default for one); ``"free"``: it
        turns as the joints solved for the point alone turn it (the RRP arm and robots of
        fewer joints always); ``None``: the default.
    payload_mass_kg
        Mass [kg] of a payload rigidly held at the tip (0: none); part of the arm: its
        weight is in the gravity efforts, its inertia in the inertial ones
        ([`Robot.with_payload`][rrp_pin.robot.robot.Robot.with_payload]).
    payload_com_m
        The payload's centre of mass [m] in the tip frame's axes, from the tip point.
    payload_inertia_kgm2
        Its inertia ``(Ixx, Iyy, Izz, Ixy, Ixz, Iyz)`` [kg·m²] about its centre, tip frame's
        axes (a rigid body's: `rrp_pin.robot.payload.Payload`).
    kind
        The kind of motion (`KINDS`): ``"line"``, straight tip moves from ``start_m``
        through ``via_m`` to the end; ``"joint"``, straight moves in joint space from the
        robot's start configuration through ``via_q`` to ``q_end``; ``"trajectory"``, the
        rows of ``trajectory_file`` (or of arrays given to
        [`rrp_pin.analyze_trajectory`][]). The tip's keys (``start_m``, ``end_m``,
        ``move_m``, ``via_m``) are for a line only, the joints' (``q_end``, ``via_q``,
        ``qd_max``, ``qdd_max``) for a joint move only.
    q_end, via_q
        A joint move's end and via points [rad or m], one value per driven joint.
    qd_max, qdd_max
        A joint move's velocity [rad/s or m/s] and acceleration [rad/s^2 or m/s^2]
        limits: one for every joint or one per joint; ``None``: `JOINT_SPEED_SHARE` of
        the URDF's velocity limits, reached in `JOINT_RAMP_S`.
    trajectory_file
        The CSV file of a trajectory (`rrp_pin.config.trajectory_file`).

    Raises
    ------
    InvalidValueError
        For a value of the wrong type, or out of its bounds, named as in a config
        (``force``, ``v_max``, ``via[2]``, ...; [`rrp_pin.load_config`][] adds the table).
    """

    arm: ArmParams | RobotSpec = field(default_factory=ArmParams)
    force_world: Vector | None = None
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
    move_m: Vector | None = None
    orientation: str | None = None
    payload_mass_kg: float = 0.0
    payload_com_m: Vector = (0.0, 0.0, 0.0)
    payload_inertia_kgm2: tuple[float, ...] = (0.0,) * 6
    kind: str = "line"
    q_end: tuple[float, ...] | None = None
    via_q: tuple[tuple[float, ...], ...] = ()
    qd_max: float | tuple[float, ...] | None = None
    qdd_max: float | tuple[float, ...] | None = None
    trajectory_file: str | None = None

    def __post_init__(self) -> None:
        if not isinstance(self.arm, RobotDescription):
            raise InvalidValueError(
                "arm",
                self.arm,
                "an ArmParams (the RRP arm) or a RobotSpec (another robot)",
                "e.g. Case(arm=rrp_pin.ArmParams(d1=0.2))",
            )
        robot = not self.arm.takes_seed_case
        if self.force_world is None:
            object.__setattr__(self, "force_world", (0.0, 0.0, 0.0) if robot else SEED_FORCE_N)
        for name, key in (("force_world", "force"), ("gravity_world", "gravity")):
            object.__setattr__(self, name, _vector(key, getattr(self, name)))
        object.__setattr__(self, "moment_world", _vector("moment", self.moment_world))
        for name in ("start_m", "end_m", "move_m"):
            value = getattr(self, name)
            if value is not None:
                object.__setattr__(self, name, _vector(name[:-2], value))
        via = _points("via", self.via_m)
        object.__setattr__(self, "via_m", via)
        for name, unit in (("v_max_mps", "v_max"), ("a_max_mps2", "a_max"), ("rate_hz", "rate")):
            object.__setattr__(self, name, as_positive(unit, getattr(self, name)))
        object.__setattr__(self, "dwell_s", as_rest_time("dwell", self.dwell_s))
        for name in ("start_m", "end_m", "move_m"):
            if getattr(self, name) is not None:
                check_metres(name[:-2], getattr(self, name))
        for i, point in enumerate(via):
            check_metres(f"via[{i}]", point)
        if self.effort_limits is not None:
            if isinstance(self.effort_limits, str | bytes) or not hasattr(
                self.effort_limits, "__iter__"
            ):
                raise InvalidValueError("effort", self.effort_limits, "a list of numbers")
            limits = tuple(as_positive("effort", v) for v in self.effort_limits)
            object.__setattr__(self, "effort_limits", limits)
        self._check_bounds()
        self._check_payload()
        if self.orientation not in (None, "hold", "free"):
            raise InvalidValueError(
                "orientation", self.orientation, '"hold" or "free" (or leave it out)'
            )
        if self.kind != "line":
            self._check_joint_motion()
            return
        for name, key in _JOINT_KEYS:
            if getattr(self, name) not in (None, ()):
                raise InvalidValueError(
                    key,
                    getattr(self, name),
                    'none for a line ([path] kind = "line")',
                    f'{key} is for a joint move: set [path] kind = "joint"',
                )
        if robot and self.end_m is None and self.move_m is None:
            raise InvalidValueError(
                "end",
                None,
                "an end point (x, y, z) [m] for a robot's path",
                "a robot takes no seed move: give end_m, or move_m = (dx, dy, dz) from the "
                "start ([path] end or move in a config)",
            )
        if self.end_m is not None and self.move_m is not None:
            raise InvalidValueError(
                "move",
                self.move_m,
                "no move when the end is given",
                "give the end point, or the move from the start, not both",
            )
        if self.arm.home_tip is not None or self.start_m is not None:
            self.task()  # refuses a segment of no length, or too many samples

    def _check_joint_motion(self) -> None:
        """Check a joint move's or a trajectory's keys; the tip's path keys are not theirs."""
        if self.kind not in KINDS:
            raise InvalidValueError("kind", self.kind, '"line", "joint" or "trajectory"')
        for name, key in _TIP_PATH_KEYS:
            if getattr(self, name) not in (None, ()):
                raise InvalidValueError(
                    key,
                    getattr(self, name),
                    f"none for a {self._kind_words}",
                    f"{key} is a tip point of a line; give the joints' values instead",
                )
        if self.orientation == "hold":
            raise InvalidValueError(
                "orientation",
                "hold",
                f'"free" (or none) for a {self._kind_words}',
                "the joints' own motion sets the tool's orientation",
            )
        if self.kind == "trajectory":
            for name, key in _JOINT_KEYS:
                if getattr(self, name) not in (None, ()):
                    raise InvalidValueError(
                        key,
                        getattr(self, name),
                        "none for a trajectory",
                        "a trajectory's rows give the joints",
                    )
            if self.trajectory_file is not None and not isinstance(self.trajectory_file, str):
                raise InvalidValueError("file", self.trajectory_file, "the path of a CSV file")
            return
        if self.trajectory_file is not None:
            raise InvalidValueError("file", self.trajectory_file, "none for a joint move")
        if self.q_end is None:
            raise InvalidValueError(
                "q_end", None, "the joint values [rad or m] the move ends at, one per joint"
            )
        object.__setattr__(self, "q_end", _joint_values("q_end", self.q_end))
        object.__setattr__(self, "via_q", _joint_points("via_q", self.via_q))
        for name in ("qd_max", "qdd_max"):
            object.__setattr__(self, name, _joint_limit(name, getattr(self, name)))

    @property
    def _kind_words(self) -> str:
        return {"joint": "joint move", "trajectory": "trajectory"}.get(self.kind, "line")

    def _check_bounds(self) -> None:
        """Refuse numbers so large (or small) that the analysis would overflow."""
        tiny = {"least": v.MIN_NONZERO, "zero_ok": True, "why": v.OVERFLOW}
        check_range("force", self.force_world, most=v.MAX_FORCE_N, unit="N", **tiny)
        check_range("moment", self.moment_world, most=v.MAX_MOMENT_NM, unit="N·m", **tiny)
        check_range("gravity", self.gravity_world, most=v.MAX_GRAVITY_MPS2, unit="m/s^2", **tiny)
        for name, value, (least, most), unit in (
            ("v_max", self.v_max_mps, v.SPEED_RANGE_MPS, "m/s"),
            ("a_max", self.a_max_mps2, v.ACCEL_RANGE_MPS2, "m/s^2"),
            ("rate", self.rate_hz, (v.MIN_RATE_HZ, math.inf), "Hz"),  # most: the sample cap
        ):
            check_range(name, value, most=most, least=least, unit=unit)
        check_range("dwell", self.dwell_s, most=v.MAX_DWELL_S, unit="s")
        if self.effort_limits is not None:
            least, most = v.EFFORT_LIMIT_RANGE
            check_range("effort", self.effort_limits, most=most, least=least, unit="N·m or N")
        self.arm.check_bounds()

    def _check_payload(self) -> None:
        """Check the payload's numbers as `Payload` does; a centre or inertia needs a mass."""
        mass = as_finite("payload_mass", self.payload_mass_kg)
        if mass < 0:
            raise InvalidValueError("payload_mass", mass, "a mass >= 0 [kg] (0: no payload)")
        # Payload checks every number: without a mass, with a unit one; a centre or an
        # inertia without a mass is then refused rather than lost.
        checked = Payload(mass or 1.0, self.payload_com_m, self.payload_inertia_kgm2)
        for key, given in (("com", checked.com_m), ("inertia", checked.inertia_kgm2)):
            if mass == 0 and any(given):
                raise InvalidValueError(
                    f"payload_{key}",
                    given,
                    "none without a payload_mass",
                    f"give the payload's mass [kg], or leave payload_{key} out",
                )
        object.__setattr__(self, "payload_mass_kg", mass)
        object.__setattr__(self, "payload_com_m", checked.com_m)
        object.__setattr__(self, "payload_inertia_kgm2", checked.inertia_kgm2)

    def holds_orientation(self, joint_count: int) -> bool:
        """Whether the tool's orientation is held on an arm of ``joint_count`` driven joints.

        Raises
        ------
        InvalidValueError
            Named ``[path] orientation`` (the robot is known only once the case is read),
            for ``"hold"`` on an arm of fewer than 6 joints.
        """
        if self.orientation is None:
            return joint_count >= 6
        if self.orientation == "hold" and joint_count < 6:
            raise InvalidValueError(
                "[path] orientation",
                "hold",
                f'"free" for an arm of {joint_count} driven joints',
                "holding the tool's orientation along a line takes 6 or more",
            )
        return self.orientation == "hold"

    @property
    def payload(self) -> Payload | None:
        """The payload held at the tip, or ``None`` (``payload_mass_kg`` 0)."""
        if self.payload_mass_kg == 0:
            return None
        return Payload(self.payload_mass_kg, self.payload_com_m, self.payload_inertia_kgm2)

    def joint_move(
        self,
        q_start: ArrayLike,
        velocity_limits: ArrayLike,
        joint_names: tuple[str, ...],
    ) -> JointMove:
        """A joint move's segments from ``q_start`` through ``via_q`` to ``q_end``.

        Parameters
        ----------
        q_start
            The robot's start configuration [rad or m], shape ``(n,)``.
        velocity_limits
            The URDF's velocity limit of each joint [rad/s or m/s], for the default
            ``qd_max`` and ``qdd_max`` (`JOINT_SPEED_SHARE`, `JOINT_RAMP_S`).
        joint_names
            The driven joints, in order, for messages.

        Raises
        ------
        InvalidValueError
            Named as in a config (``[path] q_end``, ``[profile] qd_max``), for a point or
            a limit with the wrong number of joints, a default limit where the URDF gives
            none, or a point the move cannot reach (see
            [`JointMove.through`][rrp_pin.motion.joint_move.JointMove.through]).
        """
        if self.kind != "joint" or self.q_end is None:
            raise InvalidValueError("[path] kind", self.kind, '"joint" with a q_end')
        n = len(joint_names)
        joints = ", ".join(joint_names)
        for key, point in (
            ("q_end", self.q_end),
            *((f"via_q[{i}]", p) for i, p in enumerate(self.via_q)),
        ):
            if len(point) != n:
                raise InvalidValueError(
                    f"[path] {key}",
                    list(point),
                    f"{n} joint values [rad or m], one per joint: {joints}",
                )
        limits = np.asarray(velocity_limits, dtype=float)
        speeds = self._limit(
            "qd_max", self.qd_max, n, joints, joint_names, JOINT_SPEED_SHARE * limits
        )
        default_accel = JOINT_SPEED_SHARE * limits / JOINT_RAMP_S
        accels = self._limit("qdd_max", self.qdd_max, n, joints, joint_names, default_accel)
        names = [
            "start configuration",
            *(f"[path] via_q[{i}]" for i in range(len(self.via_q))),
            "[path] q_end",
        ]
        points = np.vstack(
            [np.asarray(q_start, dtype=float), *map(np.array, self.via_q), np.array(self.q_end)]
        )
        move = JointMove.through(points, speeds, accels, dwell_s=self.dwell_s, names=names)
        move.sample_count(self.rate_hz)  # refuses too many samples
        return move

    @staticmethod
    def _limit(
        key: str,
        value: float | tuple[float, ...] | None,
        n: int,
        joints: str,
        joint_names: tuple[str, ...],
        default: Array,
    ) -> Array:
        """A joint move's limit per joint: given (one or ``n``), or the URDF's default."""
        if isinstance(value, tuple):
            if len(value) != n:
                raise InvalidValueError(
                    f"[profile] {key}", list(value), f"one number, or {n}: one per joint ({joints})"
                )
            return np.array(value)
        if value is not None:
            return np.full(n, value)
        bad = np.flatnonzero(~(np.isfinite(default) & (default > 0)))
        if bad.size:
            raise InvalidValueError(
                f"[profile] {key}",
                None,
                f"a limit for joint {joint_names[int(bad[0])]}: its URDF gives no velocity limit",
                f"give [profile] {key} (one number, or one per joint)",
            )
        return default

    def task(self, home_tip_m: ArrayLike | None = None) -> Task:
        """The tip's task: straight moves from the start through the via points to the end.

        Parameters
        ----------
        home_tip_m
            The tip position [m] a missing start defaults to; the arm's own home tip when
            omitted (the RRP arm's; a robot's comes from its start configuration).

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
        elif self.arm.home_tip is not None:
            start = np.array(self.arm.home_tip)
        else:
            raise InvalidValueError("start", None, "a start point, or the robot's start tip")
        if self.end_m is not None:
            end = np.array(self.end_m)
        else:
            end = start + (SEED_MOVE_M if self.move_m is None else np.array(self.move_m))
        points = np.vstack([start, *(np.array(p) for p in self.via_m), end])
        task = Task.through(points, self.v_max_mps, self.a_max_mps2, dwell_s=self.dwell_s)
        task.sample_count(self.rate_hz)  # refuses too many samples
        return task


def seed_case() -> Case:
    """The report's case (CONTRACT's seed case)."""
    return Case()
