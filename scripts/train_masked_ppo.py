#!/usr/bin/env python3
"""Train sb3-contrib MaskablePPO on qfp/DijkstraExpansion-v0 and print expansions and fuel regret
before and after. Needs the rl extra (./scripts/test installs qfp[all,test]).

Usage: .venv/bin/python scripts/train_masked_ppo.py [--route "Philadelphia - Boston"] [--steps 20000]
"""

from __future__ import annotations

import argparse

from qfp_env.train import train


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--route", default="Philadelphia - Boston")
    ap.add_argument("--steps", type=int, default=20_000)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--episodes", type=int, default=5)
    args = ap.parse_args(argv)
    res = train(args.route, args.steps, args.seed, args.episodes)
    for when in ("before", "after"):
        r = res[when]
        print(f"{when:>6}: expansions {r['expansions']:.1f} (Dijkstra: {r['optimum_expansions']}), "
              f"fuel regret {100 * r['regret']:.2f} %")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
