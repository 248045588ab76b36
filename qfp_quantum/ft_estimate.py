"""Fault-tolerant resource estimates from Microsoft's resource estimator (PyPI ``qdk``, ``qdk.qre``,
offline).

The circuit is emitted as OpenQASM 3 and estimated on a qubit model with the rotated surface code,
Litinski's magic-state factories and Pauli-based computation with lattice surgery (qdk's
``SurfaceCode``, ``Litinski19Factory``, ``PSSPC`` and ``LatticeSurgery``), within an error budget.
Models (``MODELS``), all in qdk's own terms:

- ``superconducting``: ``GateBased`` with the parameters of qdk's ``qubit_gate_ns_e3`` preset (gates
  50 ns, measurement 100 ns, error rate 1e-3).
- ``ion``: ``GateBased`` with the parameters of its ``qubit_gate_us_e3`` preset (gates and measurement
  100 us, error rate 1e-3).
- ``neutral_atom``: qdk's ``NeutralAtom`` model with its defaults (CZ 500 ns, one-qubit gates 1 us,
  measurement 10 us; the same numbers as the ``neutral_atom`` gate-time profile).

qdk answers with a Pareto frontier of (physical qubits, runtime); :func:`fault_tolerant_estimate`
reports its fewest-qubit point and keeps the whole frontier.
"""

from __future__ import annotations

import contextlib
import io
from dataclasses import dataclass

import numpy as np

from .emit import emit
from .errors import QuantumError
from .ir import Circuit

#: model name -> (qdk architecture class name, its keyword arguments; times in ns)
MODELS = {
    "superconducting": ("GateBased", {"gate_time": 50, "measurement_time": 100, "error_rate": 1e-3}),
    "ion": ("GateBased", {"gate_time": 100_000, "measurement_time": 100_000, "error_rate": 1e-3}),
    "neutral_atom": ("NeutralAtom", {}),
}
#: the qdk v2 preset each GateBased model takes its parameters from
V2_PRESET = {"superconducting": "qubit_gate_ns_e3", "ion": "qubit_gate_us_e3"}
PRESETS = tuple(MODELS)


@dataclass(frozen=True)
class FTEstimate:
    """One fault-tolerant estimate; runtimes in s; ``frontier``: every (physical qubits, runtime s)."""

    preset: str
    qubit_model: str
    logical_qubits: int
    algorithm_qubits: int
    physical_qubits: int
    physical_factory_qubits: int
    code_distance: int
    code_cycle_s: float
    runtime_s: float
    t_states: int
    error: float
    frontier: tuple[tuple[int, float], ...]


def architecture(preset: str):
    """The qdk architecture object behind a model name."""
    if preset not in MODELS:
        raise QuantumError(f"unknown fault-tolerant preset {preset!r}; allowed: {sorted(MODELS)}")
    from qdk.qre import models

    cls, kwargs = MODELS[preset]
    return getattr(models, cls)(**kwargs)


def fault_tolerant_estimate(circuit: Circuit, preset: str = "superconducting", *,
                            max_error: float = 1e-3) -> FTEstimate:
    """Logical and physical qubits and runtime (s) of ``circuit`` on a model, total error <= max_error."""
    return _estimate(emit(circuit, "qasm3"), preset, max_error, "this circuit")


def estimate_from_counts(num_qubits: int, t_count: int, measurements: int = 0, *, preset: str = "superconducting",
                         max_error: float = 1e-3) -> FTEstimate:
    """The same estimate from logical counts alone (qdk's ``LogicalCounts``: T gates and measurements one
    after another), for algorithms too large to build: ``num_qubits`` logical qubits, ``t_count`` T gates."""
    for name, v, low in (("num_qubits", num_qubits, 1), ("t_count", t_count, 0), ("measurements", measurements, 0)):
        if not (isinstance(v, int | np.integer) and v >= low):
            raise QuantumError(f"{name} must be an integer >= {low}, got {v!r}")
    from qdk.estimator import LogicalCounts

    counts = LogicalCounts({"numQubits": int(num_qubits), "tCount": int(t_count), "measurementCount": int(measurements)})
    return _estimate(counts, preset, max_error, f"{num_qubits} qubits, {t_count} T")


def _estimate(program, preset: str, max_error: float, what: str) -> FTEstimate:
    if not 0 < max_error < 1:
        raise QuantumError(f"max_error must be in (0, 1), got {max_error}")
    arch = architecture(preset)
    from qdk.qre import PSSPC, LatticeSurgery, estimate, instruction_name, property_name
    from qdk.qre.application import OpenQASMApplication
    from qdk.qre.models import Litinski19Factory, SurfaceCode
    from qdk.qre.property_keys import CODE_CYCLE_TIME

    said = io.StringIO()
    with contextlib.redirect_stdout(said):  # qdk prints its reasons when nothing fits the budget
        table = estimate(OpenQASMApplication(program), arch,
                         SurfaceCode.q() * Litinski19Factory.q(), PSSPC.q() * LatticeSurgery.q(),
                         max_error=max_error)
    if not len(table):
        raise QuantumError(f"qdk found no fault-tolerant layout for {what} on {preset!r} within "
                           f"max_error={max_error}. qdk says: {said.getvalue().strip()}")
    best = min(table, key=lambda e: (e.qubits, e.runtime))
    props = {property_name(k): v for k, v in best.properties.items()}
    code = next(n.transform for n in best.source.nodes if isinstance(n.transform, SurfaceCode))
    ls = next(n.instruction for n in best.source.nodes if instruction_name(n.instruction.id) == "LATTICE_SURGERY")
    cycle_ns = ls.get_property(CODE_CYCLE_TIME)
    t_states = sum(f.states for i, f in best.factories.items() if instruction_name(i) in ("T", "T_DAG"))
    return FTEstimate(
        preset, f"qdk.qre {MODELS[preset][0]}({', '.join(f'{k}={v}' for k, v in MODELS[preset][1].items())})",
        int(props["LOGICAL_COMPUTE_QUBITS"]) + int(props.get("LOGICAL_MEMORY_QUBITS", 0)),
        int(props["ALGORITHM_COMPUTE_QUBITS"]) + int(props.get("ALGORITHM_MEMORY_QUBITS", 0)),
        int(best.qubits), int(props.get("PHYSICAL_FACTORY_QUBITS", 0)), int(code.distance), cycle_ns * 1e-9,
        best.runtime * 1e-9, int(t_states), float(best.error),
        tuple(sorted((int(e.qubits), e.runtime * 1e-9) for e in table)))
