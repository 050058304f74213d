"""A URDF read as XML before Pinocchio sees it: its numbers checked, its tree summarised.

urdfdom (inside Pinocchio) takes a negative mass and gives efforts of 1e62, drops a link
whose mass is NaN, and reports broken XML on the terminal in C++ lines the caller cannot
catch. :func:`check_urdf` refuses those files first, in one line that names the link or
joint. :func:`chain_summary` gives what a user needs to pick a tip frame: the driven
joints and the end of the longest chain.
"""

from __future__ import annotations

import math
import re
import xml.etree.ElementTree as ET
from dataclasses import dataclass

from rrp_pin.errors import ModelBuildError

__all__ = ["ChainSummary", "chain_summary", "check_urdf", "parse_urdf"]

_DRIVEN = ("revolute", "continuous", "prismatic")
_TIP_NAMES = ("tool0", "tcp", "tool", "end_effector", "ee", "hand", "flange", "tip")


def parse_urdf(text: str, source: str) -> ET.Element:
    """The URDF's root element.

    Raises
    ------
    ModelBuildError
        If the text is not XML (the message gives the line and column), or its root is
        not ``<robot>``.
    """
    try:
        root = ET.fromstring(text)
    except ET.ParseError as error:
        line, column = error.position
        what = re.sub(r": line \d+, column \d+$", "", str(error.msg))
        raise ModelBuildError(
            source, f"not valid XML at line {line}, column {column + 1} ({what})"
        ) from None
    if root.tag != "robot":
        raise ModelBuildError(source, f"the root element is <{root.tag}>, not <robot>")
    return root


def _numbers(element: ET.Element, attribute: str, what: str, source: str) -> list[float]:
    text = element.get(attribute)
    if text is None:
        return []
    try:
        values = [float(v) for v in text.split()]
    except ValueError:
        raise ModelBuildError(source, f"{what} {attribute}={text!r} is not a number") from None
    if not all(math.isfinite(v) for v in values):
        raise ModelBuildError(source, f"{what} {attribute}={text!r} is not finite")
    return values


def _check_link(link: ET.Element, source: str) -> None:
    name = link.get("name", "?")
    inertial = link.find("inertial")
    if inertial is None:
        return
    mass = inertial.find("mass")
    if mass is not None:
        values = _numbers(mass, "value", f"link {name}: mass", source)
        value = values[0] if values else 0.0
        if value < 0:
            raise ModelBuildError(
                source, f"link {name} has a negative mass ({value:g} kg); masses are >= 0"
            )
    inertia = inertial.find("inertia")
    if inertia is not None:
        what = f"link {name}: inertia"
        diagonal = [
            (_numbers(inertia, key, what, source) or [0.0])[0] for key in ("ixx", "iyy", "izz")
        ]
        for key in ("ixy", "ixz", "iyz"):
            _numbers(inertia, key, what, source)
        if min(diagonal) < 0:
            raise ModelBuildError(
                source, f"link {name} has a negative moment of inertia {diagonal} (kg·m²)"
            )
    for origin in link.iter("origin"):
        _numbers(origin, "xyz", f"link {name}: origin", source)
        _numbers(origin, "rpy", f"link {name}: origin", source)


def _check_joint(joint: ET.Element, source: str) -> None:
    name, kind = joint.get("name", "?"), joint.get("type", "?")
    what = f"joint {name}"
    for tag in ("origin", "axis"):
        for element in joint.findall(tag):
            for attribute in ("xyz", "rpy"):
                _numbers(element, attribute, f"{what}: {tag}", source)
    axis = joint.find("axis")
    if axis is not None and kind in _DRIVEN:
        xyz = _numbers(axis, "xyz", f"{what}: axis", source)
        if xyz and math.hypot(*xyz) == 0.0:
            raise ModelBuildError(source, f"{what} has a zero axis; give a direction")
    limit = joint.find("limit")
    if limit is None:
        return
    values = {k: _numbers(limit, k, f"{what}: limit", source) for k in limit.attrib}
    for key in ("effort", "velocity"):
        if values.get(key) and values[key][0] < 0:
            raise ModelBuildError(
                source, f"{what} has a negative {key} limit ({values[key][0]:g}); limits are >= 0"
            )
    lower, upper = values.get("lower"), values.get("upper")
    if kind in ("revolute", "prismatic") and lower and upper and lower[0] > upper[0]:
        raise ModelBuildError(
            source, f"{what} has lower limit {lower[0]:g} above its upper limit {upper[0]:g}"
        )


def check_urdf(text: str, source: str) -> ET.Element:
    """Check a URDF's numbers before Pinocchio reads it; return its root element.

    Refuses XML that does not parse, non-finite numbers in origins, axes, masses,
    inertias and limits, negative masses, moments of inertia, efforts and velocities,
    zero joint axes and lower limits above upper ones.

    Raises
    ------
    ModelBuildError
        One line naming the link or joint and the value.
    """
    root = parse_urdf(text, source)
    for link in root.findall("link"):
        _check_link(link, source)
    for joint in root.findall("joint"):
        _check_joint(joint, source)
    return root


@dataclass(frozen=True)
class ChainSummary:
    """What a URDF's tree looks like from its root.

    Attributes
    ----------
    links
        Number of links.
    driven
        Names of the driven joints (revolute, continuous, prismatic; mimic ones left out).
    mimic
        Names of the mimic joints.
    tip
        A suggested tip frame: a link at the end of the longest chain of driven joints
        (a conventional tool name first, then alphabetically).
    """

    links: int
    driven: tuple[str, ...]
    mimic: tuple[str, ...]
    tip: str


def chain_summary(root: ET.Element) -> ChainSummary:
    """Summarise the tree of a URDF's root element (:func:`parse_urdf`)."""
    children: dict[str, list[tuple[str, bool]]] = {}
    parents, driven, mimic = set(), [], []
    for joint in root.findall("joint"):
        parent, child = joint.find("parent"), joint.find("child")
        if parent is None or child is None:
            continue
        moves = joint.get("type") in _DRIVEN and joint.find("mimic") is None
        if joint.get("type") in _DRIVEN:
            (driven if moves else mimic).append(joint.get("name", "?"))
        children.setdefault(parent.get("link", ""), []).append((child.get("link", ""), moves))
        parents.add(child.get("link", ""))
    links = [link.get("name", "") for link in root.findall("link")]
    roots = [name for name in links if name not in parents] or links[:1]
    depth: dict[str, int] = {}
    stack = [(name, 0) for name in roots]
    while stack:
        name, d = stack.pop()
        depth[name] = d
        stack += [(child, d + moves) for child, moves in children.get(name, [])]
    deepest = max(depth.values(), default=0)
    ends = sorted(n for n, d in depth.items() if d == deepest and not children.get(n))
    ends = ends or sorted(n for n, d in depth.items() if d == deepest)

    def preference(name: str) -> tuple[int, str]:
        lowered = name.lower()
        ranks = [i for i, word in enumerate(_TIP_NAMES) if word in lowered]
        return (min(ranks, default=len(_TIP_NAMES)), name)

    return ChainSummary(len(links), tuple(driven), tuple(mimic), min(ends, key=preference))
