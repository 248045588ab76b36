#!/usr/bin/env python3
"""Reproduce the paper's Table I and Table III from qfp's own runs and estimate full-route times.

Usage: .venv/bin/python scripts/reproduce_paper.py [--quick] [--out out/]   -> OUT/report.md, OUT/route_times.png
"""

from __future__ import annotations

import argparse

from rich.progress import Progress

from qfp_app.reproduce import report
from qfp_graph import PAPER_ROUTES


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="one route per category")
    ap.add_argument("--out", default="out")
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args(argv)
    with Progress() as bar:
        task = bar.add_task("quantum Dijkstra per route", total=3 if args.quick else len(PAPER_ROUTES))
        res = report(args.out, quick=args.quick, seed=args.seed, progress=lambda: bar.advance(task))
    print(f"wrote {res['report']}, {res['figure']}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
