"""Env-steps per second of the native vector env against the single env and Gymnasium's
CartPoleVectorEnv, from one pytest-benchmark run (``tests/benchmarks/test_bench_env.py``, group
``env-steps-1024``): rate = env-steps per round / mean round time (s)."""

from __future__ import annotations

import json
from pathlib import Path

from .records import made_by

GROUP = "env-steps-1024"
#: the benchmark rows, by the ``solver`` each records
LABELS = {"qfp-vector": "DijkstraExpansion-v0, native vector env, B = 1 024",
          "qfp-vector-nocopy": "the same with copy=False (the env's own arrays)",
          "qfp-single": "DijkstraExpansion-v0, single env (gym.make)",
          "cartpole-vector": "CartPoleVectorEnv (Gymnasium), B = 1 024",
          "flightpath-vector": "FlightPath-v0, native vector env, B = 1 024",
          "flightpath-single": "FlightPath-v0, single env (gym.make)"}


def rows_from_benchmark(path: str | Path) -> list[dict]:
    """One row per benchmark of the group: solver, num_envs, env_steps, mean_s, min_s, rate_per_s."""
    data = json.loads(Path(path).read_text())
    rows = []
    for b in data["benchmarks"]:
        if b["group"] != GROUP:
            continue
        x = b["extra_info"]
        rows.append({"solver": x["solver"], "num_envs": x["num_envs"], "env_steps": x["env_steps"],
                     "mean_s": b["stats"]["mean"], "min_s": b["stats"]["min"],
                     "rate_per_s": x["env_steps"] / b["stats"]["mean"]})
    if {r["solver"] for r in rows} != set(LABELS):
        raise ValueError(f"{path}: group {GROUP!r} needs the benchmarks {sorted(LABELS)}, got {[r['solver'] for r in rows]}")
    return sorted(rows, key=lambda r: list(LABELS).index(r["solver"]))


def ratios(rows: list[dict]) -> dict[str, float]:
    rate = {r["solver"]: r["rate_per_s"] for r in rows}
    return {"vector_vs_single": rate["qfp-vector"] / rate["qfp-single"],
            "vector_vs_cartpole_vector": rate["qfp-vector"] / rate["cartpole-vector"],
            "nocopy_vs_single": rate["qfp-vector-nocopy"] / rate["qfp-single"],
            "flightpath_vector_vs_single": rate["flightpath-vector"] / rate["flightpath-single"]}


def markdown(data: dict) -> str:
    """The README's table and its ratios, from results/env_speed.json."""
    rows, r = data["rows"], ratios(data["rows"])
    lines = ["| environment | env-steps per round | mean round (ms) | env-steps / s |", "|---|---|---|---|"]
    for row in rows:
        lines.append(f"| {LABELS[row['solver']]} | {row['env_steps']:,} | {row['mean_s'] * 1e3:.1f} | "
                     f"{row['rate_per_s']:,.0f} |")
    return ("\n".join(lines) + f"\n\nThe native vector env: **{r['vector_vs_single']:.1f}x** the single env's rate "
            f"({r['nocopy_vs_single']:.1f}x with copy=False), {r['vector_vs_cartpole_vector']:.2f}x CartPoleVectorEnv's at "
            f"the same B; FlightPath-v0's native vector env {r['flightpath_vector_vs_single']:.1f}x its single env's "
            f"(a new mesh every 22 steps per sub-environment bounds it). {made_by(data)}\n")
