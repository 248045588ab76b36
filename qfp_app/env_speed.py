"""Env-steps per second of the native vector env against the single env and Gymnasium's
CartPoleVectorEnv, from repeated pytest-benchmark runs (``tests/benchmarks/test_bench_env.py``,
group ``env-steps-1024``): per run, rate = env-steps per round / mean round time (s) and the
ratios of those rates; the README shows each rate's and each ratio's median over the runs and
their range (this machine's speed drifts by a third from minute to minute, so one run's ratio
says little)."""

from __future__ import annotations

import json
import statistics
from pathlib import Path

from .records import made_by

GROUP = "env-steps-1024"
#: the benchmark rows, by the ``solver`` each records
LABELS = {"qfp-vector": "DijkstraExpansion-v0, native vector env, B = 1 024",
          "qfp-vector-nocopy": "the same with copy=False (the env's own arrays) and background=2",
          "qfp-single": "DijkstraExpansion-v0, single env (gym.make)",
          "cartpole-vector": "CartPoleVectorEnv (Gymnasium), B = 1 024",
          "flightpath-vector": "FlightPath-v0, native vector env, B = 1 024",
          "flightpath-single": "FlightPath-v0, single env (gym.make)",
          "episode-draws": "the vector env's episode worker alone (env-steps its episodes last)"}
#: ratio name: (numerator, denominator) solvers
RATIOS = {"vector_vs_single": ("qfp-vector", "qfp-single"),
          "nocopy_vs_single": ("qfp-vector-nocopy", "qfp-single"),
          "vector_vs_cartpole_vector": ("qfp-vector", "cartpole-vector"),
          "flightpath_vector_vs_single": ("flightpath-vector", "flightpath-single"),
          "draw_bound_vs_single": ("episode-draws", "qfp-single"),
          "vector_vs_draw_bound": ("qfp-vector", "episode-draws"),
          "nocopy_vs_draw_bound": ("qfp-vector-nocopy", "episode-draws")}


def rows_from_benchmark(path: str | Path) -> list[dict]:
    """One run: a row per benchmark of the group (solver, num_envs, env_steps, mean_s, min_s,
    rate_per_s). The episode-draw row counts the env-steps its episodes last in the vector env's
    run of the same process (``steps_per_episode`` each, the autoreset step included)."""
    data = json.loads(Path(path).read_text())
    found = {b["extra_info"]["solver"]: b for b in data["benchmarks"] if b["group"] == GROUP}
    if set(found) != set(LABELS):
        raise ValueError(f"{path}: group {GROUP!r} needs the benchmarks {sorted(LABELS)}, got {sorted(found)}")
    steps_per_episode = found["qfp-vector"]["extra_info"]["steps_per_episode"]
    rows = []
    for solver in LABELS:
        x, stats = found[solver]["extra_info"], found[solver]["stats"]
        row = {"solver": solver, "num_envs": x["num_envs"]}
        if solver == "episode-draws":
            row.update(episodes=x["episodes"], steps_per_episode=steps_per_episode)
            env_steps = x["episodes"] * steps_per_episode
        else:
            env_steps = x["env_steps"]
        rows.append({**row, "env_steps": env_steps, "mean_s": stats["mean"], "min_s": stats["min"],
                     "rate_per_s": env_steps / stats["mean"]})
    return rows


def run_ratios(rows: list[dict]) -> dict[str, float]:
    """The ratios of one run's rates."""
    rate = {r["solver"]: r["rate_per_s"] for r in rows}
    return {name: rate[a] / rate[b] for name, (a, b) in RATIOS.items()}


def summarize(runs: list[list[dict]]) -> dict:
    """Median and range over the runs of every rate and every ratio (ratios within each run)."""
    if not runs:
        raise ValueError("summarize needs at least one run")
    rates = {s: [next(r["rate_per_s"] for r in run if r["solver"] == s) for run in runs] for s in LABELS}
    ratios = [run_ratios(run) for run in runs]
    spread = lambda xs: {"median": statistics.median(xs), "min": min(xs), "max": max(xs)}  # noqa: E731
    return {"rates": {s: spread(xs) for s, xs in rates.items()},
            "ratios": {k: spread([r[k] for r in ratios]) for k in RATIOS}}


def markdown(data: dict) -> str:
    """The README's table and its ratios, from results/env_speed.json."""
    runs = data["runs"]
    summary = summarize(runs)
    rate, ratio = summary["rates"], {k: v["median"] for k, v in summary["ratios"].items()}
    rng = summary["ratios"]
    first = {r["solver"]: r for r in runs[0]}
    lines = [f"| environment | env-steps per round | env-steps / s, median of {len(runs)} runs | range |",
             "|---|---|---|---|"]
    for solver, label in LABELS.items():
        r = rate[solver]
        lines.append(f"| {label} | {first[solver]['env_steps']:,.0f} | {r['median']:,.0f} | "
                     f"{r['min']:,.0f} – {r['max']:,.0f} |")
    draws = first["episode-draws"]
    span = lambda k: f"{rng[k]['min']:.1f}–{rng[k]['max']:.1f}x"  # noqa: E731
    return ("\n".join(lines) + f"\n\nThe native vector env: **{ratio['vector_vs_single']:.1f}x** the single env's rate "
            f"(runs: {span('vector_vs_single')}), **{ratio['nocopy_vs_single']:.1f}x** with copy=False and two workers "
            f"({span('nocopy_vs_single')}), {ratio['vector_vs_cartpole_vector']:.2f}x CartPoleVectorEnv's at the same B; "
            f"FlightPath-v0's native vector env {ratio['flightpath_vector_vs_single']:.1f}x its single env's (a new mesh "
            f"every 22 steps per sub-environment bounds it). Every episode needs a new mesh and the fuel of its "
            f"edges, which a worker process draws on the second core: {draws['episodes']:,} a round "
            f"(median {draws['steps_per_episode'] / rate['episode-draws']['median'] * 1e6:.0f} µs each), each lasting "
            f"{draws['steps_per_episode']:.1f} env-steps under this policy, so one worker alone allows "
            f"{ratio['draw_bound_vs_single']:.1f}x the single env's rate ({span('draw_bound_vs_single')}); the default "
            f"vector env reaches {ratio['vector_vs_draw_bound']:.0%} of that bound, copy=False with two workers "
            f"{ratio['nocopy_vs_draw_bound']:.0%}. {made_by(data)}\n")
