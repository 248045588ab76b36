"""IR -> braket.circuits.Circuit; gates as the gate table's ``braket`` spec (a class of
``braket.circuits.gates``) says. Braket's circuits have no mid-circuit measurement, reset or
feed-forward: those raise EmitError. Final Z measurements become measure instructions."""

from __future__ import annotations

from functools import lru_cache

from braket.circuits import Circuit as BraketCircuit
from braket.circuits import Instruction, gates

from ..gates import GATES
from ..ir import Circuit, open_controls_as_x
from .common import spec, unsupported


@lru_cache(maxsize=512)
def braket_gate(name: str, params: tuple[float, ...] = ()):
    """The Braket gate object of a table entry."""
    return getattr(gates, spec(GATES[name], "braket"))(*params)


def to_braket(circuit: Circuit) -> BraketCircuit:
    bc = BraketCircuit()
    used: set[int] = set()
    measured: list[int] = []
    for k, op in enumerate(circuit.ops):
        g, nm = GATES[op.name], op.name
        if op.condition is not None:
            raise unsupported(f"op {k} ({nm} conditioned on clbit {op.condition})", "braket",
                              "Braket circuits have no classical feed-forward")
        if measured and g.kind != "measure":
            raise unsupported(f"op {k} ({nm}) after a measurement", "braket",
                              "Braket circuits measure only at the end")
        used.update(op.qubits)
        if g.kind == "measure":
            if g.basis != "Z":
                raise unsupported(f"op {k} ({nm})", "braket", "emit measurements in the Z basis (lower without AND_DAG)")
            measured.append(op.targets[0])
        elif g.kind == "prepare":
            raise unsupported(f"op {k} ({nm})", "braket", "Braket circuits have no reset / state preparation")
        elif g.multi_controlled:
            # Zero-controls as X conjugation, not control_state=: Braket's Circuit.to_unitary ignores
            # control_state (its LocalSimulator honours it), and the two must agree.
            for piece in open_controls_as_x(op):
                ctrl = list(piece.controls) if piece.name == nm else []
                base = g.controlled[1] if piece.name == nm else piece.name
                bc.add_instruction(Instruction(braket_gate(base), target=list(piece.targets), control=ctrl))
        else:
            bc.add_instruction(Instruction(braket_gate(nm, op.params), target=list(op.targets)))
    for q in range(circuit.num_qubits):
        if q not in used:  # keep every qubit in the circuit so that to_unitary has full size
            bc.i(q)
    if measured:
        bc.measure(measured)
    return bc
