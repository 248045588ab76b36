#!/usr/bin/env python3
"""Time state-vector and density-matrix Grover search for N = 4 ... 256 on CPU and, where a GPU build
of the simulator sees a GPU (qiskit-aer-gpu, qsimcirq with CUDA), on GPU, in one run: the paper's
CPU-vs-GPU figure. Writes gpu_check.{csv,json,png} under --out (default results/).

--quick: N = 4 and 16, one repeat. Usage: .venv/bin/python scripts/gpu_check.py [--quick] [--out DIR]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from rich.progress import Progress

from qfp_app import gpu_check as gc


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--out", type=Path, default=Path("results"))
    args = ap.parse_args(argv)
    sizes, repeats = ((4, 16), 1) if args.quick else (gc.SIZES, 3)
    total = sum(len(gc.devices_for(b)) for b in gc.METHODS) * len(sizes)
    with Progress() as bar:
        task = bar.add_task("CPU vs GPU", total=total)
        rows = gc.sweep(sizes, repeats=repeats, progress=lambda: bar.advance(task))
    if not gc.gpu_name():
        print("no GPU on this machine: CPU rows only")
    for path in gc.write(rows, args.out, "scripts/gpu_check.py" + (" --quick" if args.quick else "")):
        print(f"wrote {path}")
    for r in rows:
        print(f"{r['backend']:14s} {r['device']} N={r['n_values']:4d} {r['qubits']:2d} qubits "
              f"{r['seconds_median'] * 1e3:9.1f} ms  P(marked) {r['p_marked']:.3f} (ideal {r['p_marked_ideal']:.3f})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
