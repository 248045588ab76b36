"""Lowering passes: multi-controlled gates by a named strategy, then a target basis.

Strategies for MCX / MCZ with k controls (and for AND / AND_DAG):
- ``"no-ancilla"``: kept as multi-controlled gates (each SDK's own gate when emitted); AND and
  AND_DAG become CCX. Only k <= 2 can then reach a Clifford+T basis.
- ``"clean-ancilla"``: a Toffoli ladder over k-2 clean ancillas (register ``ladder``):
  2k-3 CCX, each 7 T in Clifford+T.
- ``"logical-and"``: the ladder computed with logical-AND (Gidney 2018, arXiv:1709.06648; 4 T
  each) and uncomputed by X-measurement and a classically controlled CZ (0 T): k-1 ANDs.

Bases: ``"paper"`` = {CX, SWAP, H, PREP_X, PREP_Z, MEAS_X, MEAS_Z, X, Y, Z, S, T} (S† and T† are
kept as SDG and TDG and counted as S and T); ``"clifford+t"`` = the same plus CZ, SDG, TDG.
"""

from __future__ import annotations

from .errors import GateError
from .ir import Circuit, Op, Register, make_op, open_controls_as_x

STRATEGIES = ("no-ancilla", "clean-ancilla", "logical-and")
BASES = {
    "paper": frozenset({"CX", "SWAP", "H", "PREP_X", "PREP_Z", "MEAS_X", "MEAS_Z", "X", "Y", "Z", "S", "SDG", "T", "TDG"}),
    "clifford+t": frozenset({"CX", "CZ", "SWAP", "H", "PREP_X", "PREP_Z", "MEAS_X", "MEAS_Z", "X", "Y", "Z", "S",
                             "SDG", "T", "TDG"}),
}


def _cond(op: Op, condition) -> Op:
    return op if condition is None else op.with_condition(condition)


def ccx_clifford_t(a: int, b: int, t: int) -> list[Op]:
    """Toffoli as 7 T / T†, 6 CX, 2 H (Nielsen & Chuang Fig. 4.9)."""
    g = make_op
    return [g("H", t), g("CX", (b, t)), g("TDG", t), g("CX", (a, t)), g("T", t), g("CX", (b, t)), g("TDG", t),
            g("CX", (a, t)), g("T", b), g("T", t), g("H", t), g("CX", (a, b)), g("T", a), g("TDG", b),
            g("CX", (a, b))]


def and_clifford_t(a: int, b: int, t: int) -> list[Op]:
    """Logical-AND into a target promised |0>: 4 T / T†, 3 CX (Gidney 2018, Fig. 3)."""
    g = make_op
    return [g("H", t), g("T", t), g("CX", (a, t)), g("CX", (b, t)), g("CX", (t, a)), g("CX", (t, b)),
            g("TDG", a), g("TDG", b), g("T", t), g("CX", (t, a)), g("CX", (t, b)), g("H", t), g("S", t)]


class _Lowerer:
    def __init__(self, circuit: Circuit, strategy: str, basis: str | None):
        if strategy not in STRATEGIES:
            raise GateError(f"unknown lowering strategy {strategy!r}; allowed: {STRATEGIES}")
        if basis is not None and basis not in BASES:
            raise GateError(f"unknown basis {basis!r}; allowed: {sorted(BASES)} or None")
        self.c, self.strategy, self.basis = circuit, strategy, basis
        need = 0
        for op in circuit.ops:
            if op.name in ("MCX", "MCZ"):
                k = len(op.controls)
                need = max(need, k - 2 if strategy == "clean-ancilla" else k - 1 if strategy == "logical-and" else 0)
        self.ladder = tuple(range(circuit.num_qubits, circuit.num_qubits + max(need, 0)))
        self.num_clbits = circuit.num_clbits
        self.out: list[Op] = []

    def new_clbit(self) -> int:
        self.num_clbits += 1
        return self.num_clbits - 1

    def run(self) -> Circuit:
        for op in self.c.ops:
            self.lower_op(op)
        regs = tuple(self.c.registers)
        if self.ladder:
            regs += (Register("ladder", self.ladder[0], len(self.ladder)),)
        n = self.c.num_qubits + len(self.ladder)
        circ = Circuit(n, tuple(self.out), regs, self.num_clbits, f"{self.c.name}|{self.strategy}|{self.basis}",
                       dict(self.c.meta))
        if self.basis is not None:
            allowed = BASES[self.basis]
            bad = sorted({op.name for op in circ.ops} - allowed)
            if bad:
                raise GateError(f"after lowering, gates {bad} are not in basis {self.basis!r}")
        return circ

    # --- one op
    def emit(self, op: Op, condition=None) -> None:
        op = _cond(op, condition if condition is not None else op.condition)
        b = self.basis
        if b is None:
            self.out.append(op)
            return
        nm, cond = op.name, op.condition
        if nm == "CZ" and b == "paper":
            a, t = op.targets
            for o in (make_op("H", t), make_op("CX", (a, t)), make_op("H", t)):
                self.out.append(_cond(o, cond))
        elif nm == "CCX":
            for o in ccx_clifford_t(*op.targets):
                self.out.append(_cond(o, cond))
        elif nm == "AND":
            for o in and_clifford_t(*op.targets):
                self.emit(o, cond)
        elif nm == "AND_DAG":
            a, bq, t = op.targets
            m = self.new_clbit()
            self.out.append(_cond(make_op("MEAS_X", t, clbit=m), cond))
            self.emit(make_op("CZ", (a, bq)), m if cond is None else _combine(cond, m))
            self.out.append(_cond(make_op("PREP_Z", t), cond))
        else:
            self.out.append(op)

    def lower_op(self, op: Op) -> None:
        nm = op.name
        if nm in ("AND", "AND_DAG"):
            if self.strategy == "logical-and":
                self.emit(op)
            else:
                self.emit(Op("CCX", op.targets, condition=op.condition))
            return
        if nm not in ("MCX", "MCZ"):
            self.emit(op)
            return
        k, cond = len(op.controls), op.condition
        if self.strategy == "no-ancilla" and k >= 3:
            if self.basis is not None:
                raise GateError(f"strategy 'no-ancilla' keeps {nm} with {k} controls, which basis {self.basis!r} "
                                "cannot express; use 'clean-ancilla' or 'logical-and'")
            self.emit(op)
            return
        for piece in open_controls_as_x(op):
            if piece.name == "MCZ":
                self._mcz(piece.controls, piece.targets[0], cond)
            elif piece.name == "MCX":
                self._mcx(piece.controls, piece.targets[0], cond)
            else:
                self.emit(piece, cond)

    def _mcx(self, ctrl, t, cond) -> None:
        k = len(ctrl)
        if k == 1:
            self.emit(make_op("CX", (ctrl[0], t)), cond)
        elif k == 2 and self.strategy != "logical-and":
            self.emit(make_op("CCX", (ctrl[0], ctrl[1], t)), cond)
        elif self.strategy == "clean-ancilla":
            chain = self._ladder(ctrl[:-1], "CCX", cond)
            self.emit(make_op("CCX", (chain, ctrl[-1], t)), cond)
            self._unladder(ctrl[:-1], "CCX", cond)
        else:  # logical-and: AND the controls into one ancilla, CX, uncompute
            top = self._ladder(ctrl, "AND", cond)
            self.emit(make_op("CX", (top, t)), cond)
            self._unladder(ctrl, "AND_DAG", cond)

    def _mcz(self, ctrl, t, cond) -> None:
        k = len(ctrl)
        if k == 1:
            self.emit(make_op("CZ", (ctrl[0], t)), cond)
        elif self.strategy != "logical-and":
            self.emit(make_op("H", t), cond)
            self._mcx(ctrl, t, cond)
            self.emit(make_op("H", t), cond)
        else:
            top = self._ladder(ctrl, "AND", cond)
            self.emit(make_op("CZ", (top, t)), cond)
            self._unladder(ctrl, "AND_DAG", cond)

    def _ladder(self, ctrl, gate, cond) -> int:
        """ladder[0] = c0 & c1, ladder[i] = ladder[i-1] & c[i+1]; returns the last ancilla."""
        prev = ctrl[0]
        for i in range(1, len(ctrl)):
            a = self.ladder[i - 1]
            if gate == "CCX":
                self.emit(make_op("CCX", (prev, ctrl[i], a)), cond)
            else:
                self.lower_op(Op(gate, (prev, ctrl[i], a), condition=cond))
            prev = a
        return prev

    def _unladder(self, ctrl, gate, cond) -> None:
        for i in range(len(ctrl) - 1, 0, -1):
            prev = ctrl[0] if i == 1 else self.ladder[i - 2]
            a = self.ladder[i - 1]
            if gate == "CCX":
                self.emit(make_op("CCX", (prev, ctrl[i], a)), cond)
            else:
                self.lower_op(Op(gate, (prev, ctrl[i], a), condition=cond))


def _combine(outer: int, inner: int) -> int:
    raise GateError(f"an op conditioned on clbit {outer} would need a second condition on clbit {inner}; "
                    "qfp's IR allows one condition per op")


def lower(circuit: Circuit, *, strategy: str = "logical-and", basis: str | None = "paper") -> Circuit:
    """Rewrite multi-controlled gates by ``strategy`` and then (unless basis is None) into ``basis``."""
    return _Lowerer(circuit, strategy, basis).run()
