"""Gate counts of one Grover round per framework, and the T / CNOT comparison table: qfp's lowering
against Qiskit's transpile, N = 4 ... 256 (``scripts/compare_counts.py``)."""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np

from qfp_quantum import (
    Circuit,
    braket_counts,
    cirq_counts,
    gate_counts,
    grover_round,
    oracle_costs,
    qiskit_counts,
    quantize,
)

from .records import write_csv, write_json

QFP_STRATEGIES = ("logical-and", "clean-ancilla")
#: the table's oracle rows -> grover_round keywords (the comparator's constructions, qfp_quantum.library)
VARIANTS = {
    "marked": {"oracle": "marked"},
    "comparator": {"oracle": "comparator"},  # chain comparator, unitary QROM uncompute: runs on every SDK
    "comparator-measured": {"oracle": "comparator", "uncompute": "measure"},
    "comparator-textbook": {"oracle": "comparator", "comparator": "textbook"},  # the construction before issue 15
    # the measured round with the select-swap load at its T-optimal block size (no qubit limit)
    "comparator-qroam": {"oracle": "comparator", "uncompute": "measure", "qroam_block": "best"},
}


def _kwargs(variant: str, values: np.ndarray) -> dict:
    kw = dict(VARIANTS[variant])
    if kw.get("qroam_block") == "best":
        kw["qroam_block"] = oracle_costs.best_qroam_block(len(values), quantize(values).bits)
    return kw


def qroam_rows(n: int = 256, blocks=(1, 2, 4, 8, 16, 32, 64), seed: int = 0) -> list[dict]:
    """The select-swap trade-off of one measured comparator round (a quarter marked): per block size k,
    counted qubits and T of the logical-AND lowering, and the formula's T (oracle_costs)."""
    v = np.random.default_rng(seed).permutation(n).astype(float)
    q = quantize(v)
    rows = []
    for k in blocks:
        c = grover_round(v, float(n // 4), 1, oracle="comparator", uncompute="measure", qroam_block=k)
        g = gate_counts(c, basis="clifford+t", strategy="logical-and")
        f = oracle_costs.comparator_oracle(n, q.bits, q.threshold_code(float(n // 4)), 0, uncompute="measure",
                                           qroam_block=k) + oracle_costs.diffusion(n)
        rows.append({"N": n, "block": k, "qubits": g.qubits, "extra_qubits": oracle_costs.extra_qubits(q.bits, k),
                     "t_count": g.t_count, "t_formula": f.t_count, "toffolis": f.toffolis, "cnot_count": g.cnot_count})
    return rows


def qroam_markdown(rows: list[dict]) -> str:
    base = rows[0]["t_count"]
    lines = ["| block k | qubits | extra qubits | T per round (counted = formula) | Toffolis | T vs k = 1 |",
             "|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        lines.append(f"| {r['block']} | {r['qubits']} | {r['extra_qubits']} | {r['t_count']} | {r['toffolis']} | "
                     f"{r['t_count'] / base:.2f} |")
    return "\n".join(lines) + "\n"


def _row(framework: str, g, seconds: float | None = None) -> dict:
    row = {"kind": "counts", "framework": framework, "qubits": g.qubits, "t_count": g.t_count,
           "cnot_count": g.cnot_count, "total_gates": g.total, "depth": g.depth}
    return row if seconds is None else {**row, "seconds": seconds}


def round_counts(c: Circuit, *, levels=(0, 1, 2, 3), seed: int = 0, sdks: bool = False) -> list[dict]:
    """Rows of gate counts of ``c``: qfp's two Clifford+T lowerings, Qiskit's transpile at each level
    (with its wall time, s) and, with ``sdks``, Cirq's CZ decomposition and Braket as emitted."""
    rows = [_row(f"qfp:{s}", gate_counts(c, basis="clifford+t", strategy=s)) for s in QFP_STRATEGIES]
    for lvl in levels:
        t0 = time.perf_counter()
        g = qiskit_counts(c, optimization_level=lvl, seed=seed)
        rows.append(_row(f"qiskit:O{lvl}", g, time.perf_counter() - t0))
    if sdks:
        rows += [_row("cirq", cirq_counts(c)), _row("braket", braket_counts(c))]
    return rows


def count_rows(sizes=(4, 8, 16, 32, 64, 128, 256), oracles=tuple(VARIANTS), levels=(0, 1, 2, 3),
               seed: int = 0, progress=None) -> list[dict]:
    """One Grover round (1 iteration, a quarter of the indices marked) per N and oracle variant (VARIANTS)."""
    rng = np.random.default_rng(seed)
    rows = []
    for n in sizes:
        # distinct values (b = min bits): one draw for the marked oracle, one that every comparator variant shares
        drawn = {"marked": rng.permutation(n).astype(float), "comparator": rng.permutation(n).astype(float)}
        for oracle in oracles:
            v = drawn[VARIANTS[oracle]["oracle"]]
            c = grover_round(v, float(n // 4), 1, **_kwargs(oracle, v))
            rows += [{"N": n, "oracle": oracle, "marked": n // 4, **r} for r in round_counts(c, levels=levels, seed=seed)]
            if progress:
                progress()
    return rows


def write_rows(rows: list[dict], out: Path, stem: str = "t_counts") -> tuple[Path, Path]:
    return write_csv(rows, out / f"{stem}.csv"), write_json(rows, out / f"{stem}.json")


def markdown(rows: list[dict]) -> str:
    """N, oracle, qfp T / CX (logical-and), Qiskit O3 T / CX, T ratio."""
    lines = ["| N | oracle | qfp T | qfp CX | Qiskit O3 T | Qiskit O3 CX | Qiskit T / qfp T |", "|---|---|---|---|---|---|---|"]
    pick = {(r["N"], r["oracle"], r["framework"]): r for r in rows}
    for n in sorted({r["N"] for r in rows}):
        for o in VARIANTS:
            a, b = pick.get((n, o, "qfp:logical-and")), pick.get((n, o, "qiskit:O3"))
            if a and b:
                ratio = b["t_count"] / a["t_count"] if a["t_count"] else float("inf")
                lines.append(f"| {n} | {o} | {a['t_count']} | {a['cnot_count']} | {b['t_count']} | {b['cnot_count']} | "
                             f"{ratio:.1f} |")
    top = max(r["N"] for r in rows)
    best, plain = pick.get((top, "comparator-measured", "qfp:logical-and")), pick.get((top, "comparator", "qiskit:O3"))
    qroam = pick.get((top, "comparator-qroam", "qfp:logical-and"))
    if best and plain:
        line = (f"\nComparator round at N = {top} against Qiskit O3's {plain['t_count']} T for the unitary comparator "
                f"oracle: qfp's comparator-measured {best['t_count']} T ({plain['t_count'] / best['t_count']:.1f}x)")
        if qroam:
            line += f", comparator-qroam {qroam['t_count']} T ({plain['t_count'] / qroam['t_count']:.1f}x)"
        lines.append(line + ".")
    return "\n".join(lines) + "\n"
