"""The circuit IR: immutable data, no SDK imports.

Qubits are integers 0..n-1 grouped in named registers; qubit 0 is the least significant bit
of a basis-state index (and of a unitary's row/column index). Classical bits hold measurement
results; an operation may be conditioned on one classical bit being 1 (feed-forward).
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass, field

from .errors import GateError
from .gates import GATES, gate


@dataclass(frozen=True)
class Register:
    """A named, contiguous block of qubits: ``start .. start + size - 1``."""

    name: str
    start: int
    size: int

    @property
    def qubits(self) -> tuple[int, ...]:
        return tuple(range(self.start, self.start + self.size))


@dataclass(frozen=True)
class Op:
    """One operation of the gate table (:mod:`qfp_quantum.gates`). ``controls`` with
    ``control_values`` (1 = on |1>, 0 = on |0>) only for multi-controlled gates (MCX, MCZ);
    ``params``: the gate's angles (rad); ``clbit`` is where a measurement writes; ``condition`` is a
    classical bit that must read 1."""

    name: str
    targets: tuple[int, ...]
    controls: tuple[int, ...] = ()
    control_values: tuple[int, ...] = ()
    params: tuple[float, ...] = ()
    clbit: int | None = None
    condition: int | None = None

    @property
    def qubits(self) -> tuple[int, ...]:
        return self.controls + self.targets

    @property
    def gate(self):
        """This op's :class:`~qfp_quantum.gates.GateDef`."""
        return GATES[self.name]

    @property
    def is_unitary(self) -> bool:
        return GATES[self.name].is_unitary and self.condition is None

    def with_condition(self, condition: int | None) -> Op:
        return Op(self.name, self.targets, self.controls, self.control_values, self.params, self.clbit, condition)


def make_op(name: str, targets, controls=(), control_values=None, *, params=(), clbit=None, condition=None) -> Op:
    """Validated Op constructor (names are case-insensitive)."""
    g = gate(name)
    up = g.name
    t = tuple(int(q) for q in ((targets,) if isinstance(targets, int) else targets))
    c = tuple(int(q) for q in controls)
    if len(t) != g.targets:
        raise GateError(f"gate {up} takes {g.targets} target qubit(s), got {len(t)}: {t}")
    if c and not g.multi_controlled:
        multi = sorted(n for n, d in GATES.items() if d.multi_controlled)
        raise GateError(f"only {multi} take controls; {up} got controls {c}")
    if g.multi_controlled and not c:
        raise GateError(f"{up} needs at least one control qubit")
    p = tuple(float(x) for x in params)
    if len(p) != g.params or not all(math.isfinite(x) for x in p):
        raise GateError(f"gate {up} takes {g.params} finite parameter(s) (rad), got {params!r}")
    cv = tuple(1 for _ in c) if control_values is None else tuple(int(v) for v in control_values)
    if len(cv) != len(c) or any(v not in (0, 1) for v in cv):
        raise GateError(f"control_values must be one 0 or 1 per control ({len(c)}), got {control_values}")
    if len(set(t + c)) != len(t + c):
        raise GateError(f"gate {up} acts on repeated qubits {c + t}")
    if g.kind == "measure" and clbit is None:
        raise GateError(f"{up} needs clbit= (the classical bit to write)")
    return Op(up, t, c, cv, p, clbit, condition)


def open_controls_as_x(op: Op) -> list[Op]:
    """``op`` with every 0-control (open control) written as X conjugation of an ordinary control:
    for targets and tools that cannot express open controls (Braket's unitaries, ladders)."""
    zeros = [make_op("X", c) for c, v in zip(op.controls, op.control_values) if v == 0]
    if not zeros:
        return [op]
    closed = Op(op.name, op.targets, op.controls, (1,) * len(op.controls), op.params, op.clbit, op.condition)
    return zeros + [closed] + zeros


def op_wires(op: Op) -> list:
    """The qubits and classical bits (as ("c", b)) an op touches: what a schedule serializes on."""
    return list(op.qubits) + [("c", b) for b in (op.clbit, op.condition) if b is not None]


def asap_schedule(ops, duration: Callable[[Op], float]) -> tuple[float, float]:
    """(serial, span) of an as-soon-as-possible schedule: the sum of every op's duration and the time
    the last op ends when ops on disjoint wires overlap (:func:`op_wires`)."""
    ready: dict = {}
    serial = span = 0.0
    for op in ops:
        d = duration(op)
        wires = op_wires(op)
        end = max((ready.get(w, 0.0) for w in wires), default=0.0) + d
        for w in wires:
            ready[w] = end
        serial += d
        span = max(span, end)
    return serial, span


@dataclass(frozen=True)
class Circuit:
    """An immutable circuit: qubit count, registers, operations, classical bit count."""

    num_qubits: int
    ops: tuple[Op, ...] = ()
    registers: tuple[Register, ...] = ()
    num_clbits: int = 0
    name: str = "circuit"
    meta: dict = field(default_factory=dict, compare=False, hash=False)

    def __post_init__(self) -> None:
        if self.num_qubits < 1:
            raise GateError(f"a circuit needs at least 1 qubit, got {self.num_qubits}")
        for k, op in enumerate(self.ops):
            bad = [q for q in op.qubits if not 0 <= q < self.num_qubits]
            if bad:
                raise GateError(f"op {k} ({op.name}) uses qubit(s) {bad}; allowed: 0..{self.num_qubits - 1}")
            for cb in (op.clbit, op.condition):
                if cb is not None and not 0 <= cb < self.num_clbits:
                    raise GateError(f"op {k} ({op.name}) uses classical bit {cb}; allowed: 0..{self.num_clbits - 1}")

    def register(self, name: str) -> Register:
        for r in self.registers:
            if r.name == name:
                return r
        raise GateError(f"no register {name!r}; registers: {[r.name for r in self.registers]}")

    @property
    def is_unitary(self) -> bool:
        return all(op.is_unitary for op in self.ops)

    @property
    def measured_clbits(self) -> tuple[int, ...]:
        """The circuit's output bits: classical bits a measurement writes and no op is conditioned on
        (mid-circuit measurements consumed by feed-forward, as in a measured uncompute, are not outputs)."""
        read = {op.condition for op in self.ops if op.condition is not None}
        return tuple(op.clbit for op in self.ops if GATES[op.name].kind == "measure" and op.clbit not in read)

    def count_ops(self) -> Counter:
        return Counter(op.name for op in self.ops)

    def depth(self) -> int:
        """Layers of an as-soon-as-possible schedule (every op one time step; clbits count as wires)."""
        return int(asap_schedule(self.ops, lambda op: 1)[1])

    def inverse(self) -> Circuit:
        """The adjoint of a unitary circuit (ops reversed, each gate replaced by its table inverse)."""
        if not self.is_unitary:
            raise GateError("only a unitary circuit (no measurement, preparation or condition) has an inverse")
        return Circuit(self.num_qubits, inverse_ops(self.ops), self.registers, self.num_clbits, self.name + "_dg")

    def __len__(self) -> int:
        return len(self.ops)

    def __repr__(self) -> str:
        return f"Circuit({self.name!r}, qubits={self.num_qubits}, ops={len(self.ops)}, clbits={self.num_clbits})"


def inverse_ops(ops) -> tuple[Op, ...]:
    """Adjoint of a sequence of unitary ops: reversed, each gate replaced by its table inverse."""
    out = []
    for op in reversed(tuple(ops)):
        if not op.is_unitary:
            raise GateError(f"{op.name} (a measurement, preparation or conditioned op) has no inverse")
        name, params = GATES[op.name].inverse_of(op.params)
        out.append(Op(name, op.targets, op.controls, op.control_values, params))
    return tuple(out)


class CircuitBuilder:
    """Mutable helper that collects ops and registers, then ``build()`` freezes a Circuit."""

    def __init__(self, name: str = "circuit") -> None:
        self.name = name
        self.registers: list[Register] = []
        self.ops: list[Op] = []
        self.num_qubits = 0
        self.num_clbits = 0
        self.meta: dict = {}

    def add_register(self, name: str, size: int) -> Register:
        if size < 0:
            raise GateError(f"register {name!r} size must be >= 0, got {size}")
        if any(r.name == name for r in self.registers):
            raise GateError(f"register {name!r} already exists")
        r = Register(name, self.num_qubits, size)
        self.registers.append(r)
        self.num_qubits += size
        return r

    def add_clbits(self, n: int) -> tuple[int, ...]:
        bits = tuple(range(self.num_clbits, self.num_clbits + n))
        self.num_clbits += n
        return bits

    def op(self, name: str, targets, controls=(), control_values=None, *, params=(), clbit=None,
           condition=None) -> CircuitBuilder:
        self.ops.append(make_op(name, targets, controls, control_values, params=params, clbit=clbit,
                                condition=condition))
        return self

    def extend(self, ops) -> CircuitBuilder:
        self.ops.extend(ops)
        return self

    def build(self) -> Circuit:
        return Circuit(max(self.num_qubits, 1), tuple(self.ops), tuple(self.registers), self.num_clbits, self.name,
                       dict(self.meta))
