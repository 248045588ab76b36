"""The fault-tolerant crossover: would quantum minimum finding with the coherent (comparator) oracle
beat a classical ``argmin`` over the same N values, for N up to 2^30, on any modality?

Quantum time = the expected Dürr–Høyer oracle calls x one Grover iteration's logical counts (from the
cost formulas of :mod:`qfp_quantum.oracle_costs`, checked against counted circuits where both exist),
estimated as one fault-tolerant program by qdk's resource estimator per modality preset (logical and
physical qubits alongside). Where qdk finds no layout within the error budget (very long programs),
the time per T gate of the largest program it does lay out is used: a lower bound, since the code
distance only grows. Classical time = ``numpy.argmin`` on float64, measured up to ``max_classical_n``
and extrapolated linearly beyond (it is one memory-bound pass).

Assumptions, stated in every result: N distinct values, b = ceil(log2(N + 1)) bits; the threshold code
odd (no trailing zeros: the dearest comparator); calls = oracle calls until the minimum is first
measured (the emulator's measured mean, c sqrt(N) beyond the measured sizes: optimistic for quantum,
which cannot know it has the minimum); QROM leaves hold b/2 set bits on average (CNOTs only).
Constructions, both built by qfp and counted where they fit: ``unary`` (the comparator oracle with the
measured uncompute) and ``qroam`` (the same with the select-swap load, Low, Kliuchnikov & Schaeffer
2018, at its T-optimal block size with no qubit limit).
"""

from __future__ import annotations

import math
import time
from pathlib import Path

import numpy as np

from qfp_quantum import oracle_costs as oc
from qfp_quantum.errors import QuantumError
from qfp_quantum.ft_estimate import PRESETS, estimate_from_counts

from .plots import pyplot, save_figure
from .records import provenance, write_csv, write_json
from .scaling import scaling_rows

CONSTRUCTIONS = ("unary", "qroam")
SIZES = tuple(4**k for k in range(1, 16))  # 4 ... 2^30


def code_bits(n_values: int) -> int:
    return max(1, math.ceil(math.log2(n_values + 1)))


def qubits(n_values: int, block: int = 1) -> int:
    """Logical qubits of one measured-uncompute comparator iteration: index n, unary ancillas n, data b,
    comparator b - 1, flag 1, the diffusion's AND ladder n - 2; QROAM adds (block - 1) b + 1."""
    n, b = oc.index_bits(n_values), code_bits(n_values)
    return n + n + b + (b - 1) + 1 + max(n - 2, 0) + oc.extra_qubits(b, block)


def iteration_counts(n_values: int, construction: str = "unary", code: int = 1) -> dict:
    """One Grover iteration (oracle + diffusion): T, measurements and logical qubits, from formulas;
    ``code``: the threshold code (default odd, the comparator's dearest case)."""
    b = code_bits(n_values)
    if construction not in CONSTRUCTIONS:
        raise QuantumError(f"unknown construction {construction!r}; allowed: {CONSTRUCTIONS}")
    block = 1 if construction == "unary" else oc.best_qroam_block(n_values, b, code=code)
    orc = oc.comparator_oracle(n_values, b, code, n_values * b // 2, uncompute="measure", qroam_block=block)
    it = orc + oc.diffusion(n_values)
    return {"t_count": it.t_count, "toffolis": it.toffolis, "measurements": it.ands + b * block,  # AND_DAGs + X readouts
            "qubits": qubits(n_values, block), "block": block, "bits": b}


def calls_model(sizes=(4, 16, 64, 256, 1024, 4096), runs: int = 100, seed: int = 0) -> dict:
    """Measured mean oracle calls to the minimum (exact emulator) and c = their mean calls / sqrt(N) over
    N >= 256 (or the largest size), which extrapolates them."""
    rows = scaling_rows(sizes, runs, seed=seed)
    big = [r for r in rows if r["N"] >= 256] or rows[-1:]
    c = float(np.mean([r["mean_calls_to_min"] / math.sqrt(r["N"]) for r in big]))
    return {"measured": {r["N"]: r["mean_calls_to_min"] for r in rows}, "c": c, "runs": runs}


def expected_calls(n_values: int, model: dict) -> float:
    return model["measured"].get(n_values, model["c"] * math.sqrt(n_values))


def classical_model(max_n: int = 2**24, repeats: int = 5, seed: int = 0) -> dict:
    """numpy.argmin wall time (s, best of ``repeats``) on float64 for N = 4 ... max_n (the sizes of
    SIZES), and a linear fit t = a + s N over N >= 2^10 for the sizes beyond."""
    rng = np.random.default_rng(seed)
    sizes = [n for n in SIZES if n <= max_n]
    times = {}
    for n in sizes:
        x = rng.random(n)
        best = float("inf")
        for _ in range(repeats):
            t0 = time.perf_counter()
            np.argmin(x)
            best = min(best, time.perf_counter() - t0)
        times[n] = best
    big = [n for n in sizes if n >= 2**10] or sizes
    slope, intercept = np.polyfit(np.array(big, float), np.array([times[n] for n in big]), 1) if len(big) > 1 \
        else (times[big[0]] / big[0], 0.0)
    # a pass over memory costs at least half the largest measured rate per value: guards a noisy fit
    return {"measured": times, "per_value_s": float(max(slope, times[big[-1]] / big[-1] * 0.5)),
            "intercept_s": float(max(intercept, 0.0)), "max_n": max_n}


def classical_time(n_values: int, model: dict) -> float:
    return model["measured"].get(n_values, model["intercept_s"] + model["per_value_s"] * n_values)


def quantum_row(n_values: int, construction: str, preset: str, calls: dict, per_t: dict, max_error: float) -> dict:
    it = iteration_counts(n_values, construction)
    k = expected_calls(n_values, calls)
    t_total = max(1, round(k * it["t_count"]))
    meas = round(k * it["measurements"])
    try:
        est = estimate_from_counts(it["qubits"], t_total, meas, preset=preset, max_error=max_error)
        runtime, phys, dist, how = est.runtime_s, est.physical_qubits, est.code_distance, "qdk"
        per_t[(construction, preset)] = runtime / t_total
    except QuantumError:
        if (construction, preset) not in per_t:
            raise
        runtime, phys, dist, how = per_t[(construction, preset)] * t_total, None, None, "lower bound"
    return {"N": n_values, "construction": construction, "preset": preset, "bits": it["bits"],
            "block": it["block"], "logical_qubits": it["qubits"], "t_per_call": it["t_count"],
            "calls": k, "t_total": t_total, "physical_qubits": phys, "code_distance": dist,
            "quantum_s": runtime, "estimate": how}


def study(sizes=SIZES, constructions=CONSTRUCTIONS, presets=PRESETS, *, calls_sizes=(4, 16, 64, 256, 1024, 4096),
          runs: int = 100, max_classical_n: int = 2**24, max_error: float = 1e-3, seed: int = 0,
          progress=None) -> dict:
    calls = calls_model(calls_sizes, runs, seed)
    classical = classical_model(max_classical_n, seed=seed)
    rows, per_t = [], {}
    for construction in constructions:
        for preset in presets:
            for n in sizes:
                r = quantum_row(n, construction, preset, calls, per_t, max_error)
                r["classical_s"] = classical_time(n, classical)
                r["classical_measured"] = n in classical["measured"]
                r["quantum_over_classical"] = r["quantum_s"] / r["classical_s"]
                rows.append(r)
                if progress:
                    progress()
    return {"rows": rows, "calls": calls, "classical": classical, "max_error": max_error,
            "crossover": crossover(rows)}


def crossover(rows: list[dict]) -> dict:
    """{construction: {preset: the smallest N where quantum is faster, or None}}."""
    out: dict = {}
    for r in rows:
        best = out.setdefault(r["construction"], {}).setdefault(r["preset"], None)
        if r["quantum_s"] < r["classical_s"] and (best is None or r["N"] < best):
            out[r["construction"]][r["preset"]] = r["N"]
    return out


def markdown(result: dict) -> str:
    rows = result["rows"]
    sizes = sorted({r["N"] for r in rows})
    show = [n for n in sizes if n in (4**2, 4**5, 4**10, 4**15)] or sizes[-1:]
    lines = ["| construction | modality (qdk preset) | " + " | ".join(f"N = 2^{int(math.log2(n))}" for n in show)
             + " | crossover |", "|---|---|" + "---|" * len(show) + "---|"]
    pick = {(r["construction"], r["preset"], r["N"]): r for r in rows}
    for construction in dict.fromkeys(r["construction"] for r in rows):
        for preset in dict.fromkeys(r["preset"] for r in rows):
            cells = []
            for n in show:
                r = pick[(construction, preset, n)]
                bound = "≥ " if r["estimate"] == "lower bound" else ""
                cells.append(f"{bound}{r['quantum_over_classical']:.2g}x ({r['logical_qubits']} lq)")
            cross = result["crossover"][construction][preset]
            lines.append(f"| {construction} | {preset} | " + " | ".join(cells) + " | "
                         + ("never in range" if cross is None else f"N = {cross}") + " |")
    c = result["calls"]["c"]
    cls = result["classical"]
    return ("\n".join(lines) + f"\n\nCells: quantum time / classical argmin time (logical qubits). Calls: measured to "
            f"N = {max(int(k) for k in result['calls']['measured'])}, then {c:.2f} sqrt(N). argmin measured to N = 2^"
            f"{int(math.log2(cls['max_n']))}, then {cls['per_value_s'] * 1e9:.2f} ns per value. qdk error budget "
            f"{result['max_error']}; '≥' where qdk lays out no program that long (time per T of its largest).\n")


def plot(result: dict, path) -> Path:
    fig, ax = pyplot.subplots(figsize=(8, 5), dpi=110)
    rows = result["rows"]
    sizes = sorted({r["N"] for r in rows})
    ax.loglog(sizes, [rows[[r["N"] for r in rows].index(n)]["classical_s"] for n in sizes], "k-", lw=2,
              label="classical numpy.argmin")
    for key in dict.fromkeys((r["construction"], r["preset"]) for r in rows):
        sel = [r for r in rows if (r["construction"], r["preset"]) == key]
        ax.loglog([r["N"] for r in sel], [r["quantum_s"] for r in sel], "o-" if key[0] == "unary" else "s--", ms=3,
                  label=f"{key[0]} oracle, {key[1]}")
    ax.set_xlabel("N (values)")
    ax.set_ylabel("time to the minimum (s)")
    ax.set_title("Fault-tolerant Dürr–Høyer with the coherent oracle vs classical argmin")
    ax.legend(fontsize=7)
    return save_figure(fig, path)


def write(result: dict, out_dir, command: str) -> list[Path]:
    out = Path(out_dir)
    meta = {k: v for k, v in result.items() if k != "rows"}
    meta["calls"] = {**meta["calls"], "measured": {str(k): v for k, v in meta["calls"]["measured"].items()}}
    meta["classical"] = {**meta["classical"], "measured": {str(k): v for k, v in meta["classical"]["measured"].items()}}
    return [write_csv(result["rows"], out / "crossover.csv"),
            write_json({"rows": result["rows"], **meta, "command": command, "provenance": provenance()},
                       out / "crossover.json"),
            plot(result, out / "crossover.png")]
