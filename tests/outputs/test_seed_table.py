"""Appendix A.1 of the seed: the packaged transcription, and every cell against the seed case."""

from __future__ import annotations

import dataclasses
import re
from pathlib import Path

import numpy as np
import pytest
from prerequisites import require

import rrp_pin
from rrp_pin.outputs.seed_table import SEED_COLUMNS, compare_with_seed, is_seed_case, load_appendix

SEED_TEXT = Path(__file__).resolve().parents[3] / "shared" / "seed" / "000_81563b8b0e35125a.txt"


def _expected_errata(times: np.ndarray) -> dict[tuple[str, float], str]:
    """The cells docs/seed-errata.md says are wrong, and why: E2 and E3."""
    cells = {("external_tau2_Nmm", float(t)): "E2" for t in times if t >= 0.3}
    for column in ("gravity_tau2_Nmm", "gravity_f3_N", "external_tau1_Nmm", "external_f3_N"):
        cells[(column, 2.0)] = "E3"
    return cells


def test_transcription_matches_the_seed_text():
    require(SEED_TEXT.exists(), f"the seed text beside the clone ({SEED_TEXT})")
    lines = [
        line.split("\t")
        for line in SEED_TEXT.read_text().splitlines()
        if re.match(r"^\d\.\d{3}\t", line)
    ]
    times, table = load_appendix()
    assert [float(line[0]) for line in lines] == times.tolist()
    for k, column in enumerate(SEED_COLUMNS, start=1):
        assert [float(line[k]) for line in lines] == table[column.name].tolist()


def test_sample_times_match_the_report(seed_analysis):
    times, _ = load_appendix()
    np.testing.assert_allclose(seed_analysis.t_s, times, atol=5e-4)


def test_every_cell_agrees_except_the_documented_errata(seed_analysis):
    comparison = compare_with_seed(seed_analysis)
    times, _ = load_appendix()
    found = {(d.column, d.time_s): d.erratum for d in comparison.differences}
    assert found == _expected_errata(times)
    assert (comparison.cells, comparison.agreeing, len(comparison.differences)) == (162, 134, 28)
    assert comparison.unexplained() == []


def test_gravity_columns_are_compared_with_the_opposite_sign(seed_analysis):
    home = next(d for d in SEED_COLUMNS if d.name == "gravity_tau2_Nmm")
    # Holding link 3 out at home needs +m3 g s3_max / 2; the report prints the negative.
    assert home.ours(seed_analysis)[0] == pytest.approx(-3.0 * 9.81 * 62.5)


def test_a_wrong_value_is_unexplained(seed_analysis):
    force = seed_analysis.force.copy()
    force[3, 2] += 0.01  # f3 at t = 0.3 s, printed to 0.01 N
    wrong = dataclasses.replace(seed_analysis, force=force)
    assert [(d.column, d.time_s) for d in compare_with_seed(wrong).unexplained()] == [
        ("external_f3_N", 0.3)
    ]


def test_only_the_seed_case_is_the_seed_case(seed_analysis):
    assert is_seed_case(seed_analysis)
    other = rrp_pin.analyze(rrp_pin.Case(rate_hz=20.0))
    assert not is_seed_case(other)
    with pytest.raises(ValueError, match=r"not sampled at the rows of appendix A.1"):
        compare_with_seed(other)
