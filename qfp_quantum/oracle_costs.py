"""Costs of the Grover-round pieces from their structure, as formulas (Qualtran style: a piece's
cost is computed from its signature, not by building and counting it).

Every count is for the logical-AND lowering into Clifford+T (``lower(strategy="logical-and",
basis="clifford+t")``, qfp's T-optimal one): an AND costs 4 T and 6 CX (Gidney 2018), its
uncompute AND_DAG 0 T and 0 CX (X measurement and a classically controlled CZ), a Toffoli 7 T and
6 CX; CZ is native. ``toffolis`` counts ANDs and Toffolis alike (as Qualtran counts an ``And``).
Inputs: L values, n = ceil(log2 L) index qubits, b bits per code, the threshold code, and for the
CNOTs the total popcount of the stored codes (QROM leaves hold ``~code``: sum of b - popcount(code)).
``tests/test_oracle_costs.py`` checks each formula against the counted lowered circuit.
"""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True)
class Cost:
    """ands: logical-ANDs (4 T each); ccx: Toffolis (7 T each); cx: CNOTs."""

    ands: int = 0
    ccx: int = 0
    cx: int = 0

    @property
    def t_count(self) -> int:
        return 4 * self.ands + 7 * self.ccx

    @property
    def toffolis(self) -> int:
        return self.ands + self.ccx

    def __add__(self, other: Cost) -> Cost:
        return Cost(self.ands + other.ands, self.ccx + other.ccx, self.cx + other.cx)

    def __mul__(self, k: int) -> Cost:
        return Cost(self.ands * k, self.ccx * k, self.cx * k)


def index_bits(n_values: int) -> int:
    return max(1, math.ceil(math.log2(n_values))) if n_values > 1 else 1


def unary_iteration(n_bits: int, n_leaves: int) -> Cost:
    """The walk of :func:`qfp_quantum.library.unary_iteration`, leaves excluded. Level l (0 = root)
    visits V_l = ceil(leaves / 2^(n_bits - l)) nodes; every node but the root costs an AND (6 CX),
    the root 2 CX, and each node with a second child one switching CX (the root's is an X)."""
    if n_bits == 0:
        return Cost()
    visits = [-(-n_leaves // (1 << (n_bits - lvl))) for lvl in range(n_bits)]
    seconds = [(-(-n_leaves // (1 << (n_bits - lvl - 1)))) // 2 for lvl in range(1, n_bits)]
    ands = sum(visits[1:])
    return Cost(ands=ands, cx=2 + 6 * ands + sum(seconds))


def qrom_load(n_values: int, stored_popcount: int, block: int = 1, b: int = 0) -> Cost:
    """data ^= code[i] over L = n_values items: the unary iteration plus one CX per stored set bit.
    block k > 1: select-swap (QROAM): the iteration over the high bits (ceil(L/k) leaves, each loading k
    items; X gates when no high bits are left) and (k - 1) b controlled swaps of 1 AND and 9 CX each."""
    high = index_bits(n_values) - (block.bit_length() - 1)
    u = unary_iteration(high, -(-n_values // block))
    swaps = (block - 1) * b
    return Cost(u.ands + swaps, 0, u.cx + (stored_popcount if high else 0) + 9 * swaps)


def one_hot(m: int) -> Cost:
    """:func:`qfp_quantum.library.one_hot_ops` over m bits and its uncompute: 2^m - 2 ANDs."""
    if m == 0:
        return Cost()
    ands = (1 << m) - 2
    return Cost(ands=ands, cx=(2 + 7 * ands) + (2 + ands))


def measured_unload(n_values: int, m: int, block: int = 1) -> Cost:
    """:func:`qfp_quantum.library.measured_unload_ops` with an m-bit one-hot register: the one-hot
    and a unary iteration over the n - m high bits (its leaves are CZs: no CX, no T) up to the items a
    load of block size ``block`` fills (L rounded up to a multiple of it)."""
    n = index_bits(n_values)
    items = -(-n_values // block) * block
    return one_hot(m) + unary_iteration(n - m, -(-items // (1 << m)))


def best_low_bits(n_values: int, free_qubits: int, block: int = 1) -> int:
    """The one-hot width minimising the measured unload's ANDs within ``free_qubits`` one-hot qubits."""
    n = index_bits(n_values)
    options = [m for m in range(n + 1) if (1 << m) <= free_qubits]
    return min(options, key=lambda m: (measured_unload(n_values, m, block).ands, m))


def free_qubits(b: int, block: int = 1) -> int:
    """Clean qubits the measured unload may use for its one-hot register: the comparator's b - 1, the
    flag, and every block's b (measured and reset), plus a select-swap load's helper."""
    return 2 * b + (block - 1) * b + (1 if block > 1 else 0)


def extra_qubits(b: int, block: int) -> int:
    """Qubits a select-swap load of block size k adds to the unary QROM's: (k - 1) b + 1 (0 for k = 1)."""
    return (block - 1) * b + 1 if block > 1 else 0


def _trailing_zeros(code: int) -> int:
    return (code & -code).bit_length() - 1


def comparator(b: int, code: int, style: str = "chain") -> Cost:
    """The phase comparator |x> -> (-1)^[x < code] |x>, compute and uncompute.
    chain: b - 1 - tz(code) ANDs; textbook: twice (b - 2 ANDs + one Toffoli per set bit of the code
    below its top bit)."""
    if not 0 < code < (1 << b):
        return Cost()
    if style == "chain":
        ands = b - 1 - _trailing_zeros(code)
        return Cost(ands=ands, cx=6 * ands)
    if b == 1:
        return Cost(cx=2)
    w = bin(code & ((1 << (b - 1)) - 1)).count("1")
    top = (code >> (b - 1)) & 1
    return Cost(ands=2 * (b - 2), ccx=2 * w, cx=2 * (top + 2 + 6 * (b - 2) + 6 * w))


def multi_controlled_z(n_qubits: int) -> Cost:
    """A Z on n qubits (n - 1 controls): n - 2 ANDs, the CZ native (n <= 2: none)."""
    k = n_qubits - 1
    return Cost(ands=k - 1, cx=6 * (k - 1)) if k >= 2 else Cost()


def diffusion(n_values: int) -> Cost:
    return multi_controlled_z(index_bits(n_values))


def marked_oracle(n_values: int, marked: int) -> Cost:
    """One multi-controlled Z per marked index."""
    return multi_controlled_z(index_bits(n_values)) * marked


def comparator_oracle(n_values: int, b: int, code: int, stored_popcount: int, *, comparator_style: str = "chain",
                      uncompute: str = "unitary", qroam_block: int = 1) -> Cost:
    """QROM load (unary, or select-swap of block size ``qroam_block``) + phase comparator + uncompute
    (unitary: the load again; measure: the measured unload with the one-hot width qfp picks from the
    qubits it frees)."""
    load = qrom_load(n_values, stored_popcount, qroam_block, b)
    if uncompute == "unitary":
        unload = load
    else:
        m = best_low_bits(n_values, free_qubits(b, qroam_block), qroam_block)
        unload = measured_unload(n_values, m, qroam_block)
    return load + comparator(b, code, comparator_style) + unload


def best_qroam_block(n_values: int, b: int, *, max_extra_qubits: int | None = None, uncompute: str = "measure",
                     code: int = 1) -> int:
    """The block size k (a power of two) that minimises the oracle's T count with at most
    ``max_extra_qubits`` qubits beyond the unary QROM's (:func:`extra_qubits`; None: no limit)."""
    options = [1 << s for s in range(index_bits(n_values) + 1)
               if max_extra_qubits is None or extra_qubits(b, 1 << s) <= max_extra_qubits]
    return min(options, key=lambda k: (comparator_oracle(n_values, b, code, 0, uncompute=uncompute,
                                                         qroam_block=k).t_count, k))


def grover_round(n_values: int, iterations: int, oracle: Cost) -> Cost:
    """``iterations`` x (oracle + diffusion); superposition and readout cost neither T nor CX."""
    return (oracle + diffusion(n_values)) * iterations
