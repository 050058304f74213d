"""reactions.csv and the staged output folder."""

from __future__ import annotations

import csv
import os

import numpy as np
import pytest

import rrp_pin
from rrp_pin.outputs.files import staged_output, write_reactions_csv


@pytest.fixture(scope="module")
def analysis() -> rrp_pin.Analysis:
    return rrp_pin.analyze()


def test_csv_round_trips_every_value_exactly(analysis, tmp_path):
    path = tmp_path / "reactions.csv"
    write_reactions_csv(analysis, path)
    with path.open() as stream:
        rows = list(csv.DictReader(stream))
    columns = analysis.columns()
    assert list(rows[0]) == [name for name, _ in columns]
    assert len(rows) == len(analysis.t_s) == 27
    for name, values in columns:
        read = [row[name] for row in rows]
        if values.dtype.kind in "Ui":  # names, and the segment numbers as integers
            assert read == [str(v) for v in values], name
        else:
            np.testing.assert_array_equal(np.array(read, dtype=float), values, err_msg=name)
    np.testing.assert_array_equal([float(r["total_s3_N"]) for r in rows], analysis.total[:, 2])
    assert {r["segment"] for r in rows} == {"1"}


def test_staging_creates_a_missing_folder(tmp_path):
    out = tmp_path / "nested" / "out"
    with staged_output(out) as staging:
        (staging / "a.txt").write_text("a")
    assert (out / "a.txt").read_text() == "a"
    assert sorted(p.name for p in out.parent.iterdir()) == ["out"]


def test_failure_leaves_an_existing_folder_untouched(tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    (out / "reactions.csv").write_text("old")

    def half_written_run() -> None:
        with staged_output(out) as staging:
            (staging / "reactions.csv").write_text("new, half written")
            raise RuntimeError("boom")

    with pytest.raises(RuntimeError, match="boom"):
        half_written_run()
    assert [p.name for p in tmp_path.iterdir()] == ["out"]
    assert (out / "reactions.csv").read_text() == "old"


def test_success_replaces_files_and_keeps_others(tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    (out / "reactions.csv").write_text("old")
    (out / "notes.txt").write_text("mine")
    with staged_output(out) as staging:
        (staging / "reactions.csv").write_text("new")
    assert (out / "reactions.csv").read_text() == "new"
    assert (out / "notes.txt").read_text() == "mine"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]


def test_a_new_folder_gets_the_umask_permissions_not_private_ones(tmp_path):
    out = tmp_path / "out"
    previous = os.umask(0o022)
    try:
        with staged_output(out) as staging:
            (staging / "a.txt").write_text("a")
    finally:
        os.umask(previous)
    assert out.stat().st_mode & 0o777 == 0o755


def test_optional_files_this_run_did_not_write_are_removed(tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    for name in ("scene.png", "mine.png"):
        (out / name).write_text("old")
    with staged_output(out, optional=["scene.png", "absent.png"]) as staging:
        (staging / "reactions.csv").write_text("new")
    assert sorted(p.name for p in out.iterdir()) == ["mine.png", "reactions.csv"]
    with staged_output(out, optional=["scene.png"]) as staging:
        (staging / "scene.png").write_text("new")
    assert (out / "scene.png").read_text() == "new"


def test_a_folder_that_cannot_be_made_is_bad_input(tmp_path):
    (tmp_path / "file").write_text("x")
    with (
        pytest.raises(rrp_pin.InvalidValueError, match=r"^--out = .*: expected a folder that can"),
        staged_output(tmp_path / "file" / "out"),
    ):
        pass
