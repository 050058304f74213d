"""Trajectory CSV files: the columns as in reactions.csv, and one clear line for each slip."""

from __future__ import annotations

import numpy as np
import pytest

from rrp_pin.config.trajectory_file import read_trajectory
from rrp_pin.errors import ConfigError

JOINTS = ("theta1", "theta2", "s3")
PRISMATIC = (False, False, True)
GOOD = "t_s,theta1_rad,theta2_rad,s3_m\n" + "".join(
    f"{0.1 * k:g},{0.01 * k:g},{-0.02 * k:g},{0.1 + 0.001 * k:g}\n" for k in range(6)
)


def write(tmp_path, text: str):
    path = tmp_path / "traj.csv"
    path.write_text(text)
    return path


def test_the_columns_may_come_in_any_order_and_rates_are_taken_as_given(tmp_path):
    rows = [(0.1 * k, 0.01 * k, -0.02 * k, 0.1, 0.1, -0.2, 0.0) for k in range(4)]
    header = "qd_theta1_radps,s3_m,t_s,theta2_rad,theta1_rad,qd_theta2_radps,qd_s3_mps"
    lines = [header]
    for t, a, b, s, qa, qb, qs in rows:
        lines.append(f"{qa},{s},{t},{b},{a},{qb},{qs}")
    trajectory = read_trajectory(write(tmp_path, "\n".join(lines) + "\n\n"), JOINTS, PRISMATIC)
    np.testing.assert_allclose(trajectory.t_s, [0.0, 0.1, 0.2, 0.3], rtol=1e-15)
    np.testing.assert_allclose(trajectory.q[:, 1], [0.0, -0.02, -0.04, -0.06], rtol=1e-15)
    np.testing.assert_array_equal(trajectory.qd, [[0.1, -0.2, 0.0]] * 4)
    assert trajectory.rates_from == "file (velocities), spline (accelerations)"


def test_a_file_without_rates_takes_them_from_a_spline(tmp_path):
    trajectory = read_trajectory(write(tmp_path, GOOD), JOINTS, PRISMATIC)
    assert trajectory.rates_from == "spline"
    np.testing.assert_allclose(trajectory.qd[:, 0], 0.1, rtol=1e-12)  # a straight line


@pytest.mark.parametrize(
    ("text", "message"),
    [
        (
            "t_s,theta1_rad,theta2_rad,s3_rad\n0,0,0,0\n",
            "unknown column 's3_rad' (column 4 of "
            "line 1); did you mean 's3_m'? the columns are t_s, theta1_rad",
        ),
        (
            "t_s,theta1_rad,theta2_rad\n0,0,0\n",
            "no column s3_m in the header (line 1); give t_s "
            "and one column per joint: theta1_rad, theta2_rad, s3_m",
        ),
        ("t_s,theta1_rad,theta1_rad,s3_m\n", "column theta1_rad given twice (line 1)"),
        (
            GOOD.replace("t_s,", "t_s,qd_theta1_radps,").replace("\n0", "\n1,0"),
            "no column qd_theta2_radps, where other joints have their velocity; give a velocity "
            "column for every joint, or for none",
        ),
        (
            GOOD.replace("0.3,", "0.3,nan,", 1).replace("0.03,", "", 1),
            "line 5, column 2: 'nan' is not a finite number; give numbers in SI units",
        ),
        (GOOD.replace("0.2,", "0.2,x", 1), "line 4, column 2: 'x0.02' is not a finite number"),
        (GOOD + "9,1\n", "line 8 has 2 cells, the header 4; give one number per column"),
        (
            GOOD.replace("0.3,", "0.1,", 1),
            "line 5: t_s = 0.1 is not a time after t_s[2] = 0.2 s "
            "(times increase strictly); sort the rows by time",
        ),
        (
            "t_s,theta1_rad,theta2_rad,s3_m\n\n",
            "no rows after the header; give one line per sample",
        ),
        (
            "t_s,theta1_rad,theta2_rad,s3_m\n0,0,0,0\n1,0,0,0\n",
            "2 rows: at least 4 rows to take "
            "the rates from a cubic spline; give more rows, or both qd and qdd",
        ),
    ],
)
def test_each_slip_is_one_line_naming_the_line_and_column(tmp_path, text, message):
    path = write(tmp_path, text)
    with pytest.raises(ConfigError) as error:
        read_trajectory(path, JOINTS, PRISMATIC)
    assert str(error.value).startswith(f"{path}: ")
    assert message in str(error.value), str(error.value)
    assert "\n" not in str(error.value)


def test_a_missing_file_or_a_folder_is_refused_before_it_is_read(tmp_path):
    with pytest.raises(ConfigError, match="trajectory file not found; give the path of a CSV"):
        read_trajectory(tmp_path / "none.csv", JOINTS, PRISMATIC)
    with pytest.raises(ConfigError, match="a folder, not a regular file; give the path of a CSV"):
        read_trajectory(tmp_path, JOINTS, PRISMATIC)
