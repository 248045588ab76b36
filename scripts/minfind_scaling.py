#!/usr/bin/env python3
"""Oracle calls of Dürr-Høyer minimum finding vs N = 4 ... 4096 (exact emulator), with a fit.

Each (N, seed) run is a cell of the sweep runner (qfp_app.sweeps): serial by default, --engine process or
ray (a local Ray, or a cluster with --address auto|ray://host:port); the cells stream to OUT/sweeps/ and
an interrupted run resumes there.

Usage: .venv/bin/python scripts/minfind_scaling.py [--quick] [--runs 200] [--engine serial|process|ray]
       [--workers K] [--address A] [--out out/]
"""

from __future__ import annotations

import argparse
from pathlib import Path

from rich.progress import Progress

from qfp_app.scaling import fit, summarize_cells, write
from qfp_app.sweeps import Grid, add_engine_arguments, engine_from, run_sweep


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="N = 4 ... 256, 50 runs")
    ap.add_argument("--runs", type=int, default=None, help="runs per N (default 200, --quick 50)")
    add_engine_arguments(ap)
    ap.add_argument("--out", default="out")
    args = ap.parse_args(argv)
    sizes = (4, 16, 64, 256) if args.quick else (4, 16, 64, 256, 1024, 4096)
    runs = args.runs or (50 if args.quick else 200)
    grid = Grid("minfind_scaling", "qfp_app.scaling:calls_cell", {"N": list(sizes)}, seeds=runs)
    with engine_from(args) as executor, Progress() as bar:
        task = bar.add_task("Dürr-Høyer runs", total=len(grid.cells()))
        cells = run_sweep(grid, Path(args.out) / "sweeps", executor=executor,
                          progress=lambda done, failed, left: bar.update(task, completed=done,
                                                                         description=f"runs ({failed} failed)"))
    rows = summarize_cells(cells)
    for r in rows:
        print(f"N={r['N']:5d}  calls to min {r['mean_calls_to_min']:8.1f}  budget {r['budget']:5d}  "
              f"success {r['success_rate']:.3f}")
    f = fit(rows)
    large = f["exponent_large_n"]
    print(f"power-law exponent {f['exponent']:.3f} over all N; "
          + (f"{large:.3f} over N >= {f['large_n']}; " if large is not None else "")
          + f"max calls / sqrt(N) = {f['max_calls_per_sqrt_n']:.2f}")
    print("wrote", ", ".join(str(p) for p in write(rows, Path(args.out))))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
