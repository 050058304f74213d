"""Any serial arm from a URDF: its Pinocchio model (locked joints removed) and its statics.

The same methods as :class:`rrp_pin.model.arm.Arm`: ``fk``, ``gravity_torques``,
``force_torques``, ``tip_jacobian``, ``visual_model``, each for one configuration or a
batch, efforts in the holding convention of :mod:`rrp_pin.model.statics`. Joints must be
revolute or prismatic (one coordinate each); locked joints are held at their ``q_start``
value through ``pinocchio.buildReducedModel``.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from rrp_pin.errors import InvalidValueError, ModelBuildError
from rrp_pin.model._efforts import Efforts
from rrp_pin.model.robot_source import resolve_example_robot

if TYPE_CHECKING:
    import pinocchio

__all__ = ["Robot", "RobotSpec", "load_robot"]

Array = NDArray[np.float64]


@dataclass(frozen=True)
class RobotSpec:
    """Which robot, which frame follows the path, where it starts, what is locked.

    Attributes
    ----------
    urdf
        Path of a URDF file; or ``None`` with ``example_robot_data`` set.
    example_robot_data
        Name of a robot shipped by example-robot-data (``"ur5"``, ``"panda"``).
    tip_frame
        The frame whose origin follows the path.
    q_start
        Start configuration of every joint of the URDF, in the model's order [rad or m];
        ``None`` is the neutral configuration (clipped to the limits).
    locked_joints
        Joints held at their ``q_start`` value.
    """

    urdf: str | None = None
    example_robot_data: str | None = None
    tip_frame: str = "tool0"
    q_start: tuple[float, ...] | None = None
    locked_joints: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        if (self.urdf is None) == (self.example_robot_data is None):
            given = [k for k in ("urdf", "example_robot_data") if getattr(self, k) is not None]
            raise InvalidValueError(
                "[robot] urdf or example_robot_data",
                f"{' and '.join(given) or 'neither'} given",
                "exactly one of the two keys",
                'e.g. example_robot_data = "ur5", or urdf = "path/to/robot.urdf"',
            )

    @property
    def name(self) -> str:
        """The robot's name for reports: the example-robot-data name or the file name."""
        return self.example_robot_data or Path(self.urdf or "").name


def _is_prismatic(joint: pinocchio.JointModel) -> bool:
    return joint.shortname().startswith(("JointModelP", "JointModelPrismatic"))


@dataclass(eq=False)
class Robot(Efforts):
    """A loaded robot: reduced model, tip frame, start configuration and limits.

    Attributes
    ----------
    spec
        What was asked for.
    urdf
        The URDF text.
    urdf_path
        Its file.
    package_dirs
        Where ``package://`` mesh paths are looked up.
    full_model
        The model of every joint of the URDF.
    model
        The model without the locked joints: the one analysed.
    q_start
        Start configuration of ``model`` [rad or m].
    """

    spec: RobotSpec
    urdf: str
    urdf_path: Path
    package_dirs: list[Path]
    full_model: pinocchio.Model = field(repr=False)
    model: pinocchio.Model = field(repr=False)
    q_start: Array
    _q_full: Array = field(repr=False)
    _data: pinocchio.Data = field(init=False, repr=False)
    _tip_id: int = field(init=False, repr=False)

    def __post_init__(self) -> None:
        self._data = self.model.createData()
        self._tip_id = self.model.getFrameId(self.spec.tip_frame)

    @property
    def joint_names(self) -> tuple[str, ...]:
        """Names of the analysed (unlocked) joints, in the order of ``q``."""
        return tuple(self.model.names[1:])

    @property
    def prismatic(self) -> tuple[bool, ...]:
        """For each analysed joint, whether it is prismatic."""
        return tuple(_is_prismatic(j) for j in self.model.joints[1:])

    @property
    def tip_frame_id(self) -> int:
        """Pinocchio frame index of the tip frame in :attr:`model`."""
        return self._tip_id

    @property
    def urdf_filename(self) -> str:
        """File name of the analysed URDF in an output folder: ``<robot name>.urdf``.

        The name is the URDF's ``<robot name="...">`` (else the spec's name), with every
        character other than letters, digits, ``.``, ``_`` and ``-`` replaced by ``_``.
        """
        name = self.full_model.name or Path(self.spec.name).stem
        return re.sub(r"[^A-Za-z0-9._-]", "_", name).lstrip(".") + ".urdf"

    def visual_model(self) -> pinocchio.GeometryModel:
        """The URDF's visual geometry (meshes loaded), reduced like :attr:`model`."""
        import coal
        import pinocchio as pin

        dirs = [str(d) for d in self.package_dirs]
        visuals = pin.buildGeomFromUrdf(
            self.full_model, str(self.urdf_path), pin.GeometryType.VISUAL, package_dirs=dirs
        )
        for visual in visuals.geometryObjects:
            if visual.meshPath and isinstance(visual.geometry, coal.BVHModelBase):
                # Draw the triangles assimp loaded (scale applied), not the file: three.js
                # misplaces the sub-meshes of some COLLADA files (UR5's, seen here).
                visual.meshPath = ""
                visual.meshScale = np.ones(3)
        locked = [self.full_model.getJointId(n) for n in self.spec.locked_joints]
        _, (reduced,) = pin.buildReducedModel(self.full_model, [visuals], locked, self._q_full)
        return reduced


def _start(model: pinocchio.Model, q_start: tuple[float, ...] | None) -> Array:
    import pinocchio as pin

    if q_start is None:
        neutral = pin.neutral(model)
        return np.clip(neutral, model.lowerPositionLimit, model.upperPositionLimit)
    q = np.asarray(q_start, dtype=float)
    if q.shape != (model.nq,):
        names = ", ".join(model.names[1:])
        raise InvalidValueError(
            "[robot] q_start", list(q_start), f"{model.nq} values, one per joint ({names})"
        )
    return q


def load_robot(spec: RobotSpec) -> Robot:
    """Load the URDF of ``spec`` into Pinocchio and lock its ``locked_joints``.

    Raises
    ------
    ModelBuildError
        If the file cannot be read or parsed, or has joints rrp-pin does not handle.
    InvalidValueError
        For an unknown robot, tip frame or locked joint, or a ``q_start`` of the wrong size.
    """
    import pinocchio as pin

    if spec.example_robot_data is not None:
        path, package_dirs = resolve_example_robot(spec.example_robot_data)
    else:
        path, package_dirs = Path(spec.urdf or ""), [Path(spec.urdf or "").resolve().parent]
    try:
        text = path.read_text(encoding="utf-8")
        full = pin.buildModelFromXML(text)
    except (OSError, UnicodeDecodeError, ValueError, RuntimeError) as error:
        raise ModelBuildError(str(path), str(error)) from None
    odd = [
        n for n, j in zip(full.names[1:], full.joints[1:], strict=True) if j.nq != 1 or j.nv != 1
    ]
    if odd:
        raise ModelBuildError(str(path), f"joint {odd[0]} is not revolute or prismatic")
    unknown = [n for n in spec.locked_joints if not full.existJointName(n)]
    if unknown:
        raise InvalidValueError(
            "[robot] locked_joints", unknown[0], "a joint of " + ", ".join(full.names[1:])
        )
    if not full.existFrame(spec.tip_frame):
        frames = sorted({f.name for f in full.frames if f.type == pin.FrameType.BODY})
        raise InvalidValueError("[robot] tip_frame", spec.tip_frame, "a link: " + ", ".join(frames))
    q_full = _start(full, spec.q_start)
    locked = [full.getJointId(n) for n in spec.locked_joints]
    model = pin.buildReducedModel(full, locked, q_full) if locked else full
    kept = [full.getJointId(n) for n in model.names[1:]]
    q_start = np.array([q_full[full.joints[j].idx_q] for j in kept])
    return Robot(spec, text, path, package_dirs, full, model, q_start, q_full)
