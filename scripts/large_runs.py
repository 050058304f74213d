"""Measure long runs of the command: wall time, peak memory and output sizes, in this run.

The seed case sampled so densely that it has about 10^5 and 10^6 samples, each run in a
fresh process (``--no-still``), as a user would start it; then the UR5 example's line with
about 10^5 samples against a trajectory file of the same 10^5 rows (its joints, read from
the line's ``reactions.csv``), and the ratio of their wall times:

    .venv/bin/python scripts/large_runs.py [--samples 100000 1000000] [--trajectory-rows N]
"""

from __future__ import annotations

import argparse
import csv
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


UR5_EXAMPLE = ROOT / "docs" / "examples" / "ur5.toml"
UR5_DURATION_S = 1.432  # about T of the UR5 example's line: 233 mm at 0.25 m/s, 0.5 m/s^2


def _command(config: Path, out: Path) -> tuple[float, str]:
    """Run the command once; its wall time [s] and the line to print (or the failure)."""
    start = time.perf_counter()
    result = subprocess.run(
        [sys.executable, "-c", CHILD, "--config", str(config), "--out", str(out), "--no-still"],
        capture_output=True,
        text=True,
        check=False,
    )
    wall = time.perf_counter() - start
    if result.returncode != 0:
        return wall, f"exit {result.returncode}: {result.stderr.strip()}"
    rss = int(result.stderr.split("peak-rss-kib ")[1].split()[0]) / 1024
    sizes = {name: (out / name).stat().st_size / 1e6 for name in ("scene.html", "report.md")}
    rows = (out / "reactions.csv").read_text().count("\n") - 1
    return wall, (
        f"{rows:>9} samples: {wall:6.1f} s, peak memory {rss:6.0f} MiB, scene.html "
        f"{sizes['scene.html']:.2f} MB, report.md {sizes['report.md']:.3f} MB"
    )


def _run(samples: int, folder: Path) -> str:
    rate = (samples - 1) / SEED_DURATION_S
    config = folder / f"case_{samples}.toml"
    config.write_text(f"[profile]\nrate = {rate!r}\n")
    return _command(config, folder / f"out_{samples}")[1]


def _trajectory_against_line(rows: int, folder: Path) -> str:
    """The UR5 example's line with ``rows`` samples, then its joints as a trajectory file."""
    text = UR5_EXAMPLE.read_text().replace(
        "a_max = 0.5", f"a_max = 0.5\nrate = {rows / UR5_DURATION_S!r}"
    )
    line_config = folder / "ur5_line.toml"
    line_config.write_text(text)
    line_wall, line = _command(line_config, folder / "out_line")
    with (folder / "out_line" / "reactions.csv").open() as source:
        reader = csv.reader(source)
        header = next(reader)
        keep = [0, *(k for k, name in enumerate(header) if name.endswith("_joint_rad"))]
        with (folder / "traj.csv").open("w", newline="") as target:
            writer = csv.writer(target)
            for row in [header, *reader]:
                writer.writerow([row[k] for k in keep])
    robot = text.split("[load]")[0]
    trajectory_config = folder / "ur5_trajectory.toml"
    trajectory_config.write_text(f'{robot}[trajectory]\nfile = "traj.csv"\n')
    trajectory_wall, trajectory = _command(trajectory_config, folder / "out_trajectory")
    return (
        f"UR5 line       {line}\nUR5 trajectory {trajectory}\n"
        f"trajectory / line wall time: {trajectory_wall / line_wall:.2f}"
    )


def main() -> None:
    """Run each size once and print one line per run."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=int, nargs="*", default=[100_000, 1_000_000])
    parser.add_argument("--trajectory-rows", type=int, default=100_000)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as folder:
        for samples in args.samples:
            print(_run(samples, Path(folder)), flush=True)
        if args.trajectory_rows:
            print(_trajectory_against_line(args.trajectory_rows, Path(folder)), flush=True)


if __name__ == "__main__":
    main()
