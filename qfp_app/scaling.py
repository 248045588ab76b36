"""How Dürr-Høyer's oracle calls grow with N, measured with the exact emulator."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from qfp_quantum import minimum
from qfp_quantum.minfind import durr_hoyer_budget

from .plots import pyplot
from .records import write_csv, write_json


def scaling_rows(sizes=(4, 16, 64, 256, 1024, 4096), runs: int = 200, seed: int = 0, progress=None) -> list[dict]:
    """Per N: mean oracle calls until the minimum was first measured, success rate, budget."""
    rng = np.random.default_rng(seed)
    rows = []
    for n in sizes:
        to_best, ok = [], 0
        for _ in range(runs):
            v = rng.normal(size=n)
            res = minimum(v, seed=int(rng.integers(2**31)))
            to_best.append(res.calls_to_best)
            ok += bool(v[res.index] == v.min())
        rows.append({"N": n, "runs": runs, "mean_calls_to_min": float(np.mean(to_best)),
                     "std_calls_to_min": float(np.std(to_best)), "budget": durr_hoyer_budget(n),
                     "success_rate": ok / runs})
        if progress:
            progress()
    return rows


def calls_cell(N: int, seed: int) -> dict:
    """One sweep cell (qfp_app.sweeps): a Dürr-Høyer run on N normal values drawn from ``seed``."""
    rng = np.random.default_rng(seed)
    v = rng.normal(size=N)
    res = minimum(v, seed=int(rng.integers(2**31)))
    return {"calls_to_min": res.calls_to_best, "oracle_calls": res.oracle_calls, "found": bool(v[res.index] == v.min())}


def summarize_cells(cells: list[dict]) -> list[dict]:
    """Rows of :func:`calls_cell` (a sweep over N and seeds) -> one row per N, as :func:`scaling_rows` gives."""
    out = []
    for n in sorted({c["N"] for c in cells}):
        sel = [c for c in cells if c["N"] == n]
        calls = [c["calls_to_min"] for c in sel]
        out.append({"N": n, "runs": len(sel), "mean_calls_to_min": float(np.mean(calls)),
                    "std_calls_to_min": float(np.std(calls)), "budget": durr_hoyer_budget(n),
                    "success_rate": sum(c["found"] for c in sel) / len(sel)})
    return out


def fit(rows: list[dict], large_n: int = 256) -> dict:
    """Power-law exponents of mean calls vs N (log-log least squares) over all sizes and over
    N >= ``large_n``, and the largest calls / sqrt(N). Small lists are often solved by k = 0 rounds,
    which sample uniformly and cost no oracle call, so the full-range exponent runs high."""
    n = np.array([r["N"] for r in rows], dtype=float)
    c = np.array([r["mean_calls_to_min"] for r in rows])
    big = n >= large_n
    out = {"exponent": float(np.polyfit(np.log(n), np.log(c), 1)[0]), "large_n": large_n,
           "max_calls_per_sqrt_n": float(np.max(c / np.sqrt(n)))}
    out["exponent_large_n"] = float(np.polyfit(np.log(n[big]), np.log(c[big]), 1)[0]) if big.sum() >= 2 else None
    return out


def write(rows: list[dict], out: Path) -> list[Path]:
    plt = pyplot

    f = fit(rows)
    write_csv(rows, out / "minfind_scaling.csv")
    write_json({"rows": rows, "fit": f}, out / "minfind_scaling.json")
    n = np.array([r["N"] for r in rows], dtype=float)
    fig, ax = plt.subplots(figsize=(6, 4), dpi=110)
    ax.loglog(n, [r["mean_calls_to_min"] for r in rows], "o-", label="measured (emulator)")
    ax.loglog(n, [r["budget"] for r in rows], "--", label="Dürr-Høyer budget 22.5√N + 1.4 log²N")
    ax.loglog(n, np.sqrt(n), ":", label="√N")
    ax.set_xlabel("N (list length)")
    ax.set_ylabel("oracle calls until the minimum is measured")
    ax.set_title(f"Dürr-Høyer scaling: power-law exponent {f['exponent']:.2f}")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "minfind_scaling.png")
    plt.close(fig)
    return [out / "minfind_scaling.csv", out / "minfind_scaling.json", out / "minfind_scaling.png"]
