"""The analysis result: its table and DataFrame, its sizing, its rich display in Jupyter."""

from __future__ import annotations

import html.parser
import sys

import numpy as np
import pandas
import pytest

import rrp_pin
from rrp_pin.model import closed_form, kinematics

CONTRACT_COLUMNS = [
    "t_s",
    "theta1_rad",
    "theta2_rad",
    "s3_m",
    "x_m",
    "y_m",
    "z_m",
    "gravity_theta1_Nm",
    "gravity_theta2_Nm",
    "gravity_s3_N",
    "force_theta1_Nm",
    "force_theta2_Nm",
    "force_s3_N",
    "total_theta1_Nm",
    "total_theta2_Nm",
    "total_s3_N",
]
JOINTS = ("theta1", "theta2", "s3")


@pytest.fixture(scope="module")
def analysis() -> rrp_pin.Analysis:
    return rrp_pin.analyze(rrp_pin.seed_case())


def test_columns_start_with_the_contract_then_profile_and_sizing(analysis):
    headers = [name for name, _ in analysis.columns()]
    assert headers[: len(CONTRACT_COLUMNS)] == CONTRACT_COLUMNS
    assert headers[len(CONTRACT_COLUMNS) :] == [
        "path_s_m",
        "speed_mps",
        "accel_mps2",
        "segment",
        "qd_theta1_radps",
        "qd_theta2_radps",
        "qd_s3_mps",
        "qdd_theta1_radps2",
        "qdd_theta2_radps2",
        "qdd_s3_mps2",
        *(
            f"{part}_{j}_{'N' if j == 's3' else 'Nm'}"
            for part in ("inertial", "dynamic")
            for j in JOINTS
        ),
        *(f"utilisation_{j}" for j in JOINTS),
        *(f"worst_utilisation_{j}" for j in JOINTS),
        "payload_capacity_kg",
        "margin",
        "limiting_joint",
    ]


def test_the_dataframe_is_reactions_csv(analysis, seed_out):
    written = pandas.read_csv(seed_out / "reactions.csv")
    frame = analysis.to_dataframe()
    assert list(frame.columns) == list(written.columns)
    pandas.testing.assert_frame_equal(frame, written, check_exact=True)


def test_the_dataframe_holds_the_closed_forms(analysis):
    frame = analysis.to_dataframe()
    q = kinematics.ik(frame[["x_m", "y_m", "z_m"]].to_numpy(), 0.125)
    gravity = closed_form.gravity_torques(q, rrp_pin.ArmParams())
    force = closed_form.force_torques(q, [15.0, -20.0, 15.0])
    for j, (joint, unit) in enumerate(zip(JOINTS, ("Nm", "Nm", "N"), strict=True)):
        np.testing.assert_allclose(frame[f"gravity_{joint}_{unit}"], gravity[:, j], atol=1e-12)
        np.testing.assert_allclose(
            frame[f"total_{joint}_{unit}"], (gravity + force)[:, j], atol=1e-12
        )


def test_without_pandas_the_dataframe_names_the_extra(analysis, monkeypatch):
    monkeypatch.setitem(sys.modules, "pandas", None)  # import pandas now fails
    with pytest.raises(rrp_pin.MissingExtraError) as info:
        analysis.to_dataframe()
    assert str(info.value) == (
        "Analysis.to_dataframe needs pandas, which is not installed: "
        "pip install 'rrp-pin[notebook]' (or pip install pandas)"
    )
    assert info.value.package == "pandas"


def test_sizing_is_computed_once_and_is_the_public_function(analysis):
    assert analysis.sizing is analysis.sizing
    np.testing.assert_array_equal(
        analysis.sizing.utilisation, rrp_pin.size_actuators(analysis).utilisation
    )


class _Cells(html.parser.HTMLParser):
    """The text of every table cell (td), row by row."""

    def __init__(self) -> None:
        super().__init__()
        self.rows: list[list[str]] = []
        self.in_cell = False

    def handle_starttag(self, tag: str, attrs: object) -> None:
        if tag == "tr":
            self.rows.append([])
        elif tag == "td":
            self.rows[-1].append("")
            self.in_cell = True

    def handle_endtag(self, tag: str) -> None:
        if tag == "td":
            self.in_cell = False

    def handle_data(self, data: str) -> None:
        if self.in_cell:
            self.rows[-1][-1] += data


def _expected_cells(analysis: rrp_pin.Analysis) -> dict[str, list[str]]:
    """Peak cells from the closed forms, found by hand: value in N·mm or N, and its time."""
    q = kinematics.ik(analysis.p_m, 0.125)
    gravity = closed_form.gravity_torques(q, rrp_pin.ArmParams())
    parts = [gravity, closed_form.force_torques(q, [15, -20, 15])]
    parts.append(parts[0] + parts[1])
    out = {}
    for j, joint in enumerate(JOINTS):
        scale, unit = (1.0, "N") if joint == "s3" else (1e3, "N·mm")
        cells = []
        for series in parts:
            i = int(np.argmax(np.abs(series[:, j])))
            value = scale * series[i, j] if abs(series[i, j]) > 1e-9 else 0.0
            cells.append(f"{value:.4g} {unit} at {analysis.t_s[i]:.3f} s")
        out[joint] = cells
    return out


def test_jupyter_html_shows_the_case_and_independent_peaks(analysis):
    parser = _Cells()
    parser.feed(analysis._repr_html_())
    rows = {row[0]: row[1:] for row in parser.rows if row}
    assert rows == _expected_cells(analysis)
    assert "27 samples at 10 Hz" in analysis._repr_html_()


def test_jupyter_markdown_shows_the_same_peaks(analysis):
    text = analysis._repr_markdown_()
    for joint, cells in _expected_cells(analysis).items():
        assert f"| `{joint}` | {' | '.join(cells)} |" in text
    assert "RRP arm d1 = 125 mm" in text.splitlines()[0]
