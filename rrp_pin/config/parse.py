"""Read a TOML config into a [`Case`][rrp_pin.Case] (CONTRACT's schema).

With the RRP arm every key is optional and takes the seed case's value when missing; a
config with ``[robot]`` takes none of the seed's load and path (its force defaults to
zero, and it needs ``[path] end`` or ``[path] move``). An unknown table or key, a wrong
type, a vector of the wrong length or an out-of-range value is an error that names the
key as ``[table] key``. Only a regular file of at most `MAX_CONFIG_BYTES` is read.
"""

from __future__ import annotations

import difflib
import os
import stat
import tomllib
from dataclasses import dataclass
from pathlib import Path

from rrp_pin._validate import is_real_number, to_float
from rrp_pin.config.case import Case
from rrp_pin.config.schema import SCHEMA, KeySpec
from rrp_pin.errors import MAX_VALUE_CHARS, ConfigError, InvalidValueError, abbreviate
from rrp_pin.motion.motion import Motion
from rrp_pin.robot.robot import RobotSpec
from rrp_pin.rrp.arm import ArmParams

__all__ = [
    "CONFIG_FILE",
    "MAX_CONFIG_BYTES",
    "SCHEMA",
    "KeySpec",
    "TextFile",
    "case_as_config",
    "load_config",
    "parse_config",
    "read_text",
]

MAX_CONFIG_BYTES = 1 << 20
"""Largest config file read [bytes] (1 MiB; the seed's config is a few hundred)."""


_ERROR_NAMES = {key: f"[{table}] {key}" for table, keys in SCHEMA.items() for key in keys}
"""Config name of each value name the case's own checks use."""


def _suggest(word: str, choices: list[str]) -> str:
    close = difflib.get_close_matches(word[:100], choices, n=1, cutoff=0.5)
    return f"did you mean {close[0]!r}? " if close else ""


_is_number = is_real_number


def _short(name: str) -> str:
    """A table name for a message, cut as `abbreviate` cuts values."""
    return abbreviate(name)[1:-1] if len(repr(name)) <= MAX_VALUE_CHARS else abbreviate(name)[1:]


def _check_type(name: str, spec: KeySpec, value: object) -> object:
    if spec.kind == "number":
        if not _is_number(value):
            raise InvalidValueError(name, value, f"a number in {spec.unit}")
        return to_float(name, value)
    if spec.kind == "string":
        if not isinstance(value, str):
            raise InvalidValueError(name, value, "a string in quotes")
        return value
    if spec.kind in ("numbers", "strings"):
        check = _is_number if spec.kind == "numbers" else (lambda v: isinstance(v, str))
        what = f"numbers in {spec.unit}" if spec.kind == "numbers" else "strings in quotes"
        if not isinstance(value, list) or not all(check(v) for v in value):
            raise InvalidValueError(name, value, f"a list of {what}")
        return tuple(to_float(name, v) if spec.kind == "numbers" else v for v in value)
    if spec.kind == "points":
        return _check_points(name, spec, value)
    if spec.kind == "rows":
        return _check_rows(name, spec, value)
    if spec.kind == "limit":
        if _is_number(value):
            return to_float(name, value)
        if not isinstance(value, list) or not value or not all(_is_number(v) for v in value):
            raise InvalidValueError(
                name, value, f"a number in {spec.unit}, or a list of them: one per joint"
            )
        return tuple(to_float(name, v) for v in value)
    return _check_vector(name, spec, value)


def _check_rows(name: str, spec: KeySpec, value: object) -> tuple[tuple[float, ...], ...]:
    expected = f"a list of joint points [[q1, q2, ...], ...] in {spec.unit}"
    if not isinstance(value, list) or not value:
        raise InvalidValueError(name, value, expected)
    if not all(isinstance(v, list) for v in value):
        raise InvalidValueError(
            name, value, expected, "one point is written [[q1, q2, ...]], with two brackets"
        )
    rows = []
    for i, row in enumerate(value):
        if not row or not all(_is_number(v) for v in row):
            raise InvalidValueError(f"{name}[{i}]", row, f"a list of numbers in {spec.unit}")
        rows.append(tuple(to_float(f"{name}[{i}]", v) for v in row))
    return tuple(rows)


def _check_points(name: str, spec: KeySpec, value: object) -> tuple[tuple[float, ...], ...]:
    expected = f"a list of points [[x, y, z], ...] in {spec.unit}"
    if not isinstance(value, list):
        raise InvalidValueError(name, value, expected)
    if not value:
        raise InvalidValueError(
            name, value, expected, "it is empty: leave the key out for a single straight move"
        )
    if not all(isinstance(v, list) for v in value):
        raise InvalidValueError(
            name, value, expected, "one point is written [[x, y, z]], with two brackets"
        )
    vector = KeySpec("vector", spec.unit, spec.field, spec.doc)
    return tuple(_check_vector(f"{name}[{i}]", vector, v) for i, v in enumerate(value))


def _check_vector(name: str, spec: KeySpec, value: object) -> tuple[float, ...]:
    expected = f"a vector of 3 numbers [x, y, z] in {spec.unit}"
    key = name.split()[-1]
    if _is_number(value):
        raise InvalidValueError(
            name, value, expected, f"a single number is not a vector: write {key} = [x, y, z]"
        )
    if not isinstance(value, list):
        raise InvalidValueError(name, value, expected)
    if len(value) != 3:
        raise InvalidValueError(name, value, expected, f"it has {len(value)}")
    if not all(_is_number(v) for v in value):
        raise InvalidValueError(name, value, expected, "every element must be a number")
    return tuple(to_float(name, v) for v in value)


def _relative(path: str, source: str) -> str:
    """A path in a config read from ``source``: relative to the config's folder."""
    if source == "config" or Path(path).is_absolute():
        return path
    return str(Path(source).parent / path)


def _robot_paths(values: dict[str, object], source: str) -> dict[str, object]:
    """Relative ``urdf`` and ``package_dirs`` paths are relative to the config's folder."""
    if source == "config":
        return values

    def relative(path: str) -> str:
        return _relative(path, source)

    urdf = values.get("urdf")
    if isinstance(urdf, str):
        values = {**values, "urdf": relative(urdf)}
    dirs = values.get("package_dirs")
    if isinstance(dirs, tuple):
        values = {**values, "package_dirs": tuple(relative(d) for d in dirs)}
    return values


def parse_config(data: dict[str, object], source: str = "config") -> Case:
    """Turn a parsed TOML document into a case.

    Parameters
    ----------
    data
        The document, as `tomllib.loads` returns it.
    source
        Where it came from, for messages.

    Raises
    ------
    ConfigError
        For an unknown table or key.
    InvalidValueError
        For a value of the wrong type, length or range (named ``[table] key``).
    """
    if not isinstance(data, dict):
        raise InvalidValueError("config", data, "a dict of tables, as tomllib.loads returns")
    arm_values: dict[str, float] = {}
    robot_values: dict[str, object] = {}
    case_values: dict[str, object] = {}
    if "arm" in data and "robot" in data:
        raise ConfigError(
            source, "both [arm] and [robot]", "give [arm] for the RRP arm or [robot] for another"
        )
    for table, content in data.items():
        if table not in SCHEMA:
            raise ConfigError(
                source,
                f"unknown table [{_short(table)}]",
                _suggest(table, list(SCHEMA)) + "valid tables: " + ", ".join(SCHEMA),
            )
        if not isinstance(content, dict):
            raise InvalidValueError(table, content, f"a table [{table}] with keys")
        for key, value in content.items():
            keys = SCHEMA[table]
            if key not in keys:
                raise ConfigError(
                    source,
                    f"unknown key {abbreviate(key)} in [{table}]",
                    _suggest(key, list(keys)) + f"valid keys in [{table}]: " + ", ".join(keys),
                )
            spec = keys[key]
            checked = _check_type(f"[{table}] {key}", spec, value)
            target = {"arm": arm_values, "robot": robot_values}.get(table, case_values)
            target[spec.field] = checked
    if "robot" in data:
        robot_values = _robot_paths(robot_values, source)
    if case_values.get("kind") == "trajectory":
        raise InvalidValueError(
            "[path] kind",
            "trajectory",
            '"line" or "joint"',
            'a trajectory comes from a file: [trajectory] file = "traj.csv", without [path]',
        )
    if "trajectory" in data:
        if "path" in data:
            raise ConfigError(
                source,
                "both [path] and [trajectory]",
                "a trajectory's rows are the motion: give [path] or [trajectory], not both",
            )
        if "file" not in data["trajectory"]:  # type: ignore[operator]
            raise ConfigError(
                source, "[trajectory] has no file", 'add [trajectory] file = "traj.csv"'
            )
        case_values["kind"] = "trajectory"
        case_values["trajectory_file"] = _relative(str(case_values["trajectory_file"]), source)
    try:
        arm = RobotSpec(**robot_values) if "robot" in data else ArmParams(**arm_values)  # type: ignore[arg-type]
        kind = case_values.get("kind", "line")
        if kind == "line":
            _check_path_end(data.get("path", {}), robot="robot" in data, source=source)
        return Case(arm=arm, **case_values)  # type: ignore[arg-type]
    except InvalidValueError as error:
        raise InvalidValueError(
            _config_name(error.name), error.value, error.expected, error.hint
        ) from None


def _check_path_end(path: dict[str, object], *, robot: bool, source: str) -> None:
    """A robot's path needs ``end`` or ``move``; no path takes both."""
    if "end" in path and "move" in path:
        raise ConfigError(
            source,
            "[path] end and [path] move are both given",
            "give one: end is the end point, move the end relative to the start",
        )
    if robot and "end" not in path and "move" not in path:
        raise ConfigError(
            source,
            "a [robot] path needs an end, and [path] has no end or move",
            "add [path] end = [x, y, z] (m, world axes) or [path] move = [dx, dy, dz] "
            "(m, from the start); a robot takes no seed move",
        )


def _config_name(name: str) -> str:
    """``[table] key`` for a value name of the case's checks (``via[1]``: ``[path] via[1]``)."""
    key, bracket, index = name.partition("[")
    if key in _ERROR_NAMES:
        return _ERROR_NAMES[key] + bracket + index
    return name


def _kind(mode: int) -> str:
    """What a file that is not a regular file is, for messages."""
    for test, kind in (
        (stat.S_ISDIR, "a folder"),
        (stat.S_ISFIFO, "a FIFO (named pipe)"),
        (stat.S_ISCHR, "a character device"),
        (stat.S_ISBLK, "a block device"),
        (stat.S_ISSOCK, "a socket"),
    ):
        if test(mode):
            return kind
    return "not a regular file"


@dataclass(frozen=True)
class TextFile:
    """A kind of text file a user gives, for `read_text` and its messages.

    Attributes
    ----------
    kind
        What it is (``"config"``).
    format
        Its format (``"TOML"``).
    max_bytes
        Its largest size [bytes], and that size in words (``"1 MiB"``).
    """

    kind: str
    format: str
    max_bytes: int
    max_words: str

    def not_regular(self, source: str, mode: int) -> ConfigError:
        """The error for a path that is not a regular file."""
        return ConfigError(
            source,
            f"{_kind(mode)}, not a regular file",
            f"give the path of a {self.format} {self.kind} file",
        )

    def too_big(self, source: str, size: str) -> ConfigError:
        """The error for a file larger than ``max_bytes``."""
        return ConfigError(
            source,
            f"{size} bytes, more than a {self.kind} may have ({self.max_bytes} bytes, "
            f"{self.max_words})",
            f"give a {self.format} {self.kind} file of at most {self.max_words}",
        )


CONFIG_FILE = TextFile("config", "TOML", MAX_CONFIG_BYTES, "1 MiB")
"""A config file."""


def read_text(source: str, path: str | os.PathLike[str], file: TextFile = CONFIG_FILE) -> str:
    """The text of a regular file of at most ``file.max_bytes``, with universal newlines.

    It is stat-ed before it is opened (a FIFO or a device is never opened) and opened
    without blocking (should a FIFO take its place in between, the open returns and the
    second check refuses it).

    Raises
    ------
    ConfigError
        If it is missing, unreadable, not a regular file, too large or not UTF-8.
    """
    try:
        mode = os.stat(path).st_mode
        if not stat.S_ISREG(mode):
            raise file.not_regular(source, mode)
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_CLOEXEC", 0))
        with os.fdopen(fd, "rb") as opened:
            info = os.fstat(opened.fileno())
            if not stat.S_ISREG(info.st_mode):
                raise file.not_regular(source, info.st_mode)
            if info.st_size > file.max_bytes:
                raise file.too_big(source, str(info.st_size))
            raw = opened.read(file.max_bytes + 1)
    except FileNotFoundError:
        raise ConfigError(
            source, f"{file.kind} file not found", f"give the path of a {file.format} file"
        ) from None
    except OSError as error:
        reason = error.strerror or type(error).__name__
        raise ConfigError(
            source, f"cannot read it ({reason})", f"give a readable UTF-8 {file.format} file"
        ) from None
    if len(raw) > file.max_bytes:  # it grew since the fstat
        raise file.too_big(source, "more than " + str(file.max_bytes))
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as error:
        raise ConfigError(
            source, f"cannot read it ({error})", f"give a readable UTF-8 {file.format} file"
        ) from None
    return text.replace("\r\n", "\n").replace("\r", "\n")  # as a text-mode read


def load_config(path: str | os.PathLike[str]) -> Case:
    """Read a TOML config file into a case.

    Only a regular file of at most `MAX_CONFIG_BYTES` (1 MiB) is read: a folder,
    FIFO or device (``/dev/zero``) is refused before it is opened.

    Raises
    ------
    ConfigError
        If the file is missing, unreadable, not a regular file, too large, not TOML
        (nesting too deep included), has an unknown key, or is a robot's without a path
        end.
    InvalidValueError
        For a bad value, or if ``path`` is not a path.
    """
    if not isinstance(path, str | os.PathLike):
        raise InvalidValueError("config path", path, "the path of a TOML file (str or Path)")
    source = str(path)
    text = read_text(source, path)
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as error:
        raise ConfigError(source, f"not valid TOML ({error})", "fix the syntax there") from None
    except RecursionError:
        raise ConfigError(
            source, "not valid TOML here: arrays or tables nested too deep", "flatten them"
        ) from None
    except ValueError as error:  # e.g. an integer of more digits than Python converts (4300)
        if "digits" not in str(error):
            raise ConfigError(source, f"not valid TOML ({error})", "fix the value there") from None
        raise ConfigError(
            source,
            "an integer with thousands of digits",
            "write numbers below 1.8e308 in size, in SI units",
        ) from None
    return parse_config(data, source)


def case_as_config(case: Case, task: Motion | None = None) -> dict[str, dict[str, object]]:
    """The config (CONTRACT's schema, SI units) that `parse_config` turns into ``case``.

    Keys whose value is a default behaviour (``None``: no start point, the URDF's effort
    limits; no via points) are left out, as in a config that does not give them; a URDF
    path is made absolute.

    Parameters
    ----------
    case
        The case.
    task
        Its resolved motion: when it is a line's [`Task`][rrp_pin.Task], ``[path] start``
        and ``end`` are its first and last points (so that a robot's start, found from
        ``q_start``, is explicit too).
    """
    if task is not None and task.kind != "line":
        task = None
    arm_table = case.arm.config_table
    out: dict[str, dict[str, object]] = {}
    for table, keys in SCHEMA.items():
        if table in ("arm", "robot") and table != arm_table:
            continue
        source = case.arm if table == arm_table else case
        values: dict[str, object] = {}
        for key, spec in keys.items():
            value = getattr(source, spec.field)
            if task is not None and spec.field in ("start_m", "end_m"):
                value = task.points_m[0 if spec.field == "start_m" else -1].tolist()  # type: ignore[attr-defined]
            if key == "kind" and value != "joint":
                value = None  # a line is the default, a trajectory is its own table
            if key in ("urdf", "file") and value is not None:
                value = str(Path(value).resolve())  # the config may be read from elsewhere
            if key == "package_dirs":
                value = [str(Path(d).resolve()) for d in value] or None
            if key in ("via", "via_q"):
                value = [list(point) for point in value] or None
            if key == "move" and (task is not None or case.end_m is not None):
                value = None  # the end is explicit
            if key.startswith("payload") and case.payload is None:
                value = None  # no payload
            if value is not None:
                values[key] = list(value) if isinstance(value, tuple) else value
        if values:
            out[table] = values
    return out
