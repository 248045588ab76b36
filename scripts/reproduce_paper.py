#!/usr/bin/env python3
"""Reproduce the paper's Table I, Table III and Figure 6 (the IBM Quito experiment) from qfp's own runs.

Each route is a sweep cell (--engine serial|process|ray, --workers, --address): the cells stream to
OUT/sweeps/ and an interrupted run resumes.
Usage: .venv/bin/python scripts/reproduce_paper.py [--quick] [--engine E] [--workers K] [--address A] [--out out/]
  -> OUT/report.md, OUT/route_times.png, OUT/quito.csv, OUT/quito.json, OUT/quito.png
"""

from __future__ import annotations

import argparse

from rich.progress import Progress

from qfp_app.reproduce import report
from qfp_app.sweeps import add_engine_arguments, engine_from
from qfp_graph import PAPER_ROUTES


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="one route per category")
    ap.add_argument("--out", default="out")
    ap.add_argument("--seed", type=int, default=0)
    add_engine_arguments(ap)
    args = ap.parse_args(argv)
    with engine_from(args) as executor, Progress() as bar:
        task = bar.add_task("quantum Dijkstra per route", total=3 if args.quick else len(PAPER_ROUTES))
        res = report(args.out, quick=args.quick, seed=args.seed, progress=lambda: bar.advance(task),
                     executor=executor)
    print(f"wrote {res['report']}, {res['figure']}, " + ", ".join(map(str, res["quito_files"])))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
