"""The scripts beside the package: the benchmark's smoke run."""

from __future__ import annotations

import re
import sys

from command import ROOT


def test_bench_script_prints_its_ratios(tmp_path, monkeypatch, capsys):
    """``scripts/bench.py`` run as ``__main__`` in this process.

    Its own runs of analyze.py and of the bare imports are new processes still; what is
    saved is a new interpreter's start and imports.
    """
    import runpy

    bench = ROOT / "scripts" / "bench.py"
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(sys, "path", list(sys.path))  # the script puts tests/ first
    monkeypatch.setattr(
        sys,
        "argv",
        [
            str(bench),
            *["--configs", "3000", "--runs", "1", "--warm-ups", "0", "--poses", "3000"],
            *["--no-robot", "--no-still", "--no-figures", "--no-pycapacity"],
        ],
    )
    runpy.run_path(str(bench), run_name="__main__")
    stdout = capsys.readouterr().out  # a failure raised out of run_path
    assert re.search(r"ratios: loop/batch = [\d.]+x, batch/closed = [\d.]+x", stdout)
    assert re.search(r"largest difference \d\.\de-1[2-9]", stdout)
    assert "largest stage: " in stdout
    assert re.search(r"ratio analyze/bare = [\d.]+x", stdout)
    assert re.search(r"CPU of the machine in the median run: [\d.]+ s on \d+ cores", stdout)
    assert re.search(r"ratio loop/batch = [\d.]+x; largest difference", stdout)
    assert re.search(r"force capability of 3000 random poses", stdout)
    assert re.search(r"ratio batch/lambdified = [\d.]+x; largest difference \d\.\de-1[2-9]", stdout)
