"""Every error carries its offending value and builds its own one-line message."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import rrp_pin
from rrp_pin import errors


def test_every_error_is_an_rrp_error():
    for name in errors.__all__:
        assert issubclass(getattr(errors, name), rrp_pin.RRPError)
        assert getattr(rrp_pin, name) is getattr(errors, name)


def test_invalid_value_message_and_attributes():
    error = errors.InvalidValueError("[arm] d1", 125, "a length in m", "did you mean 0.125?")
    assert str(error) == "[arm] d1 = 125: expected a length in m (did you mean 0.125?)"
    assert (error.name, error.value, error.hint) == ("[arm] d1", 125, "did you mean 0.125?")
    assert isinstance(error, ValueError)


def test_unreachable_message_says_the_reach_and_the_stroke():
    error = errors.UnreachableError((0.2, 0.0, 0.125), 0.2, (0.0, 0.125), time_s=1.5)
    assert str(error) == (
        "point (200, 0, 125) mm at t = 1.5 s is out of reach: it needs s3 = 200 mm but the "
        "stroke is [0, 125] mm; move the point or change a2/s3_max"
    )
    assert error.point_m == (0.2, 0.0, 0.125)


def test_axis_message():
    error = errors.AxisSingularityError((0.0, 0.0, 0.1), 0.0, index=3)
    assert str(error).startswith("point (0, 0, 100) mm at index 3 is on the theta1 axis")


def test_config_model_and_check_messages():
    assert str(errors.ConfigError("c.toml", "unknown key 'x'", "remove it")) == (
        "c.toml: unknown key 'x'; remove it"
    )
    assert str(errors.ModelBuildError("rrp.urdf.xacro", "broken")) == (
        "cannot build a model from rrp.urdf.xacro: broken"
    )
    error = errors.ResultCheckError("tip points", 2e-6, 1e-9)
    assert str(error) == "result check failed: tip points off by 2e-06 (tolerance 1e-09)"


def test_messages_are_one_line():
    with pytest.raises(rrp_pin.InvalidValueError) as info:
        rrp_pin.ArmParams(m1=-1)
    assert "\n" not in str(info.value)


def test_render_error_says_what_went_wrong():
    error = errors.RenderError("no Chromium found; install Debian's chromium")
    assert (
        str(error) == "cannot render the scene still: no Chromium found; install Debian's chromium"
    )
    assert error.reason == "no Chromium found; install Debian's chromium"


def test_a_long_value_is_cut_to_80_characters_on_one_line():
    error = errors.InvalidValueError("[load] force", list(range(100_000)), "a vector of 3")
    text = str(error)
    assert text.startswith("[load] force = [0, 1, 2, 3, 4, ")
    assert text.endswith("...: expected a vector of 3")
    assert len(text.split(": expected")[0]) == len("[load] force = ") + errors.MAX_VALUE_CHARS
    assert len(error.value) == 100_000  # the attribute keeps it whole
    assert errors.abbreviate("x" * 80) == repr("x" * 80)[:77] + "..."
    assert errors.abbreviate("short") == "'short'"
    assert errors.abbreviate(np.eye(40)).count("\n") == 0  # NumPy's repr spans lines


@settings(max_examples=200)
@given(
    excess_m=st.floats(1e-15, 1e-3),
    stroke=st.tuples(st.floats(0.0, 0.1), st.floats(0.01, 2.0)).filter(lambda s: s[0] < s[1]),
    below=st.booleans(),
)
def test_an_out_of_reach_message_never_prints_the_bound_as_the_need(excess_m, stroke, below):
    lo, hi = stroke
    if below and lo == 0.0:
        below = False
    reach = lo - excess_m if below else hi + excess_m
    if reach in stroke or (below and reach < 0):
        return
    message = str(errors.UnreachableError((reach, 0.0, 0.0), reach, stroke))
    shown = message.split("the stroke is [")[1].split("]")[0].split(", ")[0 if below else 1]
    if f"it needs s3 just {'below' if below else 'above'} {shown} mm but" in message:
        assert f"{1e3 * reach:.6g}" == shown
        return
    needs = message.split("it needs s3 = ")[1].split(" mm")[0]
    assert needs != shown
    assert float(needs) / 1e3 == pytest.approx(reach, rel=5e-6)


def test_the_out_of_reach_message_of_issue_23():
    error = errors.UnreachableError((0.125000001, 0.0, 0.125), 0.125000000001, (0.0, 0.125))
    assert "it needs s3 just above 125 mm but the stroke is [0, 125] mm" in str(error)
    error = errors.UnreachableError((0.2, 0.0, 0.125), 0.2, (0.0, 0.125))
    assert "it needs s3 = 200 mm but the stroke is [0, 125] mm" in str(error)
