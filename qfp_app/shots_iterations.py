"""Shots x iterations: the paper's "optimal combination of diffusion operators and shots", answered.

One Grover round over N values with one marked index (the last Dürr-Høyer stage, and the paper's
experiment) and k iterations succeeds with probability p_k under noise (the noisy emulator; readout
included). Shots to see the marked index at least once with 99 % confidence: s_k = ceil(ln 0.01 /
ln(1 - p_k)). Wall time: s_k x (reset + the round's critical path on the modality, measurement
included; gate, readout and reset times from the modality profiles). The iteration count k* that
minimises it is reported per (N, p2, modality), with the ideal machine's k_opt = floor(pi/4 sqrt(N))
beside it; k = 0 is classical random sampling. N above the emulator's validated range (64) runs
with ``unvalidated=True`` and is marked so in the table.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from qfp_quantum import grover_round, index_qubits
from qfp_quantum.modalities import available_profiles, estimate, load_profile
from qfp_quantum.noise.emulator import MAX_VALIDATED_VALUES, NoisyRounds, max_iterations

from .noise_tolerance import IDEAL, noise_for
from .plots import pyplot, save_figure
from .records import provenance, write_csv, write_json
from .sweeps import Grid, run_cells

CONFIDENCE = 0.99
SIZES = (16, 32, 64, 128, 256)
P2 = (1e-5, 1e-4, 1e-3, 3e-3, 1e-2)


def shots_needed(p: float, confidence: float = CONFIDENCE) -> float:
    """Shots for at least one success with probability ``confidence`` (inf when p = 0)."""
    if p >= 1.0:
        return 1.0
    if p <= 0.0:
        return math.inf
    return float(math.ceil(math.log(1 - confidence) / math.log1p(-p)))


def success(n_values: int, level, marked: int) -> np.ndarray:
    """P(measure the marked index) after k = 0 .. max_iterations iterations, under the level's noise."""
    n = index_qubits(n_values)
    noise = noise_for(level)
    if noise is None:
        theta = math.asin(math.sqrt(1 / 2**n))
        return np.array([math.sin((2 * k + 1) * theta) ** 2 for k in range(max_iterations(n) + 1)])
    rounds = NoisyRounds(noise, n_values, unvalidated=n_values > MAX_VALIDATED_VALUES)
    return rounds.distributions([marked], max_iterations(n))[:, marked]


def round_times(n_values: int, marked: int, profile) -> np.ndarray:
    """Seconds per shot for k = 0 .. max_iterations: reset, then the round's critical path (measured)."""
    v = np.ones(n_values)
    v[marked] = 0.0
    reset = profile.time_s("PREP_Z")
    return np.array([reset + estimate(grover_round(v, 0.5, k), profile).critical_path_s
                     for k in range(max_iterations(index_qubits(n_values)) + 1)])


def size_cell(n_values: int, sizes, levels, profiles, seed: int = 0) -> dict:
    """The rows of one N (a sweep cell): every (level, profile, k). The marked index of each N is drawn
    from one rng over ``sizes`` in order, so a cell gets what a loop over the sizes would draw."""
    rng = np.random.default_rng(seed)
    for n in sizes:
        marked = int(rng.integers(n))
        if n == n_values:
            break
    else:
        raise ValueError(f"N = {n_values} is not one of the study's sizes {tuple(sizes)}")
    profiles = [load_profile(p) for p in profiles]
    times = {p.name: round_times(n_values, marked, p) for p in profiles}
    k_opt = int(math.floor(math.pi / 4 * math.sqrt(2 ** index_qubits(n_values))))
    rows = []
    for level in levels:
        level = level if level == IDEAL or not isinstance(level, str) else float(level)
        ps = success(n_values, level, marked)
        for p in profiles:
            for k, pk in enumerate(ps):
                s = shots_needed(float(pk))
                rows.append({"n_values": n_values, "level": str(level), "profile": p.name, "iterations": k,
                             "k_opt_ideal": k_opt, "p_success": float(pk), "shots_99": s,
                             "shot_s": float(times[p.name][k]), "wall_s": s * float(times[p.name][k])})
    return {"rows": rows}


def study(sizes=SIZES, levels=(IDEAL, *P2), profiles=None, seed: int = 0, progress=None, out_dir=None,
          executor=None) -> list[dict]:
    """One row per (N, level, profile, k); one cell per N, through the sweep runner with ``out_dir``
    (streamed there, resumable, on ``executor`` if given), else one after another in this process."""
    params = {"sizes": list(sizes), "levels": [str(lv) for lv in levels],
              "profiles": list(profiles or available_profiles()), "seed": seed}
    grid = Grid("shots_iterations", "qfp_app.shots_iterations:size_cell",
                {"n_values": list(sizes), **{k: [v] for k, v in params.items()}})
    cells = run_cells(grid, out_dir, executor=executor, progress=progress and (lambda *_: progress()))
    return [row for cell in cells for row in cell["rows"]]


def best(rows: list[dict]) -> list[dict]:
    """Per (N, level, profile): the row with the least wall time, and k = 0 (random sampling) beside it."""
    out = []
    keys = dict.fromkeys((r["n_values"], r["level"], r["profile"]) for r in rows)
    for key in keys:
        sel = [r for r in rows if (r["n_values"], r["level"], r["profile"]) == key]
        b = min(sel, key=lambda r: (r["wall_s"], r["iterations"]))
        k0 = next(r for r in sel if r["iterations"] == 0)
        out.append({**b, "wall_s_random": k0["wall_s"], "speedup_vs_random": k0["wall_s"] / b["wall_s"]})
    return out


def _fmt_t(s: float) -> str:
    return f"{s * 1e3:.3g} ms" if s < 1 else f"{s:.3g} s"


def markdown(rows: list[dict]) -> str:
    """Per N and p2: k* / shots (99 %) / wall time on each modality; k_opt ideal in the first column."""
    b = best(rows)
    profiles = list(dict.fromkeys(r["profile"] for r in b))
    head = "| N | p2 | k_opt ideal | " + " | ".join(f"{p}: k* · shots · wall" for p in profiles) + " |\n"
    head += "|---:|---|---:|" + "---|" * len(profiles) + "\n"
    body = ""
    for n_values, level in dict.fromkeys((r["n_values"], r["level"]) for r in b):
        cells = {r["profile"]: r for r in b if r["n_values"] == n_values and r["level"] == level}
        lv = level if level == IDEAL else f"{float(level):.0e}"
        mark = "†" if n_values > MAX_VALIDATED_VALUES and level != IDEAL else ""
        body += f"| {n_values}{mark} | {lv} | {cells[profiles[0]]['k_opt_ideal']} | " + " | ".join(
            f"{cells[p]['iterations']} · {cells[p]['shots_99']:.0f} · {_fmt_t(cells[p]['wall_s'])}" for p in profiles
        ) + " |\n"
    return head + body + (f"\n† N > {MAX_VALIDATED_VALUES}: beyond the noisy emulator's validated range "
                          "(spot checks there miss Aer by up to 0.06 TV).\n")


def findings(rows: list[dict]) -> list[str]:
    """Sentences the README states, computed from the rows."""
    b = best(rows)
    out = []
    for p in dict.fromkeys(r["profile"] for r in b):
        sel = [r for r in b if r["profile"] == p]
        fewer = [r for r in sel if r["level"] != IDEAL and r["iterations"] < r["k_opt_ideal"]]
        random = [r for r in sel if r["iterations"] == 0]
        out.append(f"{p}: k* is below the ideal k_opt in {len(fewer)} of {sum(r['level'] != IDEAL for r in sel)} "
                   f"noisy cells; random sampling (k* = 0) is fastest in {len(random)} of {len(sel)} cells (ideal "
                   f"included); the best speed-up over random sampling is "
                   f"{max(r['speedup_vs_random'] for r in sel):.1f}x.")
    return out


def plot(rows: list[dict], path: Path, n_values: int | None = None) -> Path:
    """Wall time against k for one N (the largest), one line per p2, one panel per modality."""
    n_values = n_values or max(r["n_values"] for r in rows)
    profiles = list(dict.fromkeys(r["profile"] for r in rows))
    plt = pyplot
    fig, axes = plt.subplots(1, len(profiles), figsize=(4.2 * len(profiles), 3.8), squeeze=False)
    for ax, p in zip(axes[0], profiles):
        for level in dict.fromkeys(r["level"] for r in rows):
            sel = [r for r in rows if r["n_values"] == n_values and r["profile"] == p and r["level"] == level]
            ax.plot([r["iterations"] for r in sel], [r["wall_s"] for r in sel], marker=".",
                    label=level if level == IDEAL else f"p2={float(level):.0e}")
        ax.set_yscale("log")
        ax.set_title(f"{p}, N = {n_values}")
        ax.set_xlabel("Grover iterations k")
        ax.set_ylabel("wall time to 99 % (s)")
    axes[0][0].legend(fontsize=7)
    return save_figure(fig, path)


def write(rows: list[dict], out: Path, command: str) -> list[Path]:
    out.mkdir(parents=True, exist_ok=True)
    return [write_csv(rows, out / "shots_iterations.csv"), write_csv(best(rows), out / "shots_iterations_best.csv"),
            write_json({"command": command, "provenance": provenance(), "confidence": CONFIDENCE, "rows": rows,
                        "best": best(rows)}, out / "shots_iterations.json"),
            plot(rows, out / "shots_iterations.png")]
