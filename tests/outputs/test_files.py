"""reactions.csv and the staged output folder: what it replaces, what it refuses."""

from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path

import pytest

import rrp_pin
from rrp_pin.errors import abbreviate
from rrp_pin.outputs import files
from rrp_pin.outputs.files import (
    check_output_folder,
    check_output_path,
    staged_output,
)


@pytest.fixture(scope="module")
def analysis() -> rrp_pin.Analysis:
    return rrp_pin.analyze()


def earlier_run(out: Path, files: dict[str, str]) -> None:
    """An output folder as a run leaves it: its files, and a summary.json listing them."""
    out.mkdir(parents=True, exist_ok=True)
    for name, text in files.items():
        (out / name).write_text(text)
    (out / "summary.json").write_text(json.dumps({"files": [*files, "summary.json"]}))


def digest(folder: Path) -> dict[str, str]:
    """Every entry under ``folder`` (links as links) and its content."""
    found = {}
    for path in sorted(folder.rglob("*")):
        if path.is_symlink():
            found[str(path.relative_to(folder))] = "-> " + os.readlink(path)
        elif path.is_file():
            found[str(path.relative_to(folder))] = hashlib.sha256(path.read_bytes()).hexdigest()
        else:
            found[str(path.relative_to(folder))] = "folder"
    return found


def test_staging_creates_a_missing_folder_and_leaves_nothing_beside_it(tmp_path):
    out = tmp_path / "nested" / "out"
    with staged_output(out) as staging:
        (staging / "a.txt").write_text("a")
        assert staging.parent == out.parent
        assert len(staging.name) <= 32  # so that a name of 255 bytes still fits beside it
    assert (out / "a.txt").read_text() == "a"
    assert sorted(p.name for p in out.parent.iterdir()) == ["out"]  # no lock, no staging


def test_failure_leaves_an_existing_folder_untouched(tmp_path):
    out = tmp_path / "out"
    earlier_run(out, {"reactions.csv": "old"})
    before = digest(tmp_path)

    def half_written_run() -> None:
        with staged_output(out) as staging:
            (staging / "reactions.csv").write_text("new, half written")
            raise RuntimeError("boom")

    with pytest.raises(RuntimeError, match="boom"):
        half_written_run()
    assert digest(tmp_path) == before


def test_an_earlier_run_is_replaced_as_a_whole(tmp_path):
    out = tmp_path / "out"
    earlier_run(out, {"reactions.csv": "old", "scene.png": "an old still"})
    with staged_output(out) as staging:
        (staging / "reactions.csv").write_text("new")
        (staging / "summary.json").write_text('{"files": ["reactions.csv", "summary.json"]}')
    assert sorted(p.name for p in out.iterdir()) == ["reactions.csv", "summary.json"]
    assert (out / "reactions.csv").read_text() == "new"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]


def test_unlisted_files_of_an_older_rrp_pin_count_as_its_own_when_known(tmp_path):
    out = tmp_path / "out"
    earlier_run(out, {"reactions.csv": "old"})
    (out / "envelope.png").write_text("kept by rrp-pin before issue 23, not listed")
    with staged_output(out, known=["envelope.png"]) as staging:
        (staging / "reactions.csv").write_text("new")
    assert sorted(p.name for p in out.iterdir()) == ["reactions.csv"]


def test_an_empty_folder_is_replaced_with_the_umask_permissions(tmp_path):
    out = tmp_path / "out"
    out.mkdir(mode=0o700)
    previous = os.umask(0o022)
    try:
        with staged_output(out) as staging:
            (staging / "a.txt").write_text("a")
    finally:
        os.umask(previous)
    assert out.stat().st_mode & 0o777 == 0o755
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]


def test_a_new_folder_gets_the_umask_permissions_not_private_ones(tmp_path):
    out = tmp_path / "out"
    previous = os.umask(0o027)
    try:
        with staged_output(out) as staging:
            (staging / "a.txt").write_text("a")
    finally:
        os.umask(previous)
    assert out.stat().st_mode & 0o777 == 0o750


def _user_notes(out: Path) -> None:
    earlier_run(out, {"reactions.csv": "old"})
    (out / "notes.txt").write_text("mine")


def _folder_named_like_an_output(out: Path) -> None:
    earlier_run(out, {"reactions.csv": "old"})
    (out / "report.md").mkdir()
    (out / "report.md" / "notes.txt").write_text("mine")


def _folder_named_like_a_listed_output(out: Path) -> None:
    earlier_run(out, {"scene.png": "old"})
    (out / "scene.png").unlink()
    (out / "scene.png").mkdir()
    (out / "scene.png" / "notes.txt").write_text("mine")


def _summary_linked_to_a_folder(out: Path) -> None:
    earlier_run(out, {"reactions.csv": "old"})
    (out.parent / "elsewhere").mkdir()
    (out.parent / "elsewhere" / "notes.txt").write_text("mine")
    (out / "summary.json").unlink()
    (out / "summary.json").symlink_to(out.parent / "elsewhere")


def _listed_link(out: Path) -> None:
    earlier_run(out, {"reactions.csv": "old"})
    (out / "reactions.csv").unlink()
    (out / "reactions.csv").symlink_to(out.parent / "mine.csv")


def _not_an_output_folder(out: Path) -> None:
    out.mkdir()
    (out / "reactions.csv").write_text("someone's own table")
    (out / "thesis.tex").write_text("mine")


def _summary_not_from_rrp_pin(out: Path) -> None:
    out.mkdir()
    (out / "summary.json").write_text('["not", "ours"]')


REFUSED = {
    "a user's notes.txt": (_user_notes, "it holds notes.txt, which no run of rrp-pin wrote"),
    "a folder named report.md": (
        _folder_named_like_an_output,
        "its report.md is a folder, which no run of rrp-pin wrote",
    ),
    "a folder named like a listed file": (
        _folder_named_like_a_listed_output,
        "its scene.png is a folder, which no run of rrp-pin wrote",
    ),
    "summary.json a link to a folder": (
        _summary_linked_to_a_folder,
        "its summary.json is not one that a run of rrp-pin wrote",
    ),
    "a listed file replaced by a link": (
        _listed_link,
        "its reactions.csv is a link, which no run of rrp-pin wrote",
    ),
    "not an output folder": (
        _not_an_output_folder,
        "it holds reactions.csv and 1 more but no summary.json of a run",
    ),
    "a summary.json of something else": (
        _summary_not_from_rrp_pin,
        "its summary.json is not one that a run of rrp-pin wrote",
    ),
}


@pytest.mark.parametrize(("make", "reason"), REFUSED.values(), ids=REFUSED.keys())
def test_a_folder_with_anything_no_run_wrote_is_refused_before_anything_is_written(
    tmp_path, monkeypatch, make, reason
):
    monkeypatch.chdir(tmp_path)
    out = Path("out")
    make(tmp_path / "out")
    before = digest(tmp_path)
    with (
        pytest.raises(rrp_pin.InvalidValueError) as raised,
        staged_output(out, known=["report.md"]),
    ):
        pytest.fail("the body ran")
    assert str(raised.value) == (
        f"--out = '{out}': expected a new or empty folder, or the output folder of an earlier "
        f"run ({reason}; move it out of the folder or choose another --out)"
    )
    assert digest(tmp_path) == before


def test_a_user_file_that_appears_while_the_run_writes_stops_the_swap(tmp_path):
    out = tmp_path / "out"
    earlier_run(out, {"reactions.csv": "old"})

    def late_file() -> None:
        with staged_output(out) as staging:
            (staging / "reactions.csv").write_text("new")
            (out / "late.txt").write_text("mine")

    with pytest.raises(rrp_pin.InvalidValueError, match=r"it holds late.txt, which no run"):
        late_file()
    assert (out / "late.txt").read_text() == "mine"
    assert (out / "reactions.csv").read_text() == "old"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]


def test_a_folder_that_cannot_be_made_is_bad_input(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "file").write_text("x")
    with (
        pytest.raises(rrp_pin.InvalidValueError) as raised,
        staged_output("file/out"),
    ):
        pytest.fail("the body ran")
    assert str(raised.value) == (
        "--out = 'file/out': expected a folder that can be created and written to "
        f"({tmp_path / 'file'} is a file)"
    )


def test_a_name_of_255_bytes_is_written_and_one_of_256_refused(tmp_path, monkeypatch):
    out = tmp_path / ("o" * 255)
    earlier_run(out, {"reactions.csv": "old"})
    with staged_output(out) as staging:
        (staging / "reactions.csv").write_text("new")
    assert (out / "reactions.csv").read_text() == "new"
    assert sorted(p.name for p in tmp_path.iterdir()) == [out.name]
    monkeypatch.chdir(tmp_path)
    with pytest.raises(rrp_pin.InvalidValueError) as raised:
        check_output_path("ab/" + "é" * 128)
    assert str(raised.value).endswith(
        ": expected a folder that can be created and written to (its name has 256 bytes, and "
        "a name has at most 255)"
    )
    assert str(raised.value).startswith("--out = 'ab/éééé")


def test_links_loops_and_links_to_nothing(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "loop").symlink_to(tmp_path / "loop")
    (tmp_path / "dangling").symlink_to(tmp_path / "nowhere")
    (tmp_path / "real").mkdir()
    (tmp_path / "link").symlink_to(tmp_path / "real")
    expected = "expected a folder that can be created and written to"
    with pytest.raises(rrp_pin.InvalidValueError) as raised:
        check_output_path("loop")
    assert str(raised.value) == (
        f"--out = 'loop': {expected} (it is a symbolic link loop "
        f"({tmp_path / 'loop'} -> {tmp_path / 'loop'}))"
    )
    with pytest.raises(rrp_pin.InvalidValueError) as raised:
        check_output_path("dangling/out")
    assert str(raised.value) == (
        f"--out = 'dangling/out': {expected} ({tmp_path / 'dangling'} is "
        f"a symbolic link to {tmp_path / 'nowhere'}, which does not exist)"
    )
    with pytest.raises(rrp_pin.InvalidValueError) as raised:
        check_output_path("dangling")
    assert str(raised.value) == (
        f"--out = 'dangling': {expected} (it is a symbolic link to "
        f"{tmp_path / 'nowhere'}, which does not exist)"
    )
    with staged_output(tmp_path / "link") as staging:  # a link to a folder: the folder is written
        (staging / "a.txt").write_text("a")
    assert (tmp_path / "link").is_symlink()
    assert (tmp_path / "real" / "a.txt").read_text() == "a"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["dangling", "link", "loop", "real"]


def test_a_file_is_not_a_folder(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "out").write_text("a file")
    with pytest.raises(rrp_pin.InvalidValueError) as raised:
        check_output_path("out")
    assert str(raised.value) == "--out = 'out': expected a folder (this is a file)"


def test_a_mount_point_is_not_replaced():
    with pytest.raises(rrp_pin.InvalidValueError) as raised:
        check_output_path("/proc")
    assert str(raised.value) == (
        "--out = '/proc': expected a folder that is not a mount point (give one inside it)"
    )


def _lock(out: Path) -> Path:
    return out.parent / f"{files._key(out.name)}.lock"


def _symlink_lock(lock: Path, victim: Path) -> None:
    lock.symlink_to(victim)


def _hard_link_lock(lock: Path, victim: Path) -> None:
    os.link(victim, lock)


def _someone_elses_lock(lock: Path, victim: Path) -> None:
    lock.write_text("123\n")
    os.chown(lock, 54321, 54321)


def _lock_with_content(lock: Path, victim: Path) -> None:
    lock.write_text("not a process id\n")


def _folder_as_lock(lock: Path, victim: Path) -> None:
    lock.mkdir()


BAD_LOCKS = {
    "a symbolic link": (_symlink_lock, "is a symbolic link; remove it"),
    "a hard link": (_hard_link_lock, "has other names (hard links); remove it"),
    "someone else's": (
        _someone_elses_lock,
        "belongs to another user (uid 54321); choose another --out",
    ),
    "a file with content": (_lock_with_content, "holds more than a process id; remove it"),
    "a folder": (_folder_as_lock, "is not a plain file; remove it"),
}


@pytest.mark.parametrize(("plant", "reason"), BAD_LOCKS.values(), ids=BAD_LOCKS.keys())
def test_a_lock_path_that_is_not_a_lock_file_of_ours_is_refused_and_left_alone(
    tmp_path, monkeypatch, plant, reason
):
    if plant is _someone_elses_lock and os.geteuid() != 0:
        pytest.skip("only root can give a file to another user")
    monkeypatch.chdir(tmp_path)
    out = tmp_path / "out"
    earlier_run(out, {"reactions.csv": "old"})
    victim = tmp_path / "victim.txt"
    victim.write_text("precious")
    plant(_lock(out), victim)
    before = digest(tmp_path)
    with (
        pytest.raises(rrp_pin.InvalidValueError) as raised,
        staged_output("out"),
    ):
        pytest.fail("the body ran")
    assert type(raised.value) is rrp_pin.InvalidValueError
    assert str(raised.value) == (
        f"--out = 'out': expected a folder whose lock file rrp-pin can use ({_lock(out)} {reason})"
    )
    assert digest(tmp_path) == before
    assert victim.read_text() == "precious"


def test_a_lock_file_a_killed_run_left_is_used_then_removed(tmp_path):
    out = tmp_path / "out"
    earlier_run(out, {"reactions.csv": "old"})
    _lock(out).write_text("99999999\n")  # a killed run's: its process id only
    seen = []
    with staged_output(out) as staging:
        seen.append(_lock(out).read_text())
        (staging / "reactions.csv").write_text("new")
    assert seen == [f"{os.getpid()}\n"]  # a new lock file, this run's
    assert (out / "reactions.csv").read_text() == "new"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]


def test_a_summary_over_one_mib_is_not_a_runs(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    out = tmp_path / "out"
    out.mkdir()
    (out / "reactions.csv").write_text("someone's")
    padding = " " * files.MANIFEST_MAX_BYTES
    (out / "summary.json").write_text(
        json.dumps({"files": ["reactions.csv", "summary.json"]}) + padding
    )
    before = digest(tmp_path)
    with pytest.raises(rrp_pin.InvalidValueError) as raised, staged_output("out"):
        pytest.fail("the body ran")
    assert str(raised.value) == (
        "--out = 'out': expected a new or empty folder, or the output folder of an earlier run "
        "(its summary.json is not one that a run of rrp-pin wrote; move it out of the folder "
        "or choose another --out)"
    )
    assert digest(tmp_path) == before
    (out / "summary.json").write_text(json.dumps({"files": ["reactions.csv", "summary.json"]}))
    assert check_output_folder("out") == out  # the same file, small: an earlier run's


@pytest.mark.parametrize(("make", "reason"), REFUSED.values(), ids=REFUSED.keys())
def test_the_folder_check_up_front_refuses_what_the_swap_refuses_reading_only(
    tmp_path, monkeypatch, make, reason
):
    monkeypatch.chdir(tmp_path)
    make(tmp_path / "out")
    before = digest(tmp_path)
    with pytest.raises(rrp_pin.InvalidValueError) as raised:
        check_output_folder("out", known=["report.md"])
    assert type(raised.value) is rrp_pin.InvalidValueError
    assert str(raised.value) == (
        "--out = 'out': expected a new or empty folder, or the output folder of an earlier "
        f"run ({reason}; move it out of the folder or choose another --out)"
    )
    assert digest(tmp_path) == before


def test_the_folder_check_up_front_accepts_what_the_swap_accepts(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert check_output_folder("missing/out") == tmp_path / "missing" / "out"
    (tmp_path / "empty").mkdir()
    assert check_output_folder("empty") == tmp_path / "empty"
    earlier_run(tmp_path / "earlier", {"reactions.csv": "old"})
    (tmp_path / "earlier" / "envelope.png").write_text("unlisted, of rrp-pin before 23")
    assert check_output_folder("earlier", known=["envelope.png"]) == tmp_path / "earlier"
    with pytest.raises(rrp_pin.InvalidValueError, match=r"it holds envelope\.png, which no run"):
        check_output_folder("earlier")
    with pytest.raises(rrp_pin.InvalidValueError, match=r"expected a folder \(this is a file\)"):
        check_output_folder("earlier/reactions.csv")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["earlier", "empty"]


@pytest.mark.parametrize("given", [".", "..", "work", "../..", "{cwd}", "{parent}"])
def test_the_current_folder_and_its_parents_are_refused(tmp_path, monkeypatch, given):
    work = tmp_path / "project" / "work"
    work.mkdir(parents=True)
    (work / "work").symlink_to(work)  # a link to the current folder
    monkeypatch.chdir(work)
    given = given.format(cwd=work, parent=work.parent)
    with pytest.raises(rrp_pin.InvalidValueError) as raised:
        check_output_path(given)
    assert type(raised.value) is rrp_pin.InvalidValueError
    assert str(raised.value) == (
        f"--out = {abbreviate(given)}: expected a folder below the current one (choose a "
        "folder below the current one, e.g. --out out)"
    )
    assert check_output_path("out") == work / "out"
    assert check_output_path("../sibling") == work.parent / "sibling"
