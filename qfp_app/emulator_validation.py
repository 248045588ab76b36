"""The noisy emulator checked against Aer's density matrix of the same lowered circuit.

For Grover rounds over N values (marked and comparator oracles; 1, 2 and N/4 marked indices;
1 iteration, the optimal count and the most any method runs), under uniform depolarizing noise with
readout error ("depolarizing") and the same with T1 / T2 relaxation during gates ("relaxation"),
the total variation between the emulator's outcome distribution and Aer's. The global-depolarizing
estimate (circuit fidelity = product of gate fidelities, the rest uniform) is reported beside it.
"""

from __future__ import annotations

import math
import time
from pathlib import Path

import numpy as np

from qfp_quantum import grover_round, index_qubits
from qfp_quantum.backends import success_probability
from qfp_quantum.gates import GATES
from qfp_quantum.noise import exact_distribution, uniform_noise
from qfp_quantum.noise.emulator import MAX_VALIDATED_VALUES, NoisyRounds, max_iterations, read_out
from qfp_quantum.noise.routing import lower_for_noise

from .plots import pyplot, save_figure
from .records import provenance, write_csv, write_json
from .sweeps import Grid, run_cells

TOLERANCE = 0.05
#: two-qubit error p2; single-qubit error p2 / 10 and readout error p2 on every qubit
P2 = (1e-3, 3e-3, 1e-2)
#: T1, T2 (s) and 1- / 2-qubit gate durations (s) of the "relaxation" kind (IBM Eagle-like)
RELAXATION = dict(t1_s=200e-6, t2_s=150e-6, duration_1q_s=35e-9, duration_2q_s=500e-9)
KINDS = ("depolarizing", "relaxation")


def noise_preset(p2: float, kind: str):
    """uniform_noise(p2 / 10, p2, readout p2), with Eagle-like relaxation for kind 'relaxation'."""
    if kind not in KINDS:
        raise ValueError(f"unknown noise kind {kind!r}; allowed: {KINDS}")
    return uniform_noise(p2 / 10, p2, p2, **(RELAXATION if kind == "relaxation" else {}))


def cases(quick: bool = False, seed: int = 0) -> list[dict]:
    """The validation grid (seeded marked sets): quick = N in (4, 16) and one noise level per kind."""
    rng = np.random.default_rng(seed)
    sizes = (4, 16) if quick else (4, 8, 16, 32, 64)
    levels = (3e-3,) if quick else P2
    out = []
    for n_values in sizes:
        n = index_qubits(n_values)
        for m in sorted({1, 2, max(1, n_values // 4)}):
            marked = tuple(sorted(rng.choice(n_values, m, replace=False).tolist()))
            k_opt = int(math.floor(math.pi / 4 * math.sqrt(2**n / m)))
            for k in sorted({1, k_opt, max_iterations(n)}):
                for kind in KINDS:
                    out += [dict(oracle="marked", n_values=n_values, marked=marked, iterations=k, kind=kind, p2=p2)
                            for p2 in levels]
    for kind in KINDS:  # the comparator's lowered round has 10 qubits at N = 4 (Aer's density matrix: 16 MiB)
        out += [dict(oracle="comparator", n_values=4, marked=(2,), iterations=k, kind=kind, p2=p2)
                for k in ((1,) if quick else (1, 2)) for p2 in levels]
    if not quick:  # spot checks where Aer's density matrix still fits: 11 and 13 qubits
        out += [dict(oracle="marked", n_values=128, marked=(77,), iterations=k, kind=kind, p2=1e-3)
                for k in (1, 8) for kind in KINDS]
        out += [dict(oracle="marked", n_values=256, marked=(200,), iterations=1, kind="depolarizing", p2=1e-3)]
    return out


def _values(case: dict) -> tuple[np.ndarray, float]:
    """Values whose marked set under threshold 0.5 is the case's (comparator: distinct values, rank order)."""
    n_values, marked = case["n_values"], case["marked"]
    if case["oracle"] == "marked":
        v = np.ones(n_values)
        v[list(marked)] = 0.0
        return v, 0.5
    v = np.arange(n_values, dtype=float) + 1.0
    v[list(marked)] = 0.0
    return v, 0.5


def _global_depolarizing(circuit, noise, n: int, marked, k: int) -> np.ndarray:
    """P = F * ideal + (1 - F) * uniform, F = product of (1 - error) over the gates; readout exact."""
    f = 1.0
    for op in circuit.ops:
        if GATES[op.name].kind == "unitary":
            f *= 1.0 - noise.gate_noise(op).depolarizing
    size = 2**n
    ps = success_probability(n, len(marked), k)
    ideal = np.full(size, (1 - ps) / (size - len(marked)) if size > len(marked) else 0.0)
    ideal[list(marked)] = ps / len(marked)
    return read_out(f * ideal + (1 - f) / size, noise)


def run_case(case: dict) -> dict:
    """One case: TV of the emulator and of the global-depolarizing estimate against Aer, and the times."""
    values, threshold = _values(case)
    n, k = index_qubits(case["n_values"]), case["iterations"]
    noise = noise_preset(case["p2"], case["kind"])
    circuit = lower_for_noise(grover_round(values, threshold, k, oracle=case["oracle"]))
    t0 = time.perf_counter()
    aer = exact_distribution(circuit, noise, "qiskit")[: 2**n]
    t_aer = time.perf_counter() - t0
    t0 = time.perf_counter()
    rounds = NoisyRounds(noise, case["n_values"], oracle=case["oracle"], values=values, unvalidated=True)
    emu = rounds.distributions(np.array(case["marked"]), k, threshold)[k]
    t_emu = time.perf_counter() - t0
    glob = _global_depolarizing(circuit, noise, n, case["marked"], k)
    return {**case, "marked": len(case["marked"]), "qubits": circuit.num_qubits, "gates": len(circuit.ops),
            "tv": float(0.5 * np.abs(aer - emu).sum()), "tv_global_depolarizing": float(0.5 * np.abs(aer - glob).sum()),
            "p_marked_aer": float(aer[list(case["marked"])].sum()), "p_marked_emulator": float(emu[list(case["marked"])].sum()),
            "aer_s": t_aer, "emulator_s": t_emu}


def validate(quick: bool = False, seed: int = 0, progress=None, out_dir=None, executor=None) -> list[dict]:
    """Every case; with ``out_dir`` through the sweep runner (one cell per case, streamed there,
    resumable, on ``executor`` if given), else one after another in this process."""
    grid = Grid("emulator_validation", "qfp_app.emulator_validation:run_case", {"case": cases(quick, seed)})
    rows = run_cells(grid, out_dir, executor=executor, progress=progress and (lambda *_: progress()))
    return [{k: v for k, v in row.items() if k != "case"} for row in rows]


def summary(rows: list[dict]) -> list[dict]:
    """Worst TV per (oracle, N, noise kind), emulator and global depolarizing."""
    keys = sorted({(r["oracle"], r["n_values"], r["kind"]) for r in rows}, key=lambda t: (t[0] != "marked", t[1], t[2]))
    out = []
    for oracle, n_values, kind in keys:
        sel = [r for r in rows if (r["oracle"], r["n_values"], r["kind"]) == (oracle, n_values, kind)]
        out.append(dict(oracle=oracle, n_values=n_values, kind=kind, cases=len(sel), qubits=max(r["qubits"] for r in sel),
                        worst_tv=max(r["tv"] for r in sel),
                        worst_tv_global=max(r["tv_global_depolarizing"] for r in sel)))
    return out


def markdown(rows: list[dict]) -> str:
    head = ("| oracle | N | noise | cases | qubits (lowered) | worst TV, qfp emulator | worst TV, global depolarizing |\n"
            "|---|---:|---|---:|---:|---:|---:|\n")
    body = "".join(f"| {s['oracle']} | {s['n_values']} | {s['kind']} | {s['cases']} | {s['qubits']} | "
                   f"{s['worst_tv']:.3f} | {s['worst_tv_global']:.3f} |\n" for s in summary(rows))
    inside = [r for r in rows if r["n_values"] <= MAX_VALIDATED_VALUES]
    beyond = [r for r in rows if r["n_values"] > MAX_VALIDATED_VALUES]
    text = (f"\nWorst over the {len(inside)} cases with N <= {MAX_VALIDATED_VALUES}: "
            f"{max(r['tv'] for r in inside):.3f} (tolerance {TOLERANCE}).")
    if beyond:
        text += (f" Spot checks beyond ({len(beyond)} cases, N = "
                 f"{', '.join(str(n) for n in sorted({r['n_values'] for r in beyond}))}): worst "
                 f"{max(r['tv'] for r in beyond):.3f}, so the emulator refuses N > {MAX_VALIDATED_VALUES} unless "
                 "told `unvalidated=True`.")
    return head + body + text + "\n"


def plot(rows: list[dict], path: Path) -> Path:
    plt = pyplot
    fig, ax = plt.subplots(figsize=(6.4, 4))
    for kind, mk in zip(KINDS, "os"):
        sel = [r for r in rows if r["kind"] == kind]
        ax.scatter([r["tv_global_depolarizing"] for r in sel], [r["tv"] for r in sel], marker=mk, label=kind, alpha=0.7)
    ax.axhline(TOLERANCE, color="k", lw=0.8, ls="--")
    ax.set_xlabel("TV vs Aer density matrix: global-depolarizing estimate")
    ax.set_ylabel("TV vs Aer density matrix: qfp noisy emulator")
    ax.legend()
    return save_figure(fig, path)


def write(rows: list[dict], out: Path, command: str) -> list[Path]:
    out.mkdir(parents=True, exist_ok=True)
    return [write_csv(rows, out / "emulator_validation.csv"),
            write_json({"command": command, "provenance": provenance(), "rows": rows},
                       out / "emulator_validation.json"),
            plot(rows, out / "emulator_validation.png")]
