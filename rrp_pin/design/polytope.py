"""The force polytope itself: its vertices and faces, pose by pose, batch-vectorised.

The tip forces held at a pose, ``{F : b_j - L_j <= J_j . F <= b_j + L_j}`` for every
joint with a limit (see :mod:`rrp_pin.design.capacity`), are bounded by ``2n`` planes.
Every vertex lies on three of them: all plane triples are solved at once over the batch
(``C(2n, 3)`` of them: 20 for three joints, 220 for six), and the solutions that satisfy
every slab are the vertices. A face is the vertices on one plane, in order around it. With exactly
three limited joints the polytope is the box of efforts mapped through ``J^-T``: its eight
corners for every pose in one solve.
Where fewer than three independent planes bound the set (a singular pose, joints without
limits) it is unbounded and has no vertices.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

__all__ = ["ForcePolytope", "force_polytopes"]

Array = NDArray[np.float64]


@dataclass(frozen=True, eq=False)
class ForcePolytope:
    """The tip forces held at one pose.

    Attributes
    ----------
    vertices
        Corner forces [N], world axes, ``(V, 3)``; empty when the set is unbounded.
    faces
        Each face as the indices of its vertices in order around it.
    """

    vertices: Array
    faces: tuple[tuple[int, ...], ...]

    @property
    def bounded(self) -> bool:
        """Whether the set is a polytope (bounded), not an unbounded prism or slab."""
        return len(self.vertices) >= 4


def _planes(jacobians: Array, bias: Array, limits: Array) -> tuple[Array, Array]:
    """Normals ``(N, P, 3)`` and offsets ``(N, P)``: ``normal . F <= offset`` for each plane."""
    limited = np.flatnonzero(np.isfinite(limits) & (limits > 0))
    columns = np.swapaxes(jacobians[:, :, limited], 1, 2)  # (N, m, 3): J_j
    upper, lower = bias[:, limited] + limits[limited], bias[:, limited] - limits[limited]
    return np.concatenate([columns, -columns], axis=1), np.concatenate([upper, -lower], axis=1)


def _ordered(points: Array, normal: Array) -> list[int]:
    """Indices of coplanar ``points`` in order around their centre, about ``normal``."""
    centre = points.mean(axis=0)
    e1 = points[0] - centre
    e1 = e1 / max(float(np.linalg.norm(e1)), 1e-300)
    e2 = np.cross(normal / np.linalg.norm(normal), e1)
    offsets = points - centre
    return list(np.argsort(np.arctan2(offsets @ e2, offsets @ e1)))


_CORNERS = np.array([[(k >> j) & 1 for j in range(3)] for k in range(8)])  # bits per corner
_BOX_FACES = tuple(
    tuple(
        int(
            np.flatnonzero((_CORNERS[:, j] == v) & (_CORNERS[:, a] == x) & (_CORNERS[:, b] == y))[0]
        )
        for x, y in ((0, 0), (1, 0), (1, 1), (0, 1))
    )
    for j, a, b in ((0, 1, 2), (1, 2, 0), (2, 0, 1))
    for v in (0, 1)
)
"""The six faces of the box of efforts, each as its four corners in order around it."""


def _boxes(jacobians: Array, bias: Array, limits: Array, rank_tol: float) -> list[ForcePolytope]:
    """Three joints with limits: the box of efforts mapped through ``J^-T``, all at once."""
    signs = 2.0 * _CORNERS - 1.0  # (8, 3)
    efforts = bias[:, None, :] + signs[None] * limits[None, None, :]  # (N, 8, 3): J^T F
    transposed = np.swapaxes(jacobians, 1, 2)  # (N, 3, 3): J^T
    det = np.linalg.det(transposed)
    scale = np.max(np.abs(transposed), axis=(1, 2)) ** 3
    good = np.abs(det) > rank_tol * np.maximum(scale, 1e-300)
    safe = np.where(good[:, None, None], transposed, np.eye(3))
    corners = np.linalg.solve(safe[:, None], efforts[..., None])[..., 0]  # (N, 8, 3)
    empty = ForcePolytope(np.zeros((0, 3)), ())
    return [
        ForcePolytope(c, _BOX_FACES) if ok else empty for c, ok in zip(corners, good, strict=True)
    ]


def force_polytopes(
    jacobians: Array,
    bias: Array,
    limits: Array,
    *,
    tol: float = 1e-9,
    rank_tol: float = 1e-12,
) -> list[ForcePolytope]:
    """The force polytope at every pose.

    Parameters
    ----------
    jacobians
        Tip linear Jacobians ``(N, 3, n)``, ``LOCAL_WORLD_ALIGNED``.
    bias
        Bias efforts ``(N, n)`` [N·m or N] (gravity, or gravity + inertial).
    limits
        Effort limits ``(n,)``; ``inf`` or 0 for none.
    tol
        Relative slack [of the limit] with which a plane triple's solution still counts
        as inside every slab.
    rank_tol
        Plane triples whose normals' determinant is below this are parallel (skipped).

    Returns
    -------
    list of ForcePolytope
        One per pose; empty vertices where the set is unbounded or empty (gravity over a
        limit).
    """
    limits = np.asarray(limits, dtype=float)
    limited = np.flatnonzero(np.isfinite(limits) & (limits > 0))
    if len(limited) == 3:
        jac = np.asarray(jacobians, float)[:, :, limited]
        return _boxes(jac, np.asarray(bias, float)[:, limited], limits[limited], rank_tol)
    normals, offsets = _planes(np.asarray(jacobians, float), np.asarray(bias, float), limits)
    planes = normals.shape[1]
    triples = np.array(list(itertools.combinations(range(planes), 3)), dtype=np.int64)
    if len(triples) == 0:
        return [ForcePolytope(np.zeros((0, 3)), ()) for _ in range(len(normals))]
    a = normals[:, triples]  # (N, T, 3, 3)
    b = np.take_along_axis(offsets[:, None, :], triples[None], axis=2)  # (N, T, 3)
    det = np.linalg.det(a)
    good = np.abs(det) > rank_tol * np.max(np.abs(a), axis=(2, 3)) ** 3
    safe = np.where(good[..., None, None], a, np.eye(3))
    points = np.linalg.solve(safe, b[..., None])[..., 0]  # (N, T, 3)
    slack = tol * (np.max(np.abs(offsets), axis=1, keepdims=True) + 1.0)
    values = np.einsum("npk,ntk->ntp", normals, points)  # (N, T, P)
    inside = good & np.all(values <= offsets[:, None, :] + slack[:, :, None], axis=2)
    out = []
    for k in range(len(normals)):
        found = points[k][inside[k]]
        if len(found) < 4:
            out.append(ForcePolytope(np.zeros((0, 3)), ()))
            continue
        scale = max(float(np.max(np.abs(found))), 1.0)
        _, first = np.unique(np.round(found / (scale * 1e-7)), axis=0, return_index=True)
        vertices = found[np.sort(first)]
        on = np.abs(vertices @ normals[k].T - offsets[k]) <= slack[k]  # (V, P)
        faces = []
        for p in range(planes):
            members = np.flatnonzero(on[:, p])
            if len(members) >= 3:
                order = _ordered(vertices[members], normals[k, p])
                faces.append(tuple(int(members[i]) for i in order))
        out.append(ForcePolytope(vertices, tuple(faces)))
    return out
