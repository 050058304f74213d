#!/usr/bin/env python3
"""Quasi-static holding efforts of the RRP arm along a straight path.

Usage: ``python scripts/analyze.py [--config FILE.toml] [--out DIR] [--debug]``.
Without ``--config`` it runs the seed case; without ``--out`` it writes to ``out/``.
"""

from rrp_pin.cli import main

if __name__ == "__main__":
    raise SystemExit(main())
