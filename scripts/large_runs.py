"""Measure long runs of the command: wall time, peak memory and output sizes, in this run.

The seed case sampled so densely that it has about 10^5 and 10^6 samples, each run in a
fresh process (``--no-still``), as a user would start it:

    .venv/bin/python scripts/large_runs.py [--samples 100000 1000000]
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SEED_DURATION_S = 2.3797916666666667  # T of the seed's move: 31.25/16 + 16/37.5 s
CHILD = """
import resource, sys
from rrp_pin.cli import main
status = main(sys.argv[1:])
print(f"peak-rss-kib {resource.getrusage(resource.RUSAGE_SELF).ru_maxrss}", file=sys.stderr)
sys.exit(status)
"""


def _run(samples: int, folder: Path) -> str:
    rate = (samples - 1) / SEED_DURATION_S
    config = folder / f"case_{samples}.toml"
    config.write_text(f"[profile]\nrate = {rate!r}\n")
    out = folder / f"out_{samples}"
    start = time.perf_counter()
    result = subprocess.run(
        [sys.executable, "-c", CHILD, "--config", str(config), "--out", str(out), "--no-still"],
        capture_output=True,
        text=True,
        check=False,
    )
    wall = time.perf_counter() - start
    if result.returncode != 0:
        return f"{samples:>9} samples: exit {result.returncode}: {result.stderr.strip()}"
    rss = int(result.stderr.split("peak-rss-kib ")[1].split()[0]) / 1024
    sizes = {name: (out / name).stat().st_size / 1e6 for name in ("scene.html", "report.md")}
    rows = (out / "reactions.csv").read_text().count("\n") - 1
    return (
        f"{rows:>9} samples: {wall:6.1f} s, peak memory {rss:6.0f} MiB, scene.html "
        f"{sizes['scene.html']:.2f} MB, report.md {sizes['report.md']:.3f} MB"
    )


def main() -> None:
    """Run each size once and print one line per run."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=int, nargs="+", default=[100_000, 1_000_000])
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as folder:
        for samples in args.samples:
            print(_run(samples, Path(folder)), flush=True)


if __name__ == "__main__":
    main()
