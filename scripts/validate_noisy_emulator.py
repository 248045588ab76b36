#!/usr/bin/env python3
"""Check the noisy emulator against Aer's density matrix of the same lowered circuits.

Writes emulator_validation.{csv,json,png} under --out (default results/) and prints the summary
table the README shows. --quick: N = 4 and 16, one noise level (what the tests run).

Usage: .venv/bin/python scripts/validate_noisy_emulator.py [--quick] [--out DIR]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from rich.progress import Progress

from qfp_app import emulator_validation as ev
from qfp_app.sweeps import add_engine_arguments, engine_from


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="the small grid the tests run")
    ap.add_argument("--out", type=Path, default=Path("results"))
    ap.add_argument("--seed", type=int, default=0)
    add_engine_arguments(ap)
    args = ap.parse_args(argv)
    grid = ev.cases(args.quick, args.seed)
    with engine_from(args) as executor, Progress() as bar:
        task = bar.add_task("Aer density matrix vs emulator", total=len(grid))
        rows = ev.validate(args.quick, args.seed, progress=lambda: bar.advance(task), out_dir=args.out / "sweeps",
                           executor=executor)
    command = "scripts/validate_noisy_emulator.py" + (" --quick" if args.quick else "")
    for path in ev.write(rows, args.out, command):
        print(f"wrote {path}")
    print(ev.markdown(rows))
    inside = [r["tv"] for r in rows if r["n_values"] <= ev.MAX_VALIDATED_VALUES]
    return 0 if max(inside) <= ev.TOLERANCE else 1


if __name__ == "__main__":
    sys.exit(main())
