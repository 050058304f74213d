"""Figures drawn in a forked process are the figures drawn here."""

import multiprocessing
import os
import signal
import time

import pytest

import rrp_pin
from rrp_pin.outputs import figure_job
from rrp_pin.outputs.figure_job import FigureJob, start_figures
from rrp_pin.outputs.plots import PLOT_FILES


def test_a_fresh_analysis_is_drawn_the_same_in_a_child_and_here(tmp_path, seed_arm):
    fresh = rrp_pin.analyze(rrp_pin.Case(), seed_arm)  # nothing computed on first use yet
    forked, here = tmp_path / "forked", tmp_path / "here"
    forked.mkdir()
    here.mkdir()
    job = FigureJob(fresh, forked, fork=True)
    job.wait(timeout_s=120)
    FigureJob(rrp_pin.analyze(rrp_pin.Case(), seed_arm), here, fork=False).wait()
    for name in PLOT_FILES.values():
        assert (forked / name).read_bytes() == (here / name).read_bytes(), name


def test_a_failure_in_the_child_is_one_line_in_the_parent(tmp_path, seed_arm, monkeypatch):
    def broken(*_args, **_kwargs):
        raise ValueError("no figures today")

    monkeypatch.setattr(figure_job, "write_figures", broken)
    job = start_figures(rrp_pin.analyze(rrp_pin.Case(), seed_arm), tmp_path)
    with pytest.raises(RuntimeError, match=r"^the figures failed: ValueError: no figures today \("):
        job.wait(timeout_s=120)


def test_ctrl_c_ends_the_child_without_a_word_on_stderr(tmp_path, seed_arm, capfd):
    """Ctrl-C reaches the child too; the parent alone says so (in one line, cli.py)."""
    job = start_figures(rrp_pin.analyze(rrp_pin.Case(), seed_arm), tmp_path)
    (child,) = multiprocessing.active_children()
    time.sleep(0.3)  # drawing (or importing matplotlib): a KeyboardInterrupt would print
    os.kill(child.pid, signal.SIGINT)
    with pytest.raises(RuntimeError) as failed:
        job.wait(timeout_s=120)
    assert capfd.readouterr().err == ""  # no "Process ForkProcess-1:" and traceback
    assert str(failed.value) == (
        "the figures failed: the process drawing them was stopped by SIGINT"
    )
