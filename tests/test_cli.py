"""The command line: scripts/analyze.py in a subprocess as a user runs it, and its entry point.

The entry point ``rrp_pin.cli.main`` is what the script, ``rrp-pin`` and ``python -m
rrp_pin`` call; most tests call it in this process (the same code, without the start-up of
a new interpreter), a few run the real commands.
"""

from __future__ import annotations

import hashlib
import json
import re
import subprocess
import sys
from pathlib import Path

import closed_form
import numpy as np
import pytest
from command import not_about_inertia, read_csv, run, run_process
from independent import OUTPUT_FILES

from rrp_pin.rrp import ArmParams, kinematics


def folder_digest(folder: Path) -> dict[str, str]:
    return {
        str(p.relative_to(folder)): hashlib.sha256(p.read_bytes()).hexdigest()
        for p in sorted(folder.rglob("*"))
        if p.is_file()
    }


def _independent_reference(t: np.ndarray, params: ArmParams, force, gravity, start, move, v, a):
    """Profile and statics from first principles (no rrp_pin profile, path or Pinocchio)."""
    length = float(np.linalg.norm(move))
    t1 = v / a
    total = length / v + t1
    t2 = total - t1
    s = np.where(
        t <= t1,
        0.5 * a * t**2,
        np.where(t <= t2, 0.5 * a * t1**2 + v * (t - t1), length - 0.5 * a * (total - t) ** 2),
    )
    p = np.asarray(start) + s[:, None] * np.asarray(move) / length
    q = kinematics.ik(p, params.d1)
    return (
        p,
        q,
        closed_form.gravity_torques(q, params, gravity),
        closed_form.force_torques(q, force),
    )


def assert_close_relative(actual: np.ndarray, expected: np.ndarray, rtol: float = 1e-9) -> None:
    scale = max(float(np.max(np.abs(expected))), 1e-300)
    np.testing.assert_allclose(actual, expected, rtol=0, atol=rtol * scale)


OUTPUTS = list(OUTPUT_FILES)
RUN_STDOUT = "stdout.txt"
"""Where conftest's session runs keep their standard output: beside their output folder."""


def test_seed_run_writes_the_contract_outputs_and_summary(script_run):
    """``python scripts/analyze.py --timings`` in a new process (conftest's `script_run`).

    The same run is checked for what it leaves in the temp folder in
    tests/outputs/test_leftovers.py.
    """
    result = script_run.result
    assert result.returncode == 0, result.stderr
    (timings,) = result.stderr.splitlines()  # nothing else on stderr
    stages = re.findall(r"(\w+) [\d.]+ s", timings)
    assert stages == [
        "imports",
        "model",
        "analysis",
        "snapshot",
        "plots",
        "equations",
        "writing",
        "total",
    ]
    out = script_run.cwd / "out"
    assert sorted(p.name for p in script_run.cwd.iterdir()) == ["out"]
    assert sorted(p.name for p in out.iterdir()) == sorted(OUTPUTS)
    lines = result.stdout.splitlines()
    assert lines[0].startswith("RRP arm d1 = 125 mm, s3 in [0, 125] mm")
    assert "t1 = 0.427 s, t2 = 1.953 s, T = 2.380 s; 27 samples at 10 Hz" in lines[0]
    theta2 = next(line for line in lines if line.strip().startswith("theta2"))
    assert "1839 N·mm @ 0.000 s" in theta2
    assert "-2132 N·mm @ 2.380 s" in theta2
    assert lines[-1] == "Wrote " + ", ".join(f"out/{name}" for name in OUTPUTS)


def test_without_chromium_the_run_says_so_in_one_line_and_goes_on(tmp_path, monkeypatch):
    monkeypatch.setenv("RRP_PIN_CHROMIUM", str(tmp_path / "no-such-browser"))
    result = run("--no-figures", cwd=tmp_path)  # the still's the subject, not the plots
    assert result.returncode == 0, result.stderr
    assert result.stderr == (
        f"note: cannot render the scene still: RRP_PIN_CHROMIUM={tmp_path / 'no-such-browser'} "
        "is not an executable file or a command on PATH; point it at a Chrome or Chromium, or "
        "unset it; going on without scene.png\n"
    )
    names = sorted(p.name for p in (tmp_path / "out").iterdir())
    assert names == sorted(n for n in OUTPUTS if not n.endswith(".png"))
    assert "No still of the scene: cannot render" in (tmp_path / "out" / "report.md").read_text()


def test_seed_csv_matches_independent_references(seed_out):
    table = read_csv(seed_out / "reactions.csv")
    from rrp_pin.config.case import SEED_MOVE_M

    p, q, gravity, force = _independent_reference(
        table["t_s"],
        ArmParams(),
        (15, -20, 15),
        (0, 0, -9.81),
        (0.125, 0, 0.125),
        SEED_MOVE_M,
        0.016,
        0.0375,
    )
    for k, axis in enumerate("xyz"):
        assert_close_relative(table[f"{axis}_m"], p[:, k])
    for j, (joint, unit) in enumerate((("theta1", "rad"), ("theta2", "rad"), ("s3", "m"))):
        effort = "N" if unit == "m" else "Nm"
        assert_close_relative(table[f"{joint}_{unit}"], q[:, j])
        assert_close_relative(table[f"gravity_{joint}_{effort}"], gravity[:, j])
        assert_close_relative(table[f"force_{joint}_{effort}"], force[:, j])
        assert_close_relative(table[f"total_{joint}_{effort}"], gravity[:, j] + force[:, j])


def test_config_run_with_offset_arm_and_triangular_profile(tmp_path):
    config = tmp_path / "case.toml"
    config.write_text(
        "[arm]\nd1 = 0.2\ns3_max = 0.3\na2 = 0.05\nm2 = 2\n"
        "[load]\nforce = [0, 10, -5]\ngravity = [1, 0, -9.81]\n"
        "[path]\nstart = [0.2, 0.05, 0.25]\nend = [0.2, 0.052, 0.25]\n"
        "[profile]\nrate = 20\n"
    )
    result = run(
        "--config", str(config), "--out", "results", "--no-still", "--no-figures", cwd=tmp_path
    )
    assert result.returncode == 0, result.stderr
    assert "triangular profile" in result.stdout
    assert not (tmp_path / "results" / "scene.png").exists()
    report = (tmp_path / "results" / "report.md").read_text()
    assert "No still of the scene: not asked for" in report
    assert "This is not the seed case" in report
    table = read_csv(tmp_path / "results" / "reactions.csv")
    params = ArmParams(d1=0.2, s3_max=0.3, a2=0.05, m2=2.0)
    q = np.column_stack([table["theta1_rad"], table["theta2_rad"], table["s3_m"]])
    gravity = closed_form.gravity_torques(q, params, (1, 0, -9.81))
    assert_close_relative(table["gravity_theta1_Nm"], gravity[:, 0])
    assert_close_relative(table["gravity_theta2_Nm"], gravity[:, 1])
    assert np.max(table["speed_mps"]) < 0.016


MISSING, FOLDER = object(), object()
# Every bad input of CONTRACT's list and the common slips, with the one line each one gets.
BAD_INPUTS = {
    "missing file": (MISSING, "case.toml: config file not found; give the path of a TOML file"),
    "a folder": (
        FOLDER,
        "case.toml: a folder, not a regular file; give the path of a TOML config file",
    ),
    "not UTF-8": (
        b"\xff[arm]\n",
        "case.toml: cannot read it ('utf-8' codec can't decode byte 0xff in position 0: invalid "
        "start byte); give a readable UTF-8 TOML file",
    ),
    "malformed TOML": (
        "[arm\n",
        "case.toml: not valid TOML (Expected ']' at the end of a table declaration (at line 1, "
        "column 5)); fix the syntax there",
    ),
    "unknown table": (
        "[lod]\nforce = [1, 2, 3]\n",
        "case.toml: unknown table [lod]; did you mean 'load'? valid tables: arm, load, path, "
        "profile, robot, limits, trajectory",
    ),
    "unknown key": (
        "[profile]\nvmax = 0.1\n",
        "case.toml: unknown key 'vmax' in [profile]; did you mean 'v_max'? valid keys in "
        "[profile]: v_max, a_max, rate, dwell, qd_max, qdd_max",
    ),
    "unknown key, nothing close": (
        "[arm]\nmass = 1\n",
        "case.toml: unknown key 'mass' in [arm]; valid keys in [arm]: d1, s3_max, a2, m1, m2, m3",
    ),
    "negative length": ("[arm]\nd1 = -1\n", "[arm] d1 = -1.0: expected a non-negative length [m]"),
    "negative mass": ("[arm]\nm2 = -5\n", "[arm] m2 = -5.0: expected a non-negative mass [kg]"),
    "stroke upside down": (
        "[arm]\na2 = 0.2\n",
        "[arm] a2 = 0.2: expected a length below s3_max = 0.125 m (the stroke is [a2, s3_max])",
    ),
    "zero v_max": ("[profile]\nv_max = 0\n", "[profile] v_max = 0.0: expected a positive number"),
    "negative a_max": (
        "[profile]\na_max = -1\n",
        "[profile] a_max = -1.0: expected a positive number",
    ),
    "zero rate": ("[profile]\nrate = 0\n", "[profile] rate = 0.0: expected a positive number"),
    "rate too high": (
        "[profile]\nrate = 1e9\n",
        "[profile] rate = 1000000000.0: expected at most 4.2e+05 Hz for this move (T = 2.38 s; "
        "at most 1e+06 samples) (lower the rate, or raise v_max and a_max if the move is slower "
        "than meant)",
    ),
    "NaN": (
        "[arm]\ns3_max = nan\n",
        "[arm] s3_max = nan: expected a finite number (no NaN or infinity)",
    ),
    "infinity in a vector": (
        "[load]\ngravity = [0, 0, -inf]\n",
        "[load] gravity = (0.0, 0.0, -inf): expected finite numbers (no NaN or infinity)",
    ),
    "vector too short": (
        "[path]\nend = [0.1, 0.1]\n",
        "[path] end = [0.1, 0.1]: expected a vector of 3 numbers [x, y, z] in m (it has 2)",
    ),
    "scalar for a vector": (
        "[load]\nforce = 15\n",
        "[load] force = 15: expected a vector of 3 numbers [x, y, z] in N (a single number is "
        "not a vector: write force = [x, y, z])",
    ),
    "string in a vector": (
        '[load]\nforce = [1, "2", 3]\n',
        "[load] force = [1, '2', 3]: expected a vector of 3 numbers [x, y, z] in N (every "
        "element must be a number)",
    ),
    "string for a number": ('[arm]\nd1 = "0.125"\n', "[arm] d1 = '0.125': expected a number in m"),
    "boolean for a number": ("[arm]\nm1 = true\n", "[arm] m1 = True: expected a number in kg"),
    "array for a number": (
        "[profile]\nrate = [10]\n",
        "[profile] rate = [10]: expected a number in Hz",
    ),
    "value for a table": ("arm = 3\n", "arm = 3: expected a table [arm] with keys"),
    "millimetres for metres": (
        "[arm]\nd1 = 125\n",
        "[arm] d1 = 125.0: expected metres, at most 10 m in size (lengths are in metres, not "
        "millimetres: did you mean 0.125 m?)",
    ),
    "a point in millimetres": (
        "[path]\nstart = [125, 0, 125]\n",
        "[path] start = (125.0, 0.0, 125.0): expected metres, at most 10 m in size (lengths are "
        "in metres, not millimetres: did you mean (0.125, 0, 0.125) m?)",
    ),
    "a path of no length": (
        "[path]\nstart = [0.1, 0.0, 0.125]\nend = [0.1, 0.0, 0.125]\n",
        "[path] end = (0.1, 0.0, 0.125): expected a point other than the start (the path would "
        "have no length)",
    ),
    "out of reach": (
        "[path]\nend = [0.3, 0, 0.125]\n",
        "point (125, 0, 125) mm at t = 7.303e-06 s is out of reach: it needs s3 just above 125 mm "
        "there, "
        "and up to 300 mm at t = 11.36 s, but the stroke is [0, 125] mm; move the point or "
        "change a2/s3_max",
    ),
    "inside a2 between the ends": (
        "[arm]\na2 = 0.05\n[path]\nstart = [0.06, 0.03, 0.125]\nend = [-0.06, 0.03, 0.125]\n",
        "point (40, 30, 125) mm at t = 1.463 s is out of reach: it needs s3 just below 50 mm "
        "there, and "
        "down to 30 mm at t = 3.963 s, but the stroke is [50, 125] mm; move the point or change "
        "a2/s3_max",
    ),
    "on the theta1 axis": (
        "[path]\nstart = [0, 0, 0.2]\n",
        "point (0, 0, 200) mm at t = 0 s is on the theta1 axis (x = y = 0, distance 0 m), where "
        "theta1 is undefined; move the path away from the z axis",
    ),
    "through the theta1 axis": (
        "[path]\nstart = [0.05, 0.05, 0.125]\nend = [-0.05, -0.05, 0.125]\n",
        "point (0, 0, 125) mm at t = 4.633 s is on the theta1 axis (x = y = 0, distance 0 m), "
        "where theta1 is undefined; move the path away from the z axis",
    ),
    "an unreachable via point": (
        "[path]\nvia = [[0.1, -0.02, 0.1], [0.3, 0, 0.125]]\nend = [0.06, 0.06, 0.1]\n",
        # By hand: |a + tau d| = 125 mm from R2 at tau = 0.1085 of segment 2, 4.552 s in.
        "point (121.698, -17.8302, 102.712) mm on segment 2 at t = 4.552 s is out of reach: it "
        "needs s3 just above 125 mm there, and up to 300 mm at t = 16.05 s, but the stroke is "
        "[0, 125] "
        "mm; move the point or change a2/s3_max",
    ),
    "a via point equal to its neighbour": (
        "[path]\nvia = [[0.1, -0.02, 0.1], [0.1, -0.02, 0.1]]\n",
        "[path] via[1] = (0.1, -0.02, 0.1): expected a point other than via[0], the point before "
        "it (segment 2 would have no length; remove one of the two or move it)",
    ),
    "a last via point equal to the end": (
        "[path]\nvia = [[0.1, -0.02, 0.1]]\nend = [0.1, -0.02, 0.1]\n",
        "[path] end = (0.1, -0.02, 0.1): expected a point other than via[0], the point before it "
        "(segment 2 would have no length; remove one of the two or move it)",
    ),
    "an empty via": (
        "[path]\nvia = []\n",
        "[path] via = []: expected a list of points [[x, y, z], ...] in m (it is empty: leave the "
        "key out for a single straight move)",
    ),
    "a single point for via": (
        "[path]\nvia = [0.1, 0.0, 0.1]\n",
        "[path] via = [0.1, 0.0, 0.1]: expected a list of points [[x, y, z], ...] in m (one point "
        "is written [[x, y, z]], with two brackets)",
    ),
    "a via point of two numbers": (
        "[path]\nvia = [[0.1, 0.0, 0.1], [0.1, 0.02]]\n",
        "[path] via[1] = [0.1, 0.02]: expected a vector of 3 numbers [x, y, z] in m (it has 2)",
    ),
    "a via point in millimetres": (
        "[path]\nvia = [[100, 0, 100]]\n",
        "[path] via[0] = (100.0, 0.0, 100.0): expected metres, at most 10 m in size (lengths are "
        "in metres, not millimetres: did you mean (0.1, 0, 0.1) m?)",
    ),
    "a negative dwell": (
        "[path]\nvia = [[0.1, 0.0, 0.1]]\n[profile]\ndwell = -0.5\n",
        "[profile] dwell = -0.5: expected a rest time of 0 s or more",
    ),
    "a dwell that is not a number": (
        '[profile]\ndwell = "1 s"\n',
        "[profile] dwell = '1 s': expected a number in s",
    ),
}


@pytest.mark.parametrize(("config", "message"), BAD_INPUTS.values(), ids=BAD_INPUTS.keys())
def test_bad_input_exits_2_with_one_line_and_writes_nothing(tmp_path, config, message):
    """Through the entry point; the first case also through the script in a new process."""
    out = tmp_path / "out"  # an earlier run's folder, which a good config would replace
    out.mkdir()
    (out / "reactions.csv").write_text("an earlier good result\n")
    (out / "summary.json").write_text('{"files": ["reactions.csv", "summary.json"]}')
    path = tmp_path / "case.toml"
    if config is FOLDER:
        path.mkdir()
    elif isinstance(config, bytes):
        path.write_bytes(config)
    elif isinstance(config, str):
        path.write_text(config)
    before = folder_digest(tmp_path)
    first = message == next(iter(BAD_INPUTS.values()))[1]
    result = (run_process if first else run)("--config", "case.toml", cwd=tmp_path)
    assert (result.returncode, result.stdout) == (2, "")
    assert result.stderr == f"error: {message}\n"
    assert folder_digest(tmp_path) == before
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(
        ["out"] + ([] if config is MISSING else ["case.toml"])
    )


def test_usage_errors_are_one_line(tmp_path):
    result = run_process("--bogus", cwd=tmp_path)
    assert result.returncode == 2
    assert (
        result.stderr.strip() == "error: unrecognized arguments: --bogus; see 'analyze.py --help'"
    )
    assert not (tmp_path / "out").exists()


def test_out_must_be_a_folder(tmp_path):
    (tmp_path / "out").write_text("a file")
    result = run(cwd=tmp_path)
    assert result.returncode == 2
    assert result.stderr.strip() == "error: --out = 'out': expected a folder (this is a file)"


def test_internal_errors_exit_1_with_one_line_and_debug_shows_the_traceback(
    tmp_path, monkeypatch, capsys
):
    from rrp_pin import cli
    from rrp_pin.analysis.result import Analysis
    from rrp_pin.errors import ResultCheckError

    def failing_check(self, **_):
        raise ResultCheckError("tip points against the path", 1.0, 1e-9)

    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(Analysis, "check", failing_check)
    assert cli.main(["--no-still"]) == 1
    assert not (tmp_path / "out").exists()
    assert capsys.readouterr().err == (
        "internal error: result check failed: tip points against the path off by 1 "
        "(tolerance 1e-09); nothing was written\n"
    )

    def broken_scene(*_):
        raise OSError("disk full")

    # Fails after reactions.csv and the plots are staged: still nothing may be written.
    monkeypatch.setattr("rrp_pin.outputs.scene.render_scene", broken_scene)
    monkeypatch.setattr(Analysis, "check", lambda self, **_: None)
    assert cli.main(["--no-still"]) == 1
    assert not (tmp_path / "out").exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == []
    assert capsys.readouterr().err == (
        "internal error: OSError: disk full (run again with --debug for the traceback)\n"
    )
    with pytest.raises(OSError, match="disk full"):
        cli.main(["--debug", "--no-still"])


def test_a_path_near_the_theta1_axis_warns_in_one_line_and_runs(tmp_path):
    config = tmp_path / "near.toml"
    config.write_text("[path]\nstart = [0.1, 0.005, 0.125]\nend = [-0.1, 0.005, 0.125]\n")
    result = run("--config", str(config), "--no-still", "--no-figures", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert not_about_inertia(result.stderr) == (
        "warning: the path passes 5 mm from the theta1 axis (at t = 6.463 s), where theta1 must "
        "turn at up to 3.2 rad/s (at t = 6.463 s; its limit is 1 rad/s): the cause is the path's "
        "position; the efforts hold, but move the path away from the z axis\n"
    )
    assert "## Warnings" in (tmp_path / "out" / "report.md").read_text()


def test_the_same_config_gives_byte_identical_results(tmp_path):
    config = tmp_path / "case.toml"
    config.write_text("[arm]\na2 = 0.02\n[load]\ngravity = [0.5, -1, -9.81]\n")
    digests = []
    for out in ("first", "second"):
        assert (
            run("--config", str(config), "--out", out, "--no-still", cwd=tmp_path).returncode == 0
        )
        digests.append(folder_digest(tmp_path / out))
    first, second = digests
    for name in (
        "reactions.csv",
        "rrp.urdf",
        "report.md",
        *(n for n in first if n.endswith(".png")),
    ):
        assert first[name] == second[name], name


def test_out_under_a_file_is_bad_input(tmp_path):
    (tmp_path / "results").write_text("a file")
    result = run("--out", "results/case1", "--no-still", cwd=tmp_path)
    assert (result.returncode, result.stdout) == (2, "")
    assert result.stderr == (
        "error: --out = 'results/case1': expected a folder that can be created and written to "
        f"({tmp_path / 'results'} is a file)\n"
    )
    assert sorted(p.name for p in tmp_path.iterdir()) == ["results"]


@pytest.mark.parametrize(
    ("command", "prog"),
    [
        ([str(Path(sys.executable).with_name("rrp-pin"))], "rrp-pin"),
        ([sys.executable, "-m", "rrp_pin"], "python -m rrp_pin"),
    ],
    ids=["console script", "python -m"],
)
def test_the_installed_commands_are_the_same_command_line(tmp_path, command, prog):
    shown = subprocess.run([*command, "--help"], cwd=tmp_path, capture_output=True, text=True)
    assert shown.returncode == 0, shown.stderr
    assert shown.stdout.startswith(f"usage: {prog} [-h] [--config CONFIG] [--out OUT]")
    text = " ".join(shown.stdout.split())
    assert "any robot from a URDF file or example-robot-data ([robot])" in text
    assert "--envelope" in text
    bad = subprocess.run([*command, "--bogus"], cwd=tmp_path, capture_output=True, text=True)
    assert (bad.returncode, bad.stdout) == (2, "")
    assert bad.stderr == f"error: unrecognized arguments: --bogus; see '{prog} --help'\n"


def test_a_folder_of_someone_elses_files_is_refused_before_the_analysis(tmp_path):
    """Checked once the model is built: the analysis (one that would fail) never starts.

    The folder stays as it was.
    """
    out = tmp_path / "out"
    out.mkdir()
    (out / "notes.txt").write_text("the user's own file\n")
    (tmp_path / "case.toml").write_text("[path]\nend = [0.3, 0, 0.125]\n")
    before = folder_digest(tmp_path)
    result = run("--config", "case.toml", "--no-still", cwd=tmp_path)
    assert result.returncode == 2
    assert result.stderr.startswith("error: --out = 'out': expected a new or empty folder")
    assert "notes.txt" in result.stderr
    assert folder_digest(tmp_path) == before


def test_no_figures_leaves_the_plots_out_and_the_report_says_so(tmp_path):
    result = run("--no-still", "--no-figures", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    written = {p.name for p in (tmp_path / "out").iterdir()}
    assert written == set(OUTPUTS) - {"scene.png"} - {n for n in OUTPUTS if n.endswith(".png")}
    report = (tmp_path / "out" / "report.md").read_text()
    assert "## Figures\n\nNot drawn for this run (`--no-figures`).\n" in report
    assert ".png)" not in report
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert sorted(summary["files"]) == sorted(written)
