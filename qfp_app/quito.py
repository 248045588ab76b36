"""The paper's IBM Quito experiment (Section V.C, Figure 6), reproduced offline on Quito's calibration
data: a 4-qubit Grover search (N = 16, one marked index) with 1, 2 and 3 iterations, ideal, noisy,
and mitigated three ways (readout-error mitigation, zero-noise extrapolation, dynamical decoupling).

Each setup's P(marked) is computed exactly on the three SDKs' density matrices (they agree to 1e-12),
and estimated from ``shots`` seeded samples with a 95 % interval. The noisy circuit is also run on
Aer's own device model, ``AerSimulator.from_backend(FakeQuitoV2())``, as an independent check.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from qfp_quantum import emit, grover_round
from qfp_quantum import mitigation as mit
from qfp_quantum.ir import Circuit
from qfp_quantum.noise import exact_distribution, noise_from_backend, route, uniform_noise

from .plots import pyplot
from .records import provenance, write_csv, write_json

SETUPS = ("ideal", "noisy", "readout-mitigated", "zne", "dynamical-decoupling")
SDKS = ("qiskit", "cirq", "braket")
BACKEND = "fake_quito"


def _ideal(circuit: Circuit) -> np.ndarray:
    return exact_distribution(circuit, uniform_noise(0, 0, 0, num_qubits=circuit.num_qubits), "qiskit")


def _aer_device(routed, shots: int, seed: int) -> tuple[dict[int, int], int]:
    """({outcome: count}, shots) of the routed circuit, on its device qubits, under Aer's own model of the
    device."""
    from qiskit_aer import AerSimulator
    from qiskit_ibm_runtime.fake_provider import FakeQuitoV2

    backend = FakeQuitoV2()
    counts = AerSimulator.from_backend(backend).run(emit(routed.on_device(backend.num_qubits), "qiskit"), shots=shots,
                                                     seed_simulator=seed).result().get_counts()
    return {int(k.replace(" ", ""), 2): v for k, v in counts.items()}, shots


def quito_rounds(iterations=(1, 2, 3), marked: int = 6) -> list[Circuit]:
    """The experiment's circuits: N = 16 with index ``marked`` the only value under the threshold,
    one Grover round per iteration count."""
    values = np.ones(16)
    values[marked] = 0.0
    return [grover_round(values, 0.5, k) for k in iterations]


def run_quito(iterations=(1, 2, 3), *, marked: int = 6, shots: int = 4000, seed: int = 0, bootstrap: int = 100,
              progress=None) -> list[dict]:
    """One row per (iterations, setup): exact P(marked) per SDK, the sampled estimate and its 95 %
    interval, shots, CX count and depth of the circuit run, and how it was routed."""
    noise = noise_from_backend(BACKEND)
    rows = []
    for k, circuit in zip(iterations, quito_rounds(iterations, marked)):
        routed = route(circuit, noise, seed=seed)
        circuits = {"ideal": routed.circuit, "noisy": routed.circuit, "readout-mitigated": routed.circuit,
                    "dynamical-decoupling": mit.dynamical_decoupling(routed, BACKEND)}
        for setup in SETUPS:
            base = {"iterations": k, "setup": setup, "marked": marked, "backend": BACKEND, "routing": routed.method}
            if setup == "zne":
                folded = mit.folded(routed, seed=seed)
                exact = {sdk: mit.richardson((1, 3, 5), [exact_distribution(c, routed.noise, sdk)[marked]
                                                         for c in folded]) for sdk in SDKS}
                est = mit.zne_estimate(routed, marked, "qiskit", shots, seed=seed, rounds=bootstrap)
                c = folded[-1]
            else:
                c = circuits[setup]
                if setup == "ideal":
                    exact = dict.fromkeys(SDKS, float(_ideal(c)[marked]))
                    est = mit.Estimate(exact["qiskit"], exact["qiskit"], exact["qiskit"], 0, "exact")
                else:
                    dists = {sdk: exact_distribution(c, routed.noise, sdk) for sdk in SDKS}
                    if setup == "readout-mitigated":
                        # infinitely many shots: REM inverts the readout confusion exactly
                        clean = routed.noise.without_readout()
                        exact = {sdk: float(exact_distribution(c, clean, sdk)[marked]) for sdk in SDKS}
                        est = mit.bootstrap(dists["qiskit"], shots,
                                            lambda n, c=c, nm=routed.noise: mit.readout_mitigate(n, c, nm)[marked],
                                            rounds=bootstrap, seed=seed)
                    else:
                        exact = {sdk: float(d[marked]) for sdk, d in dists.items()}
                        est = mit.success_estimate(dists["qiskit"], marked, shots, seed=seed)
            ops = c.count_ops()
            rows.append({**base, **{f"exact_{sdk}": float(v) for sdk, v in exact.items()}, "estimate": est.value,
                         "ci_low": est.low, "ci_high": est.high, "shots": est.shots, "interval": est.method,
                         "cx": int(ops.get("CX", 0)), "depth": c.depth(), "gates": len(c.ops)})
        counts, n = _aer_device(routed, shots, seed)
        lo, hi = mit.wilson(counts.get(marked, 0), n)
        rows.append({"iterations": k, "setup": "aer-from-backend", "marked": marked, "backend": BACKEND,
                     "routing": routed.method, "estimate": counts.get(marked, 0) / n, "ci_low": lo, "ci_high": hi,
                     "shots": n, "interval": "Wilson", "cx": int(routed.circuit.count_ops().get("CX", 0)),
                     "depth": routed.circuit.depth(), "gates": len(routed.circuit.ops)})
        if progress:
            progress()
    return rows


def findings(rows: list[dict]) -> list[str]:
    """What the numbers say about the second iteration and the mitigations (read off, not assumed)."""
    get = {(r["iterations"], r["setup"]): r for r in rows}
    ks = sorted({r["iterations"] for r in rows})
    out = []
    for setup in ("ideal", "noisy", "zne"):
        vals = [get[(k, setup)]["exact_qiskit"] for k in ks]
        best = ks[int(np.argmax(vals))]
        out.append(f"{setup}: P(marked) = " + ", ".join(f"{v:.3f} ({k} it.)" for k, v in zip(ks, vals))
                   + f"; best with {best} iteration{'s' if best > 1 else ''}")
    for setup in ("readout-mitigated", "zne", "dynamical-decoupling"):
        deltas = [get[(k, setup)]["exact_qiskit"] - get[(k, "noisy")]["exact_qiskit"] for k in ks]
        out.append(f"{setup} vs noisy: " + ", ".join(f"{d:+.3f} ({k} it.)" for k, d in zip(ks, deltas)))
    return out


def quito_markdown(rows: list[dict]) -> str:
    lines = ["| iterations | setup | exact P(marked): Qiskit / Cirq / Braket | estimate [95 % interval] | shots | CX | depth |",
             "|---|---|---|---|---|---|---|"]
    for r in rows:
        exact = " / ".join(f"{r[f'exact_{s}']:.4f}" for s in SDKS) if "exact_qiskit" in r else "(Aer's device model)"
        ci = f"{r['estimate']:.4f} [{r['ci_low']:.4f}, {r['ci_high']:.4f}]" if r["shots"] else f"{r['estimate']:.4f}"
        lines.append(f"| {r['iterations']} | {r['setup']} | {exact} | {ci} | {r['shots']} | {r['cx']} | {r['depth']} |")
    return "\n".join(lines) + "\n"


def quito_png(rows: list[dict], path) -> Path:
    """The paper's Figure 6 as bars: P(marked) per setup, 1 vs 2 vs 3 iterations, with 95 % intervals."""
    plt = pyplot
    ks = sorted({r["iterations"] for r in rows})
    setups = [s for s in (*SETUPS, "aer-from-backend") if any(r["setup"] == s for r in rows)]
    fig, ax = plt.subplots(figsize=(9, 4.5), dpi=110)
    width = 0.8 / len(ks)
    x = np.arange(len(setups))
    for i, k in enumerate(ks):
        sel = [next(r for r in rows if r["iterations"] == k and r["setup"] == s) for s in setups]
        est = np.array([r["estimate"] for r in sel])
        err = np.array([[r["estimate"] - r["ci_low"] for r in sel], [r["ci_high"] - r["estimate"] for r in sel]])
        ax.bar(x + i * width, est, width, yerr=np.clip(err, 0, None), capsize=3, label=f"{k} iteration{'s' * (k > 1)}")
    ax.set_xticks(x + width * (len(ks) - 1) / 2, setups, fontsize=8)
    ax.set_ylabel("P(marked index measured)")
    ax.set_ylim(0, 1)
    ax.set_title("4-qubit Grover on IBM Quito's calibration (fake_quito): ideal, noisy, mitigated")
    ax.legend(fontsize=8)
    fig.tight_layout()
    out = Path(path)
    fig.savefig(out)
    pyplot.close(fig)
    return out


def write_quito(rows: list[dict], out_dir) -> list[Path]:
    out = Path(out_dir)
    return [write_csv(rows, out / "quito.csv"), write_json({**provenance(), "rows": rows}, out / "quito.json"),
            quito_png(rows, out / "quito.png")]
