"""The paper's IBM Quito experiment on a device, through the vendors' own clients
(:mod:`qfp_quantum.devices`): the same 4-qubit Grover rounds (N = 16, one marked index, 1-3
iterations) submitted to ``ibm:<backend>`` or ``braket:<ARN>``, or to a local testing device
(``ibm:fake_quito``: Runtime's local mode with Quito's calibration, no account needed).

For a fake IBM backend the counts are checked against an independent run of the very circuits
that were sent (the record's QPY) on ``AerSimulator.from_backend``.
"""

from __future__ import annotations

import base64
import io
from pathlib import Path

from qfp_quantum import devices
from qfp_quantum.mitigation import wilson

from .quito import quito_rounds
from .records import provenance, write_csv, write_json

DEFAULT_BACKEND = "ibm:fake_quito"


def submit_quito(backend: str = DEFAULT_BACKEND, *, iterations=(1, 2, 3), marked: int = 6, shots: int = 4000,
                 seed: int = 0, confirm: bool = False, jobs_dir=None) -> devices.JobRecord:
    """Submit the experiment's rounds as one job; a real device needs ``confirm=True``."""
    return devices.submit(quito_rounds(iterations, marked), backend, shots=shots, seed=seed, confirm=confirm,
                          jobs_dir=jobs_dir)


def _iterations(name: str) -> int:
    return int(name.rsplit("_k", 1)[1])  # grover_round names end in _k<iterations>


def rows(record: devices.JobRecord, counts: list[dict[int, int]], marked: int = 6) -> list[dict]:
    """One row per circuit: P(marked) with its 95 % Wilson interval, shots, routed two-qubit gates."""
    out = []
    for circ, c in zip(record.circuits, counts):
        n = sum(c.values())
        lo, hi = wilson(c.get(marked, 0), n)
        out.append({"iterations": _iterations(circ.name), "backend": record.backend, "job": record.id,
                    "p_marked": c.get(marked, 0) / n, "ci_low": lo, "ci_high": hi, "shots": n,
                    "two_qubit_gates": circ.two_qubit_gates, "reexecuted": record.reexecuted,
                    "circuit_sha256": circ.sha256})
    return out


def aer_check(record: devices.JobRecord, marked: int = 6, *, seed: int = 1) -> list[float]:
    """P(marked) of each sent circuit on ``AerSimulator.from_backend`` of the same fake backend
    (independent of SamplerV2's path); only for ``ibm:fake_*`` records."""
    if not record.backend.startswith("ibm:fake_"):
        raise devices.DeviceError(f"the Aer check needs a fake IBM backend; {record.backend} is not one")
    from qiskit import qpy
    from qiskit_aer import AerSimulator

    backend = devices.resolve(record.backend).backend
    sim = AerSimulator.from_backend(backend, seed_simulator=seed)
    out = []
    for circ in record.circuits:
        qc = qpy.load(io.BytesIO(base64.b64decode(circ.payload)))[0]
        counts = sim.run(qc, shots=record.shots).result().get_counts()
        hit = sum(v for k, v in counts.items() if int(k.replace(" ", ""), 2) == marked)
        out.append(hit / record.shots)
    return out


def write(table: list[dict], out_dir: str | Path, command: str) -> list[Path]:
    out = Path(out_dir)
    return [write_csv(table, out / "quito_device.csv"),
            write_json({"rows": table, "command": command, "provenance": provenance()}, out / "quito_device.json")]


def braket_cost_rows(*, iterations=(1, 2, 3), marked: int = 6, shots: int = 4000) -> list[dict]:
    """Per Braket QPU family in the cited price table: prices, and the experiment's cost and
    estimated QPU time (modality profile of the provider) if sent there."""
    from qfp_quantum.devices.braket import ANALOG, PROFILE_OF
    from qfp_quantum.modalities import estimate

    circuits = quito_rounds(iterations, marked)
    out = []
    for family, p in devices.price_table()["families"].items():
        gate_based = p["provider"] not in ANALOG
        profile = PROFILE_OF.get(p["provider"])
        qpu = shots * sum(estimate(c, profile).critical_path_s for c in circuits) if profile else None
        out.append({"family": family, "provider": p["provider"], "per_task_usd": p["per_task_usd"],
                    "per_shot_usd": p["per_shot_usd"], "circuits": len(circuits), "shots": shots,
                    "cost_usd": devices.cost_usd(family, len(circuits), shots) if gate_based else None,
                    "profile": profile, "qpu_time_s": qpu})
    return out


def braket_cost_markdown(rows: list[dict]) -> str:
    table = devices.price_table()
    lines = ["| QPU family | provider | per task | per shot | Quito experiment | est. QPU time |", "|---|---|---|---|---|---|"]
    for r in rows:
        cost = "analog only (no gate circuits)" if r["cost_usd"] is None else f"${r['cost_usd']:,.2f}"
        qpu = "n/a" if r["qpu_time_s"] is None else f"{r['qpu_time_s']:.3g} s ({r['profile']})"
        lines.append(f"| {r['family']} | {r['provider']} | ${r['per_task_usd']:.2f} | ${r['per_shot_usd']:g} | {cost} | "
                     f"{qpu} |")
    n, shots = rows[0]["circuits"], rows[0]["shots"]
    return ("\n".join(lines) + f"\n\nQuito experiment: {n} circuits x {shots} shots, one task each. Prices: "
            f"{table['source']}.\n")
