"""The terminal summary: every number it prints, against independent values."""

from __future__ import annotations

import re

import numpy as np
import pytest

import rrp_pin
from rrp_pin.describe import case_line, peak_table
from rrp_pin.model import closed_form, kinematics


@pytest.fixture(scope="module")
def analysis() -> rrp_pin.Analysis:
    return rrp_pin.analyze()


def test_case_line_numbers(analysis):
    line = case_line(analysis)
    assert "RRP arm d1 = 125 mm, s3 in [0, 125] mm, m = (7.5, 5, 3) kg" in line
    assert "F = (15, -20, 15) N, g = (0, 0, -9.81) m/s^2" in line
    # End point: home + 31.25 mm along (-1, -1, -2)/sqrt(6).
    end = 125 + 31.25 * np.array([-1, -1, -2]) / np.sqrt(6) + np.array([0, -125, 0])
    assert (
        f"path 31.25 mm from (125, 0, 125) to ({end[0]:.4g}, {end[1]:.4g}, {end[2]:.4g}) mm" in line
    )
    assert "v_max = 16 mm/s, a_max = 37.5 mm/s^2" in line


def test_peak_table_numbers_are_independent_maxima(analysis):
    # Recompute the samples' efforts from the closed forms and find the peaks by hand.
    q = kinematics.ik(analysis.p_m, 0.125)
    parts = {
        "gravity": closed_form.gravity_torques(q, rrp_pin.ArmParams()),
        "force": closed_form.force_torques(q, [15, -20, 15]),
    }
    parts["total"] = parts["gravity"] + parts["force"]
    rows = {line.split()[0]: line for line in peak_table(analysis)[2:]}
    for j, joint in enumerate(("theta1", "theta2", "s3")):
        cells = re.findall(r"(-?[\d.e+-]+) (N·mm|N)\s+@ ([\d.]+) s", rows[joint])
        assert len(cells) == 3
        for (value, unit, time), part in zip(cells, ("gravity", "force", "total"), strict=True):
            series = parts[part][:, j]
            i = int(np.argmax(np.abs(series)))
            scale = 1e3 if unit == "N·mm" else 1.0
            assert unit == ("N" if joint == "s3" else "N·mm")
            assert float(value) == pytest.approx(scale * series[i], rel=5e-4, abs=1e-9)
            assert float(time) == pytest.approx(analysis.t_s[i], abs=5e-4)


def test_the_case_line_names_a_tip_moment_only_when_there_is_one(analysis):
    assert "N·m," not in case_line(analysis)
    moment = rrp_pin.analyze(rrp_pin.Case(moment_world=(0.0, 0.0, -10.0)))
    assert "F = (15, -20, 15) N, M = (0, 0, -10) N·m, g = (0, 0, -9.81) m/s^2" in case_line(moment)
