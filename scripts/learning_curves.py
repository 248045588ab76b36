#!/usr/bin/env python3
"""Learning curves of MaskablePPO (sb3-contrib) and RLlib PPO with action masking on
qfp/DijkstraExpansion-v0: mean episode return against env steps, written as
OUT/learning_curves.{csv,json,png}; the RLlib checkpoint goes to OUT/rllib_ppo/.

RLlib runs --env-runners env runners (each stepping a native vector env of --envs-per-runner
sub-environments) on a local Ray, or on a cluster with --address auto|ray://host:port.
--quick: Philadelphia - Boston, 1 024 MaskablePPO steps and one RLlib iteration of 512 steps (what the
tests run).
Usage: .venv/bin/python scripts/learning_curves.py [--route paper] [--ppo-steps 20000] [--iterations 10]
       [--env-runners 2] [--envs-per-runner 8] [--address A] [--quick] [--out results]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from rich.console import Console

from qfp_app import learning_curves as lc


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--route", default="paper")
    ap.add_argument("--ppo-steps", type=int, default=20_000)
    ap.add_argument("--iterations", type=int, default=10)
    ap.add_argument("--env-runners", type=int, default=2)
    ap.add_argument("--envs-per-runner", type=int, default=8)
    ap.add_argument("--train-batch", type=int, default=2048)
    ap.add_argument("--address", default=None)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--out", default="results")
    args = ap.parse_args(argv)
    if args.quick:
        args.ppo_steps, args.iterations, args.train_batch, args.envs_per_runner = 1024, 1, 512, 4
        args.route = "Philadelphia - Boston"
    console = Console()
    with console.status("MaskablePPO"):
        rows = lc.maskable_ppo_curve(args.route, steps=args.ppo_steps, seed=args.seed)
    console.print(f"MaskablePPO: {len(rows)} episodes in {args.ppo_steps} steps")

    def show(row):
        console.print(f"RLlib PPO iteration {row['iteration']}: {row['env_steps']} env steps, "
                      f"mean return {row['episode_return_mean']}")

    rl_rows, ckpt = lc.rllib_ppo_curve(args.route, iterations=args.iterations, seed=args.seed, address=args.address,
                                       checkpoint=str(Path(args.out).resolve() / "rllib_ppo"), progress=show,
                                       num_env_runners=args.env_runners, num_envs_per_env_runner=args.envs_per_runner,
                                       train_batch_size=args.train_batch,
                                       minibatch_size=min(256, args.train_batch))
    command = "scripts/learning_curves.py " + " ".join(argv if argv is not None else sys.argv[1:])
    # the checkpoint (tens of MB) stays beside the results, named relative to --out; results/rllib_ppo/ is ignored by git
    rel = str(Path(ckpt).relative_to(Path(args.out).resolve())) if ckpt else None
    for path in lc.write(rows + rl_rows, args.out, "learning_curves", command.strip(), route=args.route,
                         ppo_steps=args.ppo_steps, rllib_iterations=args.iterations, rllib_checkpoint=rel):
        console.print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
