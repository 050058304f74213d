"""Each kind of motion in the outputs: the case line, the report, the summary, figure, scene."""

from __future__ import annotations

import json

import numpy as np
import pytest

import rrp_pin
from rrp_pin.analysis.describe import case_line
from rrp_pin.analysis.motion_view import view_of
from rrp_pin.config.parse import case_as_config, parse_config
from rrp_pin.outputs.summary import summary_json

Q_END = (0.6, 0.3, 0.08)
VIA_Q = ((0.3, -0.2, 0.1),)


@pytest.fixture(scope="module")
def joint_move(seed_arm) -> rrp_pin.Analysis:
    case = rrp_pin.Case(kind="joint", q_end=Q_END, via_q=VIA_Q, dwell_s=0.25, rate_hz=20.0)
    return rrp_pin.analyze(case, seed_arm)


@pytest.fixture(scope="module")
def trajectory(seed_arm) -> rrp_pin.Analysis:
    t = 1.0 + np.linspace(0.0, 1.5, 61)
    q = np.column_stack([0.3 * np.sin(t), 0.2 * np.cos(t), 0.1 + 0.01 * t])
    return rrp_pin.analyze_trajectory(seed_arm, t, q)


def test_a_joint_move_is_told_as_one_in_every_output(joint_move):
    view = view_of(joint_move)
    assert view.where(joint_move) == "a joint-space move of 2 segments"
    line = case_line(joint_move)
    assert (
        "joint move from (0, 0, 0.125) through (0.3, -0.2, 0.1) to (0.6, 0.3, 0.08) rad or m"
        in line
    )
    assert "2 segments, 0.25 s rest at each via point" in line
    report = rrp_pin.report_markdown(joint_move)
    assert "along a joint-space move of 2 segments" in report.splitlines()[0]
    assert "| end configuration q2 | (0.6, 0.3, 0.08) | rad or m |" in report
    assert "| 2 | (0.3, -0.2, 0.1) | (0.6, 0.3, 0.08) |" in report  # the Segments table
    data = json.loads(summary_json(joint_move, []))
    assert data["task"]["kind"] == "joint"
    assert [s["q_to"] for s in data["task"]["segments"]] == [list(VIA_Q[0]), list(Q_END)]
    assert data["task"]["tip_length_m"] == pytest.approx(joint_move.path_s_m[-1])
    assert parse_config(data["case"]) == joint_move.case  # the summary's case runs again


def test_a_trajectory_is_told_by_its_rows_and_where_its_rates_come_from(trajectory):
    line = case_line(trajectory)
    assert "trajectory of 61 rows from t = 1 s, rates from the spline" in line
    assert line.endswith("; 61 samples")
    report = rrp_pin.report_markdown(trajectory)
    assert "along a trajectory" in report.splitlines()[0]
    assert "| velocities and accelerations | from the spline |  |" in report
    assert "## Segments" not in report
    data = json.loads(summary_json(trajectory, []))
    assert data["task"] == {
        "kind": "trajectory",
        "rows": 61,
        "start_s": 1.0,
        "duration_s": pytest.approx(1.5, rel=1e-15),
        "rates_from": "spline",
        "tip_length_m": pytest.approx(trajectory.path_s_m[-1]),
    }
    assert "path" not in case_as_config(trajectory.case)


def test_the_profile_figure_and_the_scenes_path_follow_the_samples(joint_move, trajectory):
    for analysis in (joint_move, trajectory):
        profile = view_of(analysis).profile(analysis)
        np.testing.assert_array_equal(profile.times_s, analysis.t_s)
        np.testing.assert_array_equal(profile.velocity(analysis.t_s), analysis.speed_mps)
        np.testing.assert_array_equal(profile.distance(analysis.t_s), analysis.path_s_m)
        drawing = view_of(analysis).drawing(analysis)
        assert drawing.tubes == []
        np.testing.assert_array_equal(drawing.polyline, analysis.p_m)
    marked = view_of(joint_move).drawing(joint_move).points
    np.testing.assert_allclose(marked[1], joint_move.arm.fk(VIA_Q[0]), atol=1e-15)
    figures = rrp_pin.make_figures(trajectory)
    axes = figures["profile"].axes
    assert axes[-1].get_xlim() == (1.0, 2.5)  # the trajectory's own times
