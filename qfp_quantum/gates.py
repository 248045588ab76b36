"""The gate table: every operation qfp's IR knows, declared once.

Each :class:`GateDef` holds the name, arity, parameters, matrix, inverse, T cost and how each
emission target writes it. The IR's validation and inverse, the reference simulators, the
lowering's basis check, the gate counts and the four emitters read this table; adding a gate is one
:func:`register` call (or one entry below) and nothing else (``tests/test_gate_table.py`` adds one).

Conventions. ``matrix(params)`` is the (2^k x 2^k) unitary over the gate's k targets with target 0
the least significant bit of its index (qfp's order). ``controlled = (c, base)`` says the gate is the
1-qubit ``base`` on its last target controlled by its first c targets (the simulators' fast path and
the reversible basis simulator use it). ``multi_controlled`` gates (MCX, MCZ) take any number of
controls besides their single target. Emission specs, all strings so nothing imports an SDK here:
``cirq`` an attribute of ``cirq`` (called with the parameters when the gate has any; ``"S**-1"`` takes
a power); ``qiskit`` a class of ``qiskit.circuit.library``; ``braket`` a class of
``braket.circuits.gates``; ``qasm3`` / ``qasm3_braket`` the OpenQASM 3 names in ``stdgates.inc`` and in
Braket's built-in set. Angles are in radians.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from .errors import GateError

KINDS = ("unitary", "measure", "prepare")


@dataclass(frozen=True)
class GateDef:
    """One gate of the table (see the module docstring for each field's meaning)."""

    name: str
    targets: int
    matrix: Callable[[tuple[float, ...]], np.ndarray] | None = None
    params: int = 0
    inverse: str | None = None  # None: self-inverse (a parametrized gate: the same gate, angles negated)
    t_cost: int | None = 0  # T / T-dagger gates in Clifford+T as qfp lowers it; None: not exactly Clifford+T
    controlled: tuple[int, str] | None = None
    multi_controlled: bool = False
    kind: str = "unitary"
    basis: str = "Z"  # measure / prepare: the basis, "Z" or "X"
    cirq: str | None = None
    qiskit: str | None = None
    braket: str | None = None
    qasm3: str | None = None
    qasm3_braket: str | None = None
    diagonal: bool = field(init=False)  # the matrix is diagonal for every parameter (checked at two angles)

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise GateError(f"gate {self.name}: kind must be one of {KINDS}, got {self.kind!r}")
        if self.kind == "unitary" and self.matrix is None:
            raise GateError(f"gate {self.name}: a unitary gate needs a matrix")
        diag = self.matrix is not None and all(
            np.allclose(m, np.diag(np.diag(m))) for m in (self.unitary((0.3,) * self.params),
                                                          self.unitary((1.1,) * self.params)))
        object.__setattr__(self, "diagonal", bool(diag))
        if self.matrix is not None and self.inverse is None and not self.params:
            m = self.unitary()
            if not np.allclose(m @ m, np.eye(m.shape[0])):
                raise GateError(f"gate {self.name} is not its own inverse: declare inverse= (the adjoint's name)")

    @property
    def is_unitary(self) -> bool:
        return self.kind == "unitary"

    def unitary(self, params: tuple[float, ...] = ()) -> np.ndarray:
        if self.matrix is None:
            raise GateError(f"{self.name} is not a unitary gate")
        return np.asarray(self.matrix(tuple(params)), dtype=complex)

    def inverse_of(self, params: tuple[float, ...]) -> tuple[str, tuple[float, ...]]:
        """(name, params) of this gate's adjoint."""
        if self.params:
            return self.name, tuple(-p for p in params)
        return (self.inverse or self.name), params


_S2 = 1 / np.sqrt(2)


def _const(m) -> Callable:
    arr = np.asarray(m, dtype=complex)
    arr.setflags(write=False)
    return lambda params: arr


def _controlled_matrix(c: int, base: np.ndarray) -> np.ndarray:
    """Base on the top target, controlled by the c lower targets (target 0 = least significant)."""
    dim = 2 ** (c + 1)
    m = np.eye(dim, dtype=complex)
    on = 2**c - 1  # every control 1
    m[np.ix_([on, on + 2**c], [on, on + 2**c])] = base
    return m


H = [[_S2, _S2], [_S2, -_S2]]
X = [[0, 1], [1, 0]]
Y = [[0, -1j], [1j, 0]]
Z = [[1, 0], [0, -1]]
T_PHASE = np.exp(1j * np.pi / 4)
SX = np.array([[1 + 1j, 1 - 1j], [1 - 1j, 1 + 1j]]) / 2


def _rz(params) -> np.ndarray:
    (theta,) = params
    return np.diag([np.exp(-0.5j * theta), np.exp(0.5j * theta)])


_DEFS = [
    GateDef("H", 1, _const(H), cirq="H", qiskit="HGate", braket="H", qasm3="h", qasm3_braket="h"),
    GateDef("X", 1, _const(X), controlled=(0, "X"), cirq="X", qiskit="XGate", braket="X", qasm3="x",
            qasm3_braket="x"),
    GateDef("Y", 1, _const(Y), cirq="Y", qiskit="YGate", braket="Y", qasm3="y", qasm3_braket="y"),
    GateDef("Z", 1, _const(Z), controlled=(0, "Z"), cirq="Z", qiskit="ZGate", braket="Z", qasm3="z",
            qasm3_braket="z"),
    GateDef("S", 1, _const(np.diag([1, 1j])), inverse="SDG", cirq="S", qiskit="SGate", braket="S", qasm3="s",
            qasm3_braket="s"),
    GateDef("SDG", 1, _const(np.diag([1, -1j])), inverse="S", cirq="S**-1", qiskit="SdgGate", braket="Si",
            qasm3="sdg", qasm3_braket="si"),
    GateDef("T", 1, _const(np.diag([1, T_PHASE])), inverse="TDG", t_cost=1, cirq="T", qiskit="TGate", braket="T",
            qasm3="t", qasm3_braket="t"),
    GateDef("TDG", 1, _const(np.diag([1, np.conj(T_PHASE)])), inverse="T", t_cost=1, cirq="T**-1",
            qiskit="TdgGate", braket="Ti", qasm3="tdg", qasm3_braket="ti"),
    GateDef("RZ", 1, _rz, params=1, t_cost=None, cirq="rz", qiskit="RZGate", braket="Rz", qasm3="rz",
            qasm3_braket="rz"),
    # IBM's native sqrt(X) and its adjoint (stdgates.inc has sx but no sxdg).
    GateDef("SX", 1, _const(SX), inverse="SXDG", t_cost=None, cirq="X**0.5", qiskit="SXGate", braket="V",
            qasm3="sx", qasm3_braket="v"),
    GateDef("SXDG", 1, _const(np.conj(SX).T), inverse="SX", t_cost=None, cirq="X**-0.5", qiskit="SXdgGate",
            braket="Vi", qasm3=None, qasm3_braket="vi"),
    GateDef("CX", 2, _const(_controlled_matrix(1, np.array(X))), controlled=(1, "X"), cirq="CNOT",
            qiskit="CXGate", braket="CNot", qasm3="cx", qasm3_braket="cnot"),
    GateDef("CZ", 2, _const(_controlled_matrix(1, np.array(Z))), controlled=(1, "Z"), cirq="CZ", qiskit="CZGate",
            braket="CZ", qasm3="cz", qasm3_braket="cz"),
    GateDef("SWAP", 2, _const(np.eye(4)[[0, 2, 1, 3]]), cirq="SWAP", qiskit="SwapGate", braket="Swap",
            qasm3="swap", qasm3_braket="swap"),
    GateDef("CCX", 3, _const(_controlled_matrix(2, np.array(X))), controlled=(2, "X"), t_cost=7, cirq="CCX",
            qiskit="CCXGate", braket="CCNot", qasm3="ccx", qasm3_braket="ccnot"),
    # Logical-AND (Gidney 2018): the target is promised |0> (AND) or to hold c1 AND c2 (AND_DAG); as a
    # unitary both are a Toffoli, and an SDK writes them as one.
    GateDef("AND", 3, _const(_controlled_matrix(2, np.array(X))), controlled=(2, "X"), inverse="AND_DAG",
            t_cost=4, cirq="CCX", qiskit="CCXGate", braket="CCNot", qasm3="ccx", qasm3_braket="ccnot"),
    GateDef("AND_DAG", 3, _const(_controlled_matrix(2, np.array(X))), controlled=(2, "X"), inverse="AND",
            t_cost=0, cirq="CCX", qiskit="CCXGate", braket="CCNot", qasm3="ccx", qasm3_braket="ccnot"),
    GateDef("MCX", 1, _const(X), controlled=(0, "X"), multi_controlled=True, t_cost=None),
    GateDef("MCZ", 1, _const(Z), controlled=(0, "Z"), multi_controlled=True, t_cost=None),
    GateDef("PREP_Z", 1, kind="prepare", basis="Z"),
    GateDef("PREP_X", 1, kind="prepare", basis="X"),
    GateDef("MEAS_Z", 1, kind="measure", basis="Z"),
    GateDef("MEAS_X", 1, kind="measure", basis="X"),
]

#: name -> GateDef; read by everything that needs to know a gate.
GATES: dict[str, GateDef] = {g.name: g for g in _DEFS}


def register(gate: GateDef) -> GateDef:
    """Add a gate to the table (a new name only); returns it."""
    if gate.name != gate.name.upper() or not gate.name.replace("_", "").isalnum():
        raise GateError(f"gate names are upper-case letters, digits and '_', got {gate.name!r}")
    if gate.name in GATES:
        raise GateError(f"gate {gate.name} is already in the table")
    GATES[gate.name] = gate
    return gate


def unregister(name: str) -> None:
    """Remove a gate added by :func:`register` (tests use it to leave the table as it was)."""
    if name in {g.name for g in _DEFS}:
        raise GateError(f"gate {name} is one of qfp's own and cannot be removed")
    GATES.pop(name, None)


def gate(name: str) -> GateDef:
    """The table entry of ``name`` (case-insensitive)."""
    g = GATES.get(str(name).upper())
    if g is None:
        raise GateError(f"unknown gate {name!r}; allowed: {sorted(GATES)}")
    return g
