"""Learning curves of the two PPO trainers on DijkstraExpansion-v0: sb3-contrib's MaskablePPO
(one process) and RLlib's PPO with its action-masking module (env runners on Ray). Each writes
rows (env steps so far, mean episode return, mean episode length) as CSV and JSON, and a PNG."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .plots import pyplot, save_figure
from .records import made_by, provenance, write_csv, write_json


def maskable_ppo_curve(route: str = "paper", *, steps: int = 20_000, seed: int = 0, window: int = 20) -> list[dict]:
    """Train MaskablePPO ``steps`` env steps; one row per finished episode with the mean return and
    length of the last ``window`` episodes (SB3's Monitor records them)."""
    from qfp_env.train import train_with_monitor

    returns, lengths = train_with_monitor(route, steps=steps, seed=seed)
    rows, done = [], 0
    for i, n in enumerate(lengths):
        done += int(n)
        lo = max(0, i + 1 - window)
        rows.append({"trainer": "maskable-ppo", "episode": i + 1, "env_steps": done,
                     "episode_return_mean": float(np.mean(returns[lo:i + 1])),
                     "episode_len_mean": float(np.mean(lengths[lo:i + 1]))})
    return rows


def rllib_ppo_curve(route: str = "paper", *, iterations: int = 10, seed: int = 0, address: str | None = None,
                    checkpoint: str | None = None, progress=None, **config_kw) -> tuple[list[dict], str | None]:
    """Train RLlib PPO with action masking; one row per iteration (RLlib's own episode means)."""
    from qfp_env import rllib

    out = rllib.train(route, iterations=iterations, address=address, checkpoint=checkpoint, progress=progress,
                      seed=seed, **config_kw)
    return [{"trainer": "rllib-ppo", **row} for row in out["curve"]], out["checkpoint"]


def write(rows: list[dict], out_dir, name: str, command: str, **meta) -> list[Path]:
    """NAME.csv, NAME.json (with the command and provenance) and NAME.png (return vs env steps)."""
    out = Path(out_dir)
    fig, ax = pyplot.subplots(figsize=(7, 4))
    for trainer in dict.fromkeys(r["trainer"] for r in rows):
        sel = [r for r in rows if r["trainer"] == trainer and r["episode_return_mean"] is not None]
        ax.plot([r["env_steps"] for r in sel], [r["episode_return_mean"] for r in sel], label=trainer)
    ax.set_xlabel("env steps")
    ax.set_ylabel("mean episode return")
    ax.set_title(f"{name}: DijkstraExpansion-v0 ({meta.get('route', '')})")
    ax.legend()
    return [write_csv(rows, out / f"{name}.csv"),
            write_json({"rows": rows, **meta, "command": command, "provenance": provenance()}, out / f"{name}.json"),
            save_figure(fig, out / f"{name}.png")]


def markdown(data: dict) -> str:
    """The README's summary of a learning_curves.json: each trainer's first and last mean return."""
    lines = ["| trainer | env steps | mean episode return, first → last | mean episode length, first → last |",
             "|---|---|---|---|"]
    for trainer in dict.fromkeys(r["trainer"] for r in data["rows"]):
        sel = [r for r in data["rows"] if r["trainer"] == trainer and r["episode_return_mean"] is not None]
        a, b = sel[0], sel[-1]
        lines.append(f"| {trainer} | {b['env_steps']:,} | {a['episode_return_mean']:.1f} → {b['episode_return_mean']:.1f} "
                     f"| {a['episode_len_mean']:.1f} → {b['episode_len_mean']:.1f} |")
    return ("\n".join(lines) + f"\n\nRoute {data['route']!r}; MaskablePPO's rows are running means over 20 episodes, "
            f"RLlib's its own per-iteration means; the curves are `results/learning_curves.png`. {made_by(data)}\n")
