"""CPU against GPU simulation of Grover search (the paper's CPU-vs-GPU figure): state-vector and
density-matrix runs for N = 4 ... 256 on each simulator that has a GPU build (Aer, qsim), on every
device present, timed in one run. Rows say the device and, for a GPU, the card.

A GPU row appears only where the simulator's GPU build sees a GPU (``qfp_quantum.backends.gpu_available``);
on a machine without one the table has CPU rows only and says so.
"""

from __future__ import annotations

import math
import shutil
import statistics
import subprocess
import time
from pathlib import Path

import numpy as np

from qfp_quantum import grover_round, run
from qfp_quantum.backends import check_capacity, gpu_available, success_probability

from .plots import pyplot, save_figure
from .records import provenance, write_csv, write_json

SIZES = (4, 8, 16, 32, 64, 128, 256)
#: simulator backend -> its method
METHODS = {"qiskit-aer": "statevector", "qsim": "statevector", "qiskit-aer-dm": "density_matrix"}


def gpu_name() -> str:
    """The first GPU's name from nvidia-smi, or "" where there is none."""
    if not shutil.which("nvidia-smi"):
        return ""
    out = subprocess.run(["nvidia-smi", "--query-gpu=name", "--format=csv,noheader"], capture_output=True, text=True,
                         timeout=30)
    return out.stdout.strip().splitlines()[0] if out.returncode == 0 and out.stdout.strip() else ""


def search_round(n_values: int, marked: int = 1):
    """Grover search over ``n_values`` with index ``marked`` the one marked value, at the optimal
    iteration count floor(pi/4 sqrt(N))."""
    values = np.ones(n_values)
    values[marked] = 0.0
    return grover_round(values, 0.5, max(1, math.floor(math.pi / 4 * math.sqrt(n_values))))


def time_cell(backend: str, n_values: int, device: str, *, shots: int = 1024, repeats: int = 3, seed: int = 0) -> dict:
    """Median and best wall time (s) of ``run`` (emit + simulate + sample) over ``repeats``, after one
    warm-up run, and P(marked) from the last run against the ideal."""
    c = search_round(n_values)
    check_capacity(c.num_qubits, backend)
    run(c, backend=backend, shots=shots, seed=seed, device=device)  # warm-up: imports, JIT, GPU context
    times = []
    for r in range(repeats):
        t0 = time.perf_counter()
        counts = run(c, backend=backend, shots=shots, seed=seed + r, device=device)
        times.append(time.perf_counter() - t0)
    k = c.meta["iterations"]
    return {"backend": backend, "method": METHODS[backend], "device": device, "gpu": gpu_name() if device == "GPU" else "",
            "n_values": n_values, "qubits": c.num_qubits, "iterations": k, "shots": shots, "repeats": repeats,
            "seconds_median": statistics.median(times), "seconds_min": min(times),
            "p_marked": counts.get(1, 0) / shots, "p_marked_ideal": success_probability(c.meta["n_qubits_index"], 1, k)}


def devices_for(backend: str) -> list[str]:
    return ["CPU", "GPU"] if gpu_available(backend) else ["CPU"]


def sweep(sizes=SIZES, backends=tuple(METHODS), *, shots: int = 1024, repeats: int = 3, progress=None) -> list[dict]:
    rows = []
    for backend in backends:
        for device in devices_for(backend):
            for n in sizes:
                rows.append(time_cell(backend, n, device, shots=shots, repeats=repeats))
                if progress:
                    progress()
    return rows


def plot(rows: list[dict], path) -> Path:
    fig, ax = pyplot.subplots(figsize=(7, 4.5), dpi=110)
    for key in sorted({(r["backend"], r["device"]) for r in rows}):
        sel = [r for r in rows if (r["backend"], r["device"]) == key]
        ax.plot([r["n_values"] for r in sel], [r["seconds_median"] for r in sel], "o-" if key[1] == "CPU" else "s--",
                label=f"{key[0]} ({METHODS[key[0]]}) on {key[1]}")
    ax.set_xscale("log", base=2)
    ax.set_yscale("log")
    ax.set_xlabel("N (values searched)")
    ax.set_ylabel("wall time per run (s), median")
    gpus = sorted({r["gpu"] for r in rows if r["gpu"]})
    ax.set_title("Grover search, CPU vs GPU" + (f" ({', '.join(gpus)})" if gpus else " (no GPU on this machine)"))
    ax.legend(fontsize=8)
    return save_figure(fig, path)


def write(rows: list[dict], out_dir, command: str) -> list[Path]:
    out = Path(out_dir)
    meta = {"rows": rows, "command": command, "provenance": provenance(), "gpu": gpu_name() or None}
    return [write_csv(rows, out / "gpu_check.csv"), write_json(meta, out / "gpu_check.json"),
            plot(rows, out / "gpu_check.png")]
