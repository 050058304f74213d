"""Read a trajectory CSV (CONTRACT, "Motions beyond the straight line") into a trajectory.

The header names the columns: ``t_s``, one ``<joint>_rad`` (revolute) or ``<joint>_m``
(prismatic) per driven joint, as in ``reactions.csv``, and optionally, for every joint or
for none, ``qd_<joint>_radps`` / ``_mps`` and ``qdd_<joint>_radps2`` / ``_mps2``; the
columns may come in any order. Each further line is a row: a sample of the motion. Only a
regular UTF-8 file of at most `MAX_TRAJECTORY_BYTES` and `MAX_TRAJECTORY_ROWS` rows is
read, and every problem (an unknown or missing column, a cell that is not a finite number,
a row of the wrong length, times that do not increase) is a
[`ConfigError`][rrp_pin.ConfigError] that names the file, the line and the column.
"""

from __future__ import annotations

import difflib
import os
from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

from rrp_pin.config.parse import TextFile, read_text
from rrp_pin.errors import ConfigError, InvalidValueError, abbreviate
from rrp_pin.motion.trajectory import Trajectory

__all__ = ["MAX_TRAJECTORY_BYTES", "MAX_TRAJECTORY_ROWS", "read_trajectory", "trajectory_columns"]

Array = NDArray[np.float64]

MAX_TRAJECTORY_BYTES = 256 << 20
"""Largest trajectory file read [bytes] (256 MiB: some 10^6 rows of a 6-joint robot)."""
MAX_TRAJECTORY_ROWS = 1_000_000
"""Most rows a trajectory file may have, as many as a run's samples."""

_FILE = TextFile("trajectory", "CSV", MAX_TRAJECTORY_BYTES, "256 MiB")


def trajectory_columns(
    joint_names: Sequence[str], prismatic: Sequence[bool]
) -> tuple[list[str], list[str], list[str]]:
    """The column names of the joints' values, velocities and accelerations, in order."""
    q = [f"{n}_{'m' if p else 'rad'}" for n, p in zip(joint_names, prismatic, strict=True)]
    qd = [f"qd_{n}_{'mps' if p else 'radps'}" for n, p in zip(joint_names, prismatic, strict=True)]
    qdd = [
        f"qdd_{n}_{'mps2' if p else 'radps2'}" for n, p in zip(joint_names, prismatic, strict=True)
    ]
    return q, qd, qdd


def read_trajectory(
    path: str | os.PathLike[str], joint_names: Sequence[str], prismatic: Sequence[bool]
) -> Trajectory:
    """The trajectory in the CSV file ``path`` of a robot with these driven joints.

    Parameters
    ----------
    path
        The file.
    joint_names, prismatic
        The robot's driven joints and, for each, whether it is prismatic.

    Raises
    ------
    ConfigError
        If the file cannot be read, its header lacks ``t_s`` or a joint's column, has an
        unknown or repeated column or only some of the rate columns, a row has the wrong
        number of cells or a cell that is not a finite number, the times do not increase
        strictly, or it has too few or too many rows.
    """
    source = str(path)
    lines = read_text(source, path, _FILE).split("\n")
    header = [cell.strip() for cell in lines[0].split(",")]
    q_names, qd_names, qdd_names = trajectory_columns(joint_names, prismatic)
    index = _header_index(source, header, ["t_s", *q_names, *qd_names, *qdd_names])
    for needed in ("t_s", *q_names):
        if needed not in index:
            raise ConfigError(
                source,
                f"no column {needed} in the header (line 1)",
                f"give t_s and one column per joint: {', '.join(q_names)}",
            )
    for names, what in ((qd_names, "velocity"), (qdd_names, "acceleration")):
        given = [n for n in names if n in index]
        if given and len(given) < len(names):
            missing = next(n for n in names if n not in index)
            raise ConfigError(
                source,
                f"no column {missing}, where other joints have their {what}",
                f"give a {what} column for every joint, or for none (a spline then)",
            )
    table = _numbers(source, lines[1:], len(header))
    rows = table.shape[0]
    if rows > MAX_TRAJECTORY_ROWS:
        raise ConfigError(
            source,
            f"{rows} rows, more than a trajectory may have ({MAX_TRAJECTORY_ROWS})",
            "split it into several runs",
        )

    def columns(names: list[str]) -> Array | None:
        if not names or names[0] not in index:
            return None
        return table[:, [index[n] for n in names]]

    try:
        return Trajectory(
            table[:, index["t_s"]], columns(q_names), columns(qd_names), columns(qdd_names)
        )
    except InvalidValueError as error:
        raise ConfigError(source, _row_words(error), _fix(error)) from None


def _header_index(source: str, header: list[str], known: list[str]) -> dict[str, int]:
    """Each column's index by name; an empty, unknown or repeated name is refused."""
    index: dict[str, int] = {}
    for k, name in enumerate(header):
        if name not in known:
            close = difflib.get_close_matches(name[:100], known, n=1, cutoff=0.6)
            hint = f"did you mean {close[0]!r}? " if close else ""
            raise ConfigError(
                source,
                f"unknown column {abbreviate(name)} (column {k + 1} of line 1)",
                f"{hint}the columns are t_s, {', '.join(known[1:])}",
            )
        if name in index:
            raise ConfigError(
                source, f"column {name} given twice (line 1)", "give each column once"
            )
        index[name] = k
    return index


def _numbers(source: str, lines: list[str], width: int) -> Array:
    """The rows as a ``(N, width)`` array of finite numbers; blank lines are skipped."""
    cells, numbers = [], []
    for k, line in enumerate(lines, 2):
        if not line.strip():
            continue
        row = line.split(",")
        if len(row) != width:
            raise ConfigError(
                source,
                f"line {k} has {len(row)} cells, the header {width}",
                "give one number per column on every line",
            )
        cells.append(row)
        numbers.append(k)
    if not cells:
        raise ConfigError(source, "no rows after the header", "give one line per sample")
    try:
        table = np.array(cells, dtype=float)
    except ValueError:
        table = None
    if table is None or not np.all(np.isfinite(table)):
        _first_bad_cell(source, cells, numbers)
    return table  # type: ignore[return-value]


def _first_bad_cell(source: str, cells: list[list[str]], numbers: list[int]) -> None:
    """Raise the error for the first cell that is not a finite number."""
    for row, line in zip(cells, numbers, strict=True):
        for k, cell in enumerate(row):
            try:
                value = float(cell)
            except ValueError:
                value = None
            if value is None or not np.isfinite(value):
                raise ConfigError(
                    source,
                    f"line {line}, column {k + 1}: {abbreviate(cell.strip())} is not a finite "
                    "number",
                    "give numbers in SI units (s, rad, m), no NaN or infinity",
                )


def _row_words(error: InvalidValueError) -> str:
    """A trajectory's error in the file's words: ``t_s[3]`` is the time on line 5."""
    name, _, rest = error.name.partition("[")
    if name == "t_s" and rest:
        row = int(rest.rstrip("]"))
        return f"line {row + 2}: t_s = {error.value!r} is not {error.expected}"
    if name == "t_s":
        return f"{error.value}: {error.expected}"
    return f"{error.name} = {error.value!r}: {error.expected}"


def _fix(error: InvalidValueError) -> str:
    if error.hint:
        return error.hint
    if error.name.startswith("t_s["):
        return "sort the rows by time, one row per time"
    return "give more rows"
