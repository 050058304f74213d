"""The output folder's swap: killed at every step, two runs at once, Ctrl-C, bad folders.

A child process runs :func:`rrp_pin.outputs.files.staged_output` and dies (``os._exit``,
as SIGKILL would leave it) right after a chosen step; the folder must then be wholly the
old run's or wholly the new run's, and the next run must finish or undo what was left.
"""

from __future__ import annotations

import contextlib
import csv
import ctypes
import io
import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

import rrp_pin
from rrp_pin import cli
from rrp_pin.errors import abbreviate
from rrp_pin.outputs import files

OLD = ("envelope.png", "reactions.csv", "report.md", "scene.png")
NEW = ("motion_profile.png", "reactions.csv", "report.md")
PACKAGE = str(Path(rrp_pin.__file__).parent)  # the folder the child imports files.py from

# The child imports rrp_pin.outputs.files without the packages' __init__ modules (which
# import Pinocchio, NumPy and the analysis): the swap's code is the same, and a child starts
# in a tenth of the time, which the campaign below pays once for every step it kills. It
# needs nothing but the standard library and those files, so it starts without the site
# module (-S: no site-packages and their .pth hooks, a third of a bare start).
CHILD = """
import json, os, sys, time, types
from pathlib import Path

package = Path(sys.argv[7])
for name, folder in (("rrp_pin", package), ("rrp_pin.outputs", package / "outputs")):
    stub = types.ModuleType(name)
    stub.__path__ = [str(folder)]
    sys.modules[name] = stub
from rrp_pin.outputs import files

out, die_at, mode, tag, go = Path(sys.argv[1]), sys.argv[2], sys.argv[3], sys.argv[4], sys.argv[5]
names = sys.argv[6].split(",")
steps = []

def after(step):
    steps.append(step)
    if step == die_at:
        os._exit(9)

files._after = after
if mode == "renames":
    files._exchange = lambda first, second: False
with files.staged_output(out, wait_s=60) as staging:
    for name in names:
        (staging / name).write_text(f"{tag} {name}")
        after(f"wrote {name}")
    Path(go + ".inside").write_text(str(os.getpid()))
    deadline = time.monotonic() + 60
    while mode == "hold" and not Path(go).exists() and time.monotonic() < deadline:
        time.sleep(0.02)
    summary = {"files": [*names, "summary.json"], "tag": tag}
    (staging / "summary.json").write_text(json.dumps(summary))
print(json.dumps(steps))
"""


def child(
    out: Path, tag: str, *, die_at: str = "never", mode: str = "exchange", names=NEW, **popen
) -> subprocess.Popen[str]:
    """Start a run into ``out`` writing ``names`` (texts ``"<tag> <name>"``)."""
    go = out.parent.parent / f"go-{tag}"
    args = [str(out), die_at, mode, tag, str(go), ",".join(names), PACKAGE]
    return subprocess.Popen(
        [sys.executable, "-S", "-c", CHILD, *args], text=True, stdout=subprocess.PIPE, **popen
    )


def earlier_run(out: Path, tag: str = "old", names=OLD) -> None:
    out.mkdir(parents=True)
    for name in names:
        (out / name).write_text(f"{tag} {name}")
    (out / "summary.json").write_text(json.dumps({"files": [*names, "summary.json"], "tag": tag}))


def state(out: Path) -> str:
    """Whose complete output ``out`` is ("missing" if none; else it says what is there)."""
    if not out.exists():
        return "missing"
    found = {p.name: p.read_text() for p in out.iterdir()}
    tag = json.loads(found.pop("summary.json", '{"tag": "none"}'))["tag"]
    names = {"old": OLD}.get(tag, NEW)
    if found == {name: f"{tag} {name}" for name in names}:
        return tag
    return f"mixed: {sorted(found.items())}"


def in_process_run(out: Path, tag: str, **options) -> None:
    with files.staged_output(out, wait_s=5, **options) as staging:
        for name in NEW:
            (staging / name).write_text(f"{tag} {name}")
        (staging / "summary.json").write_text(
            json.dumps({"files": [*NEW, "summary.json"], "tag": tag})
        )


class _StopHereError(Exception):
    pass


def _steps(tmp_path: Path, mode: str, existing: bool) -> list[str]:
    out = tmp_path / "dry" / "out"
    out.parent.mkdir()
    if existing:
        earlier_run(out)
    run = child(out, "new", mode=mode)
    stdout, _ = run.communicate(timeout=60)
    assert run.returncode == 0
    assert state(out) == "new"
    return json.loads(stdout)


WRITING = ["locked", "recovered", *(f"wrote {name}" for name in NEW), "staged"]
REMOVING = [*(f"removed {name}" for name in OLD), "removed summary.json", "removed the old folder"]
SWAPS = {
    "exchange": [*WRITING, "exchanged", "renamed the old folder", *REMOVING],
    "renames": [
        *WRITING,
        "recorded the old folder",
        "moved the old folder aside",
        "moved the new folder in",
        *REMOVING,
    ],
    "new folder": [*WRITING, "renamed"],
}


@pytest.mark.parametrize("swap", SWAPS)
def test_a_kill_after_any_step_leaves_the_old_or_the_new_and_the_next_run_cleans_up(
    tmp_path, monkeypatch, swap
):
    mode, existing = ("exchange", False) if swap == "new folder" else (swap, True)
    assert _steps(tmp_path, mode, existing) == SWAPS[swap]  # every step is killed below
    first_new = {"exchange": "exchanged", "renames": "moved the new folder in"}
    new_from = SWAPS[swap].index(first_new.get(swap, "renamed"))
    for number, step in enumerate(SWAPS[swap]):
        out = tmp_path / str(number) / "out"
        out.parent.mkdir()
        if existing:
            earlier_run(out)
        run = child(out, "new", die_at=step, mode=mode)
        run.communicate(timeout=60)
        assert run.returncode == 9, step
        seen = state(out)
        if number >= new_from:
            assert seen == "new", step
        elif step == "moved the old folder aside":
            assert seen == "missing", step  # only where the system cannot exchange folders
        else:
            assert seen == ("old" if existing else "missing"), step

        def stop_after_recovery(done: str) -> None:
            if done == "recovered":
                raise _StopHereError

        monkeypatch.setattr(files, "_after", stop_after_recovery)
        with pytest.raises(_StopHereError), files.staged_output(out):
            pass
        assert state(out) == ("old" if existing and number < new_from else seen), step
        assert sorted(p.name for p in out.parent.iterdir()) == (["out"] if out.exists() else [])
        monkeypatch.undo()
        in_process_run(out, "next")
        assert state(out) == "next", step
        assert sorted(p.name for p in out.parent.iterdir()) == ["out"], step


@pytest.mark.parametrize("signal_number", [signal.SIGKILL, signal.SIGTERM])
def test_a_run_killed_while_writing_leaves_the_old_folder_and_its_staging_goes_next_time(
    tmp_path, signal_number
):
    out = tmp_path / "case" / "out"
    earlier_run(out)
    run = child(out, "new", mode="hold")
    inside = tmp_path / "go-new.inside"
    deadline = time.monotonic() + 60
    while not inside.exists() and time.monotonic() < deadline:
        time.sleep(0.02)
    legacy = out.parent / ".out.staging-k2j4h5g6"  # what rrp-pin before issue 23 left
    legacy.mkdir()
    (legacy / "reactions.csv").write_text("half")
    run.send_signal(signal_number)
    run.communicate(timeout=60)
    assert run.returncode == -signal_number
    assert state(out) == "old"
    left = sorted(p.name for p in out.parent.iterdir())
    assert len(left) == 4, left  # the legacy staging, the lock file, the staging
    assert left[-1] == "out"
    in_process_run(out, "next", known=["reactions.csv"])  # the names a run writes
    assert state(out) == "next"
    assert sorted(p.name for p in out.parent.iterdir()) == ["out"]


def test_runs_into_one_new_folder_wait_for_each_other_and_each_ends_cleanly(tmp_path):
    out = tmp_path / "case" / "out"
    out.parent.mkdir()
    logs = {tag: (tmp_path / f"{tag}.err").open("w+") for tag in ("a", "b", "c")}
    first = child(out, "a", mode="hold", stderr=logs["a"])
    deadline = time.monotonic() + 60
    while not (tmp_path / "go-a.inside").exists() and time.monotonic() < deadline:
        time.sleep(0.02)
    others = [child(out, tag, stderr=logs[tag]) for tag in ("b", "c")]
    while time.monotonic() < deadline and not all(
        (tmp_path / f"{tag}.err").read_text() for tag in ("b", "c")
    ):
        time.sleep(0.02)
    (tmp_path / "go-a").write_text("")
    for run in (first, *others):
        run.communicate(timeout=60)
        assert run.returncode == 0
    errors = {tag: (tmp_path / f"{tag}.err").read_text() for tag in logs}
    assert errors["a"] == ""
    for tag in ("b", "c"):
        assert errors[tag] == (
            f"note: waiting for another rrp-pin run (process {first.pid}) writing into {out}\n"
        )
    assert state(out) in ("b", "c")
    assert sorted(p.name for p in out.parent.iterdir()) == ["out"]


def test_a_run_that_waits_too_long_stops_with_one_line(tmp_path, monkeypatch):
    out = tmp_path / "case" / "out"
    earlier_run(out)
    holder = child(out, "a", mode="hold")
    deadline = time.monotonic() + 60
    while not (tmp_path / "go-a.inside").exists() and time.monotonic() < deadline:
        time.sleep(0.02)
    monkeypatch.chdir(out.parent)
    said = []
    try:
        with (
            pytest.raises(rrp_pin.InvalidValueError) as raised,
            files.staged_output("out", wait_s=0.3, say=said.append),
        ):
            pytest.fail("the body ran")
    finally:
        (tmp_path / "go-a").write_text("")
        holder.communicate(timeout=60)
    assert str(raised.value) == (
        "--out = 'out': expected a folder no other run is writing into (another rrp-pin run "
        f"(process {holder.pid}) has been writing into it for over 0.3 s; let it finish or "
        "choose another --out)"
    )
    assert said == [
        f"note: waiting for another rrp-pin run (process {holder.pid}) writing into out"
    ]
    assert state(out) == "a"


def test_ctrl_c_during_the_swap_finishes_it_and_says_so(tmp_path, monkeypatch):
    out = tmp_path / "out"
    earlier_run(out)

    def ctrl_c(step: str) -> None:
        if step == "exchanged":
            os.kill(os.getpid(), signal.SIGINT)

    monkeypatch.setattr(files, "_after", ctrl_c)
    with pytest.raises(files.InterruptedAfterWriting) as raised:
        in_process_run(out, "new")
    assert str(raised.value) == f"interrupted after {out} was written"
    assert state(out) == "new"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler


def test_ctrl_c_while_writing_leaves_the_old_folder(tmp_path):
    out = tmp_path / "out"
    earlier_run(out)

    def interrupted_run() -> None:
        with files.staged_output(out) as staging:
            (staging / "reactions.csv").write_text("new")
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        interrupted_run()
    assert state(out) == "old"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]


def _command(argv: list[str], cwd: Path) -> tuple[int, str]:
    stderr = io.StringIO()
    with contextlib.chdir(cwd), contextlib.redirect_stderr(stderr):
        status = cli.main(argv, prog="rrp-pin")
    return status, stderr.getvalue()


INTERRUPTS = {
    "while analysing": (
        lambda args: KeyboardInterrupt(),
        "interrupted; nothing was written (out is as it was)",
    ),
    "during the swap": (
        lambda args: files.InterruptedAfterWriting(args.out),
        "interrupted after the results were written to out",
    ),
    "after writing": (
        lambda args: setattr(args, "written", True) or KeyboardInterrupt(),
        "interrupted after the results were written to out",
    ),
}


@pytest.mark.parametrize(("interrupt", "line"), INTERRUPTS.values(), ids=INTERRUPTS.keys())
def test_the_command_says_truly_what_ctrl_c_left(tmp_path, monkeypatch, interrupt, line):
    def interrupted(args, *_):
        raise interrupt(args)

    monkeypatch.setattr(cli, "_analyse_and_write", interrupted)
    assert _command(["--no-still"], tmp_path) == (1, f"{line}\n")


def _without_root_powers() -> None:
    """In the child: drop root's power to write anywhere (CAP_DAC_OVERRIDE, ..._READ_SEARCH)."""
    if os.geteuid() == 0:
        libc = ctypes.CDLL(None, use_errno=True)
        for capability in (1, 2):
            if libc.prctl(24, capability, 0, 0, 0) != 0:  # PR_CAPBSET_DROP
                raise OSError(ctypes.get_errno(), "cannot drop a capability")


def test_bad_output_folders_exit_2_with_one_line_before_anything_runs(tmp_path, capfd):
    """Each bad ``--out``: one line on stderr, exit status 2, nothing made.

    The folders that are not writable by ``python -m rrp_pin`` in a new process without
    root's powers (which would write there); the bad names and links in this process, with
    what reaches its file descriptors 1 and 2 captured as a new process's pipes would be.
    """
    (tmp_path / "loop").symlink_to("loop")
    (tmp_path / "dangling").symlink_to("nowhere")
    (tmp_path / "locked").mkdir(mode=0o555)
    earlier_run(tmp_path / "read-only")
    (tmp_path / "read-only").chmod(0o555)
    writable = "expected a folder that can be created and written to"
    cases = {
        "o" * 256: "its name has 256 bytes, and a name has at most 255",
        "loop": "it is a symbolic link loop (" + str(tmp_path / "loop") + " -> loop)",
        "dangling": "it is a symbolic link to nowhere, which does not exist",
        "locked/out": f"{tmp_path / 'locked'} is not writable",
        "read-only": f"{tmp_path / 'read-only'} is not writable",
    }
    in_a_new_process = {"locked/out", "read-only"}
    for out, reason in cases.items():
        if out in in_a_new_process:
            run = subprocess.run(
                [sys.executable, "-m", "rrp_pin", "--out", out, "--no-still"],
                cwd=tmp_path,
                capture_output=True,
                text=True,
                preexec_fn=_without_root_powers,
                timeout=120,
            )
        else:
            capfd.readouterr()  # what came before is not this run's
            with contextlib.chdir(tmp_path):
                status = cli.main(["--out", out, "--no-still"], prog="python -m rrp_pin")
            ctypes.CDLL(None).fflush(None)  # C stdio buffers, as a process's exit flushes them
            captured = capfd.readouterr()
            run = subprocess.CompletedProcess(out, status, captured.out, captured.err)
        assert (run.returncode, run.stdout) == (2, ""), out
        assert run.stderr.startswith(f"error: --out = {repr(out)[:40]}"), out
        assert run.stderr.endswith(f": {writable} ({reason})\n"), out
        assert run.stderr.count("\n") == 1, out
    assert sorted(p.name for p in tmp_path.iterdir()) == [
        "dangling",
        "locked",
        "loop",
        "read-only",
    ]
    assert list((tmp_path / "locked").iterdir()) == []
    assert state(tmp_path / "read-only") == "old"


def test_a_hostile_joint_name_cannot_run_in_a_spreadsheet_and_a_rerun_replaces_the_folder(
    tmp_path,
):
    from independent import MIMIC

    hostile = '=HYPERLINK("http://evil.example/?leak","click")'
    urdf = (
        MIMIC.format(kind="continuous")
        .replace('<mimic joint="j1" multiplier="0.5" offset="0.1"/>', "")
        .replace('effort="10"', 'effort="100"')
        .replace('name="j1"', 'name="' + hostile.replace('"', "&quot;") + '"')
    )
    (tmp_path / "arm.urdf").write_text(urdf)
    (tmp_path / "case.toml").write_text(
        '[robot]\nurdf = "arm.urdf"\ntip_frame = "tip"\nq_start = [0.3, -0.6]\n'
        "[path]\nend = [0.5, 0.0, 0.1]\n[profile]\nv_max = 0.1\na_max = 0.5\n"
    )
    argv = ["--config", "case.toml", "--no-still", "--no-figures", "--out", "results"]
    (tmp_path / "results").mkdir()  # empty: fine
    status, stderr = _command(argv, tmp_path)
    assert status == 0, stderr
    with (tmp_path / "results" / "reactions.csv").open(newline="") as stream:
        header = next(csv.reader(stream))
    assert header[:3] == ["t_s", f"'{hostile}_rad", "j2_rad"]
    assert f"gravity_{hostile}_Nm" in header  # not at the start of its cell: it runs nothing
    assert not any(cell.startswith(("=", "+", "-", "@")) for cell in header)
    first = {p.name: p.stat().st_ino for p in (tmp_path / "results").iterdir()}
    status, stderr = _command(argv, tmp_path)  # the first run's folder, replaced whole
    assert status == 0, stderr
    summary = json.loads((tmp_path / "results" / "summary.json").read_text())
    second = {p.name: p.stat().st_ino for p in (tmp_path / "results").iterdir()}
    assert sorted(second) == sorted(summary["files"]) == sorted(first)
    assert not set(first.values()) & set(second.values())  # every file new
    assert sorted(p.name for p in tmp_path.iterdir()) == ["arm.urdf", "case.toml", "results"]


def test_a_swap_whose_first_move_fails_leaves_the_old_folder_and_no_staging(tmp_path, monkeypatch):
    out = tmp_path / "out"
    earlier_run(out)

    def busy(first: Path, second: Path) -> bool:
        raise OSError(16, "Device or resource busy", str(second))

    monkeypatch.setattr(files, "_exchange", busy)
    with pytest.raises(OSError, match="Device or resource busy"):
        in_process_run(out, "new")
    assert state(out) == "old"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]


def digest(folder: Path) -> dict[str, str]:
    """Every entry under ``folder`` and its content (links as links)."""
    found = {}
    for path in sorted(folder.rglob("*")):
        name = str(path.relative_to(folder))
        if path.is_symlink():
            found[name] = "-> " + os.readlink(path)
        elif path.is_file():
            found[name] = path.read_text()
        else:
            found[name] = "folder"
    return found


def _old_folder(out: Path, number: int, tag: str, names=OLD) -> Path:
    """An old folder as a swap leaves it beside ``out`` (``.rrp-<key>.old-<number>``)."""
    old = out.parent / f"{files._key(out.name)}.old-{number}"
    earlier_run(old, tag, names)
    return old


def _recover_only(out: Path, monkeypatch, known=()) -> list[str]:
    """Run up to the end of the recovery (then stop); the notes it gave."""

    def stop_after_recovery(done: str) -> None:
        if done == "recovered":
            raise _StopHereError

    said: list[str] = []
    monkeypatch.setattr(files, "_after", stop_after_recovery)
    with pytest.raises(_StopHereError), files.staged_output(out, known=known, say=said.append):
        pass
    monkeypatch.undo()
    return said


def test_a_legacy_staging_folder_holding_a_users_files_is_left_and_one_of_ours_goes(
    tmp_path, monkeypatch
):
    out = tmp_path / "out"
    earlier_run(out)
    thesis = tmp_path / ".out.staging-mythesis"  # eight characters, as mkdtemp's were
    (thesis / "chapters").mkdir(parents=True)
    (thesis / "thesis.tex").write_text("mine")
    (thesis / "reactions.csv").write_text("mine too")
    (thesis / "chapters" / "one.tex").write_text("mine")
    nested = tmp_path / ".out.staging-abcdefgh"  # rrp-pin's names, but one is a folder
    (nested / "report.md").mkdir(parents=True)
    linked = tmp_path / ".out.staging-linked12"  # rrp-pin's name, but a link
    linked.mkdir()
    (linked / "reactions.csv").symlink_to(thesis / "thesis.tex")
    ours = tmp_path / ".out.staging-k2j4h5g6"  # what rrp-pin before issue 23 left
    ours.mkdir()
    (ours / "reactions.csv").write_text("half")
    (ours / "report.md").write_text("half")
    empty = tmp_path / ".out.staging-zzzzzzzz"
    empty.mkdir()
    before = {name: digest(tmp_path / name) for name in (thesis, nested, linked)}
    assert _recover_only(out, monkeypatch, known=OLD) == []
    assert {name: digest(tmp_path / name) for name in (thesis, nested, linked)} == before
    assert not ours.exists()
    assert not empty.exists()
    assert state(out) == "old"


def test_a_kept_old_folder_is_never_put_back_in_place_of_a_missing_output_folder(
    tmp_path, monkeypatch
):
    out = tmp_path / "out"
    kept = _old_folder(out, 1234, "old")
    for name in OLD:  # what a swap left after removing its files: the user's one only
        (kept / name).unlink()
    (kept / "summary.json").unlink()
    (kept / "notes.txt").write_text("mine")
    assert _recover_only(out, monkeypatch) == [
        f"note: kept {kept}: it holds notes.txt, which no run of rrp-pin wrote"
    ]
    assert not out.exists()
    assert digest(kept) == {"notes.txt": "mine"}
    in_process_run(out, "new")
    assert state(out) == "new"
    assert digest(kept) == {"notes.txt": "mine"}


def test_an_output_folder_the_user_removed_stays_removed_when_a_run_fails(tmp_path):
    out = tmp_path / "out"
    old = _old_folder(out, 1234, "old")  # a finished swap's old folder, then out/ removed

    def failing_run() -> None:
        with files.staged_output(out) as staging:
            (staging / "reactions.csv").write_text("half")
            raise RuntimeError("boom")

    with pytest.raises(RuntimeError, match="boom"):
        failing_run()
    assert not out.exists()
    assert not old.exists()  # its files were rrp-pin's: removed, as from any old folder
    assert sorted(p.name for p in tmp_path.iterdir()) == []


def _kept_folder(out: Path, number: int) -> Path:
    """An old folder whose run removed its own files but had to keep the user's."""
    kept = out.parent / f"{files._key(out.name)}.old-{number}"
    kept.mkdir()
    (kept / "notes.txt").write_text(f"mine {number}")
    return kept


def test_only_the_old_folder_the_swap_recorded_is_put_back(tmp_path, monkeypatch):
    out = tmp_path / "case" / "out"
    earlier_run(out)
    kept = [_kept_folder(out, number) for number in (1, 2, 3)]
    run = child(
        out, "new", die_at="moved the old folder aside", mode="renames", stderr=subprocess.DEVNULL
    )
    run.communicate(timeout=60)
    assert run.returncode == 9
    assert state(out) == "missing"
    kept += [_kept_folder(out, number) for number in (4, 5, 6)]  # before and after it
    assert _recover_only(out, monkeypatch) == [
        f"note: kept {folder}: it holds notes.txt, which no run of rrp-pin wrote" for folder in kept
    ]
    assert state(out) == "old"
    for number, folder in enumerate(kept, 1):
        assert digest(folder) == {"notes.txt": f"mine {number}"}
    assert sorted(p.name for p in out.parent.iterdir()) == sorted(
        [*(folder.name for folder in kept), "out"]
    )


def test_a_recorded_old_folder_whose_new_folder_came_in_is_not_put_back(tmp_path, monkeypatch):
    out = tmp_path / "case" / "out"
    earlier_run(out)
    run = child(out, "new", die_at="moved the old folder aside", mode="renames")
    run.communicate(timeout=60)
    assert run.returncode == 9
    key = files._key("out")
    (stage,) = out.parent.glob(f"{key}.stage-*")
    stage.rename(out)  # as if the new folder had come in before the kill...
    shutil.rmtree(out)  # ...and the user then removed it on purpose
    assert (out.parent / f"{key}.swap").is_file()
    assert files.check_output_folder(out) == out  # missing: nothing to check
    assert _recover_only(out, monkeypatch) == []
    assert not out.exists()
    assert sorted(p.name for p in out.parent.iterdir()) == []


def test_a_file_that_cannot_be_removed_is_named_in_the_note(tmp_path, monkeypatch):
    out = tmp_path / "out"
    earlier_run(out)
    old = out.parent / f"{files._key('out')}.old-{os.getpid()}"
    real_unlink = os.unlink

    def unlink(path, *args, **kwargs):
        if Path(path) == old / "scene.png":
            raise PermissionError(13, "Permission denied", str(path))
        return real_unlink(path, *args, **kwargs)

    said: list[str] = []
    monkeypatch.setattr(os, "unlink", unlink)
    in_process_run(out, "new", say=said.append)
    monkeypatch.undo()
    assert said == [f"note: kept {old}: its scene.png could not be removed (Permission denied)"]
    assert state(out) == "new"
    assert sorted(p.name for p in old.iterdir()) == ["scene.png", "summary.json"]
    in_process_run(out, "next")  # the summary kept lets the next run finish the removal
    assert state(out) == "next"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]


def test_the_command_line_installs_no_sigterm_handler_and_the_docs_say_none_is_needed(
    tmp_path, monkeypatch
):
    before = signal.getsignal(signal.SIGTERM)
    seen = []

    def record(args, *_):
        seen.append(signal.getsignal(signal.SIGTERM))
        return 0

    monkeypatch.setattr(cli, "_analyse_and_write", record)
    assert _command(["--no-still"], tmp_path) == (0, "")
    assert seen == [before]
    source = Path(files.__file__).read_text()
    assert "command line's SIGTERM" not in source
    assert "the command line installs none" in " ".join(
        files.InterruptedAfterWriting.__doc__.split()
    )
    assert "the command line does not" in " ".join(files.staged_output.__doc__.split())


@pytest.mark.parametrize("out", [".", "{cwd}"])
def test_the_command_refuses_to_replace_the_folder_the_shell_is_in(tmp_path, out):
    work = tmp_path / "project" / "work"
    earlier_run(work)  # the shell in an earlier run's folder: replacing it would be allowed
    out = out.format(cwd=work)
    status, stderr = _command(["--no-still", "--out", out], work)
    assert (status, stderr) == (
        2,
        f"error: --out = {abbreviate(out)}: expected a folder below the current one (choose a "
        "folder below the current one, e.g. --out out)\n",
    )
    assert state(work) == "old"
    assert sorted(p.name for p in work.parent.iterdir()) == ["work"]


def test_a_folder_in_the_journals_place_is_refused_and_left_alone(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    out = tmp_path / "out"
    earlier_run(out)
    journal = tmp_path / f"{files._key('out')}.swap"
    journal.mkdir()
    (journal / "notes.txt").write_text("mine")
    with pytest.raises(rrp_pin.InvalidValueError) as raised, files.staged_output("out"):
        pytest.fail("the body ran")
    assert type(raised.value) is rrp_pin.InvalidValueError
    assert str(raised.value) == (
        "--out = 'out': expected a folder whose swap journal rrp-pin can use "
        f"({journal} is a folder, which rrp-pin did not make; remove it)"
    )
    assert (journal / "notes.txt").read_text() == "mine"
    assert state(out) == "old"
    assert sorted(p.name for p in tmp_path.iterdir()) == [journal.name, "out"]
