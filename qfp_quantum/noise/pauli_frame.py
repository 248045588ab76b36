"""Errors pushed through the rest of a circuit in the Pauli frame, every location at once.

Each noisy gate's channels (:meth:`NoiseModel.channels`: depolarizing, amplitude and phase damping)
are error *locations*, each written as E(rho) = sum_ab chi_ab P_a rho P_b^dagger over the Paulis of
its qubits. Every P_a is conjugated through every later gate as a sum of Paulis with complex
coefficients (a Clifford maps a Pauli to one Pauli; T maps X to (X + Y) / sqrt 2), so each location's
error at the circuit's end is exact. :func:`block_errors` then traces out the ancillas (|0> in and
out) and splits it into its Pauli-diagonal part and its off-diagonal (coherent) part.

Paulis are bit masks over the circuit's qubits (bit q: x or z component on qubit q), at most 63 qubits.
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np

from ..gates import GATES
from ..ir import Circuit
from .model import Channel, NoiseError, NoiseModel

_PAULI = (np.eye(2), np.array([[0, 1], [1, 0]]), np.array([[0, -1j], [1j, 0]]), np.diag([1.0, -1.0]))
_XZ = ((0, 0), (1, 0), (1, 1), (0, 1))  # I, X, Y, Z as (x, z) bits
MAX_FRAME_QUBITS = 63


def _pauli_matrix(labels: tuple[int, ...]) -> np.ndarray:
    m = np.array([[1.0 + 0j]])
    for lab in reversed(labels):  # labels[0] acts on target 0, the least significant bit
        m = np.kron(m, _PAULI[lab])
    return m


@lru_cache(maxsize=256)
def conjugation_table(name: str, params: tuple[float, ...], m: int) -> tuple[tuple[tuple[int, complex], ...], ...]:
    """For each m-qubit Pauli label P (base-4 digit j: target j; 0=I 1=X 2=Y 3=Z), U P U^dagger as
    sum_Q c_Q Q with c_Q = tr(Q U P U^dagger) / 2^m (one Q of modulus 1 for a Clifford)."""
    u = GATES[name].unitary(params)
    labels = [tuple((p >> (2 * j)) & 3 for j in range(m)) for p in range(4**m)]
    mats = [_pauli_matrix(lab) for lab in labels]
    table = []
    for mp in mats:
        c = u @ mp @ u.conj().T
        row = []
        for qi, mq in enumerate(mats):
            coef = complex(np.trace(mq.conj().T @ c) / 2**m)
            if abs(coef) > 1e-9:
                row.append((qi, coef))
        table.append(tuple(row))
    return tuple(table)


def _mask(qs, labels) -> tuple[int, int]:
    x = z = 0
    for q, lab in zip(qs, labels):
        bx, bz = _XZ[lab]
        x |= bx << q
        z |= bz << q
    return x, z


def channel_chi(ch: Channel) -> tuple[list[tuple[int, int]], np.ndarray]:
    """One channel as E(rho) = sum_ab chi_ab P_a rho P_b^dagger: its Paulis P_a (x, z masks; the
    identity first) and the Hermitian chi matrix."""
    qs = ch.qubits
    if ch.kind == "depolarizing":
        m = len(qs)
        basis = [_mask(qs, [(p >> (2 * j)) & 3 for j in range(m)]) for p in range(4**m)]
        chi = np.diag([1.0 - ch.p] + [ch.p / (4**m - 1)] * (4**m - 1)).astype(complex)
        return basis, chi
    basis = [_mask(qs, [lab]) for lab in (0, 1, 2, 3)]  # I, X, Y, Z
    if ch.kind == "amplitude_damping":  # K0 = diag(1, s) = (1+s)/2 I + (1-s)/2 Z, K1 = sqrt(g) (X + iY) / 2
        s, r = math.sqrt(1.0 - ch.p), math.sqrt(ch.p) / 2
        kraus = [np.array([(1 + s) / 2, 0, 0, (1 - s) / 2]), np.array([0, r, 1j * r, 0])]
    elif ch.kind == "phase_damping":  # K0 = diag(1, r), K1 = diag(0, sqrt(lambda))
        r, t = math.sqrt(1.0 - ch.p), math.sqrt(ch.p) / 2
        kraus = [np.array([(1 + r) / 2, 0, 0, (1 - r) / 2]), np.array([t, 0, 0, -t])]
    else:
        raise NoiseError(f"no Pauli form for channel {ch.kind!r}")
    chi = sum(np.outer(k, np.conj(k)) for k in kraus)
    return basis, chi


class _Batch:
    """Rows (operator id, x, z, coefficient): each tracked operator as a sum of Paulis so far."""

    def __init__(self) -> None:
        self.op = np.zeros(0, np.int64)
        self.x = np.zeros(0, np.uint64)
        self.z = np.zeros(0, np.uint64)
        self.c = np.zeros(0, complex)

    def add(self, op_ids, masks) -> None:
        if not masks:
            return
        xs, zs = zip(*masks)
        self.op = np.concatenate([self.op, np.asarray(op_ids, np.int64)])
        self.x = np.concatenate([self.x, np.array(xs, np.uint64)])
        self.z = np.concatenate([self.z, np.array(zs, np.uint64)])
        self.c = np.concatenate([self.c, np.ones(len(masks), complex)])

    def conjugate(self, name: str, params: tuple[float, ...], targets: tuple[int, ...]) -> None:
        """Every tracked operator O -> U O U^dagger for one gate U on ``targets``."""
        m = len(targets)
        label = np.zeros(self.x.size, np.int64)
        for j, q in enumerate(targets):
            bx = ((self.x >> np.uint64(q)) & np.uint64(1)).astype(np.int64)
            bz = ((self.z >> np.uint64(q)) & np.uint64(1)).astype(np.int64)
            label |= np.choose(bx * 2 + bz, [0, 3, 1, 2]) << (2 * j)  # (x, z) -> I, Z, X, Y digit
        if not label.any():
            return
        table = conjugation_table(name, params, m)
        clear = np.uint64(sum(1 << q for q in targets))
        keep = label == 0
        parts = [(self.op[keep], self.x[keep], self.z[keep], self.c[keep])]
        branched = False
        for p in np.unique(label[~keep]).tolist():
            rows = label == p
            op, x0, z0, c0 = self.op[rows], self.x[rows] & ~clear, self.z[rows] & ~clear, self.c[rows]
            branched |= len(table[p]) > 1
            for qi, coef in table[p]:
                bx, bz = _mask(targets, [(qi >> (2 * j)) & 3 for j in range(m)])
                parts.append((op, x0 | np.uint64(bx), z0 | np.uint64(bz), c0 * coef))
        self.op, self.x, self.z, self.c = (np.concatenate(col) for col in zip(*parts))
        if branched:
            self.merge()

    def merge(self) -> None:
        order = np.lexsort((self.z, self.x, self.op))
        op, x, z, c = self.op[order], self.x[order], self.z[order], self.c[order]
        start = np.ones(op.size, bool)
        start[1:] = (op[1:] != op[:-1]) | (x[1:] != x[:-1]) | (z[1:] != z[:-1])
        group = np.cumsum(start) - 1
        c = np.bincount(group, weights=c.real) + 1j * np.bincount(group, weights=c.imag)
        live = np.abs(c) > 1e-12
        self.op, self.x, self.z, self.c = op[start][live], x[start][live], z[start][live], c[live]


def block_errors(circuit: Circuit, noise: NoiseModel, index_qubits: int):
    """The error channel of a noisy, lowered, unitary ``circuit`` at its end, on its first
    ``index_qubits`` qubits, every other qubit starting and ending in |0> (traced out there).

    Returns (locations, coherent): locations[l] = {(x, z): weight} over index Paulis, the diagonal of
    location l's error in the Pauli basis (its Pauli twirl, to all orders when composed);
    coherent = {((x, z), (x', z')): coefficient} of P rho P'^dagger, the off-diagonal part summed over
    the locations (first order: coherent T-gate images and amplitude damping's drift to |0>)."""
    if circuit.num_qubits > MAX_FRAME_QUBITS or index_qubits > 16:
        raise NoiseError(f"the Pauli frame holds at most {MAX_FRAME_QUBITS} qubits, 16 of them kept; the circuit "
                         f"has {circuit.num_qubits}, {index_qubits} kept")
    noise.check(circuit)
    batch = _Batch()
    chis: list[np.ndarray] = []
    first_op: list[int] = []
    n_ops = 0
    for op in circuit.ops:
        g = GATES[op.name]
        if g.kind != "unitary":
            raise NoiseError(f"the Pauli frame takes unitary circuits; {op.name} is a {g.kind}")
        if op.controls:
            raise NoiseError(f"{op.name} with controls: lower the circuit to 1- and 2-qubit gates first")
        batch.conjugate(op.name, op.params, op.targets)
        for ch in noise.channels(op):
            basis, chi = channel_chi(ch)
            chis.append(chi)
            first_op.append(n_ops)
            batch.add(range(n_ops, n_ops + len(basis)), basis)
            n_ops += len(basis)
    mask = (1 << index_qubits) - 1
    anc = np.uint64(~mask & ((1 << MAX_FRAME_QUBITS) - 1))
    order = np.argsort(batch.op, kind="stable")
    op_of, x_all, z_all, c_all = batch.op[order], batch.x[order], batch.z[order], batch.c[order]
    bounds = np.searchsorted(op_of, np.arange(n_ops + 1))
    # the ancillas' part of a term: <0| A'^dagger A |0> = delta(x_A, x_A') i^(#Y in A) (-i)^(#Y in A')
    ph_all = 1j ** (np.bitwise_count(x_all & z_all & anc).astype(np.int64) % 4)
    locations: list[dict] = []
    coherent: dict = {}
    m64 = np.uint64(mask)
    for loc, chi in enumerate(chis):
        ops = range(first_op[loc], first_op[loc] + chi.shape[0])
        images = [(slice(bounds[o], bounds[o + 1])) for o in ops]
        cols: list[tuple] = []
        for a, sa in enumerate(images):
            for b, sb in enumerate(images):
                w = chi[a, b]
                if abs(w) < 1e-15:
                    continue
                xa, za, ca = x_all[sa], z_all[sa], c_all[sa] * ph_all[sa]
                xb, zb, cb = x_all[sb], z_all[sb], np.conj(c_all[sb] * ph_all[sb])
                ia, ib = np.nonzero((xa[:, None] & anc) == (xb[None, :] & anc))
                cols.append((xa[ia] & m64, za[ia] & m64, xb[ib] & m64, zb[ib] & m64, w * ca[ia] * cb[ib]))
        xa, za, xb, zb, v = (np.concatenate(c) for c in zip(*cols))
        sh = np.uint64(index_qubits)  # one integer key per (P, P'): 4 fields of n bits (n <= 16)
        key = ((((xa << sh) | za) << sh | xb) << sh) | zb
        uniq, inv = np.unique(key, return_inverse=True)
        v = np.bincount(inv, weights=v.real, minlength=len(uniq)) + 1j * np.bincount(inv, weights=v.imag,
                                                                                     minlength=len(uniq))
        f = (1 << index_qubits) - 1
        n = index_qubits
        diag = {}
        for kk, val in zip(uniq.tolist(), v.tolist()):
            p1, p2, q1, q2 = kk >> (3 * n), (kk >> (2 * n)) & f, (kk >> n) & f, kk & f
            if (p1, p2) == (q1, q2):
                diag[(p1, p2)] = val.real
            elif abs(val) > 1e-15:
                pair = ((p1, p2), (q1, q2))
                coherent[pair] = coherent.get(pair, 0.0) + val
        locations.append(diag)
    return locations, coherent
