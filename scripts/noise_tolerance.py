#!/usr/bin/env python3
"""Noise tolerance of quantum Dijkstra on the paper's nine routes (noisy emulator, Dürr-Høyer).

Writes noise_tolerance{,_runs}.csv, noise_tolerance.json and noise_tolerance.png under --out
(default results/) and prints the README table. --quick: one route, two levels, two seeds.

Usage: .venv/bin/python scripts/noise_tolerance.py [--quick] [--seeds 20] [--workers 2] [--out DIR]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from rich.progress import Progress

from qfp_app import noise_tolerance as nt
from qfp_app.sweeps import add_engine_arguments, engine_from
from qfp_quantum.modalities import available_profiles, load_profile


def published() -> dict[str, float]:
    """Two-qubit error rate per bundled modality profile (each cited in its file)."""
    return {name: load_profile(name).error["two_qubit"] for name in available_profiles()}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--seeds", type=int, default=20, help="runs per (route, error rate)")
    add_engine_arguments(ap)
    ap.add_argument("--out", type=Path, default=Path("results"))
    args = ap.parse_args(argv)
    if args.seeds < 2:
        ap.error("--seeds must be >= 2")
    grid = nt.grid(args.quick, args.seeds)
    with engine_from(args) as executor, Progress() as bar:
        task = bar.add_task("quantum Dijkstra runs", total=len(grid.cells()))
        rows = nt.sweep(grid, args.out / "sweeps", executor,
                        progress=lambda done, failed, left: bar.update(task, completed=done))
    command = "scripts/noise_tolerance.py" + (" --quick" if args.quick else f" --seeds {args.seeds}")
    for path in nt.write(rows, args.out, command, published()):
        print(f"wrote {path}")
    print(nt.markdown(rows, published()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
