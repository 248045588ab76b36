#!/usr/bin/env python3
"""Shots x iterations per modality: the iteration count that minimises the wall time to see the
marked index with 99 % confidence, for N = 16 ... 256 and two-qubit errors 1e-5 ... 1e-2.

Writes shots_iterations{,_best}.csv, shots_iterations.json and shots_iterations.png under --out
(default results/) and prints the README table. --quick: N = 16, ideal and p2 = 1e-3.

Usage: .venv/bin/python scripts/shots_iterations.py [--quick] [--out DIR]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from rich.progress import Progress

from qfp_app import shots_iterations as si
from qfp_app.noise_tolerance import IDEAL


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--out", type=Path, default=Path("results"))
    args = ap.parse_args(argv)
    sizes, levels = ((16,), (IDEAL, 1e-3)) if args.quick else (si.SIZES, (IDEAL, *si.P2))
    with Progress() as bar:
        task = bar.add_task("noisy rounds per (N, p2)", total=len(sizes) * len(levels))
        rows = si.study(sizes, levels, progress=lambda: bar.advance(task))
    command = "scripts/shots_iterations.py" + (" --quick" if args.quick else "")
    for path in si.write(rows, args.out, command):
        print(f"wrote {path}")
    print(si.markdown(rows))
    for line in si.findings(rows):
        print(f"- {line}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
