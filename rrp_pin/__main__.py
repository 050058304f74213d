"""``python -m rrp_pin``: the same command line as ``rrp-pin`` and ``scripts/analyze.py``."""

from rrp_pin.cli import main

if __name__ == "__main__":
    raise SystemExit(main(prog="python -m rrp_pin"))
