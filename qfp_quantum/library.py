"""Circuit builders: superposition, threshold marking oracles, diffusion, Grover rounds.

Index register ``idx`` (n = ceil(log2 N) qubits, qubit 0 = least significant bit). Padded
indices N .. 2^n - 1 are never marked.

Oracle styles:
- ``"marked"`` (the paper's U_array): the marked set {i : v_i < t} is computed classically and
  each marked index gets one multi-controlled Z (control values = the bits of i).
- ``"comparator"`` (coherent): a QROM by unary iteration loads each value's b-bit code into a
  data register, a comparator against the classical threshold code flips a flag, Z on the flag
  kicks the phase, then comparator and QROM are uncomputed, leaving every ancilla clean.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .errors import OracleError
from .ir import Circuit, CircuitBuilder, Op, inverse_ops, make_op
from .limits import check_circuit_values, is_int
from .quantize import Quantized, check_threshold, check_values, quantize

ORACLES = ("marked", "comparator")


def index_qubits(n_values: int) -> int:
    """n = ceil(log2 N), at least 1."""
    return max(1, math.ceil(math.log2(n_values))) if n_values > 1 else 1


def marked_indices(values, threshold) -> np.ndarray:
    """Indices i with values[i] < threshold (the classical reference)."""
    v = check_values(values)
    return np.flatnonzero(v < check_threshold(threshold))


# ---------------------------------------------------------------- pieces (lists of ops)
def superposition_ops(idx: tuple[int, ...]) -> list[Op]:
    return [make_op("H", q) for q in idx]


def diffusion_ops(idx: tuple[int, ...]) -> list[Op]:
    """2|s><s| - I up to a global phase of -1: H^n X^n (MCZ) X^n H^n."""
    ops = [make_op("H", q) for q in idx] + [make_op("X", q) for q in idx]
    ops += [make_op("Z", idx[0])] if len(idx) == 1 else [make_op("MCZ", idx[-1], idx[:-1])]
    ops += [make_op("X", q) for q in idx] + [make_op("H", q) for q in idx]
    return ops


def _bits_of(i: int, n: int) -> tuple[int, ...]:
    return tuple((i >> k) & 1 for k in range(n))


def marked_phase_ops(idx: tuple[int, ...], marked: np.ndarray) -> list[Op]:
    """One multi-controlled Z per marked index (the paper's oracle)."""
    n = len(idx)
    ops = []
    for i in marked.tolist():
        bits = _bits_of(i, n)
        # Z on the last index qubit, controlled by the others; X-conjugated when that bit is 0.
        flip = [] if bits[-1] else [make_op("X", idx[-1])]
        z = make_op("Z", idx[-1]) if n == 1 else make_op("MCZ", idx[-1], idx[:-1], bits[:-1])
        ops += flip + [z] + flip
    return ops


def marked_flip_ops(idx: tuple[int, ...], marked: np.ndarray, flag: int) -> list[Op]:
    """Bit-flip form: flag ^= [index is marked], one MCX per marked index."""
    n = len(idx)
    return [make_op("MCX", flag, idx, _bits_of(i, n)) for i in marked.tolist()]


def unary_qrom_ops(idx: tuple[int, ...], anc: tuple[int, ...], data: tuple[int, ...], codes: list[int],
                   n_values: int) -> list[Op]:
    """data ^= code[index] by unary iteration (Babbush et al. 2018, arXiv:1805.03662, Fig. 7 style).

    Walks the index bits from most to least significant; ``anc[l]`` holds "the top l+1 index
    bits equal this prefix". Each internal node costs one AND, one CX to switch to the second
    branch and one AND_DAG. Padded indices (>= n_values) must read the all-ones code; rather than
    visit them, the leaves load ``~code`` and the register is inverted at the end, so subtrees
    lying wholly beyond ``n_values`` are skipped. ``len(anc) == len(idx)``.
    """
    n = len(idx)
    msb_first = list(reversed(idx))
    pad = (1 << len(data)) - 1
    ops: list[Op] = []

    def visit(level: int, prefix: int, parent: int | None) -> None:
        bit, a = msb_first[level], anc[level]
        span = 1 << (n - level - 1)  # leaves under each child
        has_second = (prefix * 2 + 1) * span < n_values
        if parent is None:
            ops.extend([make_op("CX", (bit, a)), make_op("X", a)])  # a = NOT bit
        else:
            ops.extend([make_op("X", bit), make_op("AND", (parent, bit, a)), make_op("X", bit)])
        child(level, prefix * 2, a)
        if has_second:
            # a ^= parent turns "parent AND NOT bit" into "parent AND bit".
            ops.append(make_op("X", a) if parent is None else make_op("CX", (parent, a)))
            child(level, prefix * 2 + 1, a)
            ops.append(make_op("CX", (bit, a)) if parent is None else make_op("AND_DAG", (parent, bit, a)))
        elif parent is None:
            ops.extend([make_op("X", a), make_op("CX", (bit, a))])
        else:
            ops.extend([make_op("X", bit), make_op("AND_DAG", (parent, bit, a)), make_op("X", bit)])

    def child(level: int, prefix: int, ctrl: int) -> None:
        if level < n - 1:
            visit(level + 1, prefix, ctrl)
            return
        stored = pad ^ codes[prefix]  # prefix < n_values here
        ops.extend(make_op("CX", (ctrl, data[j])) for j in range(len(data)) if (stored >> j) & 1)

    visit(0, 0, None)
    ops.extend(make_op("X", q) for q in data)
    return ops


def comparator_ops(data: tuple[int, ...], eq: tuple[int, ...], flag: int, code: int) -> list[Op]:
    """flag ^= [data < code] for a classical ``code`` (0 <= code <= 2^b); ``len(eq) == b - 1``.

    x < c iff at the most significant bit where they differ x has 0 and c has 1. ``eq`` holds the
    chain "all bits above this one equal c's"; the terms for the bits where c has 1 are
    disjoint, so XOR-ing each into the flag computes their OR. The chain is uncomputed after.
    """
    b = len(data)
    if code >= (1 << b):
        return [make_op("X", flag)]
    if code <= 0:
        return []
    cb = [(code >> j) & 1 for j in range(b)]
    seq: list[Op] = []  # terms and chain, in program order
    chain: list[Op] = []
    above = None  # qubit that is 1 iff the bits above match c (None: no bits above)
    for j in range(b - 1, -1, -1):
        x = data[j]
        if cb[j]:
            term = make_op("CX", (x, flag)) if above is None else make_op("CCX", (above, x, flag))
            seq += [make_op("X", x), term, make_op("X", x)]
        if j == 0:
            break
        e = eq[b - 1 - j]
        flip = [] if cb[j] else [make_op("X", x)]
        piece = flip + [make_op("CX", (x, e)) if above is None else make_op("AND", (above, x, e))] + flip
        chain += piece
        seq += piece
        above = e
    return seq + list(inverse_ops(chain))


# ---------------------------------------------------------------- whole circuits
@dataclass(frozen=True)
class OracleLayout:
    """Qubits used by an oracle: idx (index), anc (unary iteration), data (values), eq (comparator), flag."""

    idx: tuple[int, ...]
    anc: tuple[int, ...] = ()
    data: tuple[int, ...] = ()
    eq: tuple[int, ...] = ()
    flag: int | None = None


def _layout(b: CircuitBuilder, n_values: int, oracle: str, bits: int | None, flag: bool) -> OracleLayout:
    n = index_qubits(n_values)
    idx = b.add_register("idx", n).qubits
    if oracle == "marked":
        f = b.add_register("flag", 1).qubits[0] if flag else None
        return OracleLayout(idx, flag=f)
    anc = b.add_register("anc", n).qubits
    data = b.add_register("data", bits).qubits
    eq = b.add_register("eq", max(bits - 1, 0)).qubits
    f = b.add_register("flag", 1).qubits[0]
    return OracleLayout(idx, anc, data, eq, f)


def _oracle_ops(lay: OracleLayout, values: np.ndarray, threshold: float, oracle: str, q: Quantized | None,
                phase: bool) -> list[Op]:
    if oracle == "marked":
        marked = np.flatnonzero(values < threshold)
        return marked_phase_ops(lay.idx, marked) if phase else marked_flip_ops(lay.idx, marked, lay.flag)
    load = unary_qrom_ops(lay.idx, lay.anc, lay.data, q.codes.tolist(), len(values))
    compare = comparator_ops(lay.data, lay.eq, lay.flag, q.threshold_code(threshold))
    if phase:  # compute the flag, kick the phase, uncompute: every ancilla returns to |0>
        return load + compare + [make_op("Z", lay.flag)] + list(inverse_ops(compare)) + list(inverse_ops(load))
    return load + compare + list(inverse_ops(load))  # flip form: the flag keeps the answer


def _check_oracle(oracle: str) -> None:
    if oracle not in ORACLES:
        raise OracleError(f"unknown oracle style {oracle!r}; allowed: {ORACLES}")


def marking_oracle(values, threshold, *, oracle: str = "marked", phase: bool = True, bits: int | None = None) -> Circuit:
    """The threshold oracle alone. phase=True: |i> -> -|i> for marked i. phase=False: a flag qubit
    (register ``flag``) is XOR-ed with [v_i < threshold] (checkable by :func:`basis_simulate`)."""
    _check_oracle(oracle)
    v = check_values(values)
    check_circuit_values(v.size, oracle)
    t = check_threshold(threshold)
    q = quantize(v, bits) if oracle == "comparator" else None
    b = CircuitBuilder(f"oracle_{oracle}")
    lay = _layout(b, len(v), oracle, q.bits if q else None, flag=not phase)
    b.extend(_oracle_ops(lay, v, t, oracle, q, phase))
    b.meta.update(n_values=len(v), threshold=t, oracle=oracle, bits=q.bits if q else None)
    return b.build()


def grover_round(values, threshold, iterations: int, *, oracle: str = "marked", measure: bool = True,
                 bits: int | None = None) -> Circuit:
    """Superposition over the indices, ``iterations`` x (oracle + diffusion), then (optionally)
    Z-measurement of the index register into classical bits 0..n-1 (bit k = index qubit k)."""
    return GroverTemplate(values, iterations, oracle=oracle, measure=measure, bits=bits).circuit(threshold)


class GroverTemplate:
    """A Grover round pre-built for fixed values and iterations; ``circuit(threshold)`` swaps in
    only the threshold-dependent part (the marked set, or the comparator for the QROM oracle).

    The superposition, the diffusion, and for ``"comparator"`` the QROM and its inverse are
    built once; a new threshold costs one comparator (O(b) ops) or one marked list.
    """

    def __init__(self, values, iterations: int, *, oracle: str = "marked", measure: bool = True,
                 bits: int | None = None) -> None:
        _check_oracle(oracle)
        if not is_int(iterations, 0):
            raise OracleError(f"iterations must be an integer >= 0, got {iterations!r}")
        self.values = check_values(values)
        check_circuit_values(self.values.size, oracle)
        self.oracle, self.iterations, self.measure = oracle, int(iterations), measure
        self.q = quantize(self.values, bits) if oracle == "comparator" else None
        b = CircuitBuilder("template")
        self.layout = _layout(b, len(self.values), oracle, self.q.bits if self.q else None, flag=False)
        self._regs = tuple(b.registers)
        self._n = b.num_qubits
        idx = self.layout.idx
        self._prep = superposition_ops(idx)
        self._diff = diffusion_ops(idx)
        self._meas = [make_op("MEAS_Z", qb, clbit=c) for c, qb in enumerate(idx)] if measure else []
        if oracle == "comparator":
            self._load = unary_qrom_ops(idx, self.layout.anc, self.layout.data, self.q.codes.tolist(), len(self.values))
            self._unload = list(inverse_ops(self._load))

    def circuit(self, threshold) -> Circuit:
        t = check_threshold(threshold)
        lay = self.layout
        if self.oracle == "marked":
            orc = marked_phase_ops(lay.idx, np.flatnonzero(self.values < t))
        else:
            cmp_ = comparator_ops(lay.data, lay.eq, lay.flag, self.q.threshold_code(t))
            orc = self._load + cmp_ + [make_op("Z", lay.flag)] + list(inverse_ops(cmp_)) + self._unload
        body = orc + self._diff
        ops = self._prep + body * self.iterations + self._meas
        marked = np.flatnonzero(self.values < t)
        meta = dict(n_values=len(self.values), threshold=t, oracle=self.oracle, iterations=self.iterations,
                    marked=int(marked.size), marked_indices=tuple(marked.tolist()), n_qubits_index=len(lay.idx),
                    bits=self.q.bits if self.q else None)
        name = f"grover_{self.oracle}_N{len(self.values)}_k{self.iterations}"
        return Circuit(self._n, tuple(ops), self._regs, len(self._meas), name, meta)
