"""Reference simulators in numpy, the ground truth for tests.

- :func:`simulate`: state vector for small circuits (<= 20 qubits), with mid-circuit
  measurement, preparation and feed-forward; outcomes sampled from ``seed`` or forced.
- :func:`unitary`: the full unitary of a unitary circuit (<= 12 qubits).
- :func:`basis_simulate`: reversible circuits (X, CX, CCX, MCX, SWAP, AND, AND_DAG) on many
  basis states at once, as bit arrays: checks an oracle on every index for N up to 2^12 and more.
Index convention everywhere: qubit q is bit q of the basis-state index (qubit 0 least significant).
"""

from __future__ import annotations

import numpy as np

from .errors import CapacityError, GateError
from .gates import GATES
from .ir import Circuit, Op

MAX_SV_QUBITS = 20
MAX_UNITARY_QUBITS = 12
_H = GATES["H"].unitary()


def _apply_1q(psi: np.ndarray, n: int, q: int, m: np.ndarray, ctrl=(), cval=()) -> np.ndarray:
    """psi has shape (2,)*n with axis n-1-q for qubit q (so that reshape(-1) is the index order)."""
    psi = psi.copy()
    idx = [slice(None)] * n
    for c, v in zip(ctrl, cval):
        idx[n - 1 - c] = v
    sub = psi[tuple(idx)]
    # Axis of the target inside sub: axes of controls were removed.
    ax = (n - 1 - q) - sum(1 for c in ctrl if (n - 1 - c) < (n - 1 - q))
    sub = np.moveaxis(np.tensordot(m, np.moveaxis(sub, ax, 0), axes=(1, 0)), 0, ax)
    psi[tuple(idx)] = sub
    return psi


def _apply_k(psi: np.ndarray, n: int, targets: tuple[int, ...], m: np.ndarray) -> np.ndarray:
    """A k-target matrix (target 0 = least significant bit of its index) on qubit axes."""
    k = len(targets)
    axes = [n - 1 - q for q in reversed(targets)]  # the matrix's most significant target first
    out = np.tensordot(m.reshape((2,) * (2 * k)), psi, axes=(list(range(k, 2 * k)), axes))
    return np.moveaxis(out, list(range(k)), axes)


def apply_op(psi: np.ndarray, n: int, op: Op) -> np.ndarray:
    """Apply one unitary op to a tensor whose first n axes are qubits (any trailing axes are a batch)."""
    g = GATES[op.name]
    if not g.is_unitary:
        raise GateError(f"{op.name} is not a unitary gate")
    if g.controlled is not None:  # fast path: a 1-qubit base under controls
        c, base = g.controlled
        ctrl = op.controls + op.targets[:c]
        vals = op.control_values + (1,) * c
        return _apply_1q(psi, n, op.targets[-1], GATES[base].unitary(), ctrl, vals)
    if g.targets == 1 and not op.controls:
        return _apply_1q(psi, n, op.targets[0], g.unitary(op.params))
    if op.controls:
        raise GateError(f"{op.name} has controls but no controlled form in the gate table")
    return _apply_k(psi, n, op.targets, g.unitary(op.params))


def _check_size(n: int, limit: int, what: str) -> None:
    if n > limit:
        need = 16 * 2 ** (2 * n if what == "unitary" else n)
        raise CapacityError(f"{what} of {n} qubits needs {need / 2**30:.1f} GiB; the reference simulator allows "
                            f"at most {limit} qubits")


def simulate(circuit: Circuit, *, initial: np.ndarray | int = 0, seed=None, forced: dict[int, int] | None = None):
    """Run the circuit once. Returns (state vector (2^n,), classical bits (num_clbits,) int array).

    ``forced`` maps op positions of measurements to the outcome to post-select (the state is
    renormalized); other outcomes are sampled from ``seed``.
    """
    n = circuit.num_qubits
    _check_size(n, MAX_SV_QUBITS, "state vector")
    rng = np.random.default_rng(seed)
    if isinstance(initial, int | np.integer):
        psi = np.zeros(2**n, dtype=complex)
        psi[int(initial)] = 1.0
    else:
        psi = np.asarray(initial, dtype=complex).copy()
    psi = psi.reshape((2,) * n)
    bits = np.zeros(circuit.num_clbits, dtype=np.int64)
    for k, op in enumerate(circuit.ops):
        if op.condition is not None and bits[op.condition] != 1:
            continue
        if not GATES[op.name].is_unitary:  # preparation or measurement
            psi = _nonunitary(psi, n, op, k, bits, rng, forced or {})
        else:
            psi = apply_op(psi, n, op)
    return psi.reshape(-1), bits


def _nonunitary(psi, n, op, k, bits, rng, forced):
    q = op.targets[0]
    g = GATES[op.name]
    if g.basis == "X":
        psi = _apply_1q(psi, n, q, _H)
    ax = n - 1 - q
    p1 = float(np.sum(np.abs(np.take(psi, 1, axis=ax)) ** 2))
    if g.kind == "measure":
        out = forced.get(k)
        if out is None:
            out = int(rng.random() < p1)
        p = p1 if out else 1 - p1
        if p < 1e-12:
            raise GateError(f"forced outcome {out} of op {k} has probability 0")
        keep = np.zeros(2)
        keep[out] = 1 / np.sqrt(p)
        psi = psi * keep.reshape([2 if i == ax else 1 for i in range(n)])
        bits[op.clbit] = out
    else:  # PREP: measure, then flip to |0> (or |+> after the H below)
        out = int(rng.random() < p1) if 1e-12 < p1 < 1 - 1e-12 else int(p1 > 0.5)
        p = p1 if out else 1 - p1
        sel = np.take(psi, out, axis=ax) / np.sqrt(p)
        psi = np.stack([sel, np.zeros_like(sel)], axis=ax)
    if g.basis == "X":
        psi = _apply_1q(psi, n, q, _H)
    return psi


def unitary(circuit: Circuit) -> np.ndarray:
    """The unitary; column j is the circuit applied to basis state j."""
    if not circuit.is_unitary:
        bad = next(op.name for op in circuit.ops if not op.is_unitary)
        raise GateError(f"circuit has non-unitary op {bad} (measurement, preparation or condition): no unitary")
    n = circuit.num_qubits
    _check_size(n, MAX_UNITARY_QUBITS, "unitary")
    dim = 2**n
    # Evolve all basis states at once: shape (2,)*n + (dim,); apply_op leaves the batch axis alone.
    psi = np.eye(dim, dtype=complex).reshape((2,) * n + (dim,))
    for op in circuit.ops:
        psi = apply_op(psi, n, op)
    return psi.reshape(dim, dim)


def basis_simulate(circuit: Circuit, inputs: np.ndarray) -> np.ndarray:
    """Classical simulation of a reversible circuit on basis states.

    inputs: (B,) integer basis-state indices. Returns (B,) output indices. Raises on any op
    that does not map basis states to basis states (H, T, measurement ...).
    """
    n = circuit.num_qubits
    x = np.asarray(inputs, dtype=np.int64)
    bits = ((x[:, None] >> np.arange(n)) & 1).astype(bool)  # (B, n)
    for k, op in enumerate(circuit.ops):
        nm, g = op.name, GATES[op.name]
        if nm == "AND" and np.any(bits[:, op.targets[2]]):
            raise GateError(f"op {k}: AND target qubit {op.targets[2]} is not |0> (logical-AND promise broken)")
        if nm == "AND_DAG" and np.any(bits[:, op.targets[2]] != (bits[:, op.targets[0]] & bits[:, op.targets[1]])):
            raise GateError(f"op {k}: AND_DAG target qubit {op.targets[2]} does not hold the AND (promise broken)")
        if op.condition is None and g.controlled is not None and g.controlled[1] == "X":
            c = g.controlled[0]
            on = np.ones(len(x), dtype=bool)
            for q, v in zip(op.controls + op.targets[:c], op.control_values + (1,) * c):
                on &= bits[:, q] == bool(v)
            bits[:, op.targets[-1]] ^= on
        elif nm == "SWAP":
            a, b = op.targets
            bits[:, [a, b]] = bits[:, [b, a]]
        elif op.condition is None and g.diagonal:
            continue  # diagonal: permutes nothing (phases are ignored by this simulator)
        else:
            raise GateError(f"basis_simulate handles reversible gates only; op {k} is {nm}")
    return (bits.astype(np.int64) << np.arange(n)).sum(axis=1)
