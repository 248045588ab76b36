#!/usr/bin/env python3
"""Measure env-steps per second: the native vector env at B = 1 024 against the single env,
Gymnasium's CartPoleVectorEnv and the vector env's episode worker alone, in each of several
pytest-benchmark runs; writes results/env_speed.json (every run's rows, the medians and ranges of
rates and ratios, the command, machine and date) for the README's table.

Usage: .venv/bin/python scripts/env_speed.py [--runs 5] [--out results]
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
from pathlib import Path

from rich.progress import track

from qfp_app import env_speed
from qfp_app.records import provenance, write_json

ROOT = Path(__file__).resolve().parents[1]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=5, help="benchmark runs (each a fresh pytest process)")
    ap.add_argument("--out", default=str(ROOT / "results"))
    args = ap.parse_args(argv)
    if args.runs < 1:
        ap.error(f"--runs must be >= 1, got {args.runs}")
    runs = []
    with tempfile.TemporaryDirectory() as tmp:
        for i in track(range(args.runs), description="benchmark runs"):
            bench = Path(tmp) / f"bench{i}.json"
            subprocess.run([sys.executable, "-m", "pytest", str(ROOT / "tests/benchmarks/test_bench_env.py"), "-k",
                            "b1024", "--benchmark-only", f"--benchmark-json={bench}", "-q", "-p", "no:cacheprovider"],
                           check=True, cwd=ROOT, stdout=subprocess.DEVNULL)
            runs.append(env_speed.rows_from_benchmark(bench))
    data = {"runs": runs, "summary": env_speed.summarize(runs), "command": f"scripts/env_speed.py --runs {args.runs}",
            "provenance": provenance()}
    print(env_speed.markdown(data))
    write_json(data, Path(args.out) / "env_speed.json")
    return 0


if __name__ == "__main__":
    sys.exit(main())
