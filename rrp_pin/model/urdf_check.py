"""A URDF read as XML before Pinocchio sees it: its numbers checked, its tree summarised.

urdfdom (inside Pinocchio) takes a negative mass and gives efforts of 1e62, drops a link
whose mass it cannot read, overflows its stack on a chain of a few thousand joints, and
reports broken XML on the terminal in C++ lines the caller cannot catch. :func:`check_urdf`
refuses those files first, in one line that names the link or joint, and returns the tree
it checked; :func:`canonical_text` writes that tree back out for Pinocchio, so the two read
one document. :func:`chain_summary` gives what a user needs to pick a tip frame: the driven
joints and the end of the longest chain.

One parser
    The text is read by expat without namespaces, the way urdfdom's TinyXML reads it: a
    ``<link xmlns="...">`` is a link to both. A DOCTYPE (and so any entity) or a processing
    instruction is refused, as is a number urdfdom would not read the same way (``1_0``,
    ``2 ``, a tab between coordinates), instead of being dropped by urdfdom without a word.

Limits (module constants)
    A file of at most :data:`MAX_URDF_BYTES`, a regular one (:func:`read_urdf` neither
    blocks on a FIFO nor reads a device); at most :data:`MAX_ELEMENTS` elements, nested at
    most :data:`MAX_XML_DEPTH` deep; at most :data:`MAX_LINKS` links and joints, of them at
    most :data:`MAX_DRIVEN_JOINTS` driven; at most :data:`MAX_CHAIN_DEPTH` joints from the
    root to any link. Numbers, by magnitude: lengths
    (origins, shapes, prismatic limits) :data:`MAX_LENGTH_M`, angles (``rpy``, revolute
    limits) :data:`MAX_ANGLE_RAD`, masses :data:`MAX_MASS_KG`, inertias
    :data:`MAX_INERTIA_KGM2`, axes and mesh scales :data:`MAX_SCALE`, colours in [0, 1],
    other numbers urdfdom reads (effort and velocity limits, damping, friction)
    :data:`MAX_OTHER`. Names have no control characters. Each refusal is one line, in a
    :class:`~rrp_pin.errors.ModelLimitError` for a limit.
"""

from __future__ import annotations

import math
import os
import re
import stat
import unicodedata
import xml.etree.ElementTree as ET
import xml.parsers.expat as expat
from dataclasses import dataclass
from pathlib import Path

from rrp_pin.errors import ModelBuildError, ModelLimitError

__all__ = [
    "MAX_ANGLE_RAD",
    "MAX_CHAIN_DEPTH",
    "MAX_DRIVEN_JOINTS",
    "MAX_ELEMENTS",
    "MAX_INERTIA_KGM2",
    "MAX_LENGTH_M",
    "MAX_LINKS",
    "MAX_MASS_KG",
    "MAX_OTHER",
    "MAX_SCALE",
    "MAX_URDF_BYTES",
    "MAX_XML_DEPTH",
    "ChainSummary",
    "canonical_text",
    "chain_summary",
    "check_urdf",
    "parse_urdf",
    "read_urdf",
]

MAX_URDF_BYTES = 16 * 2**20
"""Largest URDF file read [bytes]: 80 times example-robot-data's largest (tiago_dual, 206 KiB)."""

MAX_XML_DEPTH = 100
"""Deepest nesting of XML elements (a URDF nests 6 deep; urdfdom's TinyXML recurses)."""

MAX_ELEMENTS = 200_000
"""Most XML elements: 52 times example-robot-data's most (tiago_dual, 3,851); a file of
4 million empty elements would take 6 s to read, 200,000 take 0.3 s."""

MAX_LINKS = 1000
"""Most links (and most joints) in a URDF: 7 times example-robot-data's largest (tiago_dual,
130 links); a chain of 10,000 is refused in half a second instead of crashing Pinocchio."""

MAX_DRIVEN_JOINTS = 200
"""Most driven joints (revolute, continuous, prismatic; mimic ones not counted): twice
example-robot-data's most (tiago_dual, 101). Pinocchio's ``Data`` holds four n x n x n
tensors of second derivatives: 256 MB at 200 joints, 4 GB (and 9 s) at 500, and at 1,000 the
process is killed for its memory."""

MAX_CHAIN_DEPTH = 500
"""Most joints (fixed ones too) from the root to a link: Pinocchio's recursive reading of the
tree parses 3,000 and crashes the process at 4,000 on an 8 MiB stack; example-robot-data's
deepest is 21."""

MAX_LENGTH_M = 1e3
"""Largest length [m]: origins, box, cylinder and sphere sizes, prismatic limits and offsets."""

MAX_ANGLE_RAD = 1e4
"""Largest angle [rad]: ``rpy``, revolute limits and mimic offsets."""

MAX_MASS_KG = 1e6
"""Largest link mass [kg]."""

MAX_INERTIA_KGM2 = MAX_MASS_KG * MAX_LENGTH_M**2
"""Largest moment or product of inertia [kg·m²]: the largest mass at the longest distance."""

MAX_SCALE = 1e3
"""Largest component of a joint axis (before its normalisation) and of a mesh scale."""

MAX_OTHER = 1e9
"""Largest other number urdfdom reads: effort and velocity limits, damping, friction, the
safety controller and calibration, mimic multipliers."""

_MIN_AXIS = 1e-6  # shorter axes are taken as zero: normalising them loses the direction
_DRIVEN = ("revolute", "continuous", "prismatic")
_TIP_NAMES = ("tool0", "tcp", "tool", "end_effector", "ee", "hand", "flange", "tip")
# What urdfdom's std::istringstream reads as a double, and nothing else (no "1_0", "0x1p3").
_NUMBER = re.compile(r"\s*[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?")
_NAMED = ("name", "link", "joint", "filename")


def read_urdf(path: Path) -> str:
    """The text of a URDF file, read only if it is a regular file within the size limit.

    The file is looked at before it is opened, and opened without blocking, so that a FIFO
    or a device (``/dev/zero``) is refused instead of hanging or filling the memory.

    Raises
    ------
    ModelBuildError
        If the file is missing, not a regular file, not UTF-8, or cannot be read.
    ModelLimitError
        If it is larger than :data:`MAX_URDF_BYTES`.
    """
    source = str(path)
    try:
        mode = os.stat(path).st_mode
        if not stat.S_ISREG(mode):
            raise ModelBuildError(source, f"not a regular file ({_kind(mode)}); give a URDF file")
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_CLOEXEC", 0))
        with os.fdopen(fd, "rb") as file:
            info = os.fstat(file.fileno())
            if not stat.S_ISREG(info.st_mode):  # replaced between the two looks
                raise ModelBuildError(source, f"not a regular file ({_kind(info.st_mode)})")
            size = info.st_size
            if size <= MAX_URDF_BYTES:
                data = file.read(MAX_URDF_BYTES + 1)
                size = len(data)
    except OSError as error:
        raise ModelBuildError(source, str(error)) from None
    if size > MAX_URDF_BYTES:
        raise ModelLimitError(source, "the file", size / 2**20, MAX_URDF_BYTES / 2**20, "MiB")
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as error:
        raise ModelBuildError(
            source, f"not UTF-8 text (byte {error.start} is {data[error.start]:#04x})"
        ) from None


def _kind(mode: int) -> str:
    kinds = [
        (stat.S_ISDIR, "a directory"),
        (stat.S_ISFIFO, "a FIFO"),
        (stat.S_ISCHR, "a character device"),
        (stat.S_ISBLK, "a block device"),
        (stat.S_ISSOCK, "a socket"),
    ]
    return next((text for test, text in kinds if test(mode)), "not a file")


class _RefusedError(Exception):
    """Raised inside expat's callbacks; turned into a ModelBuildError by parse_urdf."""


def parse_urdf(text: str, source: str) -> ET.Element:
    """The URDF's root element, read without namespaces as urdfdom reads it.

    Raises
    ------
    ModelBuildError
        If the text is not XML (the message gives the line and column), has a DOCTYPE or a
        processing instruction, nests elements deeper than :data:`MAX_XML_DEPTH`, or its
        root is not ``<robot>``.
    ModelLimitError
        If it is longer than :data:`MAX_URDF_BYTES` or has more than :data:`MAX_ELEMENTS`
        elements.
    """
    if len(text) > MAX_URDF_BYTES:
        raise ModelLimitError(source, "the text", len(text) / 2**20, MAX_URDF_BYTES / 2**20, "MiB")
    builder = ET.TreeBuilder()
    parser = expat.ParserCreate()  # no namespace_separator: "a:link" stays "a:link"
    depth = count = 0

    def start(tag: str, attributes: dict[str, str]) -> None:
        nonlocal depth, count
        depth, count = depth + 1, count + 1
        if count > MAX_ELEMENTS:
            what = f"the number of XML elements, counted until line {parser.CurrentLineNumber},"
            raise ModelLimitError(source, what, count, MAX_ELEMENTS)
        if depth > MAX_XML_DEPTH:
            raise _RefusedError(f"elements nested deeper than {MAX_XML_DEPTH} (<{tag}>)")
        builder.start(tag, attributes)

    def end(tag: str) -> None:
        nonlocal depth
        depth -= 1
        builder.end(tag)

    def doctype(name: str, *_: object) -> None:
        raise _RefusedError(f"a DOCTYPE (<!DOCTYPE {name} ...>); a URDF has no DTD or entities")

    def instruction(target: str, _data: str) -> None:
        raise _RefusedError(f"a processing instruction (<?{target} ...?>); remove it")

    parser.StartElementHandler = start
    parser.EndElementHandler = end
    parser.StartDoctypeDeclHandler = doctype
    parser.ProcessingInstructionHandler = instruction
    try:
        parser.Parse(text, True)
    except expat.ExpatError as error:
        what = expat.errors.messages[error.code]
        raise ModelBuildError(
            source, f"not valid XML at line {error.lineno}, column {error.offset + 1} ({what})"
        ) from None
    except _RefusedError as refused:
        line, column = parser.CurrentLineNumber, parser.CurrentColumnNumber + 1
        raise ModelBuildError(source, f"line {line}, column {column} has {refused}") from None
    root = builder.close()
    if root.tag != "robot":
        raise ModelBuildError(source, f"the root element is <{root.tag}>, not <robot>")
    return root


def canonical_text(root: ET.Element) -> str:
    """The checked tree written out as XML: the document Pinocchio is given.

    Written from the tree, it has no comments, no DOCTYPE, and attributes as expat read them
    (whitespace normalised), so urdfdom reads the numbers :func:`check_urdf` checked.
    """
    return ET.tostring(root, encoding="unicode")


def _numbers(
    element: ET.Element, attribute: str, what: str, source: str, count: int | None = None
) -> list[float]:
    """An attribute's numbers as urdfdom reads them (split at spaces), checked to be finite."""
    text = element.get(attribute)
    if text is None:
        return []
    pieces = [p for p in text.split(" ") if p] if count != 1 else [text]
    unread = [p for p in pieces if not _NUMBER.fullmatch(p)]
    if unread:
        if all(p.strip().lower().lstrip("+-") in ("nan", "inf", "infinity") for p in unread):
            raise ModelBuildError(source, f"{what} {attribute}={text!r} is not finite")
        raise ModelBuildError(source, f"{what} {attribute}={text!r} is not a number")
    values = [float(p) for p in pieces]
    if not all(math.isfinite(v) for v in values):
        raise ModelBuildError(source, f"{what} {attribute}={text!r} is not finite")
    if count is not None and len(values) != count:
        raise ModelBuildError(
            source, f"{what} {attribute}={text!r} has {len(values)} numbers, not {count}"
        )
    return values


def _bounded(
    element: ET.Element,
    attribute: str,
    what: str,
    source: str,
    limit: tuple[float, str],
    count: int = 1,
) -> list[float]:
    """:func:`_numbers`, each at most ``limit`` (a bound and its unit) in magnitude."""
    values = _numbers(element, attribute, what, source, count)
    bound, unit = limit
    for value in values:
        if abs(value) > bound:
            text = element.get(attribute)
            raise ModelLimitError(
                source, f"{what} {attribute}={text!r}", value, bound, unit, signed=True
            )
    return values


_LENGTH = (MAX_LENGTH_M, "m")
_ANGLE = (MAX_ANGLE_RAD, "rad")
_SCALE = (MAX_SCALE, "")
_OTHER = (MAX_OTHER, "")
# The numbers urdfdom reads in a link's elements, by tag: attribute, bound, count.
_LINK_NUMBERS: dict[str, tuple[tuple[str, tuple[float, str], int], ...]] = {
    "origin": (("xyz", _LENGTH, 3), ("rpy", _ANGLE, 3)),
    "box": (("size", _LENGTH, 3),),
    "cylinder": (("radius", _LENGTH, 1), ("length", _LENGTH, 1)),
    "capsule": (("radius", _LENGTH, 1), ("length", _LENGTH, 1)),
    "sphere": (("radius", _LENGTH, 1),),
    "mesh": (("scale", _SCALE, 3),),
}
_JOINT_NUMBERS: dict[str, tuple[tuple[str, tuple[float, str], int], ...]] = {
    "origin": _LINK_NUMBERS["origin"],
    "safety_controller": tuple(
        (key, _OTHER, 1)
        for key in ("soft_lower_limit", "soft_upper_limit", "k_position", "k_velocity")
    ),
    "calibration": tuple((key, _OTHER, 1) for key in ("rising", "falling", "reference_position")),
    "dynamics": (("damping", _OTHER, 1), ("friction", _OTHER, 1)),
}


def _check_shapes(
    element: ET.Element,
    rules: dict[str, tuple[tuple[str, tuple[float, str], int], ...]],
    what: str,
    source: str,
) -> None:
    for item in element.iter():
        for attribute, limit, count in rules.get(item.tag, ()):
            _bounded(item, attribute, f"{what}: {item.tag}", source, limit, count)
        if item.tag == "color":
            _check_color(item, f"{what}: color", source)


def _check_color(color: ET.Element, what: str, source: str) -> None:
    rgba = _numbers(color, "rgba", what, source, 4)
    if any(not 0.0 <= v <= 1.0 for v in rgba):
        raise ModelBuildError(
            source, f"{what} rgba={color.get('rgba')!r} is outside [0, 1]; give 4 numbers in it"
        )


def _check_link(link: ET.Element, source: str) -> None:
    name = link.get("name", "?")
    what = f"link {name}"
    _check_shapes(link, _LINK_NUMBERS, what, source)
    inertial = link.find("inertial")
    if inertial is None:
        return
    mass = inertial.find("mass")
    if mass is not None:
        values = _bounded(mass, "value", f"{what}: mass", source, (MAX_MASS_KG, "kg"))
        value = values[0] if values else 0.0
        if value < 0:
            raise ModelBuildError(
                source, f"link {name} has a negative mass ({value:g} kg); masses are >= 0"
            )
    inertia = inertial.find("inertia")
    if inertia is not None:
        limit = (MAX_INERTIA_KGM2, "kg·m²")
        diagonal = [
            (_bounded(inertia, key, f"{what}: inertia", source, limit) or [0.0])[0]
            for key in ("ixx", "iyy", "izz")
        ]
        for key in ("ixy", "ixz", "iyz"):
            _bounded(inertia, key, f"{what}: inertia", source, limit)
        if min(diagonal) < 0:
            raise ModelBuildError(
                source, f"link {name} has a negative moment of inertia {diagonal} (kg·m²)"
            )


def _check_joint(joint: ET.Element, source: str) -> None:
    name, kind = joint.get("name", "?"), joint.get("type", "?")
    what = f"joint {name}"
    position = _LENGTH if kind == "prismatic" else _ANGLE
    _check_shapes(joint, _JOINT_NUMBERS, what, source)
    for axis in joint.findall("axis"):
        xyz = _bounded(axis, "xyz", f"{what}: axis", source, _SCALE, 3)
        if xyz and kind in _DRIVEN and math.hypot(*xyz) < _MIN_AXIS:
            raise ModelBuildError(source, f"{what} has a zero axis; give a direction")
    for mimic in joint.findall("mimic"):
        _bounded(mimic, "multiplier", f"{what}: mimic", source, _SCALE)
        _bounded(mimic, "offset", f"{what}: mimic", source, position)
    limit = joint.find("limit")
    if limit is None:
        return
    bounds = {"effort": _OTHER, "velocity": _OTHER}
    if kind in ("revolute", "prismatic"):  # urdfdom ignores the others' positions
        bounds |= {"lower": position, "upper": position}
    values = {
        key: _bounded(limit, key, f"{what}: limit", source, bounds.get(key, (math.inf, "")))
        for key in ("lower", "upper", "effort", "velocity")
    }
    for key in ("effort", "velocity"):
        if values[key] and values[key][0] < 0:
            raise ModelBuildError(
                source, f"{what} has a negative {key} limit ({values[key][0]:g}); limits are >= 0"
            )
    lower, upper = values["lower"], values["upper"]
    if kind in ("revolute", "prismatic") and lower and upper and lower[0] > upper[0]:
        raise ModelBuildError(
            source, f"{what} has lower limit {lower[0]:g} above its upper limit {upper[0]:g}"
        )


def _check_names(root: ET.Element, source: str) -> None:
    """No control character (a newline, an escape) in a name: each message is one line."""
    for element in root.iter():
        for key in _NAMED:
            value = element.get(key)
            if value is not None and any(unicodedata.category(c) == "Cc" for c in value):
                raise ModelBuildError(
                    source,
                    f"<{element.tag}> {key}={value!r} has a control character; names are "
                    "printable text",
                )


def _check_tree(root: ET.Element, source: str) -> None:
    """Links, joints, driven joints and chains within the limits; one parent a link, no loop."""
    links, joints = root.findall("link"), root.findall("joint")
    for kind, elements in (("links", links), ("joints", joints)):
        if len(elements) > MAX_LINKS:
            raise ModelLimitError(source, f"the number of {kind}", len(elements), MAX_LINKS)
    driven = [j for j in joints if j.get("type") in _DRIVEN and j.find("mimic") is None]
    if len(driven) > MAX_DRIVEN_JOINTS:
        raise ModelLimitError(source, "the number of driven joints", len(driven), MAX_DRIVEN_JOINTS)
    parent_of: dict[str, tuple[str, str]] = {}
    for joint in joints:
        parent, child = joint.find("parent"), joint.find("child")
        if parent is None or child is None:
            continue  # urdfdom's own error names it
        name, child_link = joint.get("name", "?"), child.get("link", "")
        if child_link in parent_of:
            raise ModelBuildError(
                source,
                f"link {child_link} is the child of joints {parent_of[child_link][1]} and "
                f"{name}; a URDF is a tree, each link has one parent joint",
            )
        parent_of[child_link] = (parent.get("link", ""), name)
    depth: dict[str, int] = {}
    for start in parent_of:
        chain, seen, link = [], set(), start
        while link in parent_of and link not in depth:
            if link in seen:
                raise ModelBuildError(source, f"the joints form a loop through link {link}")
            chain.append(link)
            seen.add(link)
            link = parent_of[link][0]
        below = depth.get(link, 0)
        for k, name in enumerate(reversed(chain), start=1):
            depth[name] = below + k
        if depth[start] > MAX_CHAIN_DEPTH:
            raise ModelLimitError(
                source,
                f"the chain of joints from the root to link {start}",
                depth[start],
                MAX_CHAIN_DEPTH,
                "joints",
            )


def check_urdf(text: str, source: str) -> ET.Element:
    """Check a URDF before Pinocchio reads it; return its root element.

    Refuses what :func:`parse_urdf` refuses; control characters in names; trees past
    :data:`MAX_LINKS`, :data:`MAX_DRIVEN_JOINTS` or :data:`MAX_CHAIN_DEPTH`, links with two
    parents and loops; numbers urdfdom would read otherwise or not at all, non-finite ones
    and ones past the module's bounds (in origins, axes, shapes, colours, masses, inertias,
    limits, mimic rules, dynamics); negative masses, moments of inertia, efforts and
    velocities, zero joint axes and lower limits above upper ones. Give Pinocchio
    :func:`canonical_text` of the returned root.

    Raises
    ------
    ModelBuildError
        One line naming the link or joint and the value.
    ModelLimitError
        For a tree or a number past a limit (a :class:`ModelBuildError` too).
    """
    root = parse_urdf(text, source)
    _check_tree(root, source)
    _check_names(root, source)
    for material in root.findall("material"):
        for color in material.findall("color"):
            _check_color(color, f"material {material.get('name', '?')}: color", source)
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
        if name in depth:  # a loop, in a tree check_urdf has not seen
            continue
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
