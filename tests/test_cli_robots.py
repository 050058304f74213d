"""The command line with robots: the examples, URDFs of our own, the robot-only flags."""

from __future__ import annotations

import json
import math
import re
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
from command import ROOT, not_about_inertia, read_csv, run, run_fds
from independent import MIMIC

RUN_STDOUT = "stdout.txt"


@pytest.mark.parametrize("robot", ["ur5", "panda"])
def test_example_robot_configs_run_with_columns_named_after_the_joints(request, robot):
    """``--config docs/examples/<robot>.toml --no-still --no-figures``: conftest's session run.

    The same run that tests/test_recorded_outputs.py compares with its recording.
    """
    config = ROOT / "docs" / "examples" / f"{robot}.toml"
    out = request.getfixturevalue(f"{robot}_out")  # the run exited 0, or the fixture failed
    stdout = (out.parent / RUN_STDOUT).read_text(encoding="utf-8")
    assert stdout.startswith(f"robot {robot}, tip frame ")
    table = read_csv(out / "reactions.csv")
    joints = {
        "ur5": ["shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint"],
        "panda": [f"panda_joint{k}" for k in range(1, 8)],
    }[robot]
    header = list(table)
    assert header[0] == "t_s"
    assert header[1 : 1 + len(joints)] == [f"{j}_rad" for j in joints]
    for part in ("gravity", "force", "total"):
        assert f"{part}_{joints[0]}_Nm" in header
    assert "panda_finger_joint1_m" not in header  # locked
    np.testing.assert_allclose(
        table[f"total_{joints[1]}_Nm"],
        table[f"gravity_{joints[1]}_Nm"] + table[f"force_{joints[1]}_Nm"],
        rtol=1e-12,
    )
    report = (out / "report.md").read_text()
    assert f"# Quasi-static holding efforts of the robot {robot}" in report
    assert "## Actuator sizing" in report
    # Robot-neutral outputs: the URDF under the robot's own name, no seed-only sections.
    urdf_name = ET.fromstring(_example_urdf(config).read_text()).get("name")
    assert (out / f"{urdf_name}.urdf").read_text() == _example_urdf(config).read_text()
    assert not (out / "rrp.urdf").exists()
    assert f"from the URDF `{urdf_name}.urdf`" in report
    assert "appendix" not in report.lower()
    assert "## Comparison with the report" not in report
    assert "## Data\n" in report
    assert "## Equations" not in report  # robots: only with --equations
    assert not (out / "equations.md").exists()


def _example_urdf(config: Path) -> Path:
    """The URDF file example-robot-data ships for a config's robot (found by its own path)."""
    import tomllib
    from importlib import metadata

    name = tomllib.loads(config.read_text())["robot"]["example_robot_data"]
    share = Path(str(metadata.distribution("example-robot-data").locate_file("cmeel.prefix")))
    (found,) = [
        p
        for p in (share / "share" / "example-robot-data" / "robots").glob("*/urdf/*.urdf")
        if p.stem in (name, f"{name}_robot")
    ]
    return found


def test_envelope_flag_adds_the_map_and_is_for_the_rrp_arm_only(tmp_path):
    result = run("--envelope", "--no-still", "--no-figures", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert result.stdout.splitlines()[-1].endswith(
        "out/envelope.png, out/envelope.csv, out/report.md, out/summary.json"
    )
    rows = (tmp_path / "out" / "envelope.csv").read_text().splitlines()
    assert len(rows) == 1 + 61 * 41
    config = ROOT / "docs" / "examples" / "ur5.toml"
    result = run("--config", str(config), "--envelope", "--out", "robot", cwd=tmp_path)
    assert (result.returncode, result.stderr) == (
        2,
        "error: --envelope = 'ur5': expected the RRP arm (the envelope maps its theta2 and s3)\n",
    )
    assert not (tmp_path / "robot").exists()


def test_equations_flag_writes_the_page_for_a_robot_and_says_what_it_snapped(tmp_path):
    text = _two_link().replace(
        '<origin xyz="0.3 0 0"/>', '<origin xyz="0.3 0 0" rpy="0 0 1.5707963"/>'
    )
    config = _robot_config(tmp_path, text)
    result = run("--config", str(config), "--equations", "--no-still", "--no-figures", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    notes = [line for line in result.stderr.splitlines() if line.startswith("note:")]
    change = abs(1.5707963 - math.pi / 2)
    assert notes == [
        f"note: equations: 1 angles of the URDF read as multiples of pi (largest change "
        f"{change:.2g} rad)"
    ]
    assert result.stdout.splitlines()[-1].endswith(
        "out/report.md, out/equations.md, out/summary.json"
    )
    page = (tmp_path / "out" / "equations.md").read_text()
    assert page.startswith("# Equations of the mimic2\n")
    assert "| $\\theta_{2}$ | `j2`, revolute joint [rad] |  |" in page
    assert "`joint t origin rpy[2]: 1.5707963 → pi/2" in page
    report = (tmp_path / "out" / "report.md").read_text()
    assert "The same on its own page: [equations.md](equations.md)." in report
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert "equations.md" in summary["files"]


FINGER = """  <link name="finger"><inertial><mass value="0.5"/>
    <inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial></link>
  <joint name="f" type="prismatic"><parent link="l2"/><child link="finger"/>
    <origin xyz="0.3 0 0"/><axis xyz="1 0 0"/><limit lower="0" upper="0.05" effort="10"
    velocity="1"/><mimic joint="j2" multiplier="0.01"/></joint>
</robot>
"""


def _two_link(effort: float = 10.0, finger: bool = False) -> str:
    """The two-link arm of tests/independent.py: j1 continuous, j2 driven; a finger mimics j2."""
    text = MIMIC.format(kind="continuous").replace(
        '<mimic joint="j1" multiplier="0.5" offset="0.1"/>', ""
    )
    text = text.replace('effort="10"', f'effort="{effort:g}"')
    return text.replace("</robot>\n", FINGER) if finger else text


def _robot_config(tmp_path: Path, urdf_text: str) -> Path:
    (tmp_path / "arm.urdf").write_text(urdf_text)
    config = tmp_path / "case.toml"
    config.write_text(
        '[robot]\nurdf = "arm.urdf"\ntip_frame = "tip"\nq_start = [0.3, -0.6]\n'
        "[path]\nend = [0.5, 0.0, 0.1]\n[profile]\nv_max = 0.1\na_max = 0.5\n"
    )
    return config


def test_a_missing_mesh_is_a_note_and_the_results_are_written(tmp_path, capfd):
    mesh = '<visual><geometry><mesh filename="package://my_robot/meshes/arm.stl"/></geometry>'
    text = _two_link(effort=100.0, finger=True).replace(
        "</inertial></link>", f"</inertial>{mesh}</visual></link>", 1
    )
    config = _robot_config(tmp_path, text)
    result = run_fds(capfd, "--config", str(config), "--no-still", "--no-figures", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert not_about_inertia(result.stderr) == (
        "note: mesh package://my_robot/meshes/arm.stl of link l1 not found; the link is drawn "
        "without it (set [robot] package_dirs to the folder holding its package)\n"
    )
    written = {p.name for p in (tmp_path / "out").iterdir()}
    assert {"reactions.csv", "scene.html", "report.md", "summary.json"} <= written
    header = (tmp_path / "out" / "reactions.csv").read_text().splitlines()[0].split(",")
    assert header[:3] == ["t_s", "j1_rad", "j2_rad"]  # the finger f mimics j2: no column
    assert not any(name.startswith(("f_", "gravity_f_")) for name in header)


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (
            ('<mass value="2"/>', '<mass value="-2"/>'),
            "error: cannot build a model from {urdf}: link l2 has a negative mass (-2 kg); "
            "masses are >= 0",
        ),
        (
            ('<link name="tip"/>', '<link name="tip">'),
            "error: cannot build a model from {urdf}: not valid XML at line 15, column 3 "
            "(mismatched tag)",
        ),
        (
            (
                '<limit lower="-3" upper="3" effort="10" velocity="1"/></joint>\n  <joint',
                "</joint>\n  <joint",
            ),
            "error: cannot build a model from {urdf}: Joint [j1] is of type REVOLUTE but it does "
            "not specify limits (The XML stream does not contain a valid URDF model.)",
        ),
    ],
    ids=["negative mass", "broken XML", "urdfdom's own complaint"],
)
def test_a_bad_urdf_is_one_line_and_nothing_else(tmp_path, capfd, change, message):
    text = MIMIC.format(kind="revolute")
    assert change[0] in text
    config = _robot_config(tmp_path, text.replace(*change))
    result = run_fds(capfd, "--config", str(config), "--no-still", cwd=tmp_path)
    assert (result.returncode, result.stdout) == (2, "")
    assert result.stderr == message.format(urdf=tmp_path / "arm.urdf") + "\n"  # no C++ lines
    assert not (tmp_path / "out").exists()


def test_a_joint_over_its_velocity_limit_warns(tmp_path):
    # Straight in towards R2: ds3/dt is the tip's speed, 0.5 m/s from t1 = v/a = 0.1 s on,
    # against s3's URDF limit of 0.1 m/s.
    config = tmp_path / "fast.toml"
    config.write_text("[path]\nend = [0.02, 0, 0.125]\n[profile]\nv_max = 0.5\na_max = 5\n")
    result = run("--config", str(config), "--no-still", "--no-figures", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert not_about_inertia(result.stderr) == (
        "warning: joint s3 moves at up to 0.5 m/s (at t = 0.1 s), over its URDF velocity limit "
        "of 0.1 m/s; lower v_max and a_max, or check the limit\n"
    )


def test_a_joint_over_its_effort_limit_warns(tmp_path):
    config = _robot_config(tmp_path, _two_link(effort=1.0))
    config.write_text(config.read_text() + "[load]\nforce = [0, 0, 0]\n")
    result = run("--config", str(config), "--no-still", "--no-figures", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    (line,) = [s for s in result.stderr.splitlines() if s.startswith("warning: joint j1 needs")]
    match = re.fullmatch(
        r"warning: joint j1 needs (\d+) % of its effort limit \(at t = ([\d.]+) s\): it cannot "
        r"hold this load; lighten the load or choose a stronger actuator",
        line,
    )
    assert match, line
    table = read_csv(tmp_path / "out" / "reactions.csv")
    # At the start, q = (0.3, -0.6): dV/dq1 = g cos(0.3) (1 kg x 0.2 m + 2 kg x 0.55 m).
    assert table["total_j1_Nm"][0] == pytest.approx(9.81 * np.cos(0.3) * 1.3, rel=1e-12)
    i = int(np.argmax(np.abs(table["total_j1_Nm"])))
    assert int(match[1]) == round(100 * abs(table["total_j1_Nm"][i]))  # the limit is 1 N·m
    assert float(match[2]) == pytest.approx(table["t_s"][i], abs=1e-3)


def test_list_robots_prints_every_name_with_joints_and_a_tip(tmp_path):
    result = run("--list-robots", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    lines = result.stdout.splitlines()
    assert lines[0].split()[:2] == ["name", "joints"]
    rows = {line.split()[0]: line.split() for line in lines[1:]}
    assert rows["kinova"][1:4] == ["6", "j2s6s200_end_effector", "arm_up"]
    assert rows["panda"][1] == "8+1m"
    assert rows["ur3"][-1] == "ur_description/urdf/ur3_robot.urdf"
    assert not (tmp_path / "out").exists()
