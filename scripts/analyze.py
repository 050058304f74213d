#!/usr/bin/env python3
"""Quasi-static holding efforts of a serial arm (the RRP arm by default) along a straight path.

Usage: ``python scripts/analyze.py [--config FILE.toml] [--out DIR] [--debug]``.
Without ``--config`` it runs the seed case; without ``--out`` it writes to ``out/``.
The same command is installed as ``rrp-pin`` and runs as ``python -m rrp_pin``.
"""

from rrp_pin.cli import main

if __name__ == "__main__":
    raise SystemExit(main(prog="analyze.py"))
