"""The noisy emulator: a Grover round's outcome distribution under a noise model, from the lowered
circuit's structure and error rates, without simulating the lowered circuit.

The round is a few logical blocks on the n index qubits: the H layer, then per iteration the oracle
and the diffusion (H layer, X layer, multi-controlled Z, X layer, H layer). Each block acts exactly
on a density matrix of the index register alone (4^n entries; no ancillas). The layers of 1-qubit
gates take their channels exactly (one 4 x 4 superoperator per qubit). The oracle's and the
multi-controlled Z's noise is one channel after the block: every gate of the block's lowered circuit
(qfp's clean-ancilla lowering into Clifford+T, the circuit Aer, Cirq and Braket run for an all-to-all
model) is an error location, pushed through the rest of the block in the Pauli frame
(:mod:`.pauli_frame`), the ancillas traced out at the block's end (taken back clean); the diagonal
part composes to all orders, the off-diagonal part (coherent T-gate images, amplitude damping's drift
to |0>) is kept to first order. The marked oracle's channel is its multi-controlled Z's once per
marked index, with the X gates that open its controls. Readout confusion is applied exactly.

A global-depolarizing estimate (fidelity = product of gate fidelities, the rest uniform) misses by
up to 0.4 total variation on N <= 64 rounds, because most errors are local: they flip a bit or two
of the outcome, or do nothing. This model was validated against Aer's density matrix of the same
lowered circuit (``scripts/validate_noisy_emulator.py``; ``tests/test_noisy_emulator.py``). It
refuses what it was not validated on: noise models with a coupling map or a native basis (their
routed circuits differ from qfp's lowering: run them on a density-matrix backend), more than
:data:`MAX_VALIDATED_VALUES` values (up to :data:`MAX_NOISY_EMULATED_VALUES` with
``unvalidated=True``) and more than :func:`max_iterations` iterations.
"""

from __future__ import annotations

import math
from collections import OrderedDict

import numpy as np

from ..gates import GATES
from ..ir import Circuit, make_op
from ..library import index_qubits, marked_phase_ops, marking_oracle, superposition_ops
from ..quantize import quantize
from .model import Channel, NoiseError, NoiseModel
from .pauli_frame import block_errors
from .routing import lower_for_noise
from .to_sdks import confusion

#: Largest N the noisy emulator takes by default: within 0.05 TV of Aer's density matrix on every
#: validation case up to here. Spot checks beyond (N = 128: up to 0.06 under T1 / T2 at the optimal
#: iteration count) are not within it, so N in (64, 256] needs ``unvalidated=True``.
MAX_VALIDATED_VALUES = 64
#: The comparator oracle's lowered round has 10 qubits already at N = 4, the one size validated.
MAX_VALIDATED_COMPARATOR_VALUES = 4
#: Hard limit (N = 256: 13 qubits after lowering, the largest density matrix that can check it).
MAX_NOISY_EMULATED_VALUES = 256

# per-qubit Pauli transform, code c = 2x + z (0 I, 1 Z, 2 X, 3 Y): r_c = sum_ab P_c[b, a] rho[a, b]
_P = (np.eye(2), np.diag([1.0, -1.0]), np.array([[0, 1], [1, 0]]), np.array([[0, -1j], [1j, 0]]))
_T = np.array([[p[b, a] for a in (0, 1) for b in (0, 1)] for p in _P], dtype=complex)
_T_INV = np.array([[p[a, b] / 2 for p in _P] for a in (0, 1) for b in (0, 1)], dtype=complex)


def check_emulable(noise: NoiseModel, n_values: int, unvalidated: bool = False, oracle: str = "marked") -> None:
    if noise.coupling_map is not None or noise.basis is not None:
        raise NoiseError(f"the noisy emulator models all-to-all devices under qfp's lowering; {noise.name!r} has a "
                         "coupling map or native basis, so its rounds must be routed: run them on a density-matrix "
                         "backend (cirq-dm, qiskit-aer-dm, braket-dm)")
    if n_values > MAX_NOISY_EMULATED_VALUES:
        raise NoiseError(f"the noisy emulator runs at most {MAX_NOISY_EMULATED_VALUES} values (the largest a density "
                         f"matrix can check it at); {n_values:,} were given")
    if oracle == "comparator" and n_values > MAX_VALIDATED_COMPARATOR_VALUES and not unvalidated:
        raise NoiseError(f"the noisy emulator's comparator oracle is validated at N = {MAX_VALIDATED_COMPARATOR_VALUES} "
                         f"only (its lowered round outgrows Aer's density matrix beyond); {n_values:,} values were "
                         "given: run the comparator on a density-matrix backend, or pass unvalidated=True")
    if n_values > MAX_VALIDATED_VALUES and not unvalidated:
        raise NoiseError(f"the noisy emulator is within 0.05 TV of Aer's density matrix up to {MAX_VALIDATED_VALUES} "
                         f"values; {n_values:,} were given, where spot checks miss by up to 0.06, so it does not guess "
                         "(NoisyRounds(..., unvalidated=True) accepts up to "
                         f"{MAX_NOISY_EMULATED_VALUES} for studies that say so)")


def max_iterations(n_index: int) -> int:
    """ceil(sqrt(2^n)): no qfp method runs more Grover iterations in a round (BBHT caps m at sqrt(2^n);
    the paper's k = floor(pi/4 sqrt(2^n / M)) is below it); the emulator was validated up to here."""
    return math.ceil(math.sqrt(2**n_index))


class _Frame:
    """Pauli bookkeeping for n index qubits: each Q's (x, z) masks in the transform's layout."""

    def __init__(self, n: int):
        self.n = n
        codes = np.arange(4**n)
        self.xq = np.zeros(4**n, np.uint64)
        self.zq = np.zeros(4**n, np.uint64)
        for q in range(n):
            c = (codes >> (2 * q)) & 3
            self.xq |= ((c >> 1) & 1).astype(np.uint64) << np.uint64(q)
            self.zq |= (c & 1).astype(np.uint64) << np.uint64(q)

    def eigenvalues(self, locations) -> np.ndarray:
        """Pauli-channel eigenvalues lambda(Q) = prod over locations of sum_P w_P (-1)^<P, Q>."""
        lam = np.ones(4**self.n)
        groups: dict[tuple, int] = {}
        for loc in locations:
            sig = tuple(sorted((k, round(w, 15)) for k, w in loc.items() if abs(w) > 1e-15))
            if sig and sig != (((0, 0), 1.0),):
                groups[sig] = groups.get(sig, 0) + 1
        for sig, count in groups.items():
            f = np.zeros(4**self.n)
            for (x, z), w in sig:
                odd = np.bitwise_count((np.uint64(x) & self.zq) ^ (np.uint64(z) & self.xq)) & 1
                f += w * (1.0 - 2.0 * odd)
            lam *= f**count
        return lam

    def coherent(self, terms: dict) -> list[tuple[int, int, np.ndarray]]:
        """Off-diagonal first-order terms sum c P rho P'^dagger, grouped by the X parts (x, x') of P and
        P': [(x, x', G)] with (P rho P'^dagger)[i, j] summed = (G * rho)[i ^ x, j ^ x'] (G: 2^n x 2^n)."""
        d = 2**self.n
        k = np.arange(d, dtype=np.uint64)
        groups: dict[tuple[int, int], list] = {}
        for ((x, z), (x2, z2)), c in terms.items():
            groups.setdefault((x, x2), []).append((z, z2, c * 1j ** _ny(x, z) * (-1j) ** _ny(x2, z2)))
        out = []
        for (x, x2), rows in groups.items():
            zs = sorted({r[0] for r in rows})
            z2s = sorted({r[1] for r in rows})
            cm = np.zeros((len(zs), len(z2s)), complex)
            for z, z2, c in rows:
                cm[zs.index(z), z2s.index(z2)] += c
            s1 = 1.0 - 2.0 * (np.bitwise_count(k[None, :] & np.array(zs, np.uint64)[:, None]) & 1)
            s2 = 1.0 - 2.0 * (np.bitwise_count(k[None, :] & np.array(z2s, np.uint64)[:, None]) & 1)
            out.append((x, x2, s1.T @ cm @ s2))
        return out


def _ny(x: int, z: int) -> int:
    return (x & z).bit_count() % 4


def _apply_coherent(rho: np.ndarray, terms, n: int) -> np.ndarray:
    """sum over terms of (G * rho) with rows XOR-ed by x and columns by x' (see _Frame.coherent)."""
    out = np.zeros_like(rho)
    for x, x2, g in terms:
        m = (g * rho).reshape((2,) * (2 * n))
        # XOR of the row (column) index by x: reverse the axes of its set bits (qubit q = axis n-1-q)
        axes = [n - 1 - q for q in range(n) if x >> q & 1] + [2 * n - 1 - q for q in range(n) if x2 >> q & 1]
        out += (np.flip(m, axis=axes) if axes else m).reshape(rho.shape)
    return out


def _noisy(rho: np.ndarray, block, n: int) -> np.ndarray:
    """A block's noise after its ideal action: the first-order coherent part, then the twirled channel of
    every location (which also damps the coherent part by the other locations' errors)."""
    lam, coh = block
    return _apply_pauli_channel(rho + _apply_coherent(rho, coh, n), lam, n)


def _apply_pauli_channel(rho: np.ndarray, lam: np.ndarray, n: int) -> np.ndarray:
    """rho -> sum_Q lambda(Q) r_Q P_Q / 2^n (rho: 2^n x 2^n, qubit q = bit q)."""
    return _on_qubit_pairs(rho, n, lambda t: _per_axis(_per_axis(t, _T, n) * lam, _T_INV, n))


def _on_qubit_pairs(rho: np.ndarray, n: int, f) -> np.ndarray:
    """``f`` applied to rho flattened with each qubit's (row bit, column bit) as one base-4 digit (qubit n-1
    first), and the result put back in rho's layout."""
    inter = [a for k in range(n) for a in (k, n + k)]
    t = f(np.ascontiguousarray(rho.reshape((2,) * (2 * n)).transpose(inter)).reshape(-1))
    return t.reshape((2,) * (2 * n)).transpose(np.argsort(inter)).reshape(2**n, 2**n)


def _per_axis(t: np.ndarray, mat, n: int) -> np.ndarray:
    """A 4 x 4 matrix on every base-4 digit of the flat index of ``t`` (length 4^n); ``mat`` is one
    matrix for all or a list, item k for digit k (digit k = qubit n-1-k)."""
    for ax in range(n):
        m = mat[ax] if isinstance(mat, list) else mat
        t = np.matmul(m, t.reshape(4**ax, 4, 4 ** (n - ax - 1))).reshape(-1)
    return t


def _kraus(ch: Channel) -> list[np.ndarray]:
    if ch.kind == "depolarizing":
        return [math.sqrt(1 - ch.p) * _P[0]] + [math.sqrt(ch.p / 3) * _P[i] for i in (2, 3, 1)]
    if ch.kind == "amplitude_damping":
        return [np.diag([1.0, math.sqrt(1 - ch.p)]), np.array([[0.0, math.sqrt(ch.p)], [0.0, 0.0]])]
    return [np.diag([1.0, math.sqrt(1 - ch.p)]), np.diag([0.0, math.sqrt(ch.p)])]


def local_superops(noise: NoiseModel, ops, n: int) -> list[np.ndarray]:
    """Exact noise of a layer of 1-qubit gates on the index qubits: per qubit q, the 4 x 4 superoperator
    on vec(rho_q) (index 2a + b for rho[a, b]) of every channel after its gate, in order."""
    sup = [np.eye(4, dtype=complex) for _ in range(n)]
    for op in ops:
        if len(op.qubits) != 1:
            raise NoiseError(f"a local layer takes 1-qubit gates; {op.name} acts on {op.qubits}")
        q = op.qubits[0]
        for ch in noise.channels(op):
            sup[q] = sum(np.kron(k, k.conj()) for k in _kraus(ch)) @ sup[q]
    return sup[::-1]  # digit k of the interleaved index is qubit n-1-k


def _apply_local(rho: np.ndarray, sups: list[np.ndarray], n: int) -> np.ndarray:
    """Each qubit's 4 x 4 superoperator (:func:`local_superops`) on rho."""
    return _on_qubit_pairs(rho, n, lambda t: _per_axis(t, sups, n))


class NoisyRounds:
    """Outcome distributions of Grover rounds over ``n_values`` values under ``noise`` (all-to-all).

    ``distributions(marked, k_max, threshold)`` -> (probabilities, unmodeled): probabilities[k] is
    P(outcome) after k iterations, readout included (outcome = the measured index, 2^n of them);
    unmodeled[k] is the probability that some error left an ancilla flipped at the end of a block,
    the one error the model drops (it bounds how far the model can be off). Block channels are built
    once; the distributions of the last :attr:`cache_size` marked sets are kept.
    """

    cache_size = 4096

    def __init__(self, noise: NoiseModel, n_values: int, *, oracle: str = "marked", values=None,
                 bits: int | None = None, unvalidated: bool = False):
        check_emulable(noise, n_values, unvalidated, oracle)
        if n_values < 2:
            raise NoiseError("noisy rounds need at least 2 values")
        self.noise, self.oracle, self.n_values = noise, oracle, n_values
        self.n = n = index_qubits(n_values)
        self.frame = _Frame(n)
        idx = tuple(range(n))
        self._walsh = np.ones((1, 1))
        for _ in range(n):
            self._walsh = np.kron(self._walsh, GATES["H"].unitary())
        # blocks: an H layer, an X layer, the multi-controlled Z with every control 1 (oracle and
        # diffusion alike: diffusion = H X MCZ X H), and X on one qubit (the oracle's open controls)
        self._h = local_superops(noise, superposition_ops(idx), n)  # 1-qubit layers: exact, no frame
        self._xs = local_superops(noise, [make_op("X", q) for q in idx], n)
        self._core = self._block(marked_phase_ops(idx, np.array([2**n - 1])))
        if oracle == "marked":
            self._x = [self._block([make_op("X", q)]) for q in idx]
        elif oracle == "comparator":
            if values is None:
                raise NoiseError("the comparator oracle's noise depends on the values: pass values=")
            self.values = np.asarray(values, dtype=float)
            self.q = quantize(self.values, bits)
            self._cmp: dict[int, tuple[np.ndarray, float]] = {}
        else:
            raise NoiseError(f"unknown oracle style {oracle!r}; allowed: ('marked', 'comparator')")
        self._cache: OrderedDict = OrderedDict()

    def _block(self, ops, num_qubits: int | None = None) -> tuple[np.ndarray, list]:
        c = lower_for_noise(Circuit(num_qubits or self.n, tuple(ops)))
        if c.num_qubits > self.noise.num_qubits:
            raise NoiseError(f"the lowered block needs {c.num_qubits} qubits; noise model {self.noise.name!r} has "
                             f"{self.noise.num_qubits} (uniform_noise(..., num_qubits=...) sets it)")
        locations, coherent = block_errors(c, self.noise, self.n)
        return self.frame.eigenvalues(locations), self.frame.coherent(coherent)

    def _oracle(self, marked: np.ndarray, threshold) -> tuple[np.ndarray, list]:
        if self.oracle == "comparator":
            code = int(self.q.threshold_code(threshold))
            if code not in self._cmp:
                oc = marking_oracle(self.values, threshold, oracle="comparator", bits=self.q.bits)
                self._cmp[code] = self._block(oc.ops, oc.num_qubits)
            return self._cmp[code]
        lam = self._core[0] ** marked.size
        for q in range(self.n):  # X pairs opening the controls (and the target) where the index bit is 0
            zeros = int(np.count_nonzero(((marked >> q) & 1) == 0))
            if zeros:
                lam = lam * self._x[q][0] ** (2 * zeros)
        # the core's coherent terms once per marked index, conjugated by its X pattern b: G[k ^ b, l ^ b]
        k = np.arange(2**self.n)
        flips = [int(b) for b in (~marked) & (2**self.n - 1)]
        coh = [(x, x2, sum(g[np.ix_(k ^ b, k ^ b)] for b in flips)) for x, x2, g in self._core[1]]
        return lam, coh

    def distributions(self, marked, k_max: int, threshold=None) -> np.ndarray:
        marked = np.asarray(marked, dtype=np.int64)
        if not 0 <= k_max <= max_iterations(self.n):
            raise NoiseError(f"k_max={k_max} iterations; the noisy emulator runs 0..{max_iterations(self.n)} "
                             f"(ceil(sqrt(2^n)), n = {self.n}), the most any qfp method uses and what it was "
                             "validated on")
        key = (tuple(marked.tolist()), int(self.q.threshold_code(threshold)) if self.oracle == "comparator" else None)
        hit = self._cache.get(key)
        if hit is not None and hit.shape[0] > k_max:
            self._cache.move_to_end(key)
            return hit[: k_max + 1]
        n, d = self.n, 2**self.n
        orc = self._oracle(marked, threshold)
        sign = np.ones(d)
        sign[marked] = -1.0
        phase = np.outer(sign, sign)
        rho = np.zeros((d, d), complex)
        rho[0, 0] = 1.0
        w = self._walsh
        core = np.ones(d)
        core[-1] = -1.0
        core = np.outer(core, core)
        rho = _apply_local(w @ rho @ w, self._h, n)
        rows = [self._readout(rho)]
        for _ in range(k_max):
            rho = _noisy(rho * phase, orc, n)
            rho = _apply_local(w @ rho @ w, self._h, n)  # the diffusion H X MCZ X H, block by block
            rho = _apply_local(rho[::-1, ::-1], self._xs, n)  # X on every qubit: index i -> 2^n - 1 - i
            rho = _noisy(rho * core, self._core, n)
            rho = _apply_local(rho[::-1, ::-1], self._xs, n)
            rho = _apply_local(w @ rho @ w, self._h, n)
            rows.append(self._readout(rho))
        out = np.array(rows)
        self._cache[key] = out
        if len(self._cache) > self.cache_size:
            self._cache.popitem(last=False)
        return out

    def _readout(self, rho: np.ndarray) -> np.ndarray:
        p = read_out(np.clip(np.real(np.diagonal(rho)), 0.0, None), self.noise)
        return p / p.sum()


def read_out(probs: np.ndarray, noise: NoiseModel) -> np.ndarray:
    """P(read i) from P(index i) over n qubits (qubit q = bit q of i), each qubit's readout confusion."""
    n = int(probs.size).bit_length() - 1
    p = np.asarray(probs, dtype=float).reshape((2,) * n)
    for q in range(n):
        ax = n - 1 - q
        p = np.moveaxis(np.tensordot(p, confusion(noise, q), axes=([ax], [0])), -1, ax)
    return p.reshape(-1)
