#!/usr/bin/env python3
"""The baselines table of qfp/DijkstraExpansion-v0: random, greedy (Dijkstra), quantum (emulator, ideal and
p2 = 1e-3, 1e-2) and MaskablePPO after a fixed budget, on the nine paper routes and random airport pairs,
seeded, mean ± 95 % interval. Every episode is a sweep cell (--engine serial|process|ray, --address):
the cells stream to OUT/sweeps/ and an interrupted run resumes. Writes baselines{,_summary}.csv and
baselines.json under --out (default results/).

--quick: two paper routes, two random routes, 2 seeds, 512 PPO steps (what the tests run).
Usage: .venv/bin/python scripts/baselines.py [--quick] [--seeds 5] [--ppo-steps 20000] [--engine E]
       [--workers K] [--address A] [--out DIR]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from rich.progress import Progress

from qfp_app import baselines as bl
from qfp_app.sweeps import add_engine_arguments, engine_from


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--seeds", type=int, default=5)
    ap.add_argument("--ppo-steps", type=int, default=20_000)
    add_engine_arguments(ap)
    ap.add_argument("--out", type=Path, default=Path("results"))
    args = ap.parse_args(argv)
    if args.seeds < 2 or args.ppo_steps < 1:
        ap.error("--seeds must be >= 2 and --ppo-steps >= 1")
    kw = ({"routes": ["Philadelphia - Boston", "New York - Chicago"], "random_count": 2, "seeds": 2, "ppo_steps": 512}
          if args.quick else {"seeds": args.seeds, "ppo_steps": args.ppo_steps})
    with engine_from(args) as executor, Progress() as bar:
        task = bar.add_task("episodes", total=None)
        result = bl.study(args.out, executor=executor,
                          progress=lambda done, failed, left: bar.update(task, completed=done, total=done + left),
                          **kw)
    command = "scripts/baselines.py" + (" --quick" if args.quick else f" --seeds {args.seeds} --ppo-steps {args.ppo_steps}")
    for path in bl.write(result, args.out, command):
        print(f"wrote {path}")
    import json

    print(bl.markdown(json.loads((args.out / "baselines.json").read_text())))
    return 0


if __name__ == "__main__":
    sys.exit(main())
