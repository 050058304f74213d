"""reactions.csv: every value read back exactly, text cells defused for spreadsheets."""

from __future__ import annotations

import csv
from types import SimpleNamespace

import numpy as np
import pytest

import rrp_pin
from rrp_pin.outputs.reactions_csv import write_reactions_csv


@pytest.fixture(scope="module")
def analysis() -> rrp_pin.Analysis:
    return rrp_pin.analyze()


def test_csv_round_trips_every_value_exactly(analysis, tmp_path):
    path = tmp_path / "reactions.csv"
    write_reactions_csv(analysis, path)
    with path.open() as stream:
        rows = list(csv.DictReader(stream))
    columns = analysis.columns()
    assert list(rows[0]) == [name for name, _ in columns]
    assert len(rows) == len(analysis.t_s) == 27
    for name, values in columns:
        read = [row[name] for row in rows]
        if values.dtype.kind in "Ui":  # names, and the segment numbers as integers
            assert read == [str(v) for v in values], name
        else:
            np.testing.assert_array_equal(np.array(read, dtype=float), values, err_msg=name)
    np.testing.assert_array_equal([float(r["total_s3_N"]) for r in rows], analysis.total[:, 2])
    assert {r["segment"] for r in rows} == {"1"}


HOSTILE = '=HYPERLINK("http://evil.example/?leak","click")'


def test_csv_text_cells_a_spreadsheet_would_run_start_with_a_quote_and_numbers_stay(tmp_path):
    names = [HOSTILE, "+1", "-x", "@SUM(A1)", "\tcmd", "\rcmd", "plain", "a,b"]
    table = SimpleNamespace(
        t_s=np.array([0.0, 0.5]),
        columns=lambda: [
            ("t_s", np.array([0.0, 0.5])),
            (f"{HOSTILE}_rad", np.array([-1.5, -0.0])),
            ("@total_Nm", np.array([-2.25, 3.0])),
            ("segment", np.array([1, -2])),
            ("limiting_joint", np.array(names[:2])),
            ("other_joint", np.array(names[2:4])),
            ("third_joint", np.array(names[4:6])),
            ("fourth_joint", np.array(names[6:])),
        ],
    )
    path = tmp_path / "reactions.csv"
    write_reactions_csv(table, path)
    assert path.read_bytes().decode().splitlines(keepends=True)[0] == (
        't_s,"\'=HYPERLINK(""http://evil.example/?leak"",""click"")_rad",\'@total_Nm,'
        "segment,limiting_joint,other_joint,third_joint,fourth_joint\n"
    )
    with path.open(newline="") as stream:
        rows = list(csv.reader(stream))
    assert rows[1:] == [
        ["0.0", "-1.5", "-2.25", "1", f"'{HOSTILE}", "'-x", "'\tcmd", "plain"],
        ["0.5", "-0.0", "3.0", "-2", "'+1", "'@SUM(A1)", "'\rcmd", "a,b"],
    ]
