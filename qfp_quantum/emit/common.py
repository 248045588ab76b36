"""What every emitter shares: the targets, the qubit-order fix-up and the refusal error."""

from __future__ import annotations

import numpy as np

from ..errors import EmitError
from ..gates import GateDef

TARGETS = ("cirq", "qiskit", "braket", "qasm3", "qasm3-braket")
BIG_ENDIAN = {"cirq": True, "braket": True, "qiskit": False, "qasm3": False, "qasm3-braket": True}


def to_ir_order(u: np.ndarray, num_qubits: int, target: str) -> np.ndarray:
    """Reorder an SDK's unitary into qfp's convention (qubit 0 = least significant bit)."""
    if target not in BIG_ENDIAN:
        raise EmitError(f"unknown emit target {target!r}; allowed: {TARGETS}")
    if not BIG_ENDIAN[target]:
        return u
    n = num_qubits
    perm = np.array([int(format(i, f"0{n}b")[::-1], 2) for i in range(2**n)]) if n else np.array([0])
    return u[np.ix_(perm, perm)]


def unsupported(op_name: str, target: str, why: str) -> EmitError:
    return EmitError(f"target {target!r} cannot express {op_name}: {why}")


def spec(gate: GateDef, target: str) -> str:
    """The gate table's emission spec of ``gate`` for ``target`` (a field of GateDef), or a refusal."""
    value = getattr(gate, target.replace("-", "_"))
    if value is None:
        raise unsupported(gate.name, target, "the gate table has no spelling of it for this target")
    return value
