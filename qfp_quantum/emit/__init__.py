"""Emit an IR circuit to an SDK: ``emit(circuit, target)`` with target in TARGETS.

Each emitter module imports its SDK; this module imports an emitter only when it is asked for, so
``import qfp_quantum`` needs no SDK (a missing one is an error naming the ``quantum`` extra).
High-level gates map to the SDK's own gates (multi-controlled X/Z included), as the gate table
(:mod:`qfp_quantum.gates`) spells them; lowered circuits map gate for gate.

Qubit order is handled once, in :func:`to_ir_order`: qfp and Qiskit put qubit 0 in the least
significant bit of a unitary's index; Cirq (``cirq.unitary`` over ``LineQubit.range(n)``) and
Braket (``Circuit.to_unitary``) put qubit 0 in the most significant bit.
"""

from __future__ import annotations

import numpy as np

from ..errors import EmitError
from ..extras import require
from ..ir import Circuit
from .common import BIG_ENDIAN, TARGETS, to_ir_order, unsupported

__all__ = ["BIG_ENDIAN", "TARGETS", "emit", "sdk_unitary", "to_ir_order", "unsupported"]
#: target -> the module its emitter imports
NEEDS = {"cirq": "cirq", "qiskit": "qiskit", "braket": "braket.circuits"}


def emit(circuit: Circuit, target: str, **options):
    """cirq.Circuit | qiskit.QuantumCircuit | braket.circuits.Circuit | OpenQASM 3 text (str;
    "qasm3-braket" is the same program in Braket's gate names). Options: the OpenQASM 3 targets take
    ``mcz="ctrl" | "h-mcx-h"`` (see :mod:`qfp_quantum.emit.to_qasm3`); the others take none."""
    if not isinstance(circuit, Circuit):
        raise EmitError(f"emit needs a qfp_quantum Circuit, got {type(circuit).__name__}")
    if target not in TARGETS:
        raise EmitError(f"unknown emit target {target!r}; allowed: {TARGETS}")
    allowed = {"mcz"} if target.startswith("qasm3") else set()
    if set(options) - allowed:
        raise EmitError(f"target {target!r} takes no option(s) {sorted(set(options) - allowed)}; "
                        f"allowed: {sorted(allowed) or 'none'}")
    if target in NEEDS:
        require(NEEDS[target], f"emitting to {target}")
    if target == "cirq":
        from .to_cirq import to_cirq

        return to_cirq(circuit)
    if target == "qiskit":
        from .to_qiskit import to_qiskit

        return to_qiskit(circuit)
    if target == "braket":
        from .to_braket import to_braket

        return to_braket(circuit)
    from .to_qasm3 import to_qasm3

    return to_qasm3(circuit, "stdgates" if target == "qasm3" else "braket", **options)


def sdk_unitary(circuit: Circuit, target: str) -> np.ndarray:
    """The unitary that the SDK itself computes for the emitted circuit, in qfp's qubit order."""
    n = circuit.num_qubits
    if target == "cirq":
        import cirq

        u = emit(circuit, "cirq").unitary(qubit_order=cirq.LineQubit.range(n))
    elif target == "qiskit":
        from qiskit.quantum_info import Operator

        u = Operator(emit(circuit, "qiskit")).data
    elif target == "braket":
        u = emit(circuit, "braket").to_unitary()
    elif target == "qasm3":
        from qiskit.qasm3 import loads
        from qiskit.quantum_info import Operator

        u = Operator(loads(emit(circuit, "qasm3"))).data
    elif target == "qasm3-braket":
        from braket.circuits import Circuit as BraketCircuit

        bc = BraketCircuit.from_ir(emit(circuit, "qasm3-braket"))
        for q in range(n):
            if q not in bc.qubits:
                bc.i(q)
        u = bc.to_unitary()
    else:
        raise EmitError(f"unknown emit target {target!r}; allowed: {TARGETS}")
    return to_ir_order(np.asarray(u), n, target)
