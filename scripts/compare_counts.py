#!/usr/bin/env python3
"""T and CNOT counts of one Grover round, qfp's lowering vs Qiskit's transpile (O0-O3), N = 4 ... 256.

Usage: .venv/bin/python scripts/compare_counts.py [--quick] [--out out/]
Writes OUT/t_counts.csv, OUT/t_counts.json, OUT/t_counts.md.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from rich.console import Console
from rich.progress import Progress

from qfp_app.count_table import VARIANTS, count_rows, markdown, write_rows


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="N = 4, 8, 16 only")
    ap.add_argument("--out", default="out")
    args = ap.parse_args(argv)
    sizes = (4, 8, 16) if args.quick else (4, 8, 16, 32, 64, 128, 256)
    with Progress() as bar:
        task = bar.add_task("counting", total=len(sizes) * len(VARIANTS))
        rows = count_rows(sizes, progress=lambda: bar.advance(task))
    out = Path(args.out)
    csv_path, json_path = write_rows(rows, out)
    md = markdown(rows)
    (out / "t_counts.md").write_text(md)
    Console().print(md)
    print(f"wrote {csv_path}, {json_path}, {out / 't_counts.md'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
