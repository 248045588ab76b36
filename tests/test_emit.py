"""Emitting the same IR gives the same unitary in every SDK, computed by each SDK itself."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from qfp_quantum import (
    Circuit,
    EmitError,
    emit,
    gate_counts,
    grover_round,
    lower,
    make_op,
    marking_oracle,
    qiskit_counts,
    sdk_unitary,
    unitary,
)
from qfp_quantum.counts import braket_counts, cirq_counts
from qfp_quantum.library import diffusion_ops

SDKS = ["cirq", "qiskit", "braket", "qasm3", "qasm3-braket"]  # qasm3*: parsed back by Qiskit / Braket
ONE = ["H", "X", "Y", "Z", "S", "SDG", "T", "TDG"]


def _same(a, b):
    ph = np.vdot(a.ravel(), b.ravel())
    return abs(ph) > 1e-9 and np.allclose(a * (ph / abs(ph)), b, atol=1e-8)


@st.composite
def random_circuits(draw, max_qubits=5, max_ops=25):
    n = draw(st.integers(1, max_qubits))
    ops = []
    for _ in range(draw(st.integers(0, max_ops))):
        kind = draw(st.sampled_from(["one", "rz", "two", "ccx", "mc"] if n >= 3 else ["one", "rz", "two"] if n == 2
                                    else ["one", "rz"]))
        qs = draw(st.permutations(range(n)))
        if kind == "one":
            ops.append(make_op(draw(st.sampled_from(ONE)), qs[0]))
        elif kind == "rz":
            ops.append(make_op("RZ", qs[0], params=(draw(st.floats(-7, 7, allow_nan=False)),)))
        elif kind == "two":
            ops.append(make_op(draw(st.sampled_from(["CX", "CZ", "SWAP"])), (qs[0], qs[1])))
        elif kind == "ccx":
            ops.append(make_op("CCX", (qs[0], qs[1], qs[2])))
        else:
            k = draw(st.integers(1, n - 1))
            vals = draw(st.lists(st.integers(0, 1), min_size=k, max_size=k))
            ops.append(make_op(draw(st.sampled_from(["MCX", "MCZ"])), qs[k], qs[:k], vals))
    return Circuit(n, tuple(ops))


@given(random_circuits())
@settings(max_examples=40, deadline=None)
def test_random_circuits_same_unitary_in_every_sdk(circuit):
    ref = unitary(circuit)
    for sdk in SDKS:
        assert _same(sdk_unitary(circuit, sdk), ref), sdk


def _builders():
    v = [3.0, 1.0, 4.0, 1.0, 5.0]
    return {
        "superposition+diffusion": Circuit(3, tuple(make_op("H", q) for q in range(3)) + tuple(diffusion_ops((0, 1, 2)))),
        "marked-oracle": marking_oracle(v, 3.5, oracle="marked"),
        "comparator-oracle": marking_oracle([3.0, 1.0, 2.0], 2.5, oracle="comparator"),
        "grover-marked": grover_round(v, 3.5, 2, measure=False),
        "grover-comparator": grover_round([3.0, 1.0, 2.0], 2.5, 1, oracle="comparator", measure=False),
        "grover-comparator-textbook": grover_round([3.0, 1.0, 2.0], 2.5, 1, oracle="comparator", comparator="textbook",
                                                   measure=False),
        "grover-comparator-qroam": grover_round([3.0, 1.0, 2.0], 2.5, 1, oracle="comparator", qroam_block=2,
                                                measure=False),
        "grover-marked-lowered": lower(grover_round(v + [0.0, 9.0, 2.0], 3.5, 1, measure=False),
                                       strategy="clean-ancilla", basis="paper"),
    }


@pytest.mark.parametrize("name", list(_builders()))
@pytest.mark.parametrize("sdk", SDKS)
def test_every_builder_same_unitary(name, sdk):
    c = _builders()[name]
    assert c.num_qubits <= 12
    assert _same(sdk_unitary(c, sdk), unitary(c))


def test_qasm3_dialects():
    c = _builders()["grover-marked"]
    std, brk = emit(c, "qasm3"), emit(c, "qasm3-braket")
    assert 'include "stdgates.inc"' in std and "include" not in brk
    assert "negctrl" in std and "ctrl" in brk


def test_measured_round_emits_everywhere():
    c = grover_round([3.0, 1.0, 4.0, 1.0], 2.0, 1)
    assert emit(c, "qiskit").num_clbits == 2
    assert len(emit(c, "cirq").all_measurement_key_names()) == 2
    assert "measure" in emit(c, "qasm3")
    zeros = sum(v == 0 for op in c.ops for v in op.control_values)
    assert len(emit(c, "braket").instructions) == len(c.ops) + 2 * zeros


def test_feed_forward_is_refused_by_braket_and_kept_elsewhere():
    c = lower(grover_round([3.0, 1.0, 4.0, 1.0, 0.0, 2.0, 8.0, 9.0], 2.0, 1), strategy="logical-and", basis="paper")
    assert any(op.condition is not None for op in c.ops)
    with pytest.raises(EmitError, match="target 'braket' cannot express op .*MEAS_X"):
        emit(c, "braket")
    assert "if (c[" in emit(c, "qasm3")
    qc = emit(c, "qiskit")
    assert any(inst.operation.name == "if_else" for inst in qc.data)
    import cirq

    assert any(isinstance(op, cirq.ClassicallyControlledOperation) for op in emit(c, "cirq").all_operations())


def test_conditioned_op_refused_by_braket():
    c = Circuit(2, (make_op("MEAS_Z", 0, clbit=0), make_op("X", 1, condition=0)), num_clbits=1)
    with pytest.raises(EmitError, match="target 'braket' cannot express op 1 .*conditioned on clbit 0"):
        emit(c, "braket")


def test_reset_refused_by_braket():
    with pytest.raises(EmitError, match="no reset"):
        emit(Circuit(1, (make_op("PREP_Z", 0),)), "braket")


def test_unknown_target():
    with pytest.raises(EmitError, match="unknown emit target 'pennylane'"):
        emit(Circuit(1), "pennylane")


def test_t_counts_beat_qiskit_transpile():
    """Quarter of N = 64 marked: qfp's logical-AND lowering vs Qiskit's transpile to Clifford+T (O3)."""
    rng = np.random.default_rng(0)
    v = rng.normal(size=64)
    c = grover_round(v, float(np.quantile(v, 0.25)), 1, oracle="marked")
    ours = gate_counts(c, basis="clifford+t", strategy="logical-and")
    theirs = qiskit_counts(c, optimization_level=3)
    assert theirs.t_count >= 100 * ours.t_count
    assert ours.cnot_count < theirs.cnot_count


@given(st.integers(5, 200), st.integers(1, 6), st.integers(1, 3))
@settings(max_examples=40, deadline=None)
def test_marked_round_counts_follow_the_construction(n_values, marked, iterations):
    """Per iteration, M + 1 MCZs of n - 1 controls (M oracle terms and the diffusion); the logical-AND
    lowering spends n - 2 ANDs on each (4 T, 6 CX) and uncomputes them with 0 T; the paper basis
    writes each CZ (one per MCZ, one per uncomputed AND) as H CX H. Clean ancillas: 2(n-1) - 3 Toffolis
    of 7 T per MCZ."""
    marked = min(marked, n_values - 1)
    c = grover_round(np.arange(n_values, dtype=float), marked - 0.5, iterations)
    n = int(np.ceil(np.log2(n_values)))
    mcz = iterations * (marked + 1)
    assert gate_counts(c, basis=None).gates["MCZ"] == mcz
    ct = gate_counts(c, basis="clifford+t")
    assert (ct.t_count, ct.cnot_count) == (mcz * 4 * (n - 2), mcz * 6 * (n - 2))
    paper = gate_counts(c, basis="paper")
    assert "TDG" not in paper.gates and "SDG" not in paper.gates  # counted as T, S
    assert paper.gates["T"] == paper.t_count == ct.t_count
    assert paper.cnot_count == mcz * (7 * (n - 2) + 1)
    assert gate_counts(c, basis="clifford+t", strategy="clean-ancilla").t_count == mcz * 7 * (2 * (n - 1) - 3)


@pytest.mark.parametrize("n_values", [6, 8, 16, 40])
def test_qfp_counts_equal_qiskits_count_of_the_same_lowered_circuit(n_values):
    """An independent counter: Qiskit's count_ops of the emitted clean-ancilla Clifford+T circuit."""
    c = grover_round(np.arange(n_values, dtype=float), 2.5, 1, oracle="comparator")
    low = lower(c, strategy="clean-ancilla", basis="clifford+t")
    ours = gate_counts(c, basis="clifford+t", strategy="clean-ancilla")
    theirs = emit(low, "qiskit").count_ops()
    assert ours.t_count == theirs.get("t", 0) + theirs.get("tdg", 0)
    assert ours.cnot_count == theirs.get("cx", 0)
    assert ours.depth == emit(low, "qiskit").depth()


def test_sdk_count_views_follow_the_emitted_circuit():
    c = grover_round([3.0, 1.0, 4.0, 1.0, 5.0, 9.0, 2.0, 6.0], 2.5, 1)
    # Braket writes each open control as an X pair around the gate, everything else 1:1.
    zeros = sum(v == 0 for op in c.ops for v in op.control_values)
    ir = c.count_ops()
    assert braket_counts(c).gates == {"h": ir["H"], "x": ir["X"] + 2 * zeros, "c2-z": ir["MCZ"], "measure": ir["MEAS_Z"]}
    # Cirq's CZ gateset: a ladder of k CX on distinct pairs is k two-qubit gates.
    ladder = Circuit(5, tuple(make_op("CX", (q, q + 1)) for q in range(4)))
    assert cirq_counts(ladder).cnot_count == 4


@given(random_circuits())
@settings(max_examples=20, deadline=None)
def test_qiskit_simulator_native_form_same_unitary(circuit):
    from qiskit.quantum_info import Operator

    from qfp_quantum.emit.to_qiskit import to_qiskit

    assert _same(Operator(to_qiskit(circuit, simulator_native=True)).data, unitary(circuit))


def _qasm_programs():
    """Every builder, a lowered round with feed-forward, and a measured comparator round."""
    out = dict(_builders())
    out["lowered-feed-forward"] = lower(grover_round([3.0, 1.0, 4.0, 1.0, 0.0, 2.0, 8.0, 9.0], 2.0, 1),
                                        strategy="logical-and", basis="paper")
    out["measured-comparator"] = grover_round([3.0, 1.0, 2.0, 0.5, 7.0], 2.5, 1, oracle="comparator")
    out["measured-uncompute"] = grover_round([3.0, 1.0, 2.0, 0.5, 7.0], 2.5, 1, oracle="comparator", uncompute="measure")
    out["measured-qroam"] = grover_round([3.0, 1.0, 2.0, 0.5, 7.0], 2.5, 2, oracle="comparator", uncompute="measure",
                                         qroam_block=4)
    return out


@pytest.mark.parametrize("name", list(_qasm_programs()))
@pytest.mark.parametrize("target", ["qasm3", "qasm3-braket"])
def test_third_party_parsers_accept_every_program(name, target):
    """openqasm3's reference parser takes both forms; pyqasm's semantic analyser takes the h-mcx-h form
    (it refuses ctrl(k) @ z for k >= 2, valid OpenQASM 3 as that is)."""
    import openqasm3
    import pyqasm

    c = _qasm_programs()[name]
    for form in ("ctrl", "h-mcx-h"):
        openqasm3.parse(emit(c, target, mcz=form))
    pyqasm.loads(emit(c, target, mcz="h-mcx-h")).validate()


@given(random_circuits())
@settings(max_examples=25, deadline=None)
def test_h_mcx_h_form_is_the_same_unitary_and_pyqasm_reads_it(circuit):
    import pyqasm
    from qiskit.qasm3 import loads
    from qiskit.quantum_info import Operator

    text = emit(circuit, "qasm3", mcz="h-mcx-h")
    assert "@ z" not in text.replace("ctrl @ z", "")  # no multi-controlled Z left
    pyqasm.loads(text).validate()
    assert _same(Operator(loads(text)).data, unitary(circuit))


def test_emit_options_are_checked():
    c = grover_round([3.0, 1.0, 4.0, 1.0], 2.0, 1)
    with pytest.raises(EmitError, match=r"unknown multi-controlled Z form 'hzh'; allowed: \('ctrl', 'h-mcx-h'\)"):
        emit(c, "qasm3", mcz="hzh")
    with pytest.raises(EmitError, match=r"target 'cirq' takes no option\(s\) \['mcz'\]; allowed: none"):
        emit(c, "cirq", mcz="h-mcx-h")
