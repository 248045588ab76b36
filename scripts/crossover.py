#!/usr/bin/env python3
"""The fault-tolerant crossover of quantum minimum finding with the coherent oracle against classical
argmin, N = 4 ... 2^30, per modality (qdk's resource estimator): the N where quantum would win, or
that it never does in the range. Writes crossover.{csv,json,png} under --out (default results/).

--quick: N = 4 ... 4096, calls measured to N = 256 with 20 runs, argmin to 2^16 (what the tests run).
Usage: .venv/bin/python scripts/crossover.py [--quick] [--out DIR]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from rich.progress import Progress

from qfp_app import crossover as cx
from qfp_quantum.ft_estimate import PRESETS


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--out", type=Path, default=Path("results"))
    args = ap.parse_args(argv)
    if args.quick:
        sizes, kw = cx.SIZES[:6], {"calls_sizes": (4, 16, 64, 256), "runs": 20, "max_classical_n": 2**16}
    else:
        sizes, kw = cx.SIZES, {}
    with Progress() as bar:
        task = bar.add_task("crossover", total=len(sizes) * len(cx.CONSTRUCTIONS) * len(PRESETS))
        result = cx.study(sizes, progress=lambda: bar.advance(task), **kw)
    for path in cx.write(result, args.out, "scripts/crossover.py" + (" --quick" if args.quick else "")):
        print(f"wrote {path}")
    print(cx.markdown(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
