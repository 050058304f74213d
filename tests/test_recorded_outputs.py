"""Every output of the seed case, the examples and a test config, against a recorded run.

The recordings in ``tests/recorded/`` were made by this module's ``--record`` (run as
``python tests/test_recorded_outputs.py --record``) before a change of design that must
keep behaviour: text files equal to the byte, numbers (``reactions.csv``, ``summary.json``)
to 1e-12, the console's lines equal, and the 3D scene's commands equal once meshcat's
random ids are numbered in order of appearance. A change that means to alter an output
records again and says so in its commit.
"""

from __future__ import annotations

import base64
import contextlib
import csv
import hashlib
import io
import json
import math
import re
import shutil
import sys
from pathlib import Path

import numpy as np
import pytest
import umsgpack

ROOT = Path(__file__).resolve().parents[1]
RECORDED = Path(__file__).resolve().parent / "recorded"
EXAMPLES = ROOT / "docs" / "examples"
CASES = {
    "seed": None,
    "task": EXAMPLES / "task.toml",
    "ur5": EXAMPLES / "ur5.toml",
    "panda": EXAMPLES / "panda.toml",
    "joint_move": EXAMPLES / "joint_move.toml",
    "offset_moment": RECORDED / "offset_moment.toml",
}
"""Case name -> its config (``None``: the seed case, no ``--config``)."""
TEXT = ("report.md", "rrp.urdf", "ur5.urdf", "panda.urdf", "seed-errata.md", "stdout.txt")
SCENE = "scene.html"
SCENE_DIGEST = "scene.sha256"
_BLOB = re.compile(r"data:application/octet-binary;base64,([A-Za-z0-9+/=]+)")
_UUID = re.compile(r"^[0-9a-f]{8}-[0-9a-f]{4}-[0-9a-f]{4}-[0-9a-f]{4}-[0-9a-f]{12}$")


def _run(config: Path | None, out: Path, *, figures: bool = True) -> str:
    """The command line in this process, without the still; its standard output.

    The cases that only this file runs are also run without the figures (PNGs are not
    recorded); the seed and task runs, shared with other tests (`SESSION_RUNS`), draw them,
    the robots' (shared too) do not.
    """
    from rrp_pin import cli

    args = ["--no-still", "--out", str(out)] + ([] if config is None else ["--config", str(config)])
    args += [] if figures else ["--no-figures"]
    stdout = io.StringIO()
    with contextlib.redirect_stdout(stdout), contextlib.redirect_stderr(io.StringIO()):
        status = cli.main(args)
    if status != 0:
        raise AssertionError(f"{config}: exit status {status}")
    return stdout.getvalue().replace(str(out), "<out>")


def _scene_digest(html: str) -> str:
    """SHA-256 of the page without its command blobs and of each command, ids numbered."""
    ids: dict[str, str] = {}

    def numbered(item: object) -> object:
        if isinstance(item, str) and _UUID.match(item):
            return ids.setdefault(item, f"id{len(ids)}")
        if isinstance(item, dict):
            return {key: numbered(value) for key, value in item.items()}
        if isinstance(item, list):
            return [numbered(value) for value in item]
        return item

    digest = hashlib.sha256(_BLOB.sub("", html).encode("utf-8"))
    for blob in _BLOB.findall(html):
        digest.update(umsgpack.packb(numbered(umsgpack.unpackb(base64.b64decode(blob)))))
    return digest.hexdigest()


def _outputs(config: Path | None, out: Path, *, figures: bool) -> dict[str, str]:
    """What a run gives that the recordings hold: the files by name, and its console text."""
    return _held(out, _run(config, out, figures=figures))


def _held(out: Path, stdout: str) -> dict[str, str]:
    """What the recordings hold of the run into ``out`` whose standard output is ``stdout``."""
    files = {p.name: p.read_text(encoding="utf-8") for p in out.iterdir() if p.suffix != ".png"}
    files["stdout.txt"] = stdout
    files[SCENE_DIGEST] = _scene_digest(files.pop(SCENE)) + "\n"
    return files


def _numbers_close(actual: object, expected: object, where: str) -> None:
    """The same JSON structure, strings equal and numbers within 1e-12."""
    if isinstance(expected, dict):
        assert isinstance(actual, dict), where
        assert list(actual) == list(expected), where
        for key in expected:
            _numbers_close(actual[key], expected[key], f"{where}.{key}")
    elif isinstance(expected, list):
        assert isinstance(actual, list), where
        assert len(actual) == len(expected), where
        for k, (a, e) in enumerate(zip(actual, expected, strict=True)):
            _numbers_close(a, e, f"{where}[{k}]")
    elif isinstance(expected, float) and not isinstance(expected, bool):
        assert isinstance(actual, int | float), where
        if not math.isfinite(expected):
            assert actual == expected, where
        else:
            assert actual == pytest.approx(expected, rel=1e-12, abs=1e-12), where
    else:
        assert actual == expected, where


def _columns(text: str) -> dict[str, list[str]]:
    header, *rows = list(csv.reader(text.splitlines()))
    return {name: [row[k] for row in rows] for k, name in enumerate(header)}


def _is_number(cell: str) -> bool:
    try:
        float(cell)
    except ValueError:
        return False
    return True


SESSION_RUNS = {"seed": "seed_out", "task": "task_out", "ur5": "ur5_out", "panda": "panda_out"}
"""Cases whose run conftest's session fixtures make (the same options: ``--no-still``; the
robots' ``--no-figures`` too)."""
SESSION_STDOUT = "stdout.txt"
"""Where those fixtures keep the run's standard output: beside its output folder."""


@pytest.fixture(scope="module", params=sorted(CASES))
def case(request, tmp_path_factory) -> tuple[str, dict[str, str]]:
    name = request.param
    if name in SESSION_RUNS:  # one run for these tests and the other tests of its files
        out = request.getfixturevalue(SESSION_RUNS[name])
        stdout = (out.parent / SESSION_STDOUT).read_text(encoding="utf-8")
        return name, _held(out, stdout.replace(str(out), "<out>"))
    return name, _outputs(CASES[name], tmp_path_factory.mktemp(name) / "out", figures=False)


def test_the_run_writes_the_recorded_files(case):
    name, files = case
    assert sorted(files) == sorted(p.name for p in (RECORDED / name).iterdir())


def test_text_files_and_the_console_are_the_recorded_bytes(case):
    name, files = case
    for file in (*TEXT, SCENE_DIGEST):
        if file in files:
            assert files[file] == (RECORDED / name / file).read_text(encoding="utf-8"), file


def test_reactions_are_the_recorded_numbers(case):
    name, files = case
    columns = _columns(files["reactions.csv"])
    recorded = _columns((RECORDED / name / "reactions.csv").read_text(encoding="utf-8"))
    assert list(columns) == list(recorded)
    for column, cells in recorded.items():
        if all(map(_is_number, cells)):
            np.testing.assert_allclose(
                np.array(columns[column], dtype=float),
                np.array(cells, dtype=float),
                rtol=1e-12,
                atol=1e-12,
                err_msg=column,
            )
        else:  # names: the limiting joint of each sample
            assert columns[column] == cells, column


def test_the_summary_is_the_recorded_one(case):
    name, files = case
    recorded = json.loads((RECORDED / name / "summary.json").read_text(encoding="utf-8"))
    _numbers_close(json.loads(files["summary.json"]), recorded, "summary")


def _record() -> None:
    """Run every case and keep what it gives in ``tests/recorded/<case>/``."""
    import tempfile

    for name, config in CASES.items():
        with tempfile.TemporaryDirectory() as work:
            files = _outputs(config, Path(work) / "out", figures=name in ("seed", "task"))
        folder = RECORDED / name
        shutil.rmtree(folder, ignore_errors=True)
        folder.mkdir(parents=True)
        for file, text in files.items():
            (folder / file).write_text(text, encoding="utf-8")
        print(f"recorded {name}: {', '.join(sorted(files))}")


if __name__ == "__main__":
    if sys.argv[1:] != ["--record"]:
        sys.exit("usage: python tests/test_recorded_outputs.py --record")
    _record()
