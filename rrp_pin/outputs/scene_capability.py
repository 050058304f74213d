"""The force polytope in the 3D scene: translucent, at the tip, changing along the motion.

Forces are drawn as lengths at a fixed scale (`CapabilityDrawing.metres_per_newton`,
chosen so that the largest polytope spans about 40 % of the scene); the report states it in
N per m. meshcat animates transforms and properties, not shapes: one polytope is drawn for
each of at most `MAX_POLYTOPES` samples, each shown only from its sample's time to
the next one's, all moved with the tip.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from rrp_pin.design.polytope import ForcePolytope
from rrp_pin.outputs.meshcat_parts import pose
from rrp_pin.result import Analysis

__all__ = ["CAPABILITY_NODE", "MAX_POLYTOPES", "CapabilityDrawing"]

CAPABILITY_NODE = "capability"
"""meshcat node of the polytopes: ``capability/<k>`` for the k-th drawn sample."""
MAX_POLYTOPES = 40
"""At most this many polytopes, evenly spread over the samples."""

_COLOR = 0x2CA02C
_OPACITY = 0.25
Array = NDArray[np.float64]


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
