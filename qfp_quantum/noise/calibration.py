"""Noise models from real calibration data: the fake backends of ``qiskit_ibm_runtime.fake_provider``
(snapshots of IBM devices' reported T1, T2, gate errors and durations, readout errors and coupling).

How the numbers become a :class:`~qfp_quantum.noise.model.NoiseModel` (as Qiskit Aer's
``NoiseModel.from_backend`` does): each gate's reported error r is its average gate infidelity; the
T1 / T2 relaxation during the gate accounts for part of it, and the rest is a depolarizing channel of
Pauli probability p, solved so that the composite's average infidelity is r (Aer adds the two
infidelities instead; the two differ in the fourth digit of p). Readout: the target's symmetric ``measure`` error,
as Aer's model takes it (``readout="asymmetric"`` takes the properties' P(1 | prepared 0) and
P(0 | prepared 1) instead, which on Quito differ by up to 8x). RZ is virtual (error 0, duration 0). The device's two-qubit entangler (CX on
Quito, ECR on Eagle, CZ on Heron) is offered as qfp's CX (or CZ) on the same pairs with the
entangler's error and duration: an ECR differs from a CX by single-qubit gates only. A qubit whose
reported T2 exceeds 2 T1 (a calibration artefact) is clipped to 2 T1, and the source says where.
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np

from ..extras import require
from .model import GateNoise, NoiseError, NoiseModel, QubitNoise, relaxation

#: IBM instruction name -> qfp gate name (the device basis qfp runs noisy circuits in)
IBM_GATES = {"x": "X", "sx": "SX", "rz": "RZ", "cx": "CX", "ecr": "CX", "cz": "CZ", "reset": "PREP_Z"}


def fake_backends() -> dict[str, type]:
    """{backend name ("fake_quito"): class} of every fake backend qiskit-ibm-runtime ships."""
    fp = require("qiskit_ibm_runtime.fake_provider", "calibration noise models")
    out = {}
    for attr in dir(fp):
        if attr.startswith("Fake") and attr not in ("FakeProviderForBackendV2", "FakeFractionalBackend"):
            stem = attr[4:].removesuffix("V2").lower()
            out[f"fake_{stem}"] = getattr(fp, attr)
    return out


def _resolve(name: str) -> type:
    key = str(name).strip().lower().removesuffix("v2")
    key = key if key.startswith("fake_") else "fake_" + key.removeprefix("fake")
    found = fake_backends()
    if key not in found:
        raise NoiseError(f"unknown backend {name!r}; allowed: the fake backends of qiskit_ibm_runtime.fake_provider, "
                         f"e.g. {sorted(found)[:6]} ... ({len(found)} in all)")
    return found[key]


def _avg_infidelity(kraus: list[np.ndarray]) -> float:
    """1 - average gate fidelity of a channel: 1 - (d + sum |Tr K|^2) / (d (d + 1))."""
    d = kraus[0].shape[0]
    return 1.0 - (d + sum(abs(np.trace(k)) ** 2 for k in kraus)) / (d * (d + 1))


def _relaxation_kraus(q: QubitNoise, t: float) -> list[np.ndarray]:
    gamma, lam = relaxation(q, t)
    amp = [np.array([[1, 0], [0, math.sqrt(1 - gamma)]]), np.array([[0, math.sqrt(gamma)], [0, 0]])]
    phase = [np.array([[1, 0], [0, math.sqrt(1 - lam)]]), np.array([[0, 0], [0, math.sqrt(lam)]])]
    return [b @ a for a in amp for b in phase]


def _paulis(n: int) -> list[np.ndarray]:
    one = [np.eye(2), np.array([[0, 1], [1, 0]]), np.array([[0, -1j], [1j, 0]]), np.diag([1.0, -1.0])]
    out = one
    for _ in range(n - 1):
        out = [np.kron(a, b) for a in out for b in one]
    return out


def depolarizing_from_error(error: float, qubits: list[QubitNoise], duration_s: float) -> float:
    """The Pauli probability p for which depolarizing, then the relaxation during the gate, has exactly
    the reported average infidelity (the composite's infidelity is affine in p: solved, not approximated
    as a sum); 0 when relaxation alone already exceeds it."""
    relax = [np.eye(1)]
    for q in qubits:  # the relaxation channel on every qubit of the gate, as one channel
        relax = [np.kron(r, k) for k in relax for r in _relaxation_kraus(q, duration_s)]
    paulis = _paulis(len(qubits))
    d2 = len(paulis)

    def infidelity(p: float) -> float:
        dep = [np.sqrt(1 - p) * paulis[0]] + [np.sqrt(p / (d2 - 1)) * P for P in paulis[1:]]
        return _avg_infidelity([r @ k for k in dep for r in relax])

    at0, at1 = infidelity(0.0), infidelity(1.0)
    return float(min(max((float(error) - at0) / (at1 - at0), 0.0), 1.0))


READOUT = ("symmetric", "asymmetric")


@lru_cache(maxsize=16)
def noise_from_backend(name: str, *, readout: str = "symmetric") -> NoiseModel:
    """The noise model of a fake backend by name ("fake_quito", "FakeQuitoV2", "quito", "fake_sherbrooke",
    "fake_torino", ...); ``readout``: "symmetric" (the target's error) or "asymmetric" (the properties')."""
    if readout not in READOUT:
        raise NoiseError(f"readout must be one of {READOUT}, got {readout!r}")
    backend = _resolve(name)()
    target, props = backend.target, backend.properties()
    qubits, clipped = [], []
    for q in range(backend.num_qubits):
        qp = target.qubit_properties[q]
        t1, t2 = float(qp.t1), float(qp.t2)
        if t2 > 2 * t1:
            clipped.append(q)
            t2 = 2 * t1
        p01 = p10 = float(target["measure"][(q,)].error or 0.0)
        if readout == "asymmetric" and props is not None:
            pq = props.qubit_property(q)
            if "prob_meas1_prep0" in pq and "prob_meas0_prep1" in pq:
                p01, p10 = float(pq["prob_meas1_prep0"][0]), float(pq["prob_meas0_prep1"][0])
        qubits.append(QubitNoise(t1, t2, p01, p10))
    gates, coupling = {}, []
    for ibm, ours in IBM_GATES.items():
        if ibm not in target.operation_names:
            continue
        for qargs, ip in target[ibm].items():
            if ip is None or qargs is None:
                continue
            duration = float(ip.duration or 0.0)
            error = float(ip.error or 0.0)
            dep = 0.0 if ours == "PREP_Z" else depolarizing_from_error(error, [qubits[q] for q in qargs], duration)
            gates[(ours, tuple(qargs))] = GateNoise(dep, duration)
            if len(qargs) == 2:
                coupling.append(tuple(qargs))
    basis = tuple(sorted({g for g, _ in gates} | {"MEAS_Z"}))
    # sqrt(X)^dagger is the same pulse with the opposite phase: gate folding (ZNE) writes it
    gates.update({("SXDG", qs): gn for (g, qs), gn in list(gates.items()) if g == "SX"})
    source = (f"qiskit_ibm_runtime.fake_provider {type(backend).__name__} ({backend.name}, {backend.num_qubits} "
              f"qubits; entangler {[g for g in ('cx', 'ecr', 'cz') if g in target.operation_names]})")
    if clipped:
        source += f"; T2 clipped to 2 T1 on qubits {clipped}"
    source += f"; {readout} readout"
    return NoiseModel(backend.name, tuple(qubits), gates, tuple(sorted(set(coupling))), basis, ("RZ",), source)
