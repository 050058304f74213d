"""summary.json: the peaks against the table, the files against the folder, the case re-runs."""

from __future__ import annotations

import csv
import json

import numpy as np

import rrp_pin
from rrp_pin.config import parse_config


def _table(folder) -> dict[str, np.ndarray]:
    with (folder / "reactions.csv").open() as stream:
        rows = list(csv.DictReader(stream))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0] if k != "limiting_joint"}


def test_peaks_are_the_tables_largest_magnitudes(seed_out):
    summary = json.loads((seed_out / "summary.json").read_text())
    table = _table(seed_out)
    assert summary["joints"] == ["theta1", "theta2", "s3"]
    assert set(summary["peaks"]) == {"gravity", "force", "total"}
    for part, joints in summary["peaks"].items():
        assert list(joints) == summary["joints"]
        for joint, peak in joints.items():
            column = table[f"{part}_{joint}_{'N' if joint == 's3' else 'Nm'}"]
            i = int(np.argmax(np.abs(column)))
            assert peak == {"value": column[i], "time_s": table["t_s"][i]}


def test_files_are_what_the_folder_holds(seed_out):
    summary = json.loads((seed_out / "summary.json").read_text())
    assert sorted(summary["files"]) == sorted(p.name for p in seed_out.iterdir())
    assert "summary.json" in summary["files"]


def test_the_case_is_the_seed_in_si_and_runs_again_to_the_same_table(seed_out):
    case = json.loads((seed_out / "summary.json").read_text())["case"]
    assert case["arm"] == {"d1": 0.125, "s3_max": 0.125, "a2": 0.0, "m1": 7.5, "m2": 5.0, "m3": 3.0}
    assert case["load"] == {"force": [15.0, -20.0, 15.0], "gravity": [0.0, 0.0, -9.81]}
    assert case["profile"] == {"v_max": 0.016, "a_max": 0.0375, "rate": 10.0, "dwell": 0.0}
    assert case["path"]["start"] == [0.125, 0.0, 0.125]
    again = rrp_pin.analyze(parse_config(case)).to_dataframe()
    table = _table(seed_out)
    for name, values in table.items():
        np.testing.assert_allclose(again[name], values, rtol=0, atol=1e-15, err_msg=name)


def test_effort_limits_are_the_urdfs(seed_out):
    limits = json.loads((seed_out / "summary.json").read_text())["effort_limits"]
    assert limits == {"theta1": 20.0, "theta2": 20.0, "s3": 100.0}
