"""TOML configs: defaults, every key, and the errors."""

from __future__ import annotations

import dataclasses
import math
import tomllib
from pathlib import Path

import numpy as np
import pytest

import rrp_pin
from rrp_pin.config.case import SEED_MOVE_M, Case
from rrp_pin.config.parse import SCHEMA, case_as_config, load_config, parse_config
from rrp_pin.rrp import ArmParams


def test_empty_config_is_the_seed_case():
    case = parse_config({})
    assert case == Case()
    assert case.arm == ArmParams(0.125, 0.125, 0.0, 7.5, 5.0, 3.0)
    assert case.force_world == (15.0, -20.0, 15.0)
    assert case.gravity_world == (0.0, 0.0, -9.81)
    assert (case.v_max_mps, case.a_max_mps2, case.rate_hz) == (0.016, 0.0375, 10.0)
    path = case.task().segments[0].path
    assert path.start_m.tolist() == [0.125, 0.0, 0.125]
    assert path.length_m == pytest.approx(0.03125)


def test_seed_move_direction():
    assert math.hypot(*SEED_MOVE_M) == pytest.approx(0.03125)
    assert SEED_MOVE_M[0] == SEED_MOVE_M[1] == pytest.approx(SEED_MOVE_M[2] / 2)


def test_every_key_reaches_the_case():
    data = {
        "arm": {"d1": 0.2, "s3_max": 0.3, "a2": 0.05, "m1": 1, "m2": 2, "m3": 4},
        "load": {
            "force": [1, 2, 3],
            "gravity": [0, 0, -1.62],
            "moment": [0.5, 0, -1],
            "payload_mass": 1.5,
            "payload_com": [0, 0, 0.02],
            "payload_inertia": [0.002, 0.002, 0.001, 0, 0, 0],
        },
        "path": {"start": [0.2, 0.1, 0.2], "end": [0.1, 0.2, 0.25], "via": [[0.2, 0.2, 0.2]]},
        "profile": {"v_max": 0.1, "a_max": 0.2, "rate": 50, "dwell": 0.25},
        "limits": {"effort": [10, 20, 30]},
    }
    case = parse_config(data)
    assert case.arm == ArmParams(0.2, 0.3, 0.05, 1.0, 2.0, 4.0)
    assert case.force_world == (1.0, 2.0, 3.0)
    assert case.gravity_world == (0.0, 0.0, -1.62)
    assert case.moment_world == (0.5, 0.0, -1.0)
    assert case.start_m == (0.2, 0.1, 0.2)
    assert case.end_m == (0.1, 0.2, 0.25)
    assert case.via_m == ((0.2, 0.2, 0.2),)
    assert (case.v_max_mps, case.a_max_mps2, case.rate_hz, case.dwell_s) == (0.1, 0.2, 50.0, 0.25)
    assert case.effort_limits == (10.0, 20.0, 30.0)
    assert case.payload_mass_kg == 1.5
    assert case.payload_com_m == (0.0, 0.0, 0.02)
    assert case.payload_inertia_kgm2 == (0.002, 0.002, 0.001, 0.0, 0.0, 0.0)
    assert sum(len(keys) for keys in SCHEMA.values()) == 35  # [robot], [path] move, orientation,
    # the joint moves' and the trajectories' keys: their own tests


def test_a_joint_moves_keys_reach_the_case_and_a_trajectorys_file_is_the_configs_neighbour():
    case = parse_config(
        {
            "path": {"kind": "joint", "q_end": [0.1, 0.2, 0.11], "via_q": [[0, 0.1, 0.12]]},
            "profile": {"qd_max": 0.5, "qdd_max": [1, 2, 0.5], "dwell": 0.1},
        }
    )
    assert (case.kind, case.q_end, case.via_q) == ("joint", (0.1, 0.2, 0.11), ((0.0, 0.1, 0.12),))
    assert (case.qd_max, case.qdd_max, case.dwell_s) == (0.5, (1.0, 2.0, 0.5), 0.1)
    assert parse_config(case_as_config(case)) == case
    case = parse_config({"trajectory": {"file": "traj.csv"}}, "/data/cases/c.toml")
    assert (case.kind, case.trajectory_file) == ("trajectory", "/data/cases/traj.csv")
    assert parse_config(case_as_config(case)) == case


@pytest.mark.parametrize(
    ("data", "message"),
    [
        (
            {"path": {"kind": "joint", "q_end": [0, 0, 0.1], "end": [0.1, 0, 0.1]}},
            "[path] end = (0.1, 0.0, 0.1): expected none for a joint move (end is a tip point",
        ),
        ({"path": {"kind": "joint"}}, "[path] q_end = None: expected the joint values"),
        (
            {"path": {"q_end": [0, 0, 0.1]}},
            '[path] q_end = (0.0, 0.0, 0.1): expected none for a line ([path] kind = "line") '
            '(q_end is for a joint move: set [path] kind = "joint")',
        ),
        ({"path": {"kind": "circle"}}, '[path] kind = \'circle\': expected "line", "joint"'),
        ({"path": {"kind": "trajectory"}}, 'expected "line" or "joint" (a trajectory comes'),
        (
            {"path": {"kind": "joint", "q_end": [0, 0, 0.1], "orientation": "hold"}},
            "[path] orientation = 'hold': expected \"free\" (or none) for a joint move",
        ),
        (
            {"path": {"kind": "joint", "q_end": [0, 0, 0.1], "via_q": [0, 1]}},
            "one point is written [[q1, q2, ...]], with two brackets",
        ),
        ({"profile": {"qd_max": [1, "2"]}}, "[profile] qd_max = [1, '2']: expected a number"),
        (
            {"path": {"kind": "joint", "q_end": [0, 0, 0.1]}, "profile": {"qd_max": -1}},
            "[profile] qd_max = -1.0: expected a positive",
        ),
        ({"trajectory": {"file": "t.csv"}, "path": {}}, "both [path] and [trajectory]"),
        ({"trajectory": {}}, "[trajectory] has no file; add [trajectory] file"),
    ],
)
def test_joint_moves_and_trajectories_refuse_the_keys_of_other_motions(data, message):
    with pytest.raises(rrp_pin.RRPError) as error:
        parse_config(data, "c.toml")
    assert message in str(error.value), str(error.value)


def test_start_defaults_to_the_configured_home_and_end_to_the_seed_move():
    case = parse_config({"arm": {"d1": 0.3, "s3_max": 0.2}})
    path = case.task().segments[0].path
    assert path.start_m.tolist() == [0.2, 0.0, 0.3]
    assert (path.end_m - path.start_m).tolist() == pytest.approx(list(SEED_MOVE_M))


@pytest.mark.parametrize(
    ("data", "error", "message"),
    [
        (
            {"arms": {}},
            rrp_pin.ConfigError,
            r"c.toml: unknown table \[arms\]; did you mean 'arm'\? "
            r"valid tables: arm, load, path, profile, robot, limits, trajectory$",
        ),
        (
            {"arm": {"s3max": 1}},
            rrp_pin.ConfigError,
            r"unknown key 's3max' in \[arm\]; did you mean 's3_max'\? "
            r"valid keys in \[arm\]: d1, s3_max, a2, m1, m2, m3$",
        ),
        ({"arm": 3}, rrp_pin.InvalidValueError, r"arm = 3: expected a table \[arm\] with keys"),
        (
            {"arm": {"d1": "0.1"}},
            rrp_pin.InvalidValueError,
            r"\[arm\] d1 = '0.1': expected a number in m",
        ),
        (
            {"arm": {"m3": -3}},
            rrp_pin.InvalidValueError,
            r"\[arm\] m3 = -3.0: expected a non-negative mass",
        ),
        (
            {"arm": {"a2": 0.2}},
            rrp_pin.InvalidValueError,
            r"\[arm\] a2 = 0.2: expected a length below s3_max",
        ),
        ({"arm": {"d1": True}}, rrp_pin.InvalidValueError, r"\[arm\] d1 = True: expected a number"),
        (
            {"arm": {"d1": math.nan}},
            rrp_pin.InvalidValueError,
            r"\[arm\] d1 = nan: expected a finite number",
        ),
        (
            {"load": {"force": [1, 2]}},
            rrp_pin.InvalidValueError,
            r"\[load\] force = \[1, 2\]: expected a vector of 3 numbers \[x, y, z\] in N",
        ),
        (
            {"load": {"force": 15}},
            rrp_pin.InvalidValueError,
            r"\[load\] force = 15: expected a vector of 3 numbers",
        ),
        (
            {"load": {"gravity": [0, 0, math.inf]}},
            rrp_pin.InvalidValueError,
            r"\[load\] gravity = .*finite",
        ),
        (
            {"path": {"end": [0, "a", 0]}},
            rrp_pin.InvalidValueError,
            r"\[path\] end = \[0, 'a', 0\]: expected a vector of 3 numbers",
        ),
        (
            {"profile": {"v_max": 0}},
            rrp_pin.InvalidValueError,
            r"\[profile\] v_max = 0.0: expected a positive number",
        ),
        (
            {"profile": {"a_max": -1}},
            rrp_pin.InvalidValueError,
            r"\[profile\] a_max = -1.0: expected a positive number",
        ),
        (
            {"profile": {"rate": 0}},
            rrp_pin.InvalidValueError,
            r"\[profile\] rate = 0.0: expected a positive number",
        ),
    ],
)
def test_bad_configs_name_the_key(data, error, message):
    with pytest.raises(error, match=message):
        parse_config(data, "c.toml")


def test_missing_and_malformed_files(tmp_path):
    with pytest.raises(
        rrp_pin.ConfigError, match=r"nope.toml: config file not found; give the path of a TOML file"
    ):
        load_config(tmp_path / "nope.toml")
    bad = tmp_path / "bad.toml"
    bad.write_text("[arm\nd1 = 1\n")
    with pytest.raises(
        rrp_pin.ConfigError, match=r"bad.toml: not valid TOML \(.*line 1.*\); fix the syntax there"
    ):
        load_config(bad)
    good = tmp_path / "good.toml"
    good.write_text("[profile]\nrate = 20\n")
    assert load_config(good).rate_hz == 20.0


def test_readme_example_config_is_the_seed_case():
    readme = (Path(__file__).resolve().parents[2] / "README.md").read_text(encoding="utf-8")
    block = readme.split("```toml\n", 1)[1].split("```", 1)[0]
    case = parse_config(tomllib.loads(block), "README.md")
    seed = Case()
    assert case.arm == seed.arm
    assert (case.force_world, case.gravity_world) == (seed.force_world, seed.gravity_world)
    assert (case.v_max_mps, case.a_max_mps2, case.rate_hz) == (0.016, 0.0375, 10.0)
    np.testing.assert_allclose(case.task().points_m, seed.task().points_m, atol=5e-6)
    np.testing.assert_array_equal(case.task().points_m[0], seed.task().points_m[0])


def test_robot_table_makes_a_robot_case(tmp_path):
    data = {
        "robot": {
            "urdf": "arms/one.urdf",
            "tip_frame": "tip",
            "q_start": [0.1],
            "locked_joints": [],
            "tip_offset": [0.0, 0.0, 0.05],
            "package_dirs": ["meshes", "/opt/ros/share"],
        },
        "path": {"move": [0.0, 0.0, -0.1]},
        "limits": {"effort": [5]},
    }
    case = parse_config(data, str(tmp_path / "case.toml"))
    assert case.arm == rrp_pin.RobotSpec(
        urdf=str(tmp_path / "arms" / "one.urdf"),
        tip_frame="tip",
        q_start=(0.1,),
        tip_offset=(0.0, 0.0, 0.05),
        package_dirs=(str(tmp_path / "meshes"), "/opt/ros/share"),
    )
    assert case.effort_limits == (5.0,)
    assert case.move_m == (0.0, 0.0, -0.1)
    assert case.force_world == (0.0, 0.0, 0.0)  # a robot takes no seed force


@pytest.mark.parametrize(
    ("data", "message"),
    [
        ({"arm": {}, "robot": {"urdf": "a"}}, r"both \[arm\] and \[robot\]; give \[arm\] for"),
        ({"robot": {"urdf": 3}}, r"^\[robot\] urdf = 3: expected a string in quotes$"),
        (
            {"robot": {"urdf": "a", "q_start": 0.1}},
            r"^\[robot\] q_start = 0.1: expected a list of numbers in rad or m$",
        ),
        (
            {"robot": {"urdf": "a", "locked_joints": "j"}},
            r"^\[robot\] locked_joints = 'j': expected a list of strings in quotes$",
        ),
        ({"limits": {"effort": [1, -2, 3]}}, r"^\[limits\] effort = -2.0: expected a positive"),
        (
            {"robot": {}},
            r"^\[robot\] urdf or example_robot_data = 'neither given': expected exactly one of "
            r"the two keys \(e.g. example_robot_data = \"ur5\", or urdf",
        ),
    ],
)
def test_bad_robot_tables_name_the_key(data, message):
    with pytest.raises((rrp_pin.ConfigError, rrp_pin.InvalidValueError), match=message):
        parse_config(data, "c.toml")


def test_a_case_as_config_reads_back_as_the_same_case(tmp_path):

    (tmp_path / "arm.urdf").write_text("<robot name='x'/>")
    text = (
        '[robot]\nurdf = "arm.urdf"\ntip_frame = "tip"\nq_start = [0.1, 0.2]\n'
        "[load]\nforce = [1, 2, 3]\n[path]\nmove = [0, 0.1, 0]\n[profile]\nrate = 20\n"
        "[limits]\neffort = [5, 6]\n"
    )
    (tmp_path / "case.toml").write_text(text)
    case = load_config(tmp_path / "case.toml")
    data = case_as_config(case)
    assert data["robot"]["urdf"] == str((tmp_path / "arm.urdf").resolve())
    assert data["limits"] == {"effort": [5.0, 6.0]}
    assert data["path"] == {"move": [0.0, 0.1, 0.0]}  # no start given: the default stays
    assert parse_config(data) == dataclasses.replace(
        case, arm=dataclasses.replace(case.arm, urdf=str((tmp_path / "arm.urdf").resolve()))
    )
    seed = rrp_pin.seed_case()
    assert parse_config(case_as_config(seed)) == seed


def test_via_points_and_a_rest_make_a_task_that_reads_back():
    text = (
        "[path]\nvia = [[0.1, -0.02, 0.1], [0.08, 0.04, 0.14]]\nend = [0.06, 0.06, 0.1]\n"
        "[profile]\ndwell = 0.5\n"
    )
    case = parse_config(tomllib.loads(text))
    assert case.via_m == ((0.1, -0.02, 0.1), (0.08, 0.04, 0.14))
    assert case.dwell_s == 0.5
    task = case.task()
    np.testing.assert_array_equal(
        task.points_m,
        [[0.125, 0.0, 0.125], [0.1, -0.02, 0.1], [0.08, 0.04, 0.14], [0.06, 0.06, 0.1]],
    )
    data = case_as_config(case, task)
    assert data["path"] == {
        "start": [0.125, 0.0, 0.125],
        "end": [0.06, 0.06, 0.1],
        "via": [[0.1, -0.02, 0.1], [0.08, 0.04, 0.14]],
    }
    assert data["profile"]["dwell"] == 0.5
    assert parse_config(data) == dataclasses.replace(case, start_m=(0.125, 0.0, 0.125))
    assert "path" not in case_as_config(rrp_pin.seed_case())  # no via = [], which is an error


def test_readme_task_config_is_the_example_task():
    root = Path(__file__).resolve().parents[2]
    block = (root / "README.md").read_text(encoding="utf-8").split("```toml\n")[2]
    example = load_config(root / "docs" / "examples" / "task.toml")
    assert parse_config(tomllib.loads(block.split("```", 1)[0]), "README.md") == example
    assert (len(example.via_m), example.dwell_s) == (2, 0.5)
