"""The cross-framework and cross-modality sweep behind ``scripts/compare_sdks.py``.

For each N and oracle style, one Grover round (1 iteration, a quarter of N marked, which
one iteration finds with certainty): gate counts (qfp's lowering, Qiskit's transpile, Cirq's
decomposition, Braket as emitted), IR build time, emit time per SDK, Qiskit transpile time,
simulation time of a shot batch on each backend (refusals recorded), modality time estimates and
fault-tolerant estimates (qdk). Rows are flat dicts; ``write`` saves CSV, JSON (with versions and
machine) and PNG plots.
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np

from qfp_quantum import BACKENDS, emit, grover_round, minimum, run
from qfp_quantum.backends import check_capacity
from qfp_quantum.errors import CapacityError
from qfp_quantum.ft_estimate import PRESETS, fault_tolerant_estimate
from qfp_quantum.modalities import available_profiles, estimate

from .count_table import round_counts
from .plots import pyplot
from .records import provenance, write_csv, write_json
from .sweeps import Grid, run_cells

SWEEP_MAX_SIM_QUBITS = 20  # larger state vectors are refused by the sweep (time, not memory)
EMIT_TARGETS = ("cirq", "qiskit", "braket", "qasm3")


def _timed(fn, *args, repeat: int = 3, **kwargs):
    """(result, best wall time in s over ``repeat`` calls of fn(*args, **kwargs))."""
    best, out = float("inf"), None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn(*args, **kwargs)
        best = min(best, time.perf_counter() - t0)
    return out, best


def _values(n: int, sizes, seed: int) -> np.ndarray:
    """The values of size ``n``: the permutations are drawn from one rng over ``sizes`` in order, so
    every cell of the sweep gets what a loop over the sizes would draw."""
    rng = np.random.default_rng(seed)
    for m in sizes:
        values = rng.permutation(m).astype(float)
        if m == n:
            return values
    raise ValueError(f"N = {n} is not one of the sweep's sizes {tuple(sizes)}")


def sdk_cell(N: int, oracle: str, sizes, shots: int = 1000, backends=BACKENDS, qiskit_levels=(0, 1, 2, 3),
             ft: bool = True, seed: int = 0) -> dict:
    """One (N, oracle) cell: emission time per framework, gate counts (qfp and each SDK's compiler),
    simulation time and success per backend, time per modality, fault-tolerant estimates;
    ``{"rows": [...]}``. Timing cells should run one at a time (serial engine) to be comparable."""
    n = int(N)
    values = _values(n, sizes, seed)
    rows = []
    base = {"N": n, "oracle": oracle}
    c, t_build = _timed(grover_round, values, float(n // 4), 1, oracle=oracle)
    base.update(qubits=c.num_qubits, build_s=t_build)
    for target in EMIT_TARGETS:
        _, t_emit = _timed(emit, c, target)
        rows.append({**base, "kind": "emit", "framework": target, "seconds": t_emit})
    rows += [{**base, **{k: v for k, v in r.items() if k != "qubits"}}
             for r in round_counts(c, levels=tuple(qiskit_levels), seed=seed, sdks=True)]
    for b in backends:
        row = {**base, "kind": "simulate", "framework": b, "shots": shots}
        try:
            if b != "emulator" and c.num_qubits > SWEEP_MAX_SIM_QUBITS:
                raise CapacityError(f"sweep limit: {c.num_qubits} qubits > {SWEEP_MAX_SIM_QUBITS}")
            check_capacity(c.num_qubits, b)
            counts, t = _timed(run, c, backend=b, shots=shots, seed=seed, repeat=1)
            marked = sum(v for i, v in counts.items() if i < n and values[i] < n // 4)
            row.update(seconds=t, success_fraction=marked / shots)
        except CapacityError as exc:
            row.update(refused=str(exc))
        rows.append(row)
    for prof in available_profiles():
        e = estimate(c, prof)
        rows.append({**base, "kind": "modality", "framework": prof, "serial_s": e.serial_s,
                     "critical_path_s": e.critical_path_s})
    if ft:
        for preset in PRESETS:
            f = fault_tolerant_estimate(c, preset)
            rows.append({**base, "kind": "fault-tolerant", "framework": f"qdk:{preset}",
                         "qubit_model": f.qubit_model, "logical_qubits": f.logical_qubits,
                         "physical_qubits": f.physical_qubits, "code_distance": f.code_distance,
                         "code_cycle_s": f.code_cycle_s, "runtime_s": f.runtime_s,
                         "t_states": f.t_states, "error": f.error})
    return {"rows": rows}


def sweep(sizes=(4, 8, 16, 32, 64, 128, 256), oracles=("marked", "comparator"), *, shots: int = 1000,
          backends=BACKENDS, qiskit_levels=(0, 1, 2, 3), ft: bool = True, seed: int = 0, progress=None,
          out_dir=None, executor=None) -> list[dict]:
    """Every (N, oracle) cell's rows; with ``out_dir`` through the sweep runner (streamed there,
    resumable, on ``executor`` if given), else one after another in this process."""
    params = {"sizes": list(sizes), "shots": shots, "backends": list(backends), "qiskit_levels": list(qiskit_levels),
              "ft": ft}
    grid = Grid("sdk_sweep", "qfp_app.sdk_sweep:sdk_cell",
                {"N": list(sizes), "oracle": list(oracles), **{k: [v] for k, v in params.items()}, "seed": [seed]})
    cells = run_cells(grid, out_dir, executor=executor, progress=progress and (lambda *_: progress()))
    return [row for cell in cells for row in cell["rows"]]


def _loop_argmin(lst: list) -> int:
    best, idx = lst[0], 0
    for i, x in enumerate(lst):
        if x < best:
            best, idx = x, i
    return idx


def classical_min_times(sizes, seed: int = 0) -> list[dict]:
    """The paper's classical baseline, timed here: a Python loop, built-in min, numpy.argmin."""
    rng = np.random.default_rng(seed)
    out = []
    for n in sizes:
        v = rng.normal(size=n)
        lst = v.tolist()
        for name, fn, arg in (("python loop", _loop_argmin, lst), ("built-in min", min, lst),
                              ("numpy.argmin", np.argmin, v)):
            reps = 2000
            t0 = time.perf_counter()
            for _ in range(reps):
                fn(arg)
            out.append({"N": n, "method": name, "seconds": (time.perf_counter() - t0) / reps})
    return out


def write(rows: list[dict], classical: list[dict], out: Path, *, dh_rounds: dict[int, float] | None = None,
          command: str = "scripts/compare_sdks.py", seconds: float | None = None) -> list[Path]:
    """CSV + JSON (with versions, machine, date, the command and its wall time) + four PNG plots."""
    plt = pyplot
    files = [write_csv(rows, out / "compare.csv", first=("N", "oracle", "kind", "framework")),
             write_json({"provenance": provenance(), "command": command, "seconds": seconds, "rows": rows,
                         "classical_min": classical}, out / "compare.json")]

    def plot(name, kind, ykey, title, ylabel, logy=True, oracle=None):
        fig, ax = plt.subplots(figsize=(7, 4.2), dpi=110)
        sel = [r for r in rows if r["kind"] == kind and ykey in r and (oracle is None or r["oracle"] == oracle)]
        for fw in sorted({r["framework"] for r in sel}):
            for orc in sorted({r["oracle"] for r in sel}):
                pts = sorted((r["N"], r[ykey]) for r in sel if r["framework"] == fw and r["oracle"] == orc)
                if pts and any(y > 0 for _, y in pts):
                    ax.plot(*zip(*pts), "o-", label=f"{fw} ({orc})", markersize=3)
        ax.set_xscale("log", base=2)
        if logy:
            ax.set_yscale("log")
        ax.set_xlabel("N (list length)")
        ax.set_ylabel(ylabel)
        ax.set_title(title)
        ax.legend(fontsize=6, ncol=2)
        fig.tight_layout()
        fig.savefig(out / name)
        plt.close(fig)
        files.append(out / name)

    plot("gate_counts.png", "counts", "total_gates", "Gate count of one Grover round per framework", "gates")
    plot("run_times.png", "simulate", "seconds", "Simulation time per shot batch per backend", "seconds")
    plot("modality_times.png", "modality", "critical_path_s", "Estimated time of one round per modality (ASAP)",
         "seconds")
    fig, ax = plt.subplots(figsize=(7, 4.2), dpi=110)
    sc = sorted((r["N"], r["critical_path_s"]) for r in rows
                if r["kind"] == "modality" and r["framework"] == "superconducting" and r["oracle"] == "marked")
    if sc:
        rounds = dh_rounds or {}
        ax.plot([n for n, _ in sc], [t * rounds.get(n, 1.0) for n, t in sc], "o-",
                label="superconducting: Dürr-Høyer rounds × round time" if rounds else "superconducting: one round")
    for m in ("python loop", "built-in min", "numpy.argmin"):
        pts = sorted((r["N"], r["seconds"]) for r in classical if r["method"] == m)
        ax.plot(*zip(*pts), "s--", label=f"classical {m} (this machine)")
    ax.set_xscale("log", base=2)
    ax.set_yscale("log")
    ax.set_xlabel("N (list length)")
    ax.set_ylabel("seconds")
    ax.set_title("Superconducting minimum finding vs classical naive minimum")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out / "superconducting_vs_classical.png")
    plt.close(fig)
    files.append(out / "superconducting_vs_classical.png")
    return files


def durr_hoyer_rounds(sizes, runs: int = 50, seed: int = 0) -> dict[int, float]:
    """Mean circuits (rounds) of a Dürr-Høyer run per N, measured with the emulator."""
    rng = np.random.default_rng(seed)
    return {n: float(np.mean([minimum(rng.normal(size=n), seed=int(rng.integers(2**31))).circuits
                              for _ in range(runs)])) for n in sizes}


def _fmt_s(t: float) -> str:
    return f"{t * 1e6:.3g} µs" if t < 1e-3 else f"{t * 1e3:.3g} ms" if t < 1 else f"{t:.3g} s"


def summary_markdown(data: dict) -> str:
    """The README's cross-SDK summary at the sweep's largest N, from a compare.json: a shot batch on every
    backend, one round per modality, the fault-tolerant estimates, the comparator round against Qiskit
    O3, and the classical minimum timed on the same machine."""
    rows = data["rows"]
    n = max(r["N"] for r in rows)
    at = [r for r in rows if r["N"] == n]
    oracles = list(dict.fromkeys(r["oracle"] for r in at))
    get = {(r["oracle"], r["kind"], r["framework"]): r for r in at}
    shots = next(r["shots"] for r in at if r["kind"] == "simulate")
    lines = [f"| N = {n} | " + " | ".join(oracles) + " |", "|---|" + "---|" * len(oracles)]
    sims = list(dict.fromkeys(r["framework"] for r in at if r["kind"] == "simulate"))
    for b in sims:
        cells = []
        for o in oracles:
            r = get[(o, "simulate", b)]
            cells.append("refused" if "refused" in r else _fmt_s(r["seconds"]))
        lines.append(f"| {shots} shots on {b} | " + " | ".join(cells) + " |")
    for prof in dict.fromkeys(r["framework"] for r in at if r["kind"] == "modality"):
        lines.append(f"| one round on {prof} (critical path) | "
                     + " | ".join(_fmt_s(get[(o, "modality", prof)]["critical_path_s"]) for o in oracles) + " |")
    for fw in dict.fromkeys(r["framework"] for r in at if r["kind"] == "fault-tolerant"):
        cells = [f"{r['logical_qubits']} / {r['physical_qubits']:,} qubits, d = {r['code_distance']}, "
                 f"{_fmt_s(r['runtime_s'])}" for r in (get[(o, "fault-tolerant", fw)] for o in oracles)]
        lines.append(f"| {fw} (logical / physical, distance, runtime) | " + " | ".join(cells) + " |")
    for fw in ("qfp:logical-and", "qiskit:O3"):
        lines.append(f"| T count, {fw} | " + " | ".join(str(get[(o, "counts", fw)]["t_count"]) for o in oracles) + " |")
    classical = {c["method"]: c["seconds"] for c in data["classical_min"] if c["N"] == n}
    prov = data["provenance"]
    took = f" in {data['seconds'] / 60:.1f} min" if data.get("seconds") else ""
    return ("\n".join(lines) + f"\n\nClassical minimum of {n} values on the same machine: "
            + ", ".join(f"{m} {_fmt_s(t)}" for m, t in classical.items())
            + f". Made by `{data['command']}`{took} on {prov['machine']['cpus']} CPUs ({prov['machine']['processor']}), "
              f"{prov['date_utc']} UTC.\n")
