"""Circuit builders: superposition, threshold marking oracles, diffusion, Grover rounds.

Index register ``idx`` (n = ceil(log2 N) qubits, qubit 0 = least significant bit). Padded
indices N .. 2^n - 1 are never marked.

Oracle styles:
- ``"marked"`` (the paper's U_array): the marked set {i : v_i < t} is computed classically and
  each marked index gets one multi-controlled Z (control values = the bits of i).
- ``"comparator"`` (coherent): a QROM by unary iteration loads each value's b-bit code into a
  data register, a comparator against the classical threshold code computes [code < threshold]
  into one qubit, Z on it kicks the phase, then comparator and QROM are uncomputed, leaving every
  ancilla clean (``comparator="chain"``, the default, or the older ``"textbook"`` comparison).
  ``uncompute="measure"`` uncomputes the QROM by X measurement and a phase fix-up (mid-circuit
  measurement and feed-forward); ``qroam_block=k`` loads by select-swap. Costs of every piece:
  :mod:`qfp_quantum.oracle_costs`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import oracle_costs
from .errors import OracleError
from .ir import Circuit, CircuitBuilder, Op, inverse_ops, make_op
from .limits import check_circuit_values, is_int
from .quantize import Quantized, check_threshold, check_values, quantize

ORACLES = ("marked", "comparator")
COMPARATORS = ("chain", "textbook")
UNCOMPUTES = ("unitary", "measure")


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


def unary_iteration(bits: list[int], anc: tuple[int, ...], n_leaves: int, leaf) -> list[Op]:
    """The unary iteration of Babbush et al. 2018 (arXiv:1805.03662, Fig. 7 style) over ``bits``
    (most significant first): ``leaf(prefix, ctrl)`` gives the ops for leaf ``prefix`` < ``n_leaves``,
    ``ctrl`` a qubit that is 1 exactly when the bits spell ``prefix`` (None when there are no bits).
    ``anc[l]`` holds "the top l+1 bits equal this prefix"; each internal node costs one AND, one CX to
    switch to its second branch and one AND_DAG; subtrees wholly at or beyond ``n_leaves`` are skipped."""
    n = len(bits)
    if n == 0:
        return list(leaf(0, None))
    ops: list[Op] = []

    def visit(level: int, prefix: int, parent: int | None) -> None:
        bit, a = bits[level], anc[level]
        span = 1 << (n - level - 1)  # leaves under each child
        has_second = (prefix * 2 + 1) * span < n_leaves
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
        else:
            ops.extend(leaf(prefix, ctrl))

    visit(0, 0, None)
    return ops


def unary_qrom_ops(idx: tuple[int, ...], anc: tuple[int, ...], data: tuple[int, ...], codes: list[int],
                   n_values: int) -> list[Op]:
    """data ^= code[index] by unary iteration over the index (:func:`unary_iteration`): the select-swap
    load of :func:`qroam_load_ops` with one block, so no swaps and no helper.

    Padded indices (>= n_values) must read the all-ones code; rather than visit them, the leaves
    load ``~code`` and the register is inverted at the end, so subtrees lying wholly beyond
    ``n_values`` are skipped. ``len(anc) == len(idx)``."""
    return qroam_load_ops(idx, anc, (data,), None, codes, n_values)


def one_hot_ops(bits: tuple[int, ...], out: tuple[int, ...]) -> list[Op]:
    """out[l] = [bits spell l] for l < 2^len(bits) (``out`` clean, len(out) == 2^len(bits)): each bit
    splits every one-hot qubit in two, one AND apiece, the first bit by CX alone: 2^m - 2 ANDs."""
    ops = [make_op("X", out[0])]
    for t, bit in enumerate(bits):
        for s in range(1 << t):
            hi = out[s + (1 << t)]
            ops.append(make_op("CX", (bit, hi)) if t == 0 else make_op("AND", (out[s], bit, hi)))
            ops.append(make_op("CX", (hi, out[s])))
    return ops


def swap_permutation(k: int, low: int) -> list[int]:
    """Which loaded item each of the k blocks holds after :func:`swap_network_ops` for low bits ``low``
    (block 0 holds item ``low``)."""
    perm = list(range(k))
    for t in reversed(range(k.bit_length() - 1)):
        if (low >> t) & 1:
            for j in range(1 << t):
                perm[j], perm[j + (1 << t)] = perm[j + (1 << t)], perm[j]
    return perm


def swap_network_ops(low: tuple[int, ...], blocks: tuple[tuple[int, ...], ...], helper: int) -> list[Op]:
    """Bring block ``low`` (the index's s low bits, k = 2^s blocks) to block 0 by k - 1 controlled
    register swaps. Each qubit swap is CX; AND into the clean ``helper``; CX; AND_DAG; CX: exact, 4 T."""
    ops: list[Op] = []
    for t in reversed(range(len(low))):
        for j in range(1 << t):
            for a, b in zip(blocks[j], blocks[j + (1 << t)]):
                ops += [make_op("CX", (b, a)), make_op("AND", (low[t], a, helper)), make_op("CX", (helper, b)),
                        make_op("AND_DAG", (low[t], a, helper)), make_op("CX", (b, a))]
    return ops


def qroam_load_ops(idx: tuple[int, ...], anc: tuple[int, ...], blocks: tuple[tuple[int, ...], ...],
                   helper: int | None, codes: list[int], n_values: int) -> list[Op]:
    """blocks[0] ^= code[index] by select-swap (Low, Kliuchnikov & Schaeffer 2018, arXiv:1812.00954;
    Qualtran's ``QROAMClean``): a unary iteration over the index's high bits loads the k = len(blocks)
    items of each leaf into the k blocks at once, then :func:`swap_network_ops` on the s low bits brings
    the wanted one to blocks[0]. ceil(L/k) leaves and (k - 1) b controlled swaps: about 4 (L/k + b k) T
    for (k - 1) b + 1 more qubits. The other blocks keep the leaf's items (uncomputed with the load).
    Padded indices read the all-ones code (stored ``~code``, 0 for padding, inverted at the end)."""
    k = len(blocks)
    s = k.bit_length() - 1
    b = len(blocks[0])
    pad = (1 << b) - 1

    def leaf(h: int, ctrl: int | None) -> list[Op]:
        out = []
        for lo in range(k):
            i = h * k + lo
            stored = pad ^ codes[i] if i < n_values else 0
            for j in range(b):
                if (stored >> j) & 1:
                    out.append(make_op("CX", (ctrl, blocks[lo][j])) if ctrl is not None else make_op("X", blocks[lo][j]))
        return out

    ops = unary_iteration(list(reversed(idx[s:])), anc, -(-n_values // k), leaf)
    return ops + swap_network_ops(idx[:s], blocks, helper) + [make_op("X", q) for q in blocks[0]]


def qroam_contents(codes: list[int], n_values: int, b: int, k: int):
    """contents(i): the stored value each block holds for index i after a (select-swap) load of block
    size k, before block 0's final inversion (0 for padded items)."""
    pad = (1 << b) - 1

    def contents(i: int) -> list[int]:
        h, lo = divmod(i, k)
        items = [pad ^ codes[h * k + j] if h * k + j < n_values else 0 for j in range(k)]
        return [items[p] for p in swap_permutation(k, lo)]

    return contents


def measured_unload_ops(idx: tuple[int, ...], anc: tuple[int, ...], blocks: tuple[tuple[int, ...], ...],
                        free: tuple[int, ...], contents, n_items: int, clbits: tuple[int, ...],
                        low_bits: int) -> list[Op]:
    """Uncompute a QROM load (:func:`unary_qrom_ops`, or :func:`qroam_load_ops` with all its blocks) by
    measurement (Berry et al. 2019, arXiv:1902.02134, App. C; Qualtran's ``QROAMClean`` adjoint). Once
    block 0's final inversion is undone every block holds ``contents(i)`` (0 for padded items); each
    qubit is measured in the X basis into ``clbits`` (block by block) and reset, which leaves the phase
    (-1)^(m . contents(i)). A one-hot register over the ``low_bits`` least significant index bits (on the
    ``free`` qubits, which must be clean) and a unary iteration over the high bits undo it: at leaf h,
    CZ(leaf, onehot[l]) conditioned on each measured bit whose content bit is set for index
    h 2^low_bits + l, for the indices below ``n_items`` (beyond it every block holds 0). Cost
    (:func:`oracle_costs.measured_unload`): 2^low_bits - 2 + ~n_items / 2^low_bits ANDs."""
    b = len(blocks[0])
    k = 1 << low_bits
    onehot = free[:k]
    flat = [q for blk in blocks for q in blk]
    ops = [make_op("X", q) for q in blocks[0]]
    for c, q in zip(clbits, flat, strict=True):
        ops += [make_op("MEAS_X", q, clbit=c), make_op("PREP_Z", q)]
    hot = one_hot_ops(idx[:low_bits], onehot)

    def leaf(h: int, ctrl: int | None) -> list[Op]:
        out = []
        for lo in range(k):
            i = (h << low_bits) + lo
            if i >= n_items:
                continue
            for blk, value in enumerate(contents(i)):
                for j in range(b):
                    if (value >> j) & 1:
                        op = make_op("CZ", (ctrl, onehot[lo])) if ctrl is not None else make_op("Z", onehot[lo])
                        out.append(op.with_condition(clbits[blk * b + j]))
        return out

    high = list(reversed(idx[low_bits:]))
    fix = unary_iteration(high, anc, -(-n_items // k), leaf)
    return ops + hot + fix + list(inverse_ops(hot))


def _lt_chain(data: tuple[int, ...], eq: tuple[int, ...], code: int) -> tuple[list[Op], tuple[int, bool] | None]:
    """Ops computing [data < code] into one literal (qubit, negated), or None when it is constant 0.

    From the least significant bit up, lt_j = [x mod 2^(j+1) < code mod 2^(j+1)]:
    c_j = 1: lt_j = NOT x_j OR lt_(j-1) = NOT (x_j AND NOT lt_(j-1));  c_j = 0: lt_j = NOT x_j AND lt_(j-1).
    While lt is constant 0 (below the lowest set bit of the code) nothing is computed; every later
    bit costs one AND into a fresh ``eq`` qubit: b - 1 - (trailing zeros of code) ANDs."""
    ops: list[Op] = []
    lit = None
    for j, x in enumerate(data):
        cj = (code >> j) & 1
        if lit is None:
            lit = (x, True) if cj else None
            continue
        u, v, out_neg = ((x, False), (lit[0], not lit[1]), True) if cj else ((x, True), lit, False)
        flips = [make_op("X", q) for q, neg in (u, v) if neg]
        ops += flips + [make_op("AND", (u[0], v[0], eq[j - 1]))] + flips
        lit = (eq[j - 1], out_neg)
    return ops, lit


def comparator_ops(data: tuple[int, ...], eq: tuple[int, ...], flag: int, code: int, *, phase: bool = False,
                   style: str = "chain") -> list[Op]:
    """[data < code] for a classical ``code`` (0 <= code <= 2^b); ``len(eq) == b - 1``.

    phase=False: flag ^= [data < code]; phase=True: |x> -> (-1)^[x < code] |x> (flag untouched).
    Every ancilla is returned to |0>. Styles (COMPARATORS):
    - ``"chain"``: one carry-style AND chain (:func:`_lt_chain`), uncomputed by AND_DAG (0 T with the
      logical-AND lowering): 4 (b - 1 - tz(code)) T per comparison, whatever the code's set bits.
    - ``"textbook"``: the flag XOR-ed with one term per set bit of the code (x < c iff at the most
      significant differing bit x has 0 and c has 1; the terms are disjoint); each term into the
      flag is a Toffoli (7 T), the "bits above are equal" chain is uncomputed after.
    """
    if style not in COMPARATORS:
        raise OracleError(f"unknown comparator style {style!r}; allowed: {COMPARATORS}")
    b = len(data)
    if code >= (1 << b):
        return [make_op("Z", flag), make_op("X", flag), make_op("Z", flag), make_op("X", flag)] if phase \
            else [make_op("X", flag)]  # everything is below: a global -1, or the flag set
    if code <= 0:
        return []
    if style == "textbook":
        ops = _textbook_comparator(data, eq, flag, code)
        return ops + [make_op("Z", flag)] + list(inverse_ops(ops)) if phase else ops
    chain, lit = _lt_chain(data, eq, code)
    q, neg = lit
    if phase:
        mid = [make_op("X", q), make_op("Z", q), make_op("X", q)] if neg else [make_op("Z", q)]
    else:
        mid = [make_op("CX", (q, flag))] + ([make_op("X", flag)] if neg else [])
    return chain + mid + list(inverse_ops(chain))


def _textbook_comparator(data: tuple[int, ...], eq: tuple[int, ...], flag: int, code: int) -> list[Op]:
    """flag ^= [data < code], 0 < code < 2^b, with the "bits above equal" chain uncomputed."""
    b = len(data)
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
    """Qubits used by an oracle: idx (index), anc (unary iteration), data (values), eq (comparator), flag;
    for a select-swap load, its blocks (``blocks[0]`` is ``data``) and helper."""

    idx: tuple[int, ...]
    anc: tuple[int, ...] = ()
    data: tuple[int, ...] = ()
    eq: tuple[int, ...] = ()
    flag: int | None = None
    blocks: tuple[tuple[int, ...], ...] = ()  # select-swap QROAM: data and k - 1 more b-qubit blocks
    helper: int | None = None  # the clean qubit the QROAM's controlled swaps use


def _layout(b: CircuitBuilder, n_values: int, oracle: str, bits: int | None, flag: bool, block: int = 1) -> OracleLayout:
    n = index_qubits(n_values)
    idx = b.add_register("idx", n).qubits
    if oracle == "marked":
        f = b.add_register("flag", 1).qubits[0] if flag else None
        return OracleLayout(idx, flag=f)
    anc = b.add_register("anc", n).qubits
    data = b.add_register("data", bits).qubits
    eq = b.add_register("eq", max(bits - 1, 0)).qubits
    f = b.add_register("flag", 1).qubits[0]
    extra = b.add_register("qroam", (block - 1) * bits + 1).qubits if block > 1 else ()
    blocks = (data,) + tuple(extra[i * bits:(i + 1) * bits] for i in range(block - 1))
    return OracleLayout(idx, anc, data, eq, f, blocks, extra[-1] if extra else None)


def _oracle_ops(lay: OracleLayout, values: np.ndarray, threshold: float, oracle: str, q: Quantized | None,
                phase: bool, comparator: str = "chain", uncompute: str = "unitary", clbits=()) -> list[Op]:
    if oracle == "marked":
        marked = np.flatnonzero(values < threshold)
        return marked_phase_ops(lay.idx, marked) if phase else marked_flip_ops(lay.idx, marked, lay.flag)
    load = _load(lay, q, len(values))
    compare = comparator_ops(lay.data, lay.eq, lay.flag, q.threshold_code(threshold), phase=phase, style=comparator)
    # every ancilla returns to |0> (flip form: the flag keeps the answer)
    return load + compare + _unload(lay, q, len(values), uncompute, load, clbits)


def _check_block(block, n_values: int) -> int:
    n = index_qubits(n_values)
    if not (is_int(block, 1) and block & (block - 1) == 0 and block <= 1 << n):
        raise OracleError(f"qroam_block must be a power of two from 1 to 2^{n} = {1 << n} for {n_values} values, "
                          f"got {block!r}")
    return int(block)


def _check_oracle(oracle: str, comparator: str = "chain", uncompute: str = "unitary") -> None:
    if oracle not in ORACLES:
        raise OracleError(f"unknown oracle style {oracle!r}; allowed: {ORACLES}")
    if comparator not in COMPARATORS:
        raise OracleError(f"unknown comparator style {comparator!r}; allowed: {COMPARATORS}")
    if uncompute not in UNCOMPUTES:
        raise OracleError(f"unknown QROM uncompute {uncompute!r}; allowed: {UNCOMPUTES}")


def _load(lay: OracleLayout, q: Quantized, n_values: int) -> list[Op]:
    """The QROM load: unary iteration, or select-swap when the layout has more than one block."""
    return qroam_load_ops(lay.idx, lay.anc, lay.blocks or (lay.data,), lay.helper, q.codes.tolist(), n_values)


def _unload(lay: OracleLayout, q: Quantized, n_values: int, uncompute: str, load: list[Op], clbits) -> list[Op]:
    """The QROM's uncompute: its unitary inverse, or by measurement into ``clbits`` (b per block)."""
    if uncompute == "unitary":
        return list(inverse_ops(load))
    blocks = lay.blocks or (lay.data,)
    k = len(blocks)
    free = lay.eq + (lay.flag,) + tuple(x for blk in blocks for x in blk) + ((lay.helper,) if lay.helper else ())
    n_items = -(-n_values // k) * k
    m = oracle_costs.best_low_bits(n_values, len(free), k)
    return measured_unload_ops(lay.idx, lay.anc, blocks, free, qroam_contents(q.codes.tolist(), n_values, q.bits, k),
                               n_items, tuple(clbits), m)


def marking_oracle(values, threshold, *, oracle: str = "marked", phase: bool = True, bits: int | None = None,
                   comparator: str = "chain", uncompute: str = "unitary", qroam_block: int = 1) -> Circuit:
    """The threshold oracle alone. phase=True: |i> -> -|i> for marked i. phase=False: a flag qubit
    (register ``flag``) is XOR-ed with [v_i < threshold] (checkable by :func:`basis_simulate`).
    ``comparator``: the comparator oracle's comparison (COMPARATORS, see :func:`comparator_ops`);
    ``uncompute``: its QROM's uncompute, ``"unitary"`` or ``"measure"`` (:func:`measured_unload_ops`:
    mid-circuit X measurements into b classical bits per block and feed-forward, which Braket cannot run);
    ``qroam_block``: k > 1 loads by select-swap (:func:`qroam_load_ops`, (k - 1) b + 1 more qubits;
    :func:`oracle_costs.best_qroam_block` picks k under a qubit budget)."""
    _check_oracle(oracle, comparator, uncompute)
    if uncompute == "measure" and not phase:
        raise OracleError("uncompute='measure' needs phase=True: the flip form keeps the flag, whose qubits the "
                          "measured uncompute reuses")
    v = check_values(values)
    check_circuit_values(v.size, oracle)
    t = check_threshold(threshold)
    q = quantize(v, bits) if oracle == "comparator" else None
    b = CircuitBuilder(f"oracle_{oracle}")
    block = _check_block(qroam_block, len(v)) if q else 1
    lay = _layout(b, len(v), oracle, q.bits if q else None, flag=not phase, block=block)
    clbits = b.add_clbits(q.bits * block) if q and uncompute == "measure" else ()
    b.extend(_oracle_ops(lay, v, t, oracle, q, phase, comparator, uncompute, clbits))
    b.meta.update(n_values=len(v), threshold=t, oracle=oracle, bits=q.bits if q else None)
    return b.build()


def grover_round(values, threshold, iterations: int, *, oracle: str = "marked", measure: bool = True,
                 bits: int | None = None, comparator: str = "chain", uncompute: str = "unitary",
                 qroam_block: int = 1) -> Circuit:
    """Superposition over the indices, ``iterations`` x (oracle + diffusion), then (optionally)
    Z-measurement of the index register into classical bits 0..n-1 (bit k = index qubit k)."""
    return GroverTemplate(values, iterations, oracle=oracle, measure=measure, bits=bits, comparator=comparator,
                          uncompute=uncompute, qroam_block=qroam_block).circuit(threshold)


class GroverTemplate:
    """A Grover round pre-built for fixed values and iterations; ``circuit(threshold)`` swaps in
    only the threshold-dependent part (the marked set, or the comparator for the QROM oracle).

    The superposition, the diffusion, and for ``"comparator"`` the QROM and its inverse are
    built once; a new threshold costs one comparator (O(b) ops) or one marked list.
    """

    def __init__(self, values, iterations: int, *, oracle: str = "marked", measure: bool = True,
                 bits: int | None = None, comparator: str = "chain", uncompute: str = "unitary",
                 qroam_block: int = 1) -> None:
        _check_oracle(oracle, comparator, uncompute)
        self.comparator, self.uncompute = comparator, uncompute
        if not is_int(iterations, 0):
            raise OracleError(f"iterations must be an integer >= 0, got {iterations!r}")
        self.values = check_values(values)
        check_circuit_values(self.values.size, oracle)
        self.oracle, self.iterations, self.measure = oracle, int(iterations), measure
        self.q = quantize(self.values, bits) if oracle == "comparator" else None
        b = CircuitBuilder("template")
        self.block = _check_block(qroam_block, len(self.values)) if self.q else 1
        self.layout = _layout(b, len(self.values), oracle, self.q.bits if self.q else None, flag=False,
                              block=self.block)
        self._regs = tuple(b.registers)
        self._n = b.num_qubits
        idx = self.layout.idx
        self._prep = superposition_ops(idx)
        self._diff = diffusion_ops(idx)
        self._meas = [make_op("MEAS_Z", qb, clbit=c) for c, qb in enumerate(idx)] if measure else []
        self._clbits = len(self._meas)
        if oracle == "comparator":
            self._load = _load(self.layout, self.q, len(self.values))
            # measured uncompute: b classical bits per oracle call, after the index readout's n
            n, nb = len(self._meas), self.q.bits * self.block
            self._unloads = [_unload(self.layout, self.q, len(self.values), uncompute, self._load,
                                     range(n + it * nb, n + (it + 1) * nb)) for it in range(self.iterations)]
            self._clbits += self.iterations * nb if uncompute == "measure" else 0

    def circuit(self, threshold) -> Circuit:
        t = check_threshold(threshold)
        lay = self.layout
        if self.oracle == "marked":
            orc = marked_phase_ops(lay.idx, np.flatnonzero(self.values < t))
        else:
            cmp_ = comparator_ops(lay.data, lay.eq, lay.flag, self.q.threshold_code(t), phase=True, style=self.comparator)
        ops = list(self._prep)
        for it in range(self.iterations):
            ops += (orc if self.oracle == "marked" else self._load + cmp_ + self._unloads[it]) + self._diff
        ops += self._meas
        marked = np.flatnonzero(self.values < t)
        meta = dict(n_values=len(self.values), threshold=t, oracle=self.oracle, iterations=self.iterations,
                    marked=int(marked.size), marked_indices=tuple(marked.tolist()), n_qubits_index=len(lay.idx),
                    bits=self.q.bits if self.q else None, comparator=self.comparator if self.q else None,
                    uncompute=self.uncompute if self.q else None, qroam_block=self.block if self.q else None)
        name = f"grover_{self.oracle}_N{len(self.values)}_k{self.iterations}"
        return Circuit(self._n, tuple(ops), self._regs, self._clbits, name, meta)
