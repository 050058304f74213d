"""The figures plot the table: every series against reactions.csv, in the report's units."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pytest
from independent import task_reference

import rrp_pin
from rrp_pin.outputs.plots import make_figures
from rrp_pin.outputs.reactions_csv import write_reactions_csv
from rrp_pin.outputs.seed_table import load_appendix

UNITS = {
    "theta1": (1e3, "Nm", "τ1 (N·mm)"),
    "theta2": (1e3, "Nm", "τ2 (N·mm)"),
    "s3": (1.0, "N", "f3 (N)"),
}


def _table(analysis: rrp_pin.Analysis, folder: Path) -> dict[str, np.ndarray]:
    path = folder / "reactions.csv"
    write_reactions_csv(analysis, path)
    with path.open() as stream:
        rows = list(csv.DictReader(stream))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0] if not k.endswith("_joint")}


def _lines(figure) -> dict[str, tuple[np.ndarray, np.ndarray, object]]:
    return {
        line.get_gid(): (np.asarray(line.get_xdata()), np.asarray(line.get_ydata()), ax)
        for ax in figure.axes
        for line in ax.get_lines()
        if line.get_gid()
    }


@pytest.fixture(scope="module")
def sideways_triangle() -> rrp_pin.Analysis:
    """Sideways gravity (so tau1 is loaded) and a move too short to reach v_max."""
    case = rrp_pin.Case(gravity_world=(2.0, 1.0, -9.81), end_m=(0.12, -0.004, 0.123), rate_hz=25.0)
    return rrp_pin.analyze(case)


# The figures of an analysis, made once for the module: the tests only read them (their
# lines, labels, titles and limits) or save them, which leaves what they read as it was.
@pytest.fixture(scope="module")
def seed_figures(seed_analysis: rrp_pin.Analysis) -> dict:
    """``make_figures`` of the seed case."""
    return make_figures(seed_analysis)


@pytest.fixture(scope="module")
def sideways_figures(sideways_triangle: rrp_pin.Analysis) -> dict:
    """``make_figures`` of the sideways triangle."""
    return make_figures(sideways_triangle)


@pytest.mark.parametrize(
    ("name", "drawn"),
    [("seed_analysis", "seed_figures"), ("sideways_triangle", "sideways_figures")],
    ids=["seed_analysis", "sideways_triangle"],
)
def test_every_effort_series_is_the_table_column_in_report_units(name, drawn, request, tmp_path):
    analysis = request.getfixturevalue(name)
    table = _table(analysis, tmp_path)
    figures = request.getfixturevalue(drawn)
    for part in ("force", "gravity", "total"):
        lines = _lines(figures[part])
        for joint, (scale, unit, label) in UNITS.items():
            key = f"{part}/{joint}"
            if key not in lines:
                assert part == "gravity"
                assert np.all(table[f"gravity_{joint}_{unit}"] == 0.0)
                continue
            x, y, ax = lines[key]
            np.testing.assert_array_equal(x, table["t_s"])
            np.testing.assert_allclose(y, scale * table[f"{part}_{joint}_{unit}"], rtol=1e-15)
            assert ax.get_ylabel() == label
            assert ax.get_xlabel() in ("", "time t (s)")


def test_gravity_figure_leaves_out_tau1_only_when_gravity_never_loads_it(
    seed_figures, sideways_figures
):
    seed = seed_figures["gravity"]
    assert sorted(k for k in _lines(seed) if k.startswith("gravity/")) == [
        "gravity/s3",
        "gravity/theta2",
    ]
    assert "(τ1 = 0 throughout)" in seed.get_suptitle()
    sideways = sideways_figures["gravity"]
    assert sorted(k for k in _lines(sideways) if k.startswith("gravity/")) == [
        "gravity/s3",
        "gravity/theta1",
        "gravity/theta2",
    ]
    assert "throughout" not in sideways.get_suptitle()


def test_titles_state_the_sign_convention(seed_figures):
    figures = seed_figures
    assert "F = (15, -20, 15) N" in figures["force"].get_suptitle()
    assert "g = (0, 0, -9.81) m/s²" in figures["gravity"].get_suptitle()
    for part, term in (("force", "(−Jᵀ F)"), ("gravity", "(dV/dq)"), ("total", "(dV/dq − Jᵀ F)")):
        title = figures[part].get_suptitle()
        assert "holding efforts: what each actuator applies to keep the arm at rest" in title
        assert title.endswith(term)


def test_profile_series_are_the_table_and_the_limits(seed_analysis, seed_figures, tmp_path):
    table = _table(seed_analysis, tmp_path)
    lines = _lines(seed_figures["profile"])
    for name, column in (
        ("acceleration", "accel_mps2"),
        ("velocity", "speed_mps"),
        ("displacement", "path_s_m"),
    ):
        x, y, _ = lines[f"profile/{name}/samples"]
        np.testing.assert_array_equal(x, table["t_s"])
        np.testing.assert_allclose(y, 1e3 * table[column], rtol=1e-15)
    t, v, _ = lines["profile/velocity"]
    _, s, _ = lines["profile/displacement"]
    _, a, _ = lines["profile/acceleration"]
    assert (t[0], t[-1]) == (0.0, pytest.approx(2.3797917, abs=1e-6))
    assert np.max(v) == pytest.approx(16.0)
    assert np.min(v) >= 0.0
    assert set(np.round(a, 9)) == {37.5, 0.0, -37.5}
    assert s[-1] == pytest.approx(31.25)
    # Between dense points the displacement grows by the trapezoid rule on the velocity.
    np.testing.assert_allclose(np.diff(s), 0.5 * (v[1:] + v[:-1]) * np.diff(t), atol=2e-4)


def _switch_lines(ax) -> list[float]:
    return _marks(ax, "switch")


def test_switch_times_are_marked_on_every_axis(
    seed_analysis, sideways_triangle, seed_figures, sideways_figures
):
    profile = seed_analysis.task.segments[0].profile
    for figure in seed_figures.values():
        for ax in figure.axes:
            assert _switch_lines(ax) == pytest.approx([profile.t1_s, profile.t2_s])
        texts = [t.get_text() for t in figure.axes[0].texts]
        assert texts == ["t1 = 0.427 s", "t2 = 1.953 s"]
    triangle = sideways_triangle.task.segments[0].profile
    assert triangle.is_triangular
    for figure in sideways_figures.values():
        assert _switch_lines(figure.axes[-1]) == pytest.approx([triangle.t1_s])


def test_seed_figures_show_the_reports_values_in_the_holding_sign(seed_figures):
    times, table = load_appendix()
    figures = seed_figures
    for part, prefix, sign in (("force", "external", 1.0), ("gravity", "gravity", -1.0)):
        lines = _lines(figures[part])
        for joint, symbol in (("theta2", "tau2"), ("s3", "f3")):
            x, y, ax = lines[f"seed/{part}/{joint}"]
            unit = "N" if joint == "s3" else "Nmm"
            np.testing.assert_array_equal(x, times)
            np.testing.assert_array_equal(y, sign * table[f"{prefix}_{symbol}_{unit}"])
            labels = ax.get_legend_handles_labels()[1]
            assert labels[0] == "rrp-pin"
            assert labels[1].startswith("report, appendix A.1")
    other = make_figures(rrp_pin.analyze(rrp_pin.Case(rate_hz=20.0)))
    assert not any(key.startswith("seed/") for f in other.values() for key in _lines(f))


def test_an_effort_that_is_zero_but_for_rounding_is_drawn_flat_at_zero(seed_arm):
    analysis = rrp_pin.analyze(rrp_pin.Case(force_world=(0.0, 0.0, 0.0)), seed_arm)
    figures = make_figures(analysis)
    for ax in figures["force"].axes:
        assert ax.get_ylim() == (-1.0, 1.0)
    loaded = figures["gravity"].axes[0]
    assert loaded.get_ylim() != (-1.0, 1.0)


def _marks(ax, kind: str) -> list[float]:
    """The times of one kind of vertical mark: lines that span the axes' whole height."""
    (marks,) = [c for c in ax.collections if c.get_gid() == kind]
    assert marks.get_transform() == ax.get_xaxis_transform()
    times = []
    for segment in marks.get_segments():
        (x0, y0), (x1, y1) = segment
        assert (x0, y0, y1) == (x1, 0.0, 1.0)
        times.append(float(x0))
    return sorted(times)


def test_a_task_marks_its_segments_rests_and_switch_times(task_analysis, tmp_path):
    case = task_analysis.case
    points = task_analysis.task.points_m
    total, switches, _ = task_reference(points, case.v_max_mps, case.a_max_mps2, case.dwell_s)
    starts, t1, t2, ends = (np.array(switches[k::4]) for k in range(4))
    table = _table(task_analysis, tmp_path)
    figures = make_figures(task_analysis)
    for figure in figures.values():
        for ax in figure.axes:
            np.testing.assert_allclose(_marks(ax, "switch"), np.sort([*t1, *t2]), atol=1e-12)
            np.testing.assert_allclose(
                _marks(ax, "boundary"), np.sort([*starts, *ends]), atol=1e-12
            )
            (rest,) = [c for c in ax.collections if c.get_gid() == "rest"]
            rests = sorted(
                (p.vertices[:, 0].min(), np.ptp(p.vertices[:, 0])) for p in rest.get_paths()
            )
            np.testing.assert_allclose(rests, [(e, case.dwell_s) for e in ends[:-1]], atol=1e-12)
            assert ax.get_xlim() == pytest.approx((0.0, total), abs=1e-12)
        labels = [t.get_text() for t in figure.axes[0].texts]
        assert labels == ["segment 1", "segment 2", "segment 3"]
    lines = _lines(figures["profile"])
    x, y, _ = lines["profile/displacement/samples"]
    np.testing.assert_allclose(y, 1e3 * table["path_s_m"], rtol=1e-15)
    lengths = np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))
    for end, length in zip(ends, lengths, strict=True):
        assert y[np.flatnonzero(x == end)[0]] == pytest.approx(1e3 * length, abs=1e-9)


def test_dynamics_and_speed_figures_plot_the_table_and_the_urdf_limits(
    seed_analysis, seed_figures, tmp_path
):
    import xml.etree.ElementTree as ET

    table = _table(seed_analysis, tmp_path)
    figures = seed_figures
    dynamics, speeds = _lines(figures["dynamics"]), _lines(figures["speeds"])
    limits = {
        j.get("name"): float(j.find("limit").get("velocity"))
        for j in ET.fromstring(seed_analysis.arm.urdf).iter("joint")
        if j.find("limit") is not None
    }
    fine = seed_analysis.fine
    for j, (joint, (scale, unit, _)) in enumerate(UNITS.items()):
        x, y, _ = dynamics[f"total/{joint}"]
        np.testing.assert_allclose(y, scale * table[f"total_{joint}_{unit}"], rtol=1e-15)
        x, y, _ = dynamics[f"dynamic/{joint}/samples"]
        np.testing.assert_array_equal(x, table["t_s"])
        np.testing.assert_allclose(y, scale * table[f"dynamic_{joint}_{unit}"], rtol=1e-15)
        x, y, _ = dynamics[f"dynamic/{joint}"]
        np.testing.assert_array_equal(x, fine.t_s)
        assert len(x) > 3 * len(table["t_s"])
        x, y, _ = speeds[f"speed/{joint}"]
        np.testing.assert_allclose(y, fine.joint_velocity[:, j], rtol=1e-15)
        bounds = sorted(
            float(line.get_ydata()[0])
            for line in figures["speeds"].axes[j].get_lines()
            if line.get_gid() == f"limit/{joint}"
        )
        assert bounds == [-limits[joint], limits[joint]]


def test_the_capability_figure_plots_the_table(seed_analysis, seed_figures, tmp_path):
    table = _table(seed_analysis, tmp_path)
    lines = _lines(seed_figures["capacity"])
    for gid, column in (
        ("along_force", "capacity_along_force_N"),
        ("min", "capacity_min_N"),
        ("residual", "residual_capacity_min_N"),
    ):
        x, y, _ = lines[f"capacity/{gid}"]
        np.testing.assert_array_equal(x, table["t_s"])
        np.testing.assert_array_equal(y, table[column])
    _, y, _ = lines["capacity/force"]
    assert y[0] == pytest.approx(np.sqrt(850.0))


def test_a_long_run_is_drawn_on_a_few_thousand_samples_with_its_peaks():
    from rrp_pin.outputs.figure_parts import MAX_PLOTTED, plotted

    analysis = rrp_pin.analyze(rrp_pin.Case(rate_hz=3000.0))  # 7140 samples
    assert len(analysis.t_s) > MAX_PLOTTED
    rows = plotted(analysis)
    assert MAX_PLOTTED <= len(rows) < MAX_PLOTTED + 40
    for part in (analysis.total, analysis.dynamic):
        assert set(np.argmax(np.abs(part), axis=0)) <= set(rows)
    for switch in analysis.task.switch_times_s:
        assert np.min(np.abs(analysis.t_s[rows] - switch)) < 1e-9
    x, y, _ = _lines(make_figures(analysis)["total"])["total/theta2"]
    np.testing.assert_array_equal(x, analysis.t_s[rows])
    np.testing.assert_array_equal(y, 1e3 * analysis.total[rows, 1])
    np.testing.assert_array_equal(plotted(rrp_pin.analyze()), np.arange(27))
