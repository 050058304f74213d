"""The straight path."""

from __future__ import annotations

import numpy as np
import pytest

import rrp_pin
from rrp_pin import StraightPath


def test_points_along_the_segment():
    path = StraightPath([0.1, 0.0, 0.1], [0.1, 0.3, 0.5])
    assert path.length_m == pytest.approx(0.5)
    np.testing.assert_allclose(path.direction, [0, 0.6, 0.8])
    np.testing.assert_allclose(
        path.point([0.0, 0.25, 0.5]), [[0.1, 0, 0.1], [0.1, 0.15, 0.3], [0.1, 0.3, 0.5]]
    )


def test_zero_length_path_stays_at_its_start():
    path = StraightPath([0.1, 0.0, 0.1], [0.1, 0.0, 0.1])
    assert path.length_m == 0.0
    np.testing.assert_allclose(path.point([0.0]), [[0.1, 0.0, 0.1]])


def test_bad_end_points_raise():
    with pytest.raises(rrp_pin.InvalidValueError, match=r"end = .*expected a vector of 3 numbers"):
        StraightPath([0.1, 0, 0.1], [0.1, 0.2])
    with pytest.raises(rrp_pin.InvalidValueError, match=r"start = .*finite numbers"):
        StraightPath([np.inf, 0, 0.1], [0.1, 0.2, 0.0])
