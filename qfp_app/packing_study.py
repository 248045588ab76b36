"""How many copies of the Grover circuits fit on IBM-sized devices at once (qfp_quantum.packing).

For one-iteration Grover rounds over N = 16, 32 and 256 values (4, 5 and 8 index qubits; Qiskit
synthesizes the multi-controlled gates without ancillas), routed onto each fake device with its own
calibration model, the exact most disjoint copies of the routed footprint, with and without a one-qubit
idle border, and the greedy lower bound beside it. Osprey (433) is qfp's heavy-hex reconstruction;
its footprints are the ones routed on Eagle (the same local lattice). Copies = shots per device cycle.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from qfp_quantum import grover_round
from qfp_quantum.noise import noise_from_backend, route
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


def write(rows: list[dict], out: Path, command: str) -> list[Path]:
    out.mkdir(parents=True, exist_ok=True)
    flat = [{k: v for k, v in r.items() if k != "chosen"} for r in rows]
    return [write_csv(flat, out / "packing.csv"),
            write_json({"command": command, "provenance": provenance(), "rows": rows}, out / "packing.json"),
            plot(rows, out / "packing.png")]
