"""Drawing parts of the meshcat scene: poses, materials, the masses to mark, the visualizer.

Small helpers of `rrp_pin.outputs.scene`, kept apart so that the scene module holds
only what the scene draws and how it moves.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

if TYPE_CHECKING:
    import pinocchio

__all__ = [
    "link_masses",
    "material",
    "meshcat_visualizer_class",
    "node_names",
    "pose",
    "y_to",
]

Array = NDArray[np.float64]

_NOT_IN_A_NODE = re.compile(r"[^A-Za-z0-9_.-]")


def node_names(names: Sequence[str]) -> list[str]:
    """Meshcat node names for URDF names: letters, digits, ``_ . -`` only, each unique.

    meshcat's controls show a node's name as HTML, and ``/`` would nest it: every other
    character becomes ``_``. Names made only of those characters stay as they are; a
    changed name that another one has already gets ``_<k>`` after it.
    """
    taken = {name for name in names if _NOT_IN_A_NODE.search(name) is None and name}
    out = []
    for name in names:
        if name in taken and _NOT_IN_A_NODE.search(name) is None:
            out.append(name)
            continue
        node = _NOT_IN_A_NODE.sub("_", name) or "_"
        unique, k = node, 1
        while unique in taken:
            unique, k = f"{node}_{k}", k + 1
        taken.add(unique)
        out.append(unique)
    return out


def y_to(direction: Array) -> Array:
    """A rotation matrix taking meshcat's cylinder axis (+y) to ``direction``."""
    import pinocchio as pin

    unit = direction / np.linalg.norm(direction)
    return pin.Quaternion.FromTwoVectors(np.array([0.0, 1.0, 0.0]), unit).toRotationMatrix()


def pose(rotation: Array, translation: Array) -> Array:
    """The 4x4 homogeneous transform of a rotation and a translation [m]."""
    pose = np.eye(4)
    pose[:3, :3] = rotation
    pose[:3, 3] = translation
    return pose


def material(color: int, opacity: float = 1.0) -> Any:
    """A meshcat Phong material of a 0xRRGGBB colour, translucent below opacity 1."""
    import meshcat.geometry as mg

    if opacity < 1.0:
        return mg.MeshPhongMaterial(color=color, transparent=True, opacity=opacity)
    return mg.MeshPhongMaterial(color=color)


def link_masses(model: pinocchio.Model) -> list[tuple[int, str, float]]:
    """``(joint index, link name, mass [kg])`` of every body with a mass."""
    import pinocchio as pin

    names: dict[int, str] = {}
    for frame in model.frames:  # the first body on a joint is the link the joint moves
        if frame.type == pin.FrameType.BODY and frame.parentJoint > 0:
            names.setdefault(frame.parentJoint, frame.name)
    return [
        (j, names.get(j, model.names[j]), float(model.inertias[j].mass))
        for j in range(1, model.njoints)
        if model.inertias[j].mass > 0.0
    ]


def meshcat_visualizer_class() -> type:
    """Pinocchio's ``MeshcatVisualizer``, imported without a wasted half second.

    ``pinocchio.visualize`` also sets up its viser viewer, which imports trimesh (0.5 s
    here) and then gives up when viser itself is missing. When viser is not installed,
    trimesh is hidden for that one import (the viser viewer could not work either way)
    and is importable again right after.
    """
    import importlib.util
    import sys

    if "pinocchio.visualize" in sys.modules or "trimesh" in sys.modules:
        from pinocchio.visualize import MeshcatVisualizer

        return MeshcatVisualizer
    hide = importlib.util.find_spec("viser") is None
    if hide:
        sys.modules["trimesh"] = None  # type: ignore[assignment]  # import fails fast
    try:
        from pinocchio.visualize import MeshcatVisualizer
    finally:
        if hide:
            del sys.modules["trimesh"]
    return MeshcatVisualizer
