"""The 3D scene of an analysis as a meshcat static snapshot (one HTML file, no server needed).

The arm is drawn from the URDF's visual geometry through Pinocchio's meshcat support; on top
of it: a marker at each link's centre of mass (sphere volume proportional to the mass), the
path as a thin tube, the tip force as an arrow from the tip along the force, and the world
frame (x red, y green, z blue). A meshcat animation moves the arm, the markers and the arrow
along the samples, and plays when the file is opened. The camera frames the whole move.

meshcat makes the snapshot with its own server's code, run in this process without a
server (`rrp_pin.outputs.meshcat_window`).
"""

from __future__ import annotations

import html
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from rrp_pin.errors import RenderError
from rrp_pin.model.arm import Arm
from rrp_pin.model.robot import Robot
from rrp_pin.outputs.meshcat_parts import (
    link_masses,
    material,
    meshcat_visualizer_class,
    node_names,
    pose,
    y_to,
)
from rrp_pin.outputs.meshcat_window import RecordingWindow
from rrp_pin.outputs.scene_capability import CapabilityDrawing
from rrp_pin.result import Analysis

__all__ = [
    "ANIMATION_FPS",
    "END_HOLD_S",
    "MAX_KEY_FRAMES",
    "ROOT_NODE",
    "RenderedScene",
    "Scene",
    "make_scene",
    "render_scene",
    "scene_html",
]

ANIMATION_FPS = 30.0
"""Frame rate of the meshcat animation clip; sample times map to frames ``t * fps``."""
END_HOLD_S = 1.0
"""The animation holds the final pose this long [s] before it starts again."""
MAX_KEY_FRAMES = 300
"""At most this many samples become animation key frames (more are thinned evenly)."""
ROOT_NODE = "rrp"
"""meshcat node under which Pinocchio draws the arm (``rrp/visuals/<geometry>``)."""

_FORCE_COLOR = 0xD62728
_PATH_COLOR = 0x7F3FBF
_COM_COLOR = 0x222222
_VIEW_FROM_WORLD = np.array([1.0, -1.5, 0.8])  # the camera looks at the arm from here
_FIELD_OF_VIEW_DEG = 75.0  # meshcat's default camera

Array = NDArray[np.float64]


class _Scene:
    """Draws the analysis into a meshcat visualizer and keeps what the frames need."""

    def __init__(self, analysis: Analysis, arm: Arm | Robot, viewer: Any) -> None:
        MeshcatVisualizer = meshcat_visualizer_class()  # noqa: N806 (a class)

        self.analysis, self.arm, self.viewer = analysis, arm, viewer
        self.data = arm.model.createData()
        visuals, self.notes = arm.visuals()
        objects = visuals.geometryObjects
        for item, node in zip(objects, node_names([o.name for o in objects]), strict=True):
            item.name = node
        self.q = arm.coordinates.to_q(analysis.q)  # Pinocchio's configurations
        self.frames = key_frames(len(analysis.t_s))  # the samples the animation keys
        self.pinocchio_viz = MeshcatVisualizer(arm.model, None, visuals)
        self.pinocchio_viz.initViewer(viewer=viewer)
        self.pinocchio_viz.loadViewerModel(ROOT_NODE)
        masses = link_masses(arm.model)
        nodes = node_names([link for _, link, _ in masses])
        self.masses = [
            (joint, node, mass) for (joint, _, mass), node in zip(masses, nodes, strict=True)
        ]
        self.points_m = self.extent_points()  # the camera frames these too
        longest = max(s.path.length_m for s in analysis.task.segments)
        self.size_m = max(longest, float(np.ptp(self.points_m, axis=0).max()))
        force = np.array(analysis.case.force_world)
        norm = float(np.linalg.norm(force))
        self.force_length_m = 0.45 * self.size_m
        self.force_rotation = y_to(force) if norm > 0.0 else None
        self.capability = CapabilityDrawing.plan(analysis, self.frames.tolist(), self.size_m)

    def extent_points(self) -> Array:
        """Joint origins and tip points over all samples [m], world frame."""
        import pinocchio as pin

        model, data = self.arm.model, self.data
        points = [np.zeros(3)]
        for q in self.q[self.frames]:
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
            tube.set_object(mg.Cylinder(path.length_m, 0.006 * size), material(_PATH_COLOR))
            middle = 0.5 * (path.start_m + path.end_m)
            tube.set_transform(pose(y_to(path.end_m - path.start_m), middle))
        for k, point in enumerate(self.analysis.task.points_m):
            viewer[f"path/point_{k}"].set_object(mg.Sphere(0.015 * size), material(_PATH_COLOR))
            viewer[f"path/point_{k}"].set_transform(pose(np.eye(3), point))
        self.capability.draw(viewer)
        heaviest = max((mass for *_, mass in self.masses), default=1.0)
        crowd = math.sqrt(3.0 / max(3, len(self.masses)))  # smaller markers on longer arms
        for _, link, mass in self.masses:
            radius = 0.14 * crowd * size * (mass / heaviest) ** (1.0 / 3.0)
            viewer[f"com/{link}"].set_object(mg.Sphere(radius), material(_COM_COLOR, 0.55))
        if self.force_rotation is not None:
            length, radius = self.force_length_m, 0.012 * self.size_m
            head = 4.0 * radius
            shaft = viewer["force/shaft"]
            shaft.set_object(mg.Cylinder(length - head, radius), material(_FORCE_COLOR))
            shaft.set_transform(pose(np.eye(3), np.array([0.0, 0.5 * (length - head), 0.0])))
            cone = viewer["force/head"]
            cone.set_object(mg.Cylinder(head, 0.0, 0.0, 2.5 * radius), material(_FORCE_COLOR))
            cone.set_transform(pose(np.eye(3), np.array([0.0, length - 0.5 * head, 0.0])))

    def place(self, viewer: Any, q: Array, tip_m: Array) -> None:
        """Put the arm, the centre-of-mass markers and the force arrow at ``q``."""
        self.pinocchio_viz.viewer = viewer
        self.pinocchio_viz.display(q)
        data = self.pinocchio_viz.data
        for joint, link, _ in self.masses:
            com = data.oMi[joint].act(self.arm.model.inertias[joint].lever)
            viewer[f"com/{link}"].set_transform(pose(np.eye(3), com))
        if self.force_rotation is not None:
            viewer["force"].set_transform(pose(self.force_rotation, tip_m))
        self.capability.place(viewer, tip_m)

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
        self.viewer.set_transform(pose(np.eye(3), -centre))
        position = [float(view[0]), float(view[2]), float(-view[1])]
        self.viewer["/Cameras/default/rotated/<object>"].set_property("position", position)


@dataclass(frozen=True)
class RenderedScene:
    """A drawn scene and what the report says of it.

    Attributes
    ----------
    html
        The page ([`scene_html`][rrp_pin.scene_html]).
    notes
        One-line notes on what could not be drawn (missing meshes).
    polytope_newtons_per_metre
        The scale of the force polytope drawn at the tip [N per m] (``inf``: none drawn).
    """

    html: str
    notes: tuple[str, ...]
    polytope_newtons_per_metre: float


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
        As for [`scene_html`][rrp_pin.scene_html].
    """
    return Scene(scene_html(analysis, arm))


def key_frames(count: int, limit: int = MAX_KEY_FRAMES) -> NDArray[np.int64]:
    """Indices of the samples that become key frames: all, or ``limit`` evenly spread.

    The first and the last sample are always among them.
    """
    if count <= limit:
        return np.arange(count)
    return np.unique(np.round(np.linspace(0, count - 1, limit)).astype(np.int64))


def scene_html(analysis: Analysis, arm: Arm | Robot | None = None) -> str:
    """The meshcat static snapshot of ``analysis`` as one self-contained HTML page.

    Parameters
    ----------
    analysis
        The analysed case: its samples drive the animation (at most
        `MAX_KEY_FRAMES` of them, evenly spread, for a long run).
    arm
        The arm or robot it was analysed with (its URDF gives the visual geometry);
        ``analysis.arm`` when omitted.

    Returns
    -------
    str
        HTML that opens offline in a browser with WebGL and plays the move.
    """
    return render_scene(analysis, arm).html


def render_scene(analysis: Analysis, arm: Arm | Robot | None = None) -> RenderedScene:
    """``scene_html``, and one-line notes on what could not be drawn (missing meshes).

    Raises
    ------
    RenderError
        If meshcat cannot make the snapshot.
    """
    import meshcat
    from meshcat.animation import Animation

    arm = arm or analysis.arm
    viewer = meshcat.Visualizer(window=RecordingWindow())
    try:
        scene = _Scene(analysis, arm, viewer)
        scene.draw_static()
        scene.place(viewer, scene.q[0], analysis.p_m[0])
        scene.set_camera()
        animation = Animation(default_framerate=ANIMATION_FPS)
        frames = scene.frames
        times = [*analysis.t_s[frames], analysis.t_s[-1] + END_HOLD_S]
        for i, t in enumerate(times):
            k = frames[min(i, len(frames) - 1)]
            with animation.at_frame(viewer, float(t) * ANIMATION_FPS) as frame:
                scene.place(frame, scene.q[k], analysis.p_m[k])
                if i < len(frames):  # the end hold changes nothing
                    scene.capability.animate(frame, int(k), first=i == 0)
        scene.pinocchio_viz.viewer = viewer
        viewer.set_animation(animation, play=True, repetitions=math.inf)
        return RenderedScene(viewer.static_html(), scene.notes, scene.capability.newtons_per_metre)
    except (ValueError, RuntimeError, KeyError) as error:
        raise RenderError(
            f"the 3D scene could not be drawn ({' '.join(str(error).split())})"
        ) from None
