"""The 3D scene of an analysis as a meshcat static snapshot (one HTML file, no server needed).

The arm is drawn from the URDF's visual geometry through Pinocchio's meshcat support; on top
of it: a marker at each link's centre of mass (sphere volume proportional to the mass), the
path as a thin tube, the tip force as an arrow from the tip along the force, and the world
frame (x red, y green, z blue). A meshcat animation moves the arm, the markers and the arrow
along the samples, and plays when the file is opened. The camera frames the whole move.

meshcat makes the snapshot through its own server, which :func:`scene_html` starts as a
subprocess on loopback for the few tenths of a second it needs, and stops again.
"""

from __future__ import annotations

import contextlib
import html
import io
import math
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from rrp_pin.model.arm import Arm
from rrp_pin.model.robot import Robot
from rrp_pin.result import Analysis

if TYPE_CHECKING:
    import pinocchio

__all__ = [
    "ANIMATION_FPS",
    "END_HOLD_S",
    "ROOT_NODE",
    "Scene",
    "make_scene",
    "meshcat_visualizer_class",
    "scene_html",
]

ANIMATION_FPS = 30.0
"""Frame rate of the meshcat animation clip; sample times map to frames ``t * fps``."""
END_HOLD_S = 1.0
"""The animation holds the final pose this long [s] before it starts again."""
ROOT_NODE = "rrp"
"""meshcat node under which Pinocchio draws the arm (``rrp/visuals/<geometry>``)."""

_FORCE_COLOR = 0xD62728
_PATH_COLOR = 0x7F3FBF
_COM_COLOR = 0x222222
_VIEW_FROM_WORLD = np.array([1.0, -1.5, 0.8])  # the camera looks at the arm from here
_FIELD_OF_VIEW_DEG = 75.0  # meshcat's default camera

Array = NDArray[np.float64]


def _y_to(direction: Array) -> Array:
    """A rotation matrix taking meshcat's cylinder axis (+y) to ``direction``."""
    import pinocchio as pin

    unit = direction / np.linalg.norm(direction)
    return pin.Quaternion.FromTwoVectors(np.array([0.0, 1.0, 0.0]), unit).toRotationMatrix()


def _pose(rotation: Array, translation: Array) -> Array:
    pose = np.eye(4)
    pose[:3, :3] = rotation
    pose[:3, 3] = translation
    return pose


def _material(color: int, opacity: float = 1.0) -> Any:
    import meshcat.geometry as mg

    if opacity < 1.0:
        return mg.MeshPhongMaterial(color=color, transparent=True, opacity=opacity)
    return mg.MeshPhongMaterial(color=color)


def _link_masses(model: pinocchio.Model) -> list[tuple[int, str, float]]:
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


class _Scene:
    """Draws the analysis into a meshcat visualizer and keeps what the frames need."""

    def __init__(self, analysis: Analysis, arm: Arm | Robot, viewer: Any) -> None:
        MeshcatVisualizer = meshcat_visualizer_class()  # noqa: N806 (a class)

        self.analysis, self.arm, self.viewer = analysis, arm, viewer
        self.data = arm.model.createData()
        self.pinocchio_viz = MeshcatVisualizer(arm.model, None, arm.visual_model())
        self.pinocchio_viz.initViewer(viewer=viewer)
        self.pinocchio_viz.loadViewerModel(ROOT_NODE)
        self.masses = _link_masses(arm.model)
        self.points_m = self.extent_points()  # the camera frames these too
        longest = max(s.path.length_m for s in analysis.task.segments)
        self.size_m = max(longest, float(np.ptp(self.points_m, axis=0).max()))
        force = np.array(analysis.case.force_world)
        norm = float(np.linalg.norm(force))
        self.force_length_m = 0.45 * self.size_m
        self.force_rotation = _y_to(force) if norm > 0.0 else None

    def extent_points(self) -> Array:
        """Joint origins and tip points over all samples [m], world frame."""
        import pinocchio as pin

        model, data = self.arm.model, self.data
        points = [np.zeros(3)]
        for q in self.analysis.q:
            pin.forwardKinematics(model, data, q)
            points += [data.oMi[j].translation.copy() for j in range(1, model.njoints)]
        return np.vstack([points, self.analysis.p_m])

    def draw_static(self) -> None:
        import meshcat.geometry as mg

        viewer, size = self.viewer, self.size_m
        viewer["/Grid"].set_property("visible", False)
        viewer["/Axes"].set_property("visible", False)
        viewer["/Background"].set_property("top_color", [1.0, 1.0, 1.0])
        viewer["/Background"].set_property("bottom_color", [0.82, 0.84, 0.87])
        viewer["world_frame"].set_object(mg.triad(0.5 * size))
        for segment in self.analysis.task.segments:
            path = segment.path
            tube = viewer[f"path/tube_{segment.number}"]
            tube.set_object(mg.Cylinder(path.length_m, 0.006 * size), _material(_PATH_COLOR))
            middle = 0.5 * (path.start_m + path.end_m)
            tube.set_transform(_pose(_y_to(path.end_m - path.start_m), middle))
        for k, point in enumerate(self.analysis.task.points_m):
            viewer[f"path/point_{k}"].set_object(mg.Sphere(0.015 * size), _material(_PATH_COLOR))
            viewer[f"path/point_{k}"].set_transform(_pose(np.eye(3), point))
        heaviest = max((mass for *_, mass in self.masses), default=1.0)
        crowd = math.sqrt(3.0 / max(3, len(self.masses)))  # smaller markers on longer arms
        for _, link, mass in self.masses:
            radius = 0.14 * crowd * size * (mass / heaviest) ** (1.0 / 3.0)
            viewer[f"com/{link}"].set_object(mg.Sphere(radius), _material(_COM_COLOR, 0.55))
        if self.force_rotation is not None:
            length, radius = self.force_length_m, 0.012 * self.size_m
            head = 4.0 * radius
            shaft = viewer["force/shaft"]
            shaft.set_object(mg.Cylinder(length - head, radius), _material(_FORCE_COLOR))
            shaft.set_transform(_pose(np.eye(3), np.array([0.0, 0.5 * (length - head), 0.0])))
            cone = viewer["force/head"]
            cone.set_object(mg.Cylinder(head, 0.0, 0.0, 2.5 * radius), _material(_FORCE_COLOR))
            cone.set_transform(_pose(np.eye(3), np.array([0.0, length - 0.5 * head, 0.0])))

    def place(self, viewer: Any, q: Array, tip_m: Array) -> None:
        """Put the arm, the centre-of-mass markers and the force arrow at ``q``."""
        self.pinocchio_viz.viewer = viewer
        self.pinocchio_viz.display(q)
        data = self.pinocchio_viz.data
        for joint, link, _ in self.masses:
            com = data.oMi[joint].act(self.arm.model.inertias[joint].lever)
            viewer[f"com/{link}"].set_transform(_pose(np.eye(3), com))
        if self.force_rotation is not None:
            viewer["force"].set_transform(_pose(self.force_rotation, tip_m))

    def set_camera(self) -> None:
        points = self.points_m
        if self.force_rotation is not None:
            arrow = self.force_length_m * self.force_rotation[:, 1]
            points = np.vstack([points, self.analysis.p_m + arrow])
        low, high = points.min(axis=0), points.max(axis=0)
        centre = 0.5 * (low + high)
        radius = 0.5 * float(np.linalg.norm(high - low))
        distance = 1.0 * radius / math.sin(math.radians(0.5 * _FIELD_OF_VIEW_DEG))
        view = distance * _VIEW_FROM_WORLD / np.linalg.norm(_VIEW_FROM_WORLD)
        # The camera orbits the viewer's origin: shift the whole drawing so that the middle
        # of the move sits there. The camera itself is in meshcat's y-up frame, where
        # (x, y, z)_world is (x, z, -y).
        self.viewer.set_transform(_pose(np.eye(3), -centre))
        position = [float(view[0]), float(view[2]), float(-view[1])]
        self.viewer["/Cameras/default/rotated/<object>"].set_property("position", position)


@dataclass(frozen=True)
class Scene:
    """A 3D scene as one self-contained HTML page; Jupyter shows it inline.

    Attributes
    ----------
    html
        The meshcat static snapshot (opens offline in a browser with WebGL).
    height_px
        Height of the inline view in a notebook [px].
    """

    html: str
    height_px: int = 480

    def _repr_html_(self) -> str:
        page = html.escape(self.html, quote=True)
        return (
            f'<iframe srcdoc="{page}" style="width: 100%; height: {self.height_px}px; '
            'border: none"></iframe>'
        )

    def save(self, path: str | Path) -> Path:
        """Write the page to ``path`` (e.g. ``"scene.html"``) and return that path."""
        path = Path(path)
        path.write_text(self.html, encoding="utf-8")
        return path


def make_scene(analysis: Analysis, arm: Arm | Robot | None = None) -> Scene:
    """The 3D scene of ``analysis``: show it in a notebook, or ``.save(path)`` it.

    Parameters
    ----------
    analysis, arm
        As for :func:`scene_html`.
    """
    return Scene(scene_html(analysis, arm))


def scene_html(analysis: Analysis, arm: Arm | Robot | None = None) -> str:
    """The meshcat static snapshot of ``analysis`` as one self-contained HTML page.

    Parameters
    ----------
    analysis
        The analysed case: its samples drive the animation.
    arm
        The arm or robot it was analysed with (its URDF gives the visual geometry);
        ``analysis.arm`` when omitted.

    Returns
    -------
    str
        HTML that opens offline in a browser with WebGL and plays the move.
    """
    import meshcat
    from meshcat.animation import Animation

    arm = arm or analysis.arm
    with contextlib.redirect_stdout(io.StringIO()):  # meshcat prints its server's URL
        viewer = meshcat.Visualizer()
    try:
        scene = _Scene(analysis, arm, viewer)
        scene.draw_static()
        scene.place(viewer, analysis.q[0], analysis.p_m[0])
        scene.set_camera()
        animation = Animation(default_framerate=ANIMATION_FPS)
        times = [*analysis.t_s, analysis.t_s[-1] + END_HOLD_S]
        for i, t in enumerate(times):
            k = min(i, len(analysis.t_s) - 1)
            with animation.at_frame(viewer, float(t) * ANIMATION_FPS) as frame:
                scene.place(frame, analysis.q[k], analysis.p_m[k])
        scene.pinocchio_viz.viewer = viewer
        viewer.set_animation(animation, play=True, repetitions=math.inf)
        return viewer.static_html()
    finally:
        process = viewer.window.server_proc
        process.kill()
        process.wait()
