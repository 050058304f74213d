"""The config schema: every table and key a config may hold, its kind, unit and meaning.

`rrp_pin.config.parse` reads configs against it; ``docs/usage.md`` documents it (a test
keeps the two equal).
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["SCHEMA", "KeySpec"]


@dataclass(frozen=True)
class KeySpec:
    """One config key: its kind, unit and what it means.

    Attributes
    ----------
    kind
        ``"number"``, ``"vector"`` (three numbers), ``"string"``, ``"numbers"`` or
        ``"strings"`` (lists of any length), ``"points"`` (a non-empty list of vectors),
        ``"rows"`` (a non-empty list of lists of numbers), ``"limit"`` (a number, or a
        list of numbers: one per joint).
    unit
        SI unit of the value.
    field
        The [`Case`][rrp_pin.Case] (or [`ArmParams`][rrp_pin.ArmParams]) field
        it fills.
    doc
        One-line meaning.
    """

    kind: str
    unit: str
    field: str
    doc: str


SCHEMA: dict[str, dict[str, KeySpec]] = {
    "arm": {
        "d1": KeySpec("number", "m", "d1", "height of R2 above the base point O"),
        "s3_max": KeySpec("number", "m", "s3_max", "upper end of the stroke, length of link 3"),
        "a2": KeySpec("number", "m", "a2", "length of link 2, lower end of the stroke"),
        "m1": KeySpec("number", "kg", "m1", "mass of link 1"),
        "m2": KeySpec("number", "kg", "m2", "mass of link 2"),
        "m3": KeySpec("number", "kg", "m3", "mass of link 3"),
    },
    "load": {
        "force": KeySpec(
            "vector", "N", "force_world", "force on the arm at the tip, world axes (robot: 0)"
        ),
        "gravity": KeySpec("vector", "m/s^2", "gravity_world", "gravity acceleration, world axes"),
        "moment": KeySpec(
            "vector", "N·m", "moment_world", "moment on the arm's tip link, world axes"
        ),
        "payload_mass": KeySpec(
            "number", "kg", "payload_mass_kg", "mass rigidly held at the tip (default 0)"
        ),
        "payload_com": KeySpec(
            "vector", "m", "payload_com_m", "its centre, tip frame's axes, from the tip point"
        ),
        "payload_inertia": KeySpec(
            "numbers",
            "kg·m²",
            "payload_inertia_kgm2",
            "[Ixx, Iyy, Izz, Ixy, Ixz, Iyz] about its centre, tip frame's axes",
        ),
    },
    "path": {
        "start": KeySpec("vector", "m", "start_m", "path start; default: the home tip position"),
        "end": KeySpec(
            "vector", "m", "end_m", "path end; RRP arm's default: start + the seed's move"
        ),
        "move": KeySpec("vector", "m", "move_m", "path end relative to the start, instead of end"),
        "via": KeySpec("points", "m", "via_m", "points between start and end, a stop at each"),
        "orientation": KeySpec(
            "string", "", "orientation", '"hold" the tool\'s start orientation, or "free"'
        ),
        "kind": KeySpec("string", "", "kind", '"line" (default) or "joint": a joint-space move'),
        "q_end": KeySpec("numbers", "rad or m", "q_end", "joint move: its end, every joint"),
        "via_q": KeySpec("rows", "rad or m", "via_q", "joint move: points between, a stop at each"),
    },
    "profile": {
        "v_max": KeySpec("number", "m/s", "v_max_mps", "speed limit of the tip"),
        "a_max": KeySpec("number", "m/s^2", "a_max_mps2", "acceleration limit of the tip"),
        "rate": KeySpec("number", "Hz", "rate_hz", "sampling rate"),
        "dwell": KeySpec("number", "s", "dwell_s", "rest at each via point (default 0)"),
        "qd_max": KeySpec(
            "limit", "rad/s or m/s", "qd_max", "joint move: velocity limit, one or per joint"
        ),
        "qdd_max": KeySpec(
            "limit",
            "rad/s^2 or m/s^2",
            "qdd_max",
            "joint move: acceleration limit, one or per joint",
        ),
    },
    "robot": {
        "urdf": KeySpec("string", "", "urdf", "path of a URDF file (relative to the config)"),
        "example_robot_data": KeySpec(
            "string", "", "example_robot_data", "name of a robot of example-robot-data"
        ),
        "tip_frame": KeySpec("string", "", "tip_frame", "the frame that follows the path"),
        "q_start": KeySpec("numbers", "rad or m", "q_start", "start configuration, every joint"),
        "locked_joints": KeySpec("strings", "", "locked_joints", "joints held at q_start"),
        "tip_offset": KeySpec("vector", "m", "tip_offset", "tip point in the tip frame's axes"),
        "package_dirs": KeySpec(
            "strings", "", "package_dirs", "where package:// meshes are found (relative: config)"
        ),
    },
    "limits": {
        "effort": KeySpec(
            "numbers", "N·m or N", "effort_limits", "effort limit per joint; default: URDF"
        ),
    },
    "trajectory": {
        "file": KeySpec(
            "string", "", "trajectory_file", "CSV of t_s and joint columns, instead of [path]"
        ),
    },
}
"""Every table and key a config may hold."""
