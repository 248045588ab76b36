"""How many copies of the Grover circuits fit on IBM-sized devices at once (qfp_quantum.packing).

For one-iteration Grover rounds over N = 16, 32 and 256 values (4, 5 and 8 index qubits; Qiskit
synthesizes the multi-controlled gates without ancillas), routed onto each fake device with its own
calibration model, the exact most disjoint copies of the routed footprint, with and without a one-qubit
idle border, and the greedy lower bound beside it. Osprey (433) is qfp's heavy-hex reconstruction;
its footprints are the ones routed on Eagle (the same local lattice). Copies = shots per device cycle.

Packed execution (:func:`packed_execution`): each chosen copy routed onto its own qubits and run under
the device's calibration noise (Aer's density matrix). The noise model has no crosstalk, so copies in
one circuit are independent and each copy's distribution is the one it has alone (a test runs two
copies in one circuit to check): the per-copy P(marked) differs only by the qubits' calibration.
Crosstalk between simultaneously driven neighbours, which this does not model, is what the
multi-programming literature measures (Das, Tannu, Nair, Qureshi, "A Case for Multi-Programming
Quantum Computers", MICRO 2019, doi:10.1145/3352460.3358287: up to 2x throughput on IBM-Q16).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from qfp_quantum import grover_round
from qfp_quantum.backends import success_probability
from qfp_quantum.noise import exact_distribution, noise_from_backend, route
from qfp_quantum.noise.routing import restrict
from qfp_quantum.packing import device_graph, footprint, greedy_copies, heavy_hex_layout, max_copies

from .plots import pyplot, save_figure
from .records import provenance, write_csv, write_json

DEVICES = {"Eagle (fake_sherbrooke, 127)": "fake_sherbrooke", "Heron r1 (fake_torino, 133)": "fake_torino",
           "Heron r2 (fake_fez, 156)": "fake_fez", "Osprey-size heavy-hex reconstruction (433)": None}
OSPREY = (13, 27)
SIZES = (16, 32, 256)


def routed_footprint(n_values: int, backend: str) -> tuple[int, list]:
    v = np.ones(n_values)
    v[3] = 0.0
    return footprint(route(grover_round(v, 0.5, 1), noise_from_backend(backend), seed=0).circuit)


def study(sizes=SIZES, devices=None, progress=None) -> list[dict]:
    rows = []
    for label in devices or DEVICES:
        backend = DEVICES[label]
        device = heavy_hex_layout(*OSPREY)[:2] if backend is None else device_graph(backend)
        for n_values in sizes:
            fp = routed_footprint(n_values, backend or "fake_sherbrooke")
            for gap in (False, True):
                exact, greedy = max_copies(device, fp, gap=gap), greedy_copies(device, fp, gap=gap)
                rows.append({"device": label, "qubits": device[0], "n_values": n_values, "footprint_qubits": fp[0],
                             "footprint_couplings": len(fp[1]), "gap": gap, "copies": exact.copies,
                             "greedy_copies": greedy.copies, "placements": exact.candidates,
                             "qubits_used": exact.copies * fp[0], "method": exact.method,
                             "chosen": [list(s) for s in exact.placements]})
                if progress:
                    progress()
    return rows


def marked_round(n_values: int = 16):
    v = np.ones(n_values)
    v[3] = 0.0
    return grover_round(v, 0.5, 1), 3


def copy_on(backend: str, qubits) -> object:
    """The marked round routed inside ``qubits`` of the device (the model restricted to them)."""
    circuit, _ = marked_round()
    return route(circuit, restrict(noise_from_backend(backend), tuple(qubits)), seed=0)


def packed_execution(backend: str) -> dict:
    """Per-copy P(marked) of the 4-qubit round in every copy of the exact packing, under calibration noise,
    against the best copy alone: successful shots per device cycle and the throughput gain."""
    device = device_graph(backend)
    chosen = max_copies(device, routed_footprint(16, backend)).placements
    _, marked = marked_round()
    p = [float(exact_distribution(r.circuit, r.noise, "qiskit")[marked]) for r in (copy_on(backend, q) for q in chosen)]
    return {"backend": backend, "copies": len(p), "p_marked": p, "p_best": max(p), "p_mean": float(np.mean(p)),
            "p_worst": min(p), "successes_per_cycle": float(sum(p)), "gain_vs_best_alone": float(sum(p) / max(p))}


def packed_markdown(packed: list[dict]) -> str:
    ideal = success_probability(4, 1, 1)
    head = (f"| device | copies | P(marked) per copy (ideal {ideal:.3f}): best / mean / worst | successful shots per "
            "cycle | gain over the best copy alone |\n|---|---:|---|---:|---:|\n")
    return head + "".join(f"| {d['backend']} | {d['copies']} | {d['p_best']:.3f} / {d['p_mean']:.3f} / "
                          f"{d['p_worst']:.3f} | {d['successes_per_cycle']:.2f} | {d['gain_vs_best_alone']:.1f}x |\n"
                          for d in packed)


def markdown(rows: list[dict]) -> str:
    head = ("| device | N (footprint qubits) | copies = shots per cycle | with a 1-qubit gap | greedy (lower bound) | "
            "placements |\n|---|---|---:|---:|---:|---:|\n")
    body = ""
    for r in rows:
        if r["gap"]:
            continue
        g = next(x for x in rows if x["device"] == r["device"] and x["n_values"] == r["n_values"] and x["gap"])
        body += (f"| {r['device']} | {r['n_values']} ({r['footprint_qubits']}) | {r['copies']} | {g['copies']} | "
                 f"{r['greedy_copies']} / {g['greedy_copies']} | {r['placements']} |\n")
    return head + body


def plot(rows: list[dict], path: Path) -> Path:
    """The 4-qubit copies placed on the Osprey-size reconstruction (qubits coloured by copy)."""
    n, edges, pos = heavy_hex_layout(*OSPREY)
    sel = [r for r in rows if r["device"].startswith("Osprey") and r["footprint_qubits"] == min(
        x["footprint_qubits"] for x in rows) and not r["gap"]]
    plt = pyplot
    fig, ax = plt.subplots(figsize=(11, 6))
    for a, b in edges:
        ax.plot([pos[a][0], pos[b][0]], [pos[a][1], pos[b][1]], color="0.8", lw=0.6, zorder=1)
    xy = np.array([pos[q] for q in range(n)])
    ax.scatter(xy[:, 0], xy[:, 1], s=8, color="0.6", zorder=2)
    if sel:
        cmap = plt.get_cmap("tab20")
        for i, s in enumerate(sel[0]["chosen"]):
            p = np.array([pos[q] for q in s])
            ax.scatter(p[:, 0], p[:, 1], s=22, color=cmap(i % 20), zorder=3)
        ax.set_title(f"{sel[0]['copies']} copies of the {sel[0]['footprint_qubits']}-qubit Grover footprint on a "
                     "433-qubit heavy-hex (Osprey-size reconstruction)")
    ax.set_axis_off()
    return save_figure(fig, path)


def write(rows: list[dict], out: Path, command: str, packed: list[dict] | None = None) -> list[Path]:
    out.mkdir(parents=True, exist_ok=True)
    flat = [{k: v for k, v in r.items() if k != "chosen"} for r in rows]
    return [write_csv(flat, out / "packing.csv"),
            write_json({"command": command, "provenance": provenance(), "rows": rows, "packed": packed or []},
                       out / "packing.json"),
            plot(rows, out / "packing.png")]
