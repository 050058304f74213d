"""Tasks of several moves against a profile from first principles (tests/independent.py)."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from independent import task_reference

from rrp_pin import InvalidValueError, Task, TrapezoidalProfile

V, A = 0.016, 0.0375
POINTS = np.array(
    [[0.125, 0.0, 0.125], [0.10, -0.02, 0.10], [0.08, 0.04, 0.14], [0.06, 0.06, 0.10]]
)
SHORT = np.array([[0.1, 0.0, 0.1], [0.1, 0.003, 0.1], [0.1, 0.003, 0.15]])  # a triangle first


@pytest.mark.parametrize("dwell", [0.0, 0.5])
@pytest.mark.parametrize("points", [POINTS, SHORT], ids=["trapezoids", "with-a-triangle"])
def test_every_sample_is_on_the_first_principles_profile(points, dwell):
    task = Task.through(points, V, A, dwell_s=dwell)
    total, switches, position = task_reference(points, V, A, dwell)
    assert task.duration_s == pytest.approx(total, abs=1e-12)
    np.testing.assert_allclose(task.switch_times_s, switches, atol=1e-12)
    t = task.sample_times(10.0)
    expected = [position(float(x)) for x in t]
    np.testing.assert_allclose(task.point(t), [p for p, _ in expected], atol=1e-12)
    np.testing.assert_array_equal(task.segment_index(t), [k for _, k in expected])


def test_samples_are_the_grid_and_every_switch_time():
    task = Task.through(POINTS, V, A, dwell_s=0.5)
    t = task.sample_times(10.0)
    for switch in task.switch_times_s:
        assert np.min(np.abs(t - switch)) == 0.0
    grid = np.arange(0, math.floor(10 * task.duration_s) + 1) / 10.0
    near_switch = np.min(np.abs(grid[:, None] - task.switch_times_s[None, :]), axis=1) <= 1e-9
    assert set(grid[~near_switch]) <= set(t)
    assert len(t) == np.count_nonzero(~near_switch) + len(task.switch_times_s)
    assert np.all(np.diff(t) > 1e-9)
    assert (t[0], t[-1]) == (0.0, task.duration_s)


def test_without_rest_a_boundary_is_one_sample_of_the_next_segment():
    task = Task.through(POINTS, V, A)
    t = task.sample_times(10.0)
    for before, after in zip(task.segments[:-1], task.segments[1:], strict=True):
        assert before.end_s == after.start_s
        i = int(np.flatnonzero(t == after.start_s)[0])
        assert task.segment_index(t[i]) == after.number - 1
        assert task.acceleration(t[i]) == pytest.approx(A)  # the side after: the start
    assert len(t) == len(np.unique(t))


def test_position_is_continuous_and_the_tip_rests_at_each_via_point():
    task = Task.through(POINTS, V, A, dwell_s=0.5)
    for k, segment in enumerate(task.segments):
        for edge in (segment.start_s, segment.end_s):
            sides = task.point([edge - 1e-7, edge, edge + 1e-7])
            assert np.max(np.abs(np.diff(sides, axis=0))) < 1e-9  # v = 0 there: O(dt^2)
            assert task.velocity(edge) == 0.0
        if k < len(task.segments) - 1:
            rest = np.linspace(segment.end_s, segment.end_s + 0.5, 11)
            np.testing.assert_array_equal(task.point(rest), np.tile(POINTS[k + 1], (11, 1)))
            assert np.all(task.velocity(rest) == 0.0)
            assert np.all(task.acceleration(rest[1:-1]) == 0.0)
            assert task.acceleration(rest[-1]) == pytest.approx(A)  # the next move starts
            assert task.acceleration(rest[0]) == pytest.approx(-A)  # the side before: braking
            assert np.all(task.segment_index(rest[:-1]) == k)
            assert task.segment_index(rest[-1]) == k + 1


def test_distance_is_the_integral_of_the_speed():
    task = Task.through(POINTS, V, A, dwell_s=0.25)
    t = np.linspace(0.0, task.duration_s, 200_001)
    v = task.velocity(t)
    travelled = np.concatenate([[0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) * np.diff(t))])
    np.testing.assert_allclose(task.distance(t), travelled, atol=1e-9)
    assert task.distance(task.duration_s) == pytest.approx(task.length_m, abs=1e-15)
    speed = np.linalg.norm(np.gradient(task.point(t), t, axis=0), axis=1)
    inner = np.all(np.abs(t[:, None] - task.switch_times_s[None, :]) > 1e-4, axis=1)
    np.testing.assert_allclose(speed[inner], v[inner], atol=1e-7)


def test_one_segment_is_the_plain_profile_exactly():
    task = Task.through(POINTS[:2], V, A)
    profile = TrapezoidalProfile(float(np.linalg.norm(POINTS[1] - POINTS[0])), V, A)
    t = profile.sample_times(10.0)
    np.testing.assert_array_equal(task.sample_times(10.0), t)
    np.testing.assert_array_equal(task.distance(t), profile.position(t))
    np.testing.assert_array_equal(task.acceleration(t), profile.acceleration(t))
    assert task.duration_s == profile.duration_s


@pytest.mark.parametrize(
    ("points", "dwell", "message"),
    [
        (
            [POINTS[0], POINTS[1], POINTS[1], POINTS[3]],
            0.0,
            r"^via\[1\] = \(0.1, -0.02, 0.1\): expected a point other than via\[0\], the point "
            r"before it \(segment 2 would have no length; remove one of the two or move it\)$",
        ),
        (
            [POINTS[0], POINTS[0]],
            0.0,
            r"^end = \(0.125, 0.0, 0.125\): expected a point other than the start \(the path "
            r"would have no length\)$",
        ),
        ([POINTS[0]], 0.0, r"^points = .*: expected two or more points"),
        (POINTS, -0.1, r"^dwell = -0.1: expected a rest time of 0 s or more$"),
        (POINTS, math.nan, r"^dwell = nan: expected a finite number"),
    ],
    ids=["repeated via", "no move", "one point", "negative dwell", "nan dwell"],
)
def test_bad_tasks_name_the_point_or_the_rest(points, dwell, message):
    with pytest.raises(InvalidValueError, match=message):
        Task.through(points, V, A, dwell_s=dwell)


def test_too_many_samples_over_the_task_name_the_rate():
    task = Task.through(POINTS, V, A, dwell_s=0.5)
    with pytest.raises(
        InvalidValueError, match=r"^rate = 1000000.0: expected at most 7.96e\+04 Hz for this task"
    ):
        task.sample_times(1e6)


@settings(max_examples=60, deadline=None)
@given(
    points=st.lists(
        st.tuples(*(st.floats(-1.0, 1.0) for _ in range(3))), min_size=2, max_size=5
    ).filter(lambda ps: all(math.dist(p, q) > 1e-3 for p, q in itertools.pairwise(ps))),
    dwell=st.floats(0.0, 2.0),
    rate=st.floats(1.0, 50.0),
)
def test_property_the_tip_runs_through_every_point_in_order(points, dwell, rate):
    task = Task.through(points, 0.3, 0.7, dwell_s=dwell)
    t = task.sample_times(rate)
    s = task.distance(t)
    assert np.all(np.diff(s) >= -1e-15)
    for segment in task.segments:
        at_start, at_end = task.point([segment.start_s, segment.end_s])
        np.testing.assert_allclose(at_start, segment.path.start_m, atol=1e-12)
        np.testing.assert_allclose(at_end, segment.path.end_m, atol=1e-12)
        here = task.segment_index(t) == segment.number - 1
        offset = task.point(t[here]) - segment.path.start_m
        along = offset @ segment.path.direction
        across = offset - np.outer(along, segment.path.direction)
        assert np.max(np.linalg.norm(across, axis=1)) < 1e-12
        assert np.all(task.velocity(t[here]) <= segment.profile.v_peak_mps + 1e-15)
