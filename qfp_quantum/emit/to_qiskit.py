"""IR -> qiskit.QuantumCircuit (qubit q = qubit q; clbit b = clbit b; feed-forward via if_test);
gates as the gate table's ``qiskit`` spec (a class of ``qiskit.circuit.library``) says."""

from __future__ import annotations

from functools import lru_cache

from qiskit import QuantumCircuit
from qiskit.circuit import library

from ..gates import GATES
from ..ir import Circuit, Op, make_op, open_controls_as_x
from .common import spec


@lru_cache(maxsize=512)
def qiskit_gate(name: str, params: tuple[float, ...] = ()):
    """The Qiskit gate object of a table entry (immutable once appended, so cached)."""
    return getattr(library, spec(GATES[name], "qiskit"))(*params)


@lru_cache(maxsize=512)
def _mc_gate(base: str, k: int, state: int):
    # Qiskit's dedicated MCXGate (a name Aer executes natively); any other base through .control().
    if base == "X":
        return library.MCXGate(k, ctrl_state=state)
    return qiskit_gate(base).control(k, ctrl_state=state, annotated=False)


def _ctrl_state(values) -> int:
    # Qiskit's ctrl_state: bit i is the value of control i (control 0 least significant).
    return sum(int(v) << i for i, v in enumerate(values))


def _simulator_native(op: Op) -> list[Op]:
    """Multi-controlled gates in forms Aer executes without transpiling: open controls by X
    conjugation, MCZ as H MCX H."""
    if not GATES[op.name].multi_controlled:
        return [op]
    out = []
    for piece in open_controls_as_x(op):
        if piece.name == "MCZ":
            t = piece.targets[0]
            out += [make_op("H", t), make_op("MCX", t, piece.controls), make_op("H", t)]
        else:
            out.append(piece)
    return out


def _apply(qc: QuantumCircuit, op: Op) -> None:
    g, t = GATES[op.name], list(op.targets)
    if g.kind == "measure":
        if g.basis == "X":
            qc.h(t[0])
        qc.measure(t[0], op.clbit)
    elif g.kind == "prepare":
        qc.reset(t[0])
        if g.basis == "X":
            qc.h(t[0])
    elif g.multi_controlled:
        qc.append(_mc_gate(g.controlled[1], len(op.controls), _ctrl_state(op.control_values)), [*op.controls, *t])
    else:
        qc.append(qiskit_gate(op.name, op.params), t)


def to_qiskit(circuit: Circuit, *, simulator_native: bool = False) -> QuantumCircuit:
    """``simulator_native=True`` writes multi-controlled gates in forms Qiskit Aer runs without
    ``transpile`` (same unitary; used by the qiskit-aer backends)."""
    qc = QuantumCircuit(circuit.num_qubits, circuit.num_clbits, name=circuit.name)
    for op in circuit.ops:
        pieces = _simulator_native(op) if simulator_native else [op]
        if op.condition is None:
            for p in pieces:
                _apply(qc, p)
        else:
            with qc.if_test((qc.clbits[op.condition], 1)):
                for p in pieces:
                    _apply(qc, p)
    return qc
