"""The quasi-static verdict: shares, the 1 % speed-up and the warnings, by hand."""

from __future__ import annotations

import math

import numpy as np
import pytest

from rrp_pin.design.quasi_static import quasi_static

TOTAL = np.array([[2.0, 0.0, -10.0], [1.0, 0.0, -8.0]])
INERTIAL = np.array([[0.01, 0.3, 0.0], [-0.04, -0.1, 0.9]])


def test_shares_speedup_and_the_unloaded_joint_by_hand():
    verdict = quasi_static(("a", "b", "c"), TOTAL, INERTIAL)
    np.testing.assert_allclose(verdict.peak_total, [2.0, 0.0, 10.0])
    np.testing.assert_allclose(verdict.peak_inertial, [0.04, 0.3, 0.9])
    np.testing.assert_allclose(verdict.share[[0, 2]], [0.02, 0.09])
    assert math.isnan(verdict.share[1])
    assert verdict.speedup_1pct == pytest.approx(math.sqrt(0.01 / 0.09))
    assert verdict.unloaded_but_moved == ("b",)
    verdict.check()
    assert verdict.warnings() == (
        "joint c: the motion's inertial effort is 9.0 % of its peak holding effort (over 5 %): "
        "the quasi-static table is not enough, size it by the dynamic columns",
        "the holding table calls b (0.3) unloaded, but the motion loads them (peak inertial "
        "effort in N·m or N): see the dynamic columns",
    )
    assert len(verdict.warnings(threshold=0.01)) == 3


def test_no_inertia_means_no_limit_on_the_speed():
    verdict = quasi_static(("a",), TOTAL[:, :1], 0 * INERTIAL[:, :1])
    assert verdict.speedup_1pct == math.inf
    assert verdict.warnings() == ()
