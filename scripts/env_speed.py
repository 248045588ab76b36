#!/usr/bin/env python3
"""Measure env-steps per second: the native vector env at B = 1 024 against the single env and
Gymnasium's CartPoleVectorEnv, in one pytest-benchmark run; writes results/env_speed.json (rows,
ratios, the command, machine and date) for the README's table.

Usage: .venv/bin/python scripts/env_speed.py [--out results]
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
from pathlib import Path

from qfp_app import env_speed
from qfp_app.records import provenance, write_json

ROOT = Path(__file__).resolve().parents[1]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=str(ROOT / "results"))
    args = ap.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        bench = Path(tmp) / "bench.json"
        subprocess.run([sys.executable, "-m", "pytest", str(ROOT / "tests/benchmarks/test_bench_env.py"), "-k", "b1024",
                        "--benchmark-only", f"--benchmark-json={bench}", "-q", "-p", "no:cacheprovider"],
                       check=True, cwd=ROOT)
        rows = env_speed.rows_from_benchmark(bench)
    data = {"rows": rows, "ratios": env_speed.ratios(rows), "command": "scripts/env_speed.py",
            "provenance": provenance()}
    print(env_speed.markdown(data))
    write_json(data, Path(args.out) / "env_speed.json")
    return 0


if __name__ == "__main__":
    sys.exit(main())
