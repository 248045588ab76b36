#!/usr/bin/env python3
"""Oracle calls of Dürr-Høyer minimum finding vs N = 4 ... 4096 (exact emulator), with a fit.

Usage: .venv/bin/python scripts/minfind_scaling.py [--quick] [--runs 200] [--out out/]
"""

from __future__ import annotations

import argparse
from pathlib import Path

from rich.progress import Progress

from qfp_app.scaling import fit, scaling_rows, write


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="N = 4 ... 256, 50 runs")
    ap.add_argument("--runs", type=int, default=200)
    ap.add_argument("--out", default="out")
    args = ap.parse_args(argv)
    sizes = (4, 16, 64, 256) if args.quick else (4, 16, 64, 256, 1024, 4096)
    runs = 50 if args.quick else args.runs
    with Progress() as bar:
        task = bar.add_task("Dürr-Høyer runs", total=len(sizes))
        rows = scaling_rows(sizes, runs, progress=lambda: bar.advance(task))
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
