"""Reused figures draw the same pixels as new ones."""

from __future__ import annotations

import io

import pytest
from PIL import Image

import rrp_pin
from rrp_pin.outputs.figure_parts import Figures
from rrp_pin.outputs.motion_plots import dynamics_figure, speeds_figure
from rrp_pin.outputs.plots import PLOT_FILES, make_figures, save_figures, write_figures


def _png(figure) -> bytes:
    stream = io.BytesIO()
    figure.savefig(stream, format="png", metadata={"Software": None})
    return stream.getvalue()


@pytest.fixture(scope="module")
def no_force() -> rrp_pin.Analysis:
    """No tip force: the force figure's axes are flat (fixed limits), the next autoscaled."""
    return rrp_pin.analyze(rrp_pin.Case(force_world=(0.0, 0.0, 0.0), rate_hz=10.0))


@pytest.fixture(scope="module")
def seed_figures(seed_analysis: rrp_pin.Analysis) -> dict:
    """New figures of the seed case (``make_figures``), for the tests below that save them."""
    return make_figures(seed_analysis)


@pytest.fixture(scope="module")
def seed_saved(seed_figures: dict, tmp_path_factory: pytest.TempPathFactory) -> dict:
    """``save_figures`` of the new seed figures (its paths by key), for the two tests below."""
    return save_figures(seed_figures, tmp_path_factory.mktemp("seed-figures"))


def test_saved_files_are_pngs_of_the_figure_size(seed_figures, seed_saved):
    figures, paths = seed_figures, seed_saved
    assert {key: path.name for key, path in paths.items()} == PLOT_FILES
    for key, path in paths.items():
        with Image.open(path) as image:
            assert image.format == "PNG"
            width, height = figures[key].get_size_inches() * figures[key].dpi
            assert image.size == (round(width), round(height))


@pytest.mark.parametrize(
    ("name", "out"),
    [("seed_analysis", "seed_out"), ("task_analysis", "task_out"), ("no_force", "")],
)
def test_written_figures_are_the_bytes_of_new_figures_saved(name, out, request, tmp_path):
    """The command line's runs (``seed_out``, ``task_out``) wrote theirs with write_figures.

    The seed's new figures are those `test_saved_files_are_pngs_of_the_figure_size` checks.
    """
    analysis = request.getfixturevalue(name)
    if name == "seed_analysis":
        (new,) = {path.parent for path in request.getfixturevalue("seed_saved").values()}
    else:
        new = tmp_path / "new"
        new.mkdir()
        save_figures(make_figures(analysis), new)
    if out:
        reused = request.getfixturevalue(out)
    else:
        reused = tmp_path / "reused"
        reused.mkdir()
        paths = write_figures(analysis, reused)
        assert {key: path.name for key, path in paths.items()} == PLOT_FILES
    for file in PLOT_FILES.values():
        assert (reused / file).read_bytes() == (new / file).read_bytes(), file


def test_a_reused_figure_forgets_the_last_ones_labels_and_lines(seed_analysis, seed_figures):
    shelf = Figures(reuse=True)
    first = speeds_figure(seed_analysis, shelf)  # small axis labels, limit lines
    figure, axes = shelf.new(3)
    assert figure is first
    assert all(not ax.lines and not ax.texts and not ax.patches for ax in axes)
    assert all(ax.yaxis.label.get_text() == "" for ax in axes)
    dynamics = dynamics_figure(seed_analysis, shelf)  # drawn on the emptied axes
    assert dynamics is first
    assert _png(dynamics) == _png(seed_figures["dynamics"])


def test_new_figures_are_not_reused():
    shelf = Figures()
    assert shelf.new(3)[0] is not shelf.new(3)[0]
    reusing = Figures(reuse=True)
    assert reusing.new(3)[0] is not reusing.new(2)[0]
