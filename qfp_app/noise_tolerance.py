"""How much noise quantum Dijkstra tolerates, on the paper's nine routes.

Every extract-min is Dürr-Høyer minimum finding on the noisy emulator (its default oracle budget,
22.5 sqrt(N) + 1.4 log2(N)^2 calls). The two-qubit error p2 is swept; the single-qubit error is
p2 / 10 and the readout error p2 on every qubit (uniform_noise(p2 / 10, p2, p2)). Two references:
the ideal machine, and a fully depolarized one (every gate completely depolarizing, readout a coin:
its outcomes are uniform, a classical random sampler with the same budget). Per (route, p2) over
seeds: the fraction of optimal paths (Wilson 95 % interval), the mean fuel regret (kg, 95 %
interval), the oracle calls spent, and the calls spent until each extract-min first saw its minimum.
"""

from __future__ import annotations

import math
from concurrent.futures import Executor
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from qfp_graph import PAPER_ROUTES, paper_route, shortest_path
from qfp_graph.minfinder import MinFound
from qfp_quantum import minimum
from qfp_quantum.mitigation import wilson
from qfp_quantum.noise import uniform_noise

from .plots import pyplot, save_figure
from .records import provenance, write_csv, write_json
from .sweeps import Grid, run_sweep

P2 = (1e-5, 1e-4, 1e-3, 3e-3, 1e-2, 3e-2, 1e-1)
IDEAL, DEPOLARIZED = "ideal", "depolarized"
TARGET = 0.99


def noise_for(level):
    """The noise of one sweep level: None (ideal), the fully depolarized machine, or p2."""
    if level == IDEAL:
        return None
    if level == DEPOLARIZED:
        return uniform_noise(0.75, 15 / 16, 0.5)  # 1q: 3/4 and 2q: 15/16 = completely depolarizing
    return uniform_noise(level / 10, level, level)


@dataclass
class CountingFinder:
    """Dürr-Høyer on the noisy emulator, summing oracle calls and calls-to-minimum over extract-mins."""

    noise: object
    rng: np.random.Generator
    calls: int = 0
    calls_to_best: int = 0
    extractions: int = 0

    def find_min(self, values) -> MinFound:
        res = minimum(values, noise=self.noise, seed=self.rng)
        self.calls += res.oracle_calls
        self.calls_to_best += res.calls_to_best
        self.extractions += 1
        return MinFound(res.index, {})


def run_cell(route: str, level, seed: int) -> dict:
    """One quantum Dijkstra run: route (paper route name), level (p2 as a number or its string,
    IDEAL or DEPOLARIZED), seed."""
    if isinstance(level, str) and level not in (IDEAL, DEPOLARIZED):
        level = float(level)
    mesh = paper_route(route).mesh(seed=0)
    best = shortest_path(mesh).cost_kg
    finder = CountingFinder(noise_for(level), np.random.default_rng(seed))
    sp = shortest_path(mesh, "minfinder", min_finder=finder)
    return {"route": route, "level": str(level), "p2": level if isinstance(level, float) else None, "seed": seed,
            "optimal": bool(abs(sp.cost_kg - best) <= 1e-9 * best), "regret_kg": float(sp.cost_kg - best),
            "oracle_calls": finder.calls, "calls_to_best": finder.calls_to_best, "extractions": finder.extractions}


def grid(quick: bool = False, seeds: int = 20) -> Grid:
    """(route, level, seed) cells for the sweep runner; levels as strings ("ideal", "0.001", ...), as
    the rows name them."""
    routes = ["Philadelphia - Boston"] if quick else [r.name for r in PAPER_ROUTES]
    levels = [IDEAL, 1e-2, DEPOLARIZED] if quick else [IDEAL, *P2, DEPOLARIZED]
    return Grid("noise_tolerance", "qfp_app.noise_tolerance:run_cell",
                {"route": routes, "level": [str(lv) for lv in levels]}, seeds=2 if quick else seeds)


def sweep(grid_: Grid, out_dir, executor: Executor | None = None, progress=None) -> list[dict]:
    """Every cell through the sweep runner (streamed to OUT_DIR, resumable), serially or on ``executor``."""
    return run_sweep(grid_, out_dir, executor=executor, progress=progress)


def _mean_ci(x) -> tuple[float, float, float]:
    x = np.asarray(x, dtype=float)
    m = float(x.mean())
    half = 1.96 * float(x.std(ddof=1)) / math.sqrt(x.size) if x.size > 1 else 0.0
    return m, m - half, m + half


def summarize(rows: list[dict]) -> list[dict]:
    """Per (route, level): optimal fraction with its Wilson interval, regret, calls, calls to best."""
    out = []
    for route in dict.fromkeys(r["route"] for r in rows):
        for level in dict.fromkeys(r["level"] for r in rows if r["route"] == route):
            sel = [r for r in rows if r["route"] == route and r["level"] == level]
            k = sum(r["optimal"] for r in sel)
            lo, hi = wilson(k, len(sel))
            reg = _mean_ci([r["regret_kg"] for r in sel])
            per = [r["calls_to_best"] / r["extractions"] for r in sel]
            out.append({"route": route, "level": level, "runs": len(sel), "optimal": k / len(sel),
                        "optimal_lo": lo, "optimal_hi": hi, "regret_kg": reg[0], "regret_lo": reg[1],
                        "regret_hi": reg[2], "oracle_calls": float(np.mean([r["oracle_calls"] for r in sel])),
                        "calls_to_best_per_min": float(np.mean(per))})
    return out


def thresholds(summary: list[dict]) -> list[dict]:
    """Per route: the largest swept p2 at which this and every smaller p2 gave >= 99 % optimal paths,
    and the depolarized machine's optimal fraction (how much of it the budget alone buys)."""
    out = []
    for route in dict.fromkeys(s["route"] for s in summary):
        sel = {s["level"]: s for s in summary if s["route"] == route}
        swept = sorted((float(lv), s) for lv, s in sel.items() if lv not in (IDEAL, DEPOLARIZED))
        ok = None
        for p2, s in swept:
            if s["optimal"] < TARGET:
                break
            ok = p2
        ideal = sel.get(IDEAL)
        out.append({"route": route, "p2_at_99pct": ok, "largest_swept": swept[-1][0] if swept else None,
                    "optimal_depolarized": sel[DEPOLARIZED]["optimal"] if DEPOLARIZED in sel else None,
                    "calls_to_best_ideal": ideal["calls_to_best_per_min"] if ideal else None,
                    "calls_to_best_depolarized": sel[DEPOLARIZED]["calls_to_best_per_min"] if DEPOLARIZED in sel else None})
    return out


def _fmt_level(level: str) -> str:
    return level if level in (IDEAL, DEPOLARIZED) else f"{float(level):.0e}"


def markdown(rows: list[dict], published: dict[str, float]) -> str:
    """The README's table: per route and level, optimal fraction, regret and calls to the minimum; then
    the thresholds against the published two-qubit error rates."""
    summ = summarize(rows)
    levels = list(dict.fromkeys(s["level"] for s in summ))
    head = "| route | " + " | ".join(_fmt_level(lv) for lv in levels) + " |\n"
    head += "|---|" + "---:|" * len(levels) + "\n"
    body = ""
    for route in dict.fromkeys(s["route"] for s in summ):
        cells = {s["level"]: s for s in summ if s["route"] == route}
        body += f"| {route} | " + " | ".join(
            f"{cells[lv]['optimal']:.0%} · {cells[lv]['calls_to_best_per_min']:.1f}" if lv in cells else "" for lv in levels
        ) + " |\n"
    runs = summ[0]["runs"]
    text = (f"Optimal paths · oracle calls per extract-min until its minimum was first measured, over {runs} seeds "
            "per cell (columns: p2; p1 = p2 / 10, readout p2).\n\n" + head + body + "\n")
    for t in thresholds(summ):
        reach = (f"at every swept p2 up to {t['p2_at_99pct']:.0e}" if t["p2_at_99pct"] == t["largest_swept"]
                 else f"up to p2 = {t['p2_at_99pct']:.0e}" if t["p2_at_99pct"] else "at no swept p2")
        text += (f"- {t['route']}: 99 % optimal {reach}; the fully depolarized machine "
                 f"{t['optimal_depolarized']:.0%}, needing {t['calls_to_best_depolarized']:.1f} calls per minimum "
                 f"against {t['calls_to_best_ideal']:.1f} ideal.\n")
    text += "- Published two-qubit error rates: " + "; ".join(f"{k} {v:.1e}" for k, v in published.items()) + ".\n"
    return text


def plot(rows: list[dict], path: Path) -> Path:
    summ = summarize(rows)
    plt = pyplot
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4))
    for route in dict.fromkeys(s["route"] for s in summ):
        sel = sorted(((float(s["level"]), s) for s in summ if s["route"] == route and s["level"] not in
                      (IDEAL, DEPOLARIZED)), key=lambda t: t[0])
        if not sel:
            continue
        x = [p for p, _ in sel]
        a1.plot(x, [s["optimal"] for _, s in sel], marker="o", label=route)
        a2.plot(x, [s["calls_to_best_per_min"] for _, s in sel], marker="o", label=route)
    for ax in (a1, a2):
        ax.set_xscale("log")
        ax.set_xlabel("two-qubit error p2")
    a1.set_ylabel("fraction of optimal paths")
    a1.axhline(TARGET, color="k", lw=0.8, ls="--")
    a2.set_ylabel("oracle calls per extract-min to its minimum")
    a2.legend(fontsize=6)
    return save_figure(fig, path)


def write(rows: list[dict], out: Path, command: str, published: dict[str, float]) -> list[Path]:
    out.mkdir(parents=True, exist_ok=True)
    summ = summarize(rows)
    return [write_csv(rows, out / "noise_tolerance_runs.csv"), write_csv(summ, out / "noise_tolerance.csv"),
            write_json({"command": command, "provenance": provenance(), "published_p2": published, "rows": rows,
                        "summary": summ, "thresholds": thresholds(summ)}, out / "noise_tolerance.json"),
            plot(rows, out / "noise_tolerance.png")]
