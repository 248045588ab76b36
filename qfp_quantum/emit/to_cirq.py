"""IR -> cirq.Circuit (qubit q = cirq.LineQubit(q); measurement keys 'c{bit}'); gates as the gate
table's ``cirq`` spec says."""

from __future__ import annotations

from functools import lru_cache

import cirq

from ..gates import GATES
from ..ir import Circuit, Op
from .common import spec


@lru_cache(maxsize=256)
def cirq_gate(name: str, params: tuple[float, ...] = ()):
    """The cirq gate of a table entry: ``cirq.<spec>``, called with the angles, raised to ``**p``."""
    g = GATES[name]
    attr, _, power = spec(g, "cirq").partition("**")
    obj = getattr(cirq, attr)
    if g.params:
        obj = obj(*params)
    return obj ** float(power) if power else obj


def _operation(op: Op, q) -> list:
    g, t = GATES[op.name], [q[i] for i in op.targets]
    if g.kind == "measure":
        return ([cirq.H(*t)] if g.basis == "X" else []) + [cirq.measure(*t, key=f"c{op.clbit}")]
    if g.kind == "prepare":
        return [cirq.ResetChannel().on(*t)] + ([cirq.H(*t)] if g.basis == "X" else [])
    if g.multi_controlled:
        base = cirq_gate(g.controlled[1])
        return [base.controlled(num_controls=len(op.controls), control_values=list(op.control_values)).on(
            *[q[c] for c in op.controls], *t)]
    return [cirq_gate(op.name, op.params).on(*t)]


def to_cirq(circuit: Circuit) -> cirq.Circuit:
    q = cirq.LineQubit.range(circuit.num_qubits)
    ops = []
    for op in circuit.ops:
        pieces = _operation(op, q)
        if op.condition is not None:
            pieces = [p.with_classical_controls(f"c{op.condition}") for p in pieces]
        ops.extend(pieces)
    return cirq.Circuit(ops)
