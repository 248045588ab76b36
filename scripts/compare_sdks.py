#!/usr/bin/env python3
"""Cross-framework and cross-modality comparison of one Grover round, N = 4 ... 256.

Each (N, oracle) is a sweep cell streamed to OUT/sweeps/ (an interrupted run resumes); its timings are
comparable when the cells run one at a time (the default --engine serial); --engine process|ray
(--workers, --address) trades that for throughput.
Usage: .venv/bin/python scripts/compare_sdks.py [--quick] [--out out/] [--shots 1000] [--no-ft] [--engine E]
Writes OUT/compare.csv, OUT/compare.json (with versions and machine) and four PNG plots.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from rich.progress import Progress

from qfp_app.sdk_sweep import classical_min_times, durr_hoyer_rounds, sweep, write
from qfp_app.sweeps import add_engine_arguments, engine_from


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="N = 4, 8; Qiskit O0 and O3; 200 shots")
    ap.add_argument("--out", default="out")
    ap.add_argument("--shots", type=int, default=1000)
    ap.add_argument("--no-ft", action="store_true", help="skip the qdk fault-tolerant estimates")
    add_engine_arguments(ap)
    args = ap.parse_args(argv)
    sizes = (4, 8) if args.quick else (4, 8, 16, 32, 64, 128, 256)
    levels = (0, 3) if args.quick else (0, 1, 2, 3)
    shots = 200 if args.quick else args.shots
    t0 = time.perf_counter()
    with engine_from(args) as executor, Progress() as bar:
        task = bar.add_task("sweep (N x oracle)", total=len(sizes) * 2)
        rows = sweep(sizes, shots=shots, qiskit_levels=levels, ft=not args.no_ft, progress=lambda: bar.advance(task),
                     out_dir=Path(args.out) / "sweeps", executor=executor)
    command = "scripts/compare_sdks.py " + " ".join(argv if argv is not None else sys.argv[1:])
    files = write(rows, classical_min_times(sizes), Path(args.out), dh_rounds=durr_hoyer_rounds(sizes, 20 if args.quick else 100),
                  command=command.strip(), seconds=time.perf_counter() - t0)
    print("wrote", ", ".join(str(f) for f in files))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
