"""Independent references for the tests: yourdfpy's reading of the URDF and finite differences.

Nothing here uses Pinocchio or rrp_pin's own kinematics: forward kinematics and the
centres of mass come from yourdfpy's parse of the URDF text; efforts come from central
finite differences of the potential energy and of the tip position (virtual work).
"""

from __future__ import annotations

import io
import itertools
import math
import xml.etree.ElementTree as ET
from collections.abc import Callable

import numpy as np
import yourdfpy

Array = np.ndarray

# What analyze.py writes, in the order it lists them; the still comes only with a Chromium.
OUTPUT_FILES = (
    "reactions.csv",
    "rrp.urdf",
    "force_efforts.png",
    "gravity_efforts.png",
    "total_efforts.png",
    "motion_profile.png",
    "dynamic_efforts.png",
    "joint_speeds.png",
    "force_capability.png",
    "scene.html",
    "seed-errata.md",
    "scene.png",
    "report.md",
    "summary.json",
)

# A one-link arm for hand calculations: 2 kg at 0.25 m from a joint about -y (positive
# raises the tip), tip frame at 0.5 m; fill in the effort limit.
ONE_LINK = """<robot name="one">
  <link name="base"/>
  <link name="arm"><inertial><origin xyz="0.25 0 0"/><mass value="2"/>
    <inertia ixx="1e-3" ixy="0" ixz="0" iyy="1e-3" iyz="0" izz="1e-3"/></inertial></link>
  <link name="tip"/>
  <joint name="j" type="revolute"><parent link="base"/><child link="arm"/>
    <axis xyz="0 -1 0"/><limit lower="-3" upper="3" effort="{effort}" velocity="1"/></joint>
  <joint name="t" type="fixed"><parent link="arm"/><child link="tip"/>
    <origin xyz="0.5 0 0"/></joint>
</robot>
"""


def load_urdf(urdf_text: str) -> yourdfpy.URDF:
    """Parse URDF text with yourdfpy, without meshes."""
    return yourdfpy.URDF.load(
        io.BytesIO(urdf_text.encode("utf-8")),  # bytes: an XML declaration is allowed
        load_meshes=False,
        build_collision_scene_graph=False,
        load_collision_meshes=False,
    )


# Two links on joints about -y: j1 a continuous joint, j2 mimics it (j2 = 0.5 j1 + 0.1);
# 1 kg at 0.2 m on the first link, 2 kg at 0.15 m past the second joint (0.4 m out).
MIMIC = """<robot name="mimic2">
  <link name="base"/>
  <link name="l1"><inertial><origin xyz="0.2 0 0"/><mass value="1"/>
    <inertia ixx="1e-3" ixy="0" ixz="0" iyy="1e-3" iyz="0" izz="1e-3"/></inertial></link>
  <link name="l2"><inertial><origin xyz="0.15 0 0"/><mass value="2"/>
    <inertia ixx="1e-3" ixy="0" ixz="0" iyy="1e-3" iyz="0" izz="1e-3"/></inertial></link>
  <link name="tip"/>
  <joint name="j1" type="{kind}"><parent link="base"/><child link="l1"/><axis xyz="0 -1 0"/>
    <limit lower="-3" upper="3" effort="10" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/>
    <origin xyz="0.4 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-3" upper="3" effort="10" velocity="1"/>
    <mimic joint="j1" multiplier="0.5" offset="0.1"/></joint>
  <joint name="t" type="fixed"><parent link="l2"/><child link="tip"/><origin xyz="0.3 0 0"/></joint>
</robot>
"""


def rotation_vector(before: Array, after: Array) -> Array:
    """The small rotation [rad], world axes, from rotation matrix ``before`` to ``after``."""
    delta = after @ before.T
    return 0.5 * np.array(
        [delta[2, 1] - delta[1, 2], delta[0, 2] - delta[2, 0], delta[1, 0] - delta[0, 1]]
    )


def tip_rotation(robot: yourdfpy.URDF, q: Array, frame: str = "tip") -> Array:
    """Rotation matrix of ``frame`` in the base frame at configuration ``q``."""
    robot.update_cfg(np.asarray(q, dtype=float))
    return robot.get_transform(frame, robot.base_link)[:3, :3].copy()


def visual_colours(urdf_text: str) -> dict[str, tuple[float, float, float, float]]:
    """RGBA of each link's first visual, from the URDF's named materials (plain XML)."""
    root = ET.fromstring(urdf_text)
    rgba = {
        m.get("name"): tuple(float(v) for v in m.find("color").get("rgba").split())
        for m in root.iter("material")
        if m.find("color") is not None
    }
    return {
        link.get("name"): rgba[link.find("visual").find("material").get("name")]
        for link in root.iter("link")
        if link.find("visual") is not None
    }


def tip_position(robot: yourdfpy.URDF, q: Array, frame: str = "tip") -> Array:
    """Position [m] of ``frame`` in the base frame at configuration ``q``."""
    robot.update_cfg(np.asarray(q, dtype=float))
    return robot.get_transform(frame, robot.base_link)[:3, 3].copy()


def link_centres(robot: yourdfpy.URDF, q: Array) -> dict[str, tuple[float, Array]]:
    """Mass [kg] and centre of mass [m], base frame, of every link with a mass, at ``q``."""
    return {name: (mass, centre) for name, (mass, centre, _) in _link_frames(robot, q).items()}


def potential_energy(robot: yourdfpy.URDF, q: Array, gravity: Array) -> float:
    """Gravitational potential energy [J]: ``-sum m_i g . c_i`` over the URDF's links."""
    return -sum(m * float(np.dot(gravity, c)) for m, c in link_centres(robot, q).values())


def gradient(func: Callable[[Array], float], q: Array, step: float = 1e-6) -> Array:
    """Central finite-difference gradient of a scalar function."""
    q = np.asarray(q, dtype=float)
    out = np.empty_like(q)
    for i in range(q.size):
        dq = np.zeros_like(q)
        dq[i] = step
        out[i] = (func(q + dq) - func(q - dq)) / (2 * step)
    return out


def jacobian(func: Callable[[Array], Array], q: Array, step: float = 1e-6) -> Array:
    """Central finite-difference Jacobian of a vector function, shape ``(m, n)``."""
    q = np.asarray(q, dtype=float)
    columns = []
    for i in range(q.size):
        dq = np.zeros_like(q)
        dq[i] = step
        columns.append((func(q + dq) - func(q - dq)) / (2 * step))
    return np.stack(columns, axis=-1)


def random_configurations(
    rng: np.random.Generator, count: int, stroke: tuple[float, float]
) -> Array:
    """Random RRP configurations: theta1 in (-pi, pi), theta2 in (-pi/2, pi/2), s3 in the stroke."""
    lo, hi = stroke
    return np.column_stack(
        [
            rng.uniform(-np.pi, np.pi, count),
            rng.uniform(-np.pi / 2 + 1e-3, np.pi / 2 - 1e-3, count),
            rng.uniform(lo + 1e-4 * (hi - lo), hi, count),
        ]
    )


def task_reference(
    points: Array, v: float, a: float, dwell: float
) -> tuple[float, list[float], Callable[[float], tuple[Array, int]]]:
    """A task's duration, switch times and tip position, from bang-coast-bang kinematics.

    Each move accelerates at ``a`` for ``ta``, coasts at ``v_peak`` for ``tc`` and
    brakes for ``ta``: ``ta = v/a`` and ``tc = (L - v^2/a)/v`` when the move is long enough
    to reach ``v``, else ``ta = sqrt(L/a)`` and ``tc = 0``; the tip rests ``dwell`` after
    every move but the last. ``position(t)`` gives the point and the move's index (a
    boundary belongs to the move that starts there).
    """
    moves, start = [], 0.0
    for p, q in itertools.pairwise(points):
        length = float(np.linalg.norm(q - p))
        ta = v / a if length >= v * v / a else math.sqrt(length / a)
        tc = (length - a * ta * ta) / (a * ta)
        moves.append((p, (q - p) / length, length, start, ta, tc))
        start += 2 * ta + tc + dwell
    total = start - dwell

    def position(t: float) -> tuple[Array, int]:
        for k, (p, u, length, t0, ta, tc) in enumerate(moves):
            next_start = moves[k + 1][3] if k + 1 < len(moves) else math.inf
            if t < next_start:  # a boundary belongs to the move that starts there
                tau = min(max(t - t0, 0.0), 2 * ta + tc)
                if tau <= ta:
                    s = 0.5 * a * tau**2
                elif tau <= ta + tc:
                    s = 0.5 * a * ta**2 + a * ta * (tau - ta)
                else:
                    s = length - 0.5 * a * (2 * ta + tc - tau) ** 2
                return p + s * u, k
        raise AssertionError("unreachable")

    switches = [t0 + x for _, _, _, t0, ta, tc in moves for x in (0, ta, ta + tc, 2 * ta + tc)]
    return total, switches, position


def _link_frames(robot: yourdfpy.URDF, q: Array) -> dict[str, tuple[float, Array, Array]]:
    """Mass, centre [m] and world inertia tensor [kg m^2] of every link with a mass, at q."""
    robot.update_cfg(np.asarray(q, dtype=float))
    out = {}
    for name, link in robot.link_map.items():
        if link.inertial is None or link.inertial.mass == 0:
            continue
        origin = np.eye(4) if link.inertial.origin is None else link.inertial.origin
        pose = robot.get_transform(name, robot.base_link) @ origin
        rotation = pose[:3, :3]
        inertia = rotation @ np.asarray(link.inertial.inertia, dtype=float) @ rotation.T
        out[name] = (link.inertial.mass, pose[:3, 3].copy(), inertia)
    return out


def mass_matrix(robot: yourdfpy.URDF, q: Array, step: float = 1e-5) -> Array:
    """M(q) from the kinetic energy of the URDF's links: T = 1/2 qd^T M qd.

    Each link's centre velocity and angular velocity come from central differences of
    yourdfpy's forward kinematics (translation and rotation); its inertia from the URDF.
    """
    q = np.asarray(q, dtype=float)
    n = q.size
    frames = {k: [] for k in _link_frames(robot, q)}
    rotations = {k: [] for k in frames}
    for i in range(n):
        dq = np.zeros(n)
        dq[i] = step
        ahead, behind = _link_frames(robot, q + dq), _link_frames(robot, q - dq)
        for name in frames:
            frames[name].append((ahead[name][1] - behind[name][1]) / (2 * step))
        robot.update_cfg(q + dq)
        r_ahead = {k: robot.get_transform(k, robot.base_link)[:3, :3].copy() for k in frames}
        robot.update_cfg(q - dq)
        r_behind = {k: robot.get_transform(k, robot.base_link)[:3, :3].copy() for k in frames}
        for name in frames:
            rotations[name].append(rotation_vector(r_behind[name], r_ahead[name]) / (2 * step))
    here = _link_frames(robot, q)
    m = np.zeros((n, n))
    for name, (mass, _, inertia) in here.items():
        linear = np.array(frames[name]).T  # (3, n)
        angular = np.array(rotations[name]).T
        m += mass * linear.T @ linear + angular.T @ inertia @ angular
    return m


def lagrange_inertial(
    robot: yourdfpy.URDF, q: Array, qd: Array, qdd: Array, step: float = 1e-3
) -> Array:
    """``M qdd + C qd`` by Lagrange: ``d/dt(M qd) - 1/2 d(qd^T M qd)/dq``, M from the URDF."""
    q, qd, qdd = (np.asarray(x, dtype=float) for x in (q, qd, qdd))
    n = q.size
    dm = []
    for k in range(n):
        dq = np.zeros(n)
        dq[k] = step
        dm.append((mass_matrix(robot, q + dq) - mass_matrix(robot, q - dq)) / (2 * step))
    m_dot = sum(dm[k] * qd[k] for k in range(n))
    gradient_term = np.array([qd @ dm[k] @ qd for k in range(n)])
    return mass_matrix(robot, q) @ qdd + m_dot @ qd - 0.5 * gradient_term
