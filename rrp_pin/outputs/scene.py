"""The 3D scene of an analysis as a meshcat static snapshot (one HTML file, no server needed).

The arm is drawn from the URDF's visual geometry through Pinocchio's meshcat support; on top
of it: a marker at each link's centre of mass (sphere volume proportional to the mass), the
path as a thin tube, the tip force as an arrow from the tip along the force, and the world
frame (x red, y green, z blue). A meshcat animation moves the arm, the markers and the arrow
along the samples, and plays when the file is opened. The camera frames the whole move.

The force polytope rides the tip, translucent: forces are drawn as lengths at a fixed
scale (`CapabilityDrawing.metres_per_newton`, chosen so that the largest polytope spans
about 40 % of the scene; the report states it in N per m). meshcat animates transforms and
properties, not shapes: one polytope is drawn for each of at most `MAX_POLYTOPES` samples,
each shown only from its sample's time to the next one's, all moved with the tip. URDF
names become node names of letters, digits and ``_ . -`` only (`node_names`).

meshcat makes the snapshot with its own server's code, run in this process without a
server (`rrp_pin.outputs.meshcat_window`).
"""

from __future__ import annotations

import html
import math
import re
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from rrp_pin.analysis.motion_view import view_of
from rrp_pin.analysis.polytope import ForcePolytope
from rrp_pin.analysis.result import Analysis
from rrp_pin.errors import RenderError
from rrp_pin.outputs.meshcat_window import RecordingWindow
from rrp_pin.robot.robot import Robot

if TYPE_CHECKING:
    import pinocchio

__all__ = [
    "ANIMATION_FPS",
    "CAPABILITY_NODE",
    "END_HOLD_S",
    "MAX_KEY_FRAMES",
    "MAX_POLYTOPES",
    "PAYLOAD_NODE",
    "ROOT_NODE",
    "CapabilityDrawing",
    "RenderedScene",
    "Scene",
    "link_masses",
    "make_scene",
    "material",
    "meshcat_visualizer_class",
    "node_names",
    "pose",
    "render_scene",
    "scene_html",
    "y_to",
]

Array = NDArray[np.float64]


# --- Drawing parts: poses, materials, the masses to mark, safe node names, the visualizer --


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


# --- The force polytope: translucent, at the tip, changing along the motion ---------------

CAPABILITY_NODE = "capability"
"""meshcat node of the polytopes: ``capability/<k>`` for the k-th drawn sample."""
MAX_POLYTOPES = 40
"""At most this many polytopes, evenly spread over the samples."""

_COLOR = 0x2CA02C
_OPACITY = 0.25


def _triangles(faces: tuple[tuple[int, ...], ...]) -> Array:
    """Each face as a fan of triangles from its first corner."""
    return np.array([(f[0], f[i], f[i + 1]) for f in faces for i in range(1, len(f) - 1)])


@dataclass(frozen=True)
class CapabilityDrawing:
    """Which samples get a polytope, and the scale they are drawn at.

    Attributes
    ----------
    samples
        Indices of the samples drawn (bounded polytopes only).
    metres_per_newton
        Drawing scale [m/N]: a force ``F`` at the tip is drawn as the point ``tip + s F``.
    polytopes
        The polytope of each drawn sample.
    """

    samples: tuple[int, ...]
    metres_per_newton: float
    polytopes: tuple[ForcePolytope, ...] = ()

    @classmethod
    def plan(cls, analysis: Analysis, frames: Sequence[int], size_m: float) -> CapabilityDrawing:
        """Pick the polytopes to draw, and their scale.

        At most `MAX_POLYTOPES` of the animation's ``frames`` (sample indices),
        evenly spread; the largest drawn spans 40 % of the scene (``size_m`` [m]).
        """
        frames = list(frames)
        spread = np.unique(
            np.round(np.linspace(0, len(frames) - 1, min(len(frames), MAX_POLYTOPES)))
        )
        picked = [frames[int(i)] for i in spread.astype(int)]
        polytopes = dict(zip(picked, analysis.polytopes_at(picked), strict=True))
        samples = tuple(k for k in picked if polytopes[k].bounded)
        largest = max((float(np.max(np.abs(polytopes[k].vertices))) for k in samples), default=0.0)
        scale = 0.4 * size_m / largest if largest > 0 else 0.0
        return cls(samples, scale, tuple(polytopes[k] for k in samples))

    @property
    def newtons_per_metre(self) -> float:
        """The scale as the report states it [N per m of the drawing]."""
        return 1.0 / self.metres_per_newton if self.metres_per_newton > 0 else float("inf")

    def draw(self, viewer: Any) -> None:
        """Add one translucent mesh per drawn sample under `CAPABILITY_NODE`."""
        import meshcat.geometry as mg

        material = mg.MeshLambertMaterial(color=_COLOR, transparent=True, opacity=_OPACITY)
        for k, polytope in zip(self.samples, self.polytopes, strict=True):
            mesh = mg.TriangularMeshGeometry(
                self.metres_per_newton * polytope.vertices, _triangles(polytope.faces)
            )
            viewer[f"{CAPABILITY_NODE}/{k}"].set_object(mesh, material)
            viewer[f"{CAPABILITY_NODE}/{k}"].set_property("visible", k == self.samples[0])

    def place(self, viewer: Any, tip_m: Array) -> None:
        """Move every polytope with the tip."""
        if self.samples:
            viewer[CAPABILITY_NODE].set_transform(pose(np.eye(3), tip_m))

    def animate(self, frame: Any, sample: int, *, first: bool) -> None:
        """In an animation frame at ``sample``: show its polytope and hide the one before.

        On the ``first`` frame every other polytope gets a hidden key too (before its
        first key a track holds that key's value).
        """
        if first:
            for k in self.samples[1:]:
                frame[f"{CAPABILITY_NODE}/{k}"].set_property("visible", "boolean", False)
        if sample not in self.samples:
            return
        index = self.samples.index(sample)
        frame[f"{CAPABILITY_NODE}/{sample}"].set_property("visible", "boolean", True)
        if index > 0:
            before = self.samples[index - 1]
            frame[f"{CAPABILITY_NODE}/{before}"].set_property("visible", "boolean", False)


# --- The scene ---------------------------------------------------------------------------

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
_PAYLOAD_COLOR = 0xFF7F0E
PAYLOAD_NODE = "payload"
"""meshcat node of the payload: a sphere at its centre of mass, of the links' markers' scale."""
_VIEW_FROM_WORLD = np.array([1.0, -1.5, 0.8])  # the camera looks at the arm from here
_FIELD_OF_VIEW_DEG = 75.0  # meshcat's default camera


class _Scene:
    """Draws the analysis into a meshcat visualizer and keeps what the frames need."""

    def __init__(self, analysis: Analysis, arm: Robot, viewer: Any) -> None:
        MeshcatVisualizer = meshcat_visualizer_class()  # noqa: N806 (a class)

        arm = arm.with_payload(analysis.arm.payload)  # as analysed, payload included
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
        links = arm.without_payload().model  # the links' own centres; the payload at its own
        self.link_inertias = links.inertias
        masses = link_masses(links)
        nodes = node_names([link for _, link, _ in masses])
        self.masses = [
            (joint, node, mass) for (joint, _, mass), node in zip(masses, nodes, strict=True)
        ]
        self.points_m = self.extent_points()  # the camera frames these too
        self.path = view_of(analysis).drawing(analysis)
        self.size_m = max(self.path.longest_m, float(np.ptp(self.points_m, axis=0).max()))
        force = np.array(analysis.case.force_world)
        norm = float(np.linalg.norm(force))
        self.force_length_m = 0.45 * self.size_m
        self.force_rotation = y_to(force) if norm > 0.0 else None
        self.capability = CapabilityDrawing.plan(analysis, self.frames.tolist(), self.size_m)
        self.payload = arm.payload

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
        for number, (start, end) in enumerate(self.path.tubes, 1):
            tube = viewer[f"path/tube_{number}"]
            length = float(np.linalg.norm(end - start))
            tube.set_object(mg.Cylinder(length, 0.006 * size), material(_PATH_COLOR))
            tube.set_transform(pose(y_to(end - start), 0.5 * (start + end)))
        if self.path.polyline is not None:
            line = mg.PointsGeometry(np.ascontiguousarray(self.path.polyline.T, dtype=np.float32))
            viewer["path/line"].set_object(
                mg.Line(line, mg.LineBasicMaterial(color=_PATH_COLOR, linewidth=2))
            )
        for k, point in enumerate(self.path.points):
            viewer[f"path/point_{k}"].set_object(mg.Sphere(0.015 * size), material(_PATH_COLOR))
            viewer[f"path/point_{k}"].set_transform(pose(np.eye(3), point))
        self.capability.draw(viewer)
        heaviest = max((mass for *_, mass in self.masses), default=1.0)
        crowd = math.sqrt(3.0 / max(3, len(self.masses)))  # smaller markers on longer arms
        for _, link, mass in self.masses:
            radius = 0.14 * crowd * size * (mass / heaviest) ** (1.0 / 3.0)
            viewer[f"com/{link}"].set_object(mg.Sphere(radius), material(_COM_COLOR, 0.55))
        if self.payload is not None:
            radius = 0.14 * crowd * size * (self.payload.mass_kg / heaviest) ** (1.0 / 3.0)
            viewer[PAYLOAD_NODE].set_object(mg.Sphere(radius), material(_PAYLOAD_COLOR, 0.8))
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
            com = data.oMi[joint].act(self.link_inertias[joint].lever)
            viewer[f"com/{link}"].set_transform(pose(np.eye(3), com))
        if self.payload is not None:
            import pinocchio as pin

            tip = pin.updateFramePlacement(self.arm.model, data, self.arm.tip_frame_id)
            centre = tip.act(np.array(self.payload.com_m))
            viewer[PAYLOAD_NODE].set_transform(pose(tip.rotation, centre))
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


def make_scene(analysis: Analysis, arm: Robot | None = None) -> Scene:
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


def scene_html(analysis: Analysis, arm: Robot | None = None) -> str:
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


def render_scene(analysis: Analysis, arm: Robot | None = None) -> RenderedScene:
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
