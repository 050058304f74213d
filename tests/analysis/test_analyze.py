"""The seed case analysed: closed forms, the errata explained, self-checks, path errors."""

from __future__ import annotations

import dataclasses
import re
from pathlib import Path

import closed_form
import numpy as np
import pinocchio as pin
import pytest
from independent import (
    gradient,
    jacobian,
    load_urdf,
    potential_energy,
    task_reference,
    tip_position,
)

import rrp_pin
from rrp_pin.outputs.seed_table import load_appendix
from rrp_pin.robot.robot import RobotSpec
from rrp_pin.rrp import kinematics

ROOT = Path(__file__).resolve().parents[2]
ERRATA = ROOT / "docs" / "seed-errata.md"
FORCE = np.array([15.0, -20.0, 15.0])


def _agrees(ours: float, printed: float, decimals: int) -> bool:
    return abs(ours - printed) <= 0.5 * 10.0**-decimals + 1e-9


def test_our_values_are_the_closed_forms(seed_analysis):
    """Our values are physics, not a fit: the report's equations with consistent signs."""
    q = seed_analysis.q
    np.testing.assert_allclose(
        seed_analysis.gravity, closed_form.gravity_torques(q, rrp_pin.ArmParams()), atol=1e-12
    )
    np.testing.assert_allclose(seed_analysis.force, closed_form.force_torques(q, FORCE), atol=1e-12)


def _report_tau2_with_fy_sign_flipped(q: np.ndarray) -> np.ndarray:
    c1, s1, c2, s2, s3 = np.cos(q[:, 0]), np.sin(q[:, 0]), np.cos(q[:, 1]), np.sin(q[:, 1]), q[:, 2]
    fx, fy, fz = FORCE
    return 1e3 * s3 * (fx * c1 * s2 - fy * s1 * s2 - fz * c2)


def test_e2_fy_sign_flip_reproduces_the_reports_tau2_column(seed_analysis):
    _, table = load_appendix()
    flipped = _report_tau2_with_fy_sign_flipped(seed_analysis.q)
    assert np.max(np.abs(flipped - table["external_tau2_Nmm"])) < 0.5


def _state_at(time_s: float) -> np.ndarray:
    case = rrp_pin.seed_case()
    return kinematics.ik(case.task().point(time_s), 0.125)[np.newaxis]


def test_e3_the_2_000_s_row_is_the_state_at_1_9898_s():
    times, table = load_appendix()
    row = int(np.flatnonzero(times == 2.0)[0])
    q = _state_at(1.9898)
    gravity = -closed_form.gravity_torques(q, rrp_pin.ArmParams())[0]
    force = closed_form.force_torques(q, FORCE)[0]
    assert _agrees(1e3 * gravity[1], table["gravity_tau2_Nmm"][row], 0)
    assert _agrees(gravity[2], table["gravity_f3_N"][row], 3)
    assert _agrees(1e3 * force[0], table["external_tau1_Nmm"][row], 0)
    assert _agrees(_report_tau2_with_fy_sign_flipped(q)[0], table["external_tau2_Nmm"][row], 0)
    assert _agrees(force[2], table["external_f3_N"][row], 2)


def _errata_tables() -> list[list[str]]:
    rows = []
    for line in ERRATA.read_text(encoding="utf-8").splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if line.startswith("|") and len(cells) == 4 and re.fullmatch(r"-?[\d.]+", cells[1]):
            rows.append(cells)
    return rows


def test_errata_page_quotes_our_values(seed_analysis):
    e2 = [r for r in _errata_tables() if re.fullmatch(r"\d\.\d{3}", r[0])]
    assert len(e2) == 24
    flipped = _report_tau2_with_fy_sign_flipped(seed_analysis.q)
    for t_text, _, corrected, flipped_text in e2:
        i = int(np.argmin(np.abs(seed_analysis.t_s - float(t_text))))
        assert f"{1e3 * seed_analysis.force[i, 1]:.1f}" == corrected
        assert f"{flipped[i]:.1f}" == flipped_text
    e3 = [r for r in _errata_tables() if not re.fullmatch(r"\d\.\d{3}", r[0])]
    i = int(np.flatnonzero(np.isclose(seed_analysis.t_s, 2.0))[0])
    ours_at_2 = [
        f"{-1e3 * seed_analysis.gravity[i, 1]:.1f}",
        f"{-seed_analysis.gravity[i, 2]:.3f}",
        f"{1e3 * seed_analysis.force[i, 0]:.1f}",
        f"{seed_analysis.force[i, 2]:.2f}",
    ]
    assert [r[2] for r in e3] == ours_at_2


def test_check_passes_and_catches_a_corrupted_result(seed_analysis):
    seed_analysis.check()
    moved = seed_analysis.p_m.copy()
    moved[5, 2] += 1e-6
    with pytest.raises(
        rrp_pin.ResultCheckError, match=r"forward kinematics of q against p off by 1e-06"
    ):
        dataclasses.replace(seed_analysis, p_m=moved).check()
    keep = ~np.isclose(seed_analysis.t_s, seed_analysis.task.segments[0].profile.t1_s)
    without_t1 = dataclasses.replace(
        seed_analysis,
        **{
            name: getattr(seed_analysis, name)[keep]
            for name in ("t_s", "q", "p_m", "gravity", "force")
        },
    )
    with pytest.raises(
        rrp_pin.ResultCheckError,
        match=r"sample times \(0, every segment's start, t1, t2 and end, T, increasing\)",
    ):
        without_t1.check()


def test_peaks_are_the_largest_magnitudes(seed_analysis):
    peaks = {(p.joint, p.part): p for p in seed_analysis.peaks()}
    total = seed_analysis.gravity + seed_analysis.force
    for j, joint in enumerate(seed_analysis.joint_names):
        i = int(np.argmax(np.abs(total[:, j])))
        assert peaks[(joint, "total")].value == total[i, j]
        assert peaks[(joint, "total")].time_s == seed_analysis.t_s[i]
    assert peaks[("theta2", "force")].value == pytest.approx(-2.1323907, abs=1e-7)


def test_unreachable_path_names_the_first_bad_point_and_time():
    # From home straight outwards: the tip leaves the stroke right after the start.
    case = rrp_pin.Case(end_m=(0.2, 0.0, 0.125))
    with pytest.raises(
        rrp_pin.UnreachableError, match=r"point \(125, 0, 125\) mm at t = 7.3"
    ) as info:
        rrp_pin.analyze(case)
    assert info.value.time_s == pytest.approx(np.sqrt(2 * 1e-12 / 0.0375), rel=1e-3)


def test_axis_crossing_between_samples_is_caught():
    # Through the z axis at the middle of the path, at t = T/2 = 4.633 s, between samples.
    case = rrp_pin.Case(start_m=(0.05, 0.05, 0.125), end_m=(-0.05, -0.05, 0.125))
    task = case.task()
    assert not np.any(np.isclose(task.sample_times(10.0), task.duration_s / 2))
    with pytest.raises(
        rrp_pin.AxisSingularityError, match=r"point \(0, 0, 125\) mm at t = 4.633 s"
    ):
        rrp_pin.analyze(case)


def test_arm_must_match_the_case(seed_arm):
    case = rrp_pin.Case(arm=rrp_pin.ArmParams(d1=0.2))
    with pytest.raises(
        rrp_pin.InvalidValueError,
        match=r"arm = ArmParams\(d1=0.125.*expected a robot built for the case's ArmParams\(d1=0.2",
    ):
        rrp_pin.analyze(case, seed_arm)


def test_analyze_takes_a_config_file_or_an_arm_alone(tmp_path):
    config = tmp_path / "case.toml"
    config.write_text("[arm]\nm3 = 6.0\n[load]\nforce = [0, 0, 0]\n")
    from_file = rrp_pin.analyze(config)
    assert from_file.case == rrp_pin.Case(arm=rrp_pin.ArmParams(m3=6.0), force_world=(0, 0, 0))
    assert rrp_pin.analyze(str(config)).case == from_file.case
    heavy = rrp_pin.build_arm(m3=6.0)
    on_arm = rrp_pin.analyze(arm=heavy)
    assert on_arm.arm is heavy
    assert on_arm.case == rrp_pin.Case(arm=heavy.spec)
    # The seed's path on a heavier link 3: the gravity part of f3 doubles, m3 g sin(theta2).
    seed = rrp_pin.analyze()
    np.testing.assert_allclose(on_arm.gravity[:, 2], 2 * seed.gravity[:, 2], rtol=1e-12)
    expected = 6.0 * 9.81 * np.sin(on_arm.q[:, 1])
    np.testing.assert_allclose(on_arm.gravity[:, 2], expected, rtol=1e-12)


def test_analyze_names_a_missing_config_file(tmp_path):
    with pytest.raises(rrp_pin.ConfigError, match="config file not found"):
        rrp_pin.analyze(tmp_path / "none.toml")


HOME = (0.125, 0.0, 0.125)
VIA = ((0.10, -0.02, 0.10), (0.08, 0.04, 0.14))
END = (0.06, 0.06, 0.10)


def test_a_task_matches_an_independent_reference_at_every_sample(task_analysis):
    """Profile from first principles, closed-form inverse kinematics, finite differences."""
    analysis = task_analysis
    case = analysis.case
    assert (case.via_m, case.end_m, case.dwell_s) == (VIA, END, 0.5)  # docs/examples/task.toml
    _, switches, position = task_reference(np.array([HOME, *VIA, END]), 0.016, 0.0375, 0.5)
    reference = [position(float(t)) for t in analysis.t_s]
    p = np.array([point for point, _ in reference])
    np.testing.assert_allclose(analysis.p_m, p, atol=1e-12)
    np.testing.assert_array_equal(analysis.segment, [k + 1 for _, k in reference])
    assert all(np.min(np.abs(analysis.t_s - t)) < 1e-12 for t in switches)
    rel = p - np.array([0.0, 0.0, 0.125])
    q = np.column_stack(
        [
            np.arctan2(p[:, 1], p[:, 0]),
            np.arctan2(rel[:, 2], np.hypot(rel[:, 0], rel[:, 1])),
            np.linalg.norm(rel, axis=1),
        ]
    )
    np.testing.assert_allclose(analysis.q, q, atol=1e-12)
    robot = load_urdf(analysis.arm.urdf)
    g = np.array(case.gravity_world)
    for i in range(0, len(q), 4):  # every fourth sample: yourdfpy is slow
        expected = gradient(lambda x: potential_energy(robot, x, g), q[i])
        np.testing.assert_allclose(analysis.gravity[i], expected, atol=1e-7)
        jac = jacobian(lambda x: tip_position(robot, x), q[i])
        np.testing.assert_allclose(analysis.force[i], -jac.T @ FORCE, atol=1e-7)
    analysis.check()


def test_the_task_table_has_its_segments_and_rests(task_analysis):
    table = dict(task_analysis.columns())
    segment = table["segment"]
    assert segment.dtype.kind == "i"
    assert set(segment) == {1, 2, 3}
    assert np.all(np.diff(segment) >= 0)
    t = task_analysis.t_s
    for number, via in enumerate(VIA, 1):
        arrival = task_analysis.task.segments[number - 1].end_s
        resting = (segment == number) & (t >= arrival)
        assert np.count_nonzero(resting) == 6  # the arrival and five samples of the 0.5 s rest
        assert np.all(table["speed_mps"][resting] == 0.0)
        np.testing.assert_array_equal(task_analysis.p_m[resting], np.tile(via, (6, 1)))
        assert np.ptp(task_analysis.total[resting], axis=0).max() == 0.0
        moving = (segment == number) & (t > t[segment == number][0]) & (t < arrival)
        assert np.all(table["speed_mps"][moving] > 0.0)


def test_an_unreachable_via_point_names_its_segment_point_and_time():
    # Segment 2 runs from (100, -20, 100) mm outwards to (200, 0, 125) mm: it leaves the
    # 125 mm stroke at tau where |a + tau d| = 0.125 (a, d relative to R2).
    case = rrp_pin.Case(via_m=(VIA[0], (0.2, 0.0, 0.125)), end_m=END)
    a, d = np.array([0.10, -0.02, -0.025]), np.array([0.1, 0.02, 0.025])
    tau = (-(a @ d) + np.sqrt((a @ d) ** 2 - (d @ d) * (a @ a - 0.125**2))) / (d @ d)
    first = case.task().segments[0].profile.duration_s
    second = rrp_pin.TrapezoidalProfile(float(np.linalg.norm(d)), 0.016, 0.0375)
    when = first + float(second.time_at(tau * np.linalg.norm(d)))
    point = 1e3 * (np.array(VIA[0]) + tau * d)
    text = ", ".join(f"{c:.6g}" for c in point)
    arrival = first + second.duration_s  # where the reach is largest: 200 mm
    with pytest.raises(rrp_pin.UnreachableError) as info:
        rrp_pin.analyze(case)
    assert str(info.value) == (
        f"point ({text}) mm on segment 2 at t = {when:.4g} s is out of reach: it needs s3 just "
        f"above 125 mm there, and up to 200 mm at t = {arrival:.4g} s, but the stroke is "
        "[0, 125] mm; move the point or change a2/s3_max"
    )
    assert (info.value.segment, info.value.time_s) == (2, pytest.approx(when, abs=1e-9))


def test_an_axis_crossing_on_a_later_segment_is_caught_between_samples():
    # Segment 2 crosses the z axis at its middle, between samples: (50, 50) to (-50, -50) mm.
    case = rrp_pin.Case(
        start_m=(0.05, 0.05, 0.1), via_m=((0.05, 0.05, 0.125),), end_m=(-0.05, -0.05, 0.125)
    )
    task = case.task()
    middle = task.segments[1].start_s + 0.5 * task.segments[1].profile.duration_s
    assert np.min(np.abs(task.sample_times(10.0) - middle)) > 0.01
    with pytest.raises(
        rrp_pin.AxisSingularityError,
        match=rf"^point \(0, 0, 125\) mm on segment 2 at t = {middle:.4g} s is on the theta1 axis",
    ):
        rrp_pin.analyze(case)


def test_each_segment_near_the_axis_warns_by_its_number():
    near = ((0.1, 0.005, 0.125), (-0.1, 0.005, 0.125))
    case = rrp_pin.Case(start_m=(0.1, 0.05, 0.125), via_m=near, end_m=(-0.1, 0.05, 0.125))
    warnings = rrp_pin.analyze(case).path_warnings
    assert len(warnings) == 1
    assert warnings[0].startswith("segment 2: the path passes 5 mm from the theta1 axis (at t = ")


def test_a_rest_without_via_points_warns_that_it_does_nothing():
    analysis = rrp_pin.analyze(rrp_pin.Case(dwell_s=1.0))
    assert analysis.warnings == (
        "[profile] dwell = 1 s has no effect: the tip rests only at via points, and this path "
        "has none ([path] via)",
    )
    assert analysis.task.duration_s == rrp_pin.analyze().task.duration_s


def test_a_robot_task_is_tracked_through_every_point():
    spec = RobotSpec(
        example_robot_data="ur5", tip_frame="tool0", q_start=(0.0, -1.2, 1.5, -1.9, -1.57, 0.0)
    )
    robot = rrp_pin.load_robot(spec)
    start = robot.fk(robot.q_start)
    points = start + np.array([[0.0, 0.0, 0.0], [0.05, 0.0, -0.05], [0.05, 0.08, -0.05]])
    case = rrp_pin.Case(
        arm=spec, via_m=(tuple(points[1]),), end_m=tuple(points[2]), v_max_mps=0.2, a_max_mps2=0.5
    )
    analysis = rrp_pin.analyze(case, robot)
    model, data = robot.model, robot.model.createData()
    frame = model.getFrameId("tool0")
    for q, target in zip(analysis.q, analysis.p_m, strict=True):
        pin.framesForwardKinematics(model, data, q)
        assert np.linalg.norm(data.oMf[frame].translation - target) < 1e-6
    for segment in analysis.task.segments:
        i = int(np.flatnonzero(analysis.t_s == segment.end_s)[0])
        np.testing.assert_allclose(analysis.p_m[i], points[segment.number], atol=1e-15)
        here = analysis.segment == segment.number
        offset = analysis.p_m[here] - segment.path.start_m
        along = np.outer(offset @ segment.path.direction, segment.path.direction)
        assert np.max(np.linalg.norm(offset - along, axis=1)) < 1e-12
    analysis.check()


def test_the_fine_grid_integrates_every_phase_exactly_for_cubics(task_analysis):
    task = task_analysis.task
    t, w = task.fine_grid()
    assert t[0] == 0.0
    assert t[-1] == task.duration_s
    assert np.all(np.diff(t) > 0)
    assert np.sum(w) == pytest.approx(task.duration_s, rel=1e-14)
    resting = np.zeros(len(t), dtype=bool)
    for a, b in zip(task.segments[:-1], task.segments[1:], strict=True):
        resting |= (t > a.end_s) & (t < b.start_s)
    assert np.sum(resting) == 4  # two times a rest: the efforts are constant there
    # Simpson is exact for cubics inside each phase; the gaps of 2e-6 s cost O(1e-12).
    moving = rrp_pin.Task.through(task.points_m, 0.016, 0.0375)  # the same, no rests
    t, w = moving.fine_grid()
    assert w @ t**3 == pytest.approx(moving.duration_s**4 / 4, rel=1e-9)
    for switch in moving.switch_times_s[1:-1]:  # both sides of every jump
        assert np.any(np.isclose(t, switch - 1e-6, atol=1e-12, rtol=0))
        assert np.any(np.isclose(t, switch + 1e-6, atol=1e-12, rtol=0))
