"""A robot's visual geometry for the scene, which never costs the analysis.

Mesh files are looked up before Pinocchio loads them: ``package://pkg/rest`` in each
package directory (``<dir>/pkg/rest``), other paths relative to the URDF's folder. A mesh
that is not found is left out of the visuals (its link is drawn without it) with a note
saying which file and where to point ``[robot] package_dirs``; if Pinocchio still fails,
the scene is drawn without the robot's visuals, again with a note.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from rrp_pin.model import native_output

if TYPE_CHECKING:
    import pinocchio

__all__ = ["find_mesh", "visual_geometry"]


def find_mesh(filename: str, urdf_path: Path, package_dirs: list[Path]) -> Path | None:
    """The mesh file a URDF's ``filename`` names, or None if it is nowhere to be found."""
    if filename.startswith("package://"):
        rest = filename.removeprefix("package://")
        candidates = [Path(d) / rest for d in package_dirs]
    else:
        plain = Path(filename.removeprefix("file://"))
        candidates = [plain if plain.is_absolute() else urdf_path.resolve().parent / plain]
    return next((c for c in candidates if c.is_file()), None)


def _without_missing_meshes(
    text: str, urdf_path: Path, package_dirs: list[Path]
) -> tuple[str, list[str]]:
    root = ET.fromstring(text)
    notes = []
    for link in root.findall("link"):
        for visual in link.findall("visual"):
            mesh = visual.find("geometry/mesh")
            filename = mesh.get("filename", "") if mesh is not None else ""
            if mesh is not None and find_mesh(filename, urdf_path, package_dirs) is None:
                link.remove(visual)
                notes.append(
                    f"mesh {filename} of link {link.get('name')} not found; the link is drawn "
                    "without it (set [robot] package_dirs to the folder holding its package)"
                )
    if not notes:
        return text, notes
    return ET.tostring(root, encoding="unicode"), notes


def visual_geometry(
    model: pinocchio.Model, urdf: str, urdf_path: Path, package_dirs: list[Path]
) -> tuple[pinocchio.GeometryModel, tuple[str, ...]]:
    """The visual geometry of ``model`` from its URDF text, and notes on what is missing.

    Parameters
    ----------
    model
        The model built from ``urdf``.
    urdf
        The URDF text.
    urdf_path
        Its file (relative mesh paths start from its folder).
    package_dirs
        Where ``package://`` paths are looked up.
    """
    import coal
    import pinocchio as pin

    text, notes = _without_missing_meshes(urdf, urdf_path, package_dirs)
    dirs = [str(d) for d in package_dirs]
    # The meshes are drawn, not collided: the bounding volumes of plain OBBs are built in
    # three quarters of the time of the default OBBRSS ones (the triangles are the same).
    loader = coal.MeshLoader(coal.BV_OBB)
    try:
        with native_output.captured():
            visuals = pin.buildGeomFromUrdfString(
                model, text, pin.GeometryType.VISUAL, package_dirs=dirs, mesh_loader=loader
            )
    except (ValueError, RuntimeError) as error:
        reason = " ".join(str(error).split())[:200]
        return pin.GeometryModel(), (*notes, f"the robot's visuals could not be loaded ({reason})")
    for visual in visuals.geometryObjects:
        if visual.meshPath and isinstance(visual.geometry, coal.BVHModelBase):
            # Draw the triangles assimp loaded (scale applied), not the file: three.js
            # misplaces the sub-meshes of some COLLADA files (UR5's, seen here).
            visual.meshPath = ""
            visual.meshScale = np.ones(3)
    return visuals, tuple(notes)
