#!/usr/bin/env python3
"""Shots x iterations per modality: the iteration count that minimises the wall time to see the
marked index with 99 % confidence, for N = 16 ... 256 and two-qubit errors 1e-5 ... 1e-2.

Each N is a sweep cell (--engine serial|process|ray, --workers, --address), streamed to OUT/sweeps/
(an interrupted run resumes). Writes shots_iterations{,_best}.csv, shots_iterations.json and
shots_iterations.png under --out (default results/) and prints the README table.
--quick: N = 16, ideal and p2 = 1e-3.

Usage: .venv/bin/python scripts/shots_iterations.py [--quick] [--engine E] [--workers K] [--out DIR]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from rich.progress import Progress

from qfp_app import shots_iterations as si
from qfp_app.noise_tolerance import IDEAL
from qfp_app.sweeps import add_engine_arguments, engine_from


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--out", type=Path, default=Path("results"))
    add_engine_arguments(ap)
    args = ap.parse_args(argv)
    sizes, levels = ((16,), (IDEAL, 1e-3)) if args.quick else (si.SIZES, (IDEAL, *si.P2))
    with engine_from(args) as executor, Progress() as bar:
        task = bar.add_task("noisy rounds per N", total=len(sizes))
        rows = si.study(sizes, levels, progress=lambda: bar.advance(task), out_dir=args.out / "sweeps",
                        executor=executor)
    command = "scripts/shots_iterations.py" + (" --quick" if args.quick else "")
    for path in si.write(rows, args.out, command):
        print(f"wrote {path}")
    print(si.markdown(rows))
    for line in si.findings(rows):
        print(f"- {line}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
