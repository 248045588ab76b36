"""Gate counts from the circuit structure (no simulation), for qfp's IR and for what each SDK's
own compiler makes of the emitted high-level circuit."""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field

from .emit import emit
from .errors import GateError
from .gates import GATES
from .ir import Circuit
from .lower import lower

#: In the paper's basis S† and T† are counted as S and T.
PAPER_ALIASES = {"SDG": "S", "TDG": "T"}
QISKIT_CLIFFORD_T = ["cx", "h", "s", "sdg", "t", "tdg", "x", "y", "z", "measure", "reset"]


@dataclass(frozen=True)
class GateCounts:
    """Per-gate counts and the headline figures. ``source`` says who compiled the circuit."""

    gates: dict[str, int]
    t_count: int
    cnot_count: int
    qubits: int
    depth: int
    source: str = "qfp"
    extra: dict = field(default_factory=dict)

    @property
    def total(self) -> int:
        return int(sum(self.gates.values()))

    def as_row(self) -> dict:
        return {"source": self.source, "qubits": self.qubits, "depth": self.depth, "total": self.total,
                "t_count": self.t_count, "cnot_count": self.cnot_count, **self.extra}


def gate_counts(circuit: Circuit, *, basis: str | None = "paper", strategy: str = "logical-and") -> GateCounts:
    """Counts of ``circuit`` lowered by ``strategy`` into ``basis`` (None: count the IR as it is)."""
    c = lower(circuit, strategy=strategy, basis=basis) if basis is not None else circuit
    raw = c.count_ops()
    gates = Counter()
    for name, n in raw.items():
        gates[PAPER_ALIASES.get(name, name) if basis == "paper" else name] += n
    t = raw.get("T", 0) + raw.get("TDG", 0)
    return GateCounts(dict(gates), int(t), int(raw.get("CX", 0)), c.num_qubits, c.depth(),
                      f"qfp:{strategy}:{basis}")


def t_count(circuit: Circuit) -> int:
    """T gates the circuit costs in Clifford+T, from the gate table's T costs (T, T-dagger 1; CCX 7;
    AND 4; AND-dagger 0), without lowering it; raises where a gate has no exact Clifford+T cost (a
    rotation, a multi-controlled gate: lower those first)."""
    total = 0
    for name, n in circuit.count_ops().items():
        cost = GATES[name].t_cost
        if cost is None:
            raise GateError(f"gate {name} has no exact Clifford+T cost; lower the circuit first")
        total += cost * n
    return int(total)


def qiskit_counts(circuit: Circuit, *, optimization_level: int = 3, basis_gates=None, seed: int = 0) -> GateCounts:
    """Qiskit ``transpile`` of the emitted high-level circuit (default: to Clifford+T)."""
    if optimization_level not in (0, 1, 2, 3):
        raise GateError(f"optimization_level must be 0, 1, 2 or 3, got {optimization_level!r}")
    from qiskit import transpile

    qc = emit(circuit, "qiskit")
    out = transpile(qc, basis_gates=basis_gates or QISKIT_CLIFFORD_T, optimization_level=optimization_level,
                    seed_transpiler=seed)
    ops = {k: int(v) for k, v in out.count_ops().items()}
    t = ops.get("t", 0) + ops.get("tdg", 0)
    return GateCounts(ops, t, ops.get("cx", 0), out.num_qubits, out.depth(), f"qiskit:transpile:O{optimization_level}")


def cirq_counts(circuit: Circuit) -> GateCounts:
    """Cirq's own decomposition: ``optimize_for_target_gateset`` to CZ + single-qubit gates.

    Cirq has no Clifford+T target; its T-count is not defined (reported as -1) and two-qubit
    gates are CZ (reported in cnot_count as the two-qubit count)."""
    import cirq

    c = emit(circuit, "cirq")
    unitary_part = cirq.Circuit(op for op in c.all_operations() if not cirq.is_measurement(op))
    out = cirq.optimize_for_target_gateset(unitary_part, gateset=cirq.CZTargetGateset())
    ops = Counter(type(op.gate).__name__ for op in out.all_operations())
    two = sum(1 for op in out.all_operations() if len(op.qubits) == 2)
    return GateCounts(dict(ops), -1, two, len(c.all_qubits()), len(out), "cirq:CZTargetGateset")


def braket_counts(circuit: Circuit) -> GateCounts:
    """Braket's circuit as emitted (Braket compiles only on a device; a multi-controlled gate is
    one instruction)."""
    bc = emit(circuit, "braket")
    ops = Counter()
    for ins in bc.instructions:
        name = type(ins.operator).__name__.lower()
        if ins.control:
            name = f"c{len(ins.control)}-{name}"
        ops[name] += 1
    t = ops.get("t", 0) + ops.get("ti", 0)
    return GateCounts(dict(ops), t, ops.get("cnot", 0), bc.qubit_count, bc.depth, "braket:as-emitted")
