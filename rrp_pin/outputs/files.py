"""Result files: the reactions table, and an output folder that is replaced only when complete."""

from __future__ import annotations

import contextlib
import os
import shutil
import tempfile
from collections.abc import Collection, Iterator
from pathlib import Path

import numpy as np

from rrp_pin.errors import InvalidValueError
from rrp_pin.result import Analysis

__all__ = ["staged_output", "write_reactions_csv"]


_CHUNK_ROWS = 8192  # rows turned into text at a time: bounded memory for long runs


def _texts(values: np.ndarray) -> list[str]:
    """One column's cells: floats in full precision (``repr``), integers and names as such."""
    if values.dtype.kind in "iu":
        return [str(v) for v in values.tolist()]
    if values.dtype.kind in "US":
        return [_quoted(str(v)) for v in values.tolist()]
    return [repr(v) for v in values.astype(float).tolist()]


def _quoted(text: str) -> str:
    """A CSV field as the ``csv`` module writes it: quoted only when it has to be."""
    if any(c in text for c in ',"\r\n'):
        return '"' + text.replace('"', '""') + '"'
    return text


def write_reactions_csv(analysis: Analysis, path: Path) -> None:
    """Write ``reactions.csv``: a header row, then one row a sample, floats in full precision.

    The columns are :meth:`rrp_pin.Analysis.columns`; integers (the ``segment`` column)
    are written as integers. The text is what :mod:`csv` would write, column by column
    (a million rows in seconds).
    """
    columns = [(header, np.asarray(values)) for header, values in analysis.columns()]
    with path.open("w", newline="", encoding="utf-8") as stream:
        stream.write(",".join(_quoted(header) for header, _ in columns) + "\n")
        for start in range(0, len(analysis.t_s), _CHUNK_ROWS):
            cells = [_texts(values[start : start + _CHUNK_ROWS]) for _, values in columns]
            stream.write("".join(",".join(row) + "\n" for row in zip(*cells, strict=True)))


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


@contextlib.contextmanager
def staged_output(out_dir: Path, *, optional: Collection[str] = ()) -> Iterator[Path]:
    """Give a temporary folder to write into; move its files into ``out_dir`` on success.

    If the body raises, the temporary folder is removed and ``out_dir`` is left exactly
    as it was. On success a missing ``out_dir`` is created by renaming the temporary
    folder (atomic); an existing one gets each new file by an atomic replace, and keeps
    files it had that this run does not write, except those named in ``optional``.

    Parameters
    ----------
    out_dir
        The output folder.
    optional
        Names of files a run may write; on success, those this run did not write are
        removed from ``out_dir`` (e.g. an old ``scene.png`` when no still was rendered).

    Raises
    ------
    InvalidValueError
        If the folder's parent cannot be created or written to.
    """
    out_dir = Path(out_dir)
    parent = out_dir.resolve().parent
    try:
        parent.mkdir(parents=True, exist_ok=True)
        staging = Path(tempfile.mkdtemp(prefix=f".{out_dir.name}.staging-", dir=parent))
    except OSError as error:
        files = [p for p in (parent, *parent.parents) if p.exists() and not p.is_dir()]
        reason = f"{files[0]} is a file" if files else error.strerror or str(error)
        raise InvalidValueError(
            "--out", str(out_dir), "a folder that can be created and written to", reason
        ) from None
    staging.chmod(0o777 & ~_umask())  # mkdtemp makes it private; the result should not be
    try:
        yield staging
        if not out_dir.exists():
            staging.rename(out_dir)
            return
        written = {item.name for item in staging.iterdir()}
        for item in sorted(staging.iterdir()):
            target = out_dir / item.name
            if target.is_dir() and not item.is_dir():
                shutil.rmtree(target)
            os.replace(item, target)
        for name in optional:
            if not (out_dir / name).is_dir() and name not in written:
                (out_dir / name).unlink(missing_ok=True)
    finally:
        if staging.exists():
            shutil.rmtree(staging)
