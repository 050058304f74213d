"""Where a robot's URDF comes from: a file, or a robot shipped by example-robot-data.

example-robot-data installs its descriptions under ``share/example-robot-data/robots`` of
its distribution (no network, no ROS). A robot is named by its URDF file's stem
(``panda``, ``ur5_robot``), or by that stem without ``_robot`` (``ur5``). Meshes are found
through ``package://example-robot-data/...``, so the folder holding ``example-robot-data``
is the package directory.
"""

from __future__ import annotations

import difflib
from importlib import metadata
from pathlib import Path

from rrp_pin.errors import InvalidValueError

__all__ = ["ERD_KEY", "known_robots", "resolve_example_robot"]

ERD_KEY = "[robot] example_robot_data"
"""Config name used in messages about example-robot-data robots."""


def _share() -> Path:
    try:
        dist = metadata.distribution("example-robot-data")
    except metadata.PackageNotFoundError:
        raise InvalidValueError(
            ERD_KEY, "example-robot-data", "an installed package", "pip install example-robot-data"
        ) from None
    return Path(str(dist.locate_file("cmeel.prefix/share")))


def known_robots() -> dict[str, Path]:
    """Every robot example-robot-data ships: name -> URDF file."""
    robots = _share() / "example-robot-data" / "robots"
    found: dict[str, Path] = {}
    urdfs = sorted(robots.glob("*/urdf/*.urdf"))
    for urdf in urdfs:
        found[urdf.stem] = urdf
    for urdf in urdfs:
        if urdf.stem.endswith("_robot"):
            found.setdefault(urdf.stem.removesuffix("_robot"), urdf)
    return dict(sorted(found.items()))


def resolve_example_robot(name: str) -> tuple[Path, list[Path]]:
    """The URDF file of an example-robot-data robot and the package directories of its meshes.

    Raises
    ------
    InvalidValueError
        If example-robot-data is not installed or has no robot of that name (the message
        suggests the closest names).
    """
    robots = known_robots()
    if name not in robots:
        close = difflib.get_close_matches(name, list(robots), n=3, cutoff=0.5)
        hint = f"did you mean {', '.join(repr(c) for c in close)}?" if close else ""
        raise InvalidValueError(
            ERD_KEY, name, f"one of the {len(robots)} robots of example-robot-data", hint
        )
    return robots[name], [_share()]
