"""The gate table is the one place a gate is declared: a gate added there alone works everywhere."""

import numpy as np
import pytest

from qfp_quantum import (
    Circuit,
    GateError,
    emit,
    gate_counts,
    lower,
    make_op,
    sdk_unitary,
    simulate,
    unitary,
)
from qfp_quantum.counts import t_count
from qfp_quantum.gates import GATES, GateDef, register, unregister
from qfp_quantum.sim import basis_simulate

SDKS = ["cirq", "qiskit", "braket", "qasm3", "qasm3-braket"]


def _ry(params):
    (theta,) = params
    c, s = np.cos(theta / 2), np.sin(theta / 2)
    return np.array([[c, -s], [s, c]])


#: iSWAP (symmetric in its two qubits) and its adjoint.
ISWAP = np.array([[1, 0, 0, 0], [0, 0, 1j, 0], [0, 1j, 0, 0], [0, 0, 0, 1]])


@pytest.fixture
def new_gates():
    """RY (one angle) and iSWAP (two qubits, not its own inverse: ISWAP_DG is declared beside it, spelled
    only where an SDK has it), one register() call each."""
    added = [register(GateDef("RY", 1, _ry, params=1, t_cost=None, cirq="ry", qiskit="RYGate", braket="Ry",
                              qasm3="ry", qasm3_braket="ry")),
             register(GateDef("ISWAP", 2, lambda p: ISWAP, inverse="ISWAP_DG", t_cost=None, cirq="ISWAP",
                              qiskit="iSwapGate", braket="ISwap", qasm3=None, qasm3_braket="iswap")),
             register(GateDef("ISWAP_DG", 2, lambda p: ISWAP.conj().T, inverse="ISWAP", t_cost=None, cirq="ISWAP**-1"))]
    yield added
    for g in added:
        unregister(g.name)


def _equal_up_to_phase(a, b):
    ph = np.vdot(a.ravel(), b.ravel())
    return abs(ph) > 1e-9 and np.allclose(a * (ph / abs(ph)), b, atol=1e-9)


def test_a_gate_added_to_the_table_alone_works_in_every_layer(new_gates):
    c = Circuit(3, (make_op("H", 0), make_op("RY", 1, params=(0.7,)), make_op("CX", (0, 2)),
                    make_op("RY", 2, params=(-1.9,)), make_op("ISWAP", (1, 2))))
    ref = unitary(c)
    # The reference simulator against a matrix built here by hand (independent of sim.py).
    ry = lambda t: _ry((t,))  # noqa: E731
    eye = np.eye(2)
    h = np.array([[1, 1], [1, -1]]) / np.sqrt(2)
    kron = lambda a, b, c_: np.kron(c_, np.kron(b, a))  # noqa: E731  (qubit 0 least significant)
    cx02 = np.zeros((8, 8))
    for i in range(8):
        cx02[i ^ (4 if i & 1 else 0), i] = 1
    iswap12 = np.kron(ISWAP, eye)
    expect = iswap12 @ kron(eye, eye, ry(-1.9)) @ cx02 @ kron(eye, ry(0.7), eye) @ kron(h, eye, eye)
    assert np.allclose(ref, expect)
    for sdk in SDKS:
        if sdk == "qasm3":  # this entry gives no stdgates spelling: emit refuses, naming why
            with pytest.raises(Exception, match="no spelling of it for this target"):
                emit(c, sdk)
            continue
        assert _equal_up_to_phase(sdk_unitary(c, sdk), ref), sdk
    # The inverse from the table: angles negated, ISWAP -> ISWAP_DG (which Cirq alone spells).
    body = Circuit(3, c.ops[1:])
    assert np.allclose(unitary(body.inverse()) @ unitary(body), np.eye(8))
    assert _equal_up_to_phase(sdk_unitary(body.inverse(), "cirq"), unitary(body.inverse()))
    with pytest.raises(Exception, match="ISWAP_DG.*no spelling of it for this target"):
        emit(body.inverse(), "qiskit")
    # Counts and lowering pass it through; a T count is refused (it has no exact Clifford+T cost).
    assert gate_counts(c, basis=None).gates["RY"] == 2
    assert lower(c, basis=None).ops == c.ops
    with pytest.raises(GateError, match="gates \\['ISWAP', 'RY'\\] are not in basis 'paper'"):
        lower(c, basis="paper")
    with pytest.raises(GateError, match="RY has no exact Clifford\\+T cost"):
        t_count(c)
    psi, _ = simulate(c)
    assert np.allclose(psi, ref[:, 0])


def test_table_drives_t_counts_of_unlowered_circuits():
    """t_count from the table's costs equals the count after lowering, for Toffolis and ANDs."""
    c = Circuit(4, (make_op("CCX", (0, 1, 2)), make_op("T", 3), make_op("AND", (0, 1, 3)),
                    make_op("AND_DAG", (0, 1, 3))))
    assert t_count(c) == 7 + 1 + 4 + 0 == gate_counts(c, basis="clifford+t").t_count


def test_rz_is_in_the_table_for_noise_and_devices():
    c = Circuit(1, (make_op("RZ", 0, params=(0.25,)),))
    np.testing.assert_allclose(unitary(c), np.diag([np.exp(-0.125j), np.exp(0.125j)]))
    assert "rz(0.25) q[0];" in emit(c, "qasm3")


def test_basis_simulator_reads_diagonal_and_controlled_forms_from_the_table():
    c = Circuit(3, (make_op("X", 0), make_op("RZ", 0, params=(1.0,)), make_op("CCX", (0, 1, 2)),
                    make_op("MCX", 1, (0, 2), (1, 0))))
    x = np.arange(8)
    out = basis_simulate(c, x)
    ref = []
    for i in x:
        b = [(i >> k) & 1 for k in range(3)]
        b[0] ^= 1
        b[2] ^= b[0] & b[1]
        b[1] ^= b[0] & (1 - b[2])
        ref.append(b[0] + 2 * b[1] + 4 * b[2])
    assert out.tolist() == ref
    with pytest.raises(GateError, match="reversible gates only; op 0 is H"):
        basis_simulate(Circuit(1, (make_op("H", 0),)), x[:2])


@pytest.mark.parametrize("bad,match", [
    (lambda: register(GateDef("X", 1, lambda p: np.eye(2))), "already in the table"),
    (lambda: register(GateDef("my gate", 1, lambda p: np.eye(2))), "upper-case"),
    (lambda: GateDef("FOO", 1), "needs a matrix"),
    (lambda: GateDef("SX", 1, lambda p: np.array([[1 + 1j, 1 - 1j], [1 - 1j, 1 + 1j]]) / 2), "not its own inverse"),
    (lambda: unregister("CX"), "one of qfp's own"),
    (lambda: make_op("RZ", 0), r"takes 1 finite parameter\(s\) \(rad\), got \(\)"),
    (lambda: make_op("RZ", 0, params=(float("nan"),)), "finite parameter"),
    (lambda: make_op("H", 0, params=(1.0,)), r"takes 0 finite parameter"),
    (lambda: make_op("CX", (1, 2), (0,)), r"only \['MCX', 'MCZ'\] take controls"),
])
def test_table_errors(bad, match):
    with pytest.raises(GateError, match=match):
        bad()
    assert set(GATES) >= {"H", "CX", "RZ", "MCX"}
