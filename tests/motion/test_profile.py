"""The time-optimal trapezoidal profile and its sample times."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import rrp_pin
from rrp_pin import TrapezoidalProfile

SEED = TrapezoidalProfile(0.03125, 0.016, 0.0375)


def test_seed_switch_times_match_the_report():
    # Report: t1 = 0.427 s, t2 = 1.953 s, T = 2.380 s (three decimals).
    assert round(SEED.t1_s, 3) == 0.427
    assert round(SEED.t2_s, 3) == 1.953
    assert round(SEED.duration_s, 3) == 2.380
    assert SEED.t1_s == pytest.approx(0.016 / 0.0375, rel=1e-15)
    assert SEED.duration_s == pytest.approx(0.03125 / 0.016 + 0.016 / 0.0375, rel=1e-15)
    assert not SEED.is_triangular


def test_seed_sample_times_are_the_reports_27_rows():
    report = [round(0.1 * k, 1) for k in range(24)] + [0.427, 1.953, 2.380]
    assert np.round(SEED.sample_times(10.0), 3).tolist() == sorted(report)


def test_triangular_profile_when_too_short_for_v_max():
    profile = TrapezoidalProfile(0.004, 0.016, 0.0375)  # needs 6.83 mm to reach v_max
    assert profile.is_triangular
    assert profile.t1_s == profile.t2_s == pytest.approx(math.sqrt(0.004 / 0.0375))
    assert profile.v_peak_mps == pytest.approx(math.sqrt(0.004 * 0.0375))
    assert profile.v_peak_mps < 0.016
    assert profile.position(profile.duration_s) == pytest.approx(0.004)
    times = profile.sample_times(10.0)
    assert np.sum(np.isclose(times, profile.t1_s)) == 1


@pytest.mark.parametrize(
    "profile",
    [SEED, TrapezoidalProfile(0.004, 0.016, 0.0375), TrapezoidalProfile(1.0, 0.5, 2.0)],
)
def test_motion_is_consistent_and_within_limits(profile):
    t = np.linspace(0, profile.duration_s, 20001)
    dt = t[1] - t[0]
    s, v, a = profile.position(t), profile.velocity(t), profile.acceleration(t)
    away = np.all(
        [np.abs(t - k) > 2 * dt for k in (0, profile.t1_s, profile.t2_s, profile.duration_s)],
        axis=0,
    )
    np.testing.assert_allclose(np.gradient(s, dt)[away], v[away], rtol=1e-6, atol=1e-12)
    np.testing.assert_allclose(np.gradient(v, dt)[away], a[away], rtol=1e-6, atol=1e-12)
    assert np.max(v) <= profile.v_max_mps * (1 + 1e-12)
    assert np.max(np.abs(a)) <= profile.a_max_mps2
    assert s[0] == 0
    assert v[0] == 0
    assert s[-1] == pytest.approx(profile.length_m, abs=1e-15)
    assert v[-1] == pytest.approx(0, abs=1e-15)
    eps = 1e-9  # continuity in position and speed across the switch times
    for switch in (profile.t1_s, profile.t2_s):
        jump_s = profile.position(switch + eps) - profile.position(switch - eps)
        jump_v = profile.velocity(switch + eps) - profile.velocity(switch - eps)
        assert abs(jump_s) <= 2 * eps * profile.v_max_mps * (1 + 1e-6)
        assert abs(jump_v) <= 2 * eps * profile.a_max_mps2 * (1 + 1e-6)


def _farthest_distance(time_s: float, v_max: float, a_max: float) -> float:
    """Longest rest-to-rest distance [m] any motion within the limits covers in time_s."""
    if a_max * time_s / 2 <= v_max:
        return a_max * time_s**2 / 4
    return v_max * time_s - v_max**2 / a_max


@pytest.mark.parametrize("length", [0.001, 0.00683, 0.03125, 2.0])
def test_no_shorter_duration_satisfies_the_limits(length):
    profile = TrapezoidalProfile(length, 0.016, 0.0375)
    total = profile.duration_s
    assert _farthest_distance(total, 0.016, 0.0375) == pytest.approx(length, rel=1e-12)
    assert _farthest_distance(total * (1 - 1e-6), 0.016, 0.0375) < length


def test_zero_length_path_has_one_sample():
    profile = TrapezoidalProfile(0.0, 0.016, 0.0375)
    assert profile.duration_s == 0.0
    assert profile.sample_times(10.0).tolist() == [0.0]


def test_grid_time_on_a_switch_time_is_kept_once():
    profile = TrapezoidalProfile(0.3, 0.1, 0.1)  # t1 = 1 s, T = 4 s
    times = profile.sample_times(2.0)
    np.testing.assert_allclose(times, [0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0], atol=1e-12)


@pytest.mark.parametrize(
    ("args", "message"),
    [
        ((0.1, 0.0, 1.0), r"v_max = 0.0: expected a positive number"),
        ((0.1, 1.0, -2.0), r"a_max = -2.0: expected a positive number"),
        ((0.1, float("inf"), 1.0), r"v_max = inf: expected a finite number"),
        ((-0.1, 1.0, 1.0), r"path length = -0.1: expected a non-negative length"),
    ],
)
def test_bad_limits_raise(args, message):
    with pytest.raises(rrp_pin.InvalidValueError, match=message):
        TrapezoidalProfile(*args)


def test_bad_rates_raise():
    with pytest.raises(rrp_pin.InvalidValueError, match=r"rate = 0: expected a positive number"):
        SEED.sample_times(0)
    with pytest.raises(
        rrp_pin.InvalidValueError,
        match=r"rate = 1000000000.0: expected at most 4.2e\+05 Hz for this move \(T = 2.38 s; at "
        r"most 1e\+06 samples\) \(lower the rate, or raise v_max and a_max",
    ):
        SEED.sample_times(1e9)


def test_time_at_inverts_position():
    for profile in (
        TrapezoidalProfile(0.03125, 0.016, 0.0375),
        TrapezoidalProfile(0.004, 0.016, 0.0375),
    ):
        t = np.linspace(0, profile.duration_s, 101)
        np.testing.assert_allclose(profile.time_at(profile.position(t)), t, atol=1e-6)


def _reachable_distance(duration_s: float, v_max: float, a_max: float) -> float:
    """The farthest a rest-to-rest move can go in ``duration_s`` under the limits.

    Bang-bang, with a cruise when there is time for it: an independent bound on any profile.
    """
    if duration_s <= 2 * v_max / a_max:
        return a_max * duration_s**2 / 4
    return v_max * duration_s - v_max**2 / a_max


profiles = st.builds(
    TrapezoidalProfile,
    st.floats(1e-6, 10.0),
    st.floats(1e-4, 10.0),
    st.floats(1e-4, 100.0),
)


@given(profiles)
def test_property_profile_within_limits_continuous_and_ends_at_rest(profile):
    v, a, length, total = (
        profile.v_max_mps,
        profile.a_max_mps2,
        profile.length_m,
        profile.duration_s,
    )
    t = np.linspace(0.0, total, 2001)
    assert np.all(profile.velocity(t) <= v * (1 + 1e-12))
    assert np.all(profile.velocity(t) >= 0.0)
    assert np.all(np.abs(profile.acceleration(t)) <= a * (1 + 1e-12))
    assert np.all(np.diff(profile.position(t)) >= -1e-15 * length)
    assert profile.position(0.0) == 0.0
    assert profile.velocity(0.0) == pytest.approx(0.0, abs=1e-12 * v)
    assert profile.position(total) == pytest.approx(length, rel=1e-12)
    assert profile.velocity(total) == pytest.approx(0.0, abs=1e-9 * v)
    # Continuous at the switch times: across a small gap the jump is no more than the
    # largest slope allows (v_max for the position, a_max for the velocity).
    for switch in (profile.t1_s, profile.t2_s):
        lo, hi = max(switch - 1e-9 * total, 0.0), min(switch + 1e-9 * total, total)
        for quantity, slope, scale in ((profile.position, v, length), (profile.velocity, a, v)):
            jump = abs(float(quantity(hi)) - float(quantity(lo)))
            assert jump <= slope * (hi - lo) * (1 + 1e-6) + 1e-12 * scale


@given(profiles)
def test_property_no_shorter_time_satisfies_the_limits(profile):
    v, a, length, total = (
        profile.v_max_mps,
        profile.a_max_mps2,
        profile.length_m,
        profile.duration_s,
    )
    assert _reachable_distance(total, v, a) == pytest.approx(length, rel=1e-9)
    assert _reachable_distance(total * (1 - 1e-6), v, a) < length
