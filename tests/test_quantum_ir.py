"""IR, reference simulators, oracles and lowering, checked against independent references."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from qfp_quantum import (
    CapacityError,
    Circuit,
    CircuitBuilder,
    GateError,
    OracleError,
    basis_simulate,
    grover_round,
    lower,
    make_op,
    marking_oracle,
    min_bits,
    quantize,
    simulate,
    unitary,
)
from qfp_quantum.lower import and_clifford_t, ccx_clifford_t

values_lists = st.lists(st.integers(-8, 8), min_size=1, max_size=40).map(lambda xs: [float(x) for x in xs])


def _equal_up_to_phase(a, b):
    ph = np.vdot(a.ravel(), b.ravel())
    return abs(ph) > 1e-9 and np.allclose(a * (ph / abs(ph)), b, atol=1e-9)


def test_qubit_zero_is_least_significant():
    b = CircuitBuilder()
    b.add_register("q", 3)
    b.op("X", 0)
    u = unitary(b.build())
    assert np.argmax(np.abs(u[:, 0])) == 1  # |000> -> |001> = index 1


def test_known_gate_matrices():
    # CX with control 0, target 1 maps index 1 (q0=1) to index 3.
    u = unitary(Circuit(2, (make_op("CX", (0, 1)),)))
    assert np.argmax(np.abs(u[:, 1])) == 3
    s = unitary(Circuit(1, (make_op("S", 0), make_op("S", 0))))
    np.testing.assert_allclose(s, np.diag([1, -1]))
    t = unitary(Circuit(1, (make_op("T", 0), make_op("TDG", 0))))
    np.testing.assert_allclose(t, np.eye(2))


@given(values_lists, st.integers(-9, 9))
@settings(max_examples=80, deadline=None)
def test_oracles_mark_exactly_below_threshold(values, threshold):
    """Flip form checked on every index by the basis-state simulator, ancillas clean."""
    for style in ("marked", "comparator"):
        c = marking_oracle(values, threshold, oracle=style, phase=False)
        n = c.register("idx").size
        flag = c.register("flag").start
        out = basis_simulate(c, np.arange(2**n))
        marked = np.zeros(2**n, dtype=np.int64)
        marked[: len(values)] = np.asarray(values) < threshold
        np.testing.assert_array_equal(out, np.arange(2**n) + (marked << flag), err_msg=style)


def test_comparator_oracle_on_4096_indices():
    rng = np.random.default_rng(7)
    values = rng.normal(size=4096).round(2)
    t = float(np.quantile(values, 0.3))
    c = marking_oracle(values, t, oracle="comparator", phase=False)
    n = c.register("idx").size
    out = basis_simulate(c, np.arange(2**n))
    flag = c.register("flag").start
    np.testing.assert_array_equal(out >> flag, (values < t).astype(np.int64))
    np.testing.assert_array_equal(out & (2**n - 1), np.arange(2**n))


@given(values_lists, st.integers(-9, 9))
@settings(max_examples=25, deadline=None)
def test_phase_oracles_flip_sign_of_marked(values, threshold):
    values = values[:6]
    for style in ("marked", "comparator"):
        c = marking_oracle(values, threshold, oracle=style, phase=True)
        n = c.register("idx").size
        for i in range(2**n):
            psi, _ = simulate(c, initial=i)
            expect = -1.0 if i < len(values) and values[i] < threshold else 1.0
            assert psi[i] == pytest.approx(expect), (style, i)


@pytest.mark.parametrize("n_values,marked", [(4, 1), (8, 2), (16, 1), (13, 3), (32, 5)])
def test_grover_amplitudes_match_theory(n_values, marked):
    """P(marked) after k iterations is sin^2((2k+1) theta), sin^2 theta = M / 2^n (padding included)."""
    values = [0.0] * marked + [1.0] * (n_values - marked)
    n = int(np.ceil(np.log2(n_values)))
    theta = np.arcsin(np.sqrt(marked / 2**n))
    for k in range(3):
        c = grover_round(values, 0.5, k, measure=False)
        psi, _ = simulate(c)
        p = np.abs(psi.reshape(-1)[: 2**n]) ** 2
        hit = np.sin((2 * k + 1) * theta) ** 2
        # Each marked index holds hit / M; each unmarked one, padding included, (1 - hit) / (2^n - M).
        np.testing.assert_allclose(p[:marked], hit / marked, atol=1e-12)
        np.testing.assert_allclose(p[marked:], (1 - hit) / (2**n - marked), atol=1e-12)


def test_padded_indices_are_never_marked():
    values = [5.0, 6.0, 7.0]  # N = 3 padded to 4; threshold above everything
    c = marking_oracle(values, 100.0, oracle="comparator", phase=False)
    out = basis_simulate(c, np.arange(4))
    assert (out >> c.register("flag").start).tolist() == [1, 1, 1, 0]


@given(st.lists(st.floats(-100, 100, allow_nan=False).map(lambda x: round(x, 2)), min_size=1, max_size=30))
@settings(max_examples=60, deadline=None)
def test_quantization_keeps_order(values):
    q = quantize(values)
    v = np.asarray(values)
    for i in range(len(v)):
        for j in range(len(v)):
            if v[i] < v[j]:
                assert q.codes[i] < q.codes[j]
        assert (q.codes < q.threshold_code(v[i])).tolist() == (v < v[i]).tolist()
    assert q.codes.max() <= q.pad_code - 1


def test_quantization_error_names_the_bits_needed():
    values = [0.0, 0.001, 1.0]
    need = min_bits(values)
    assert need > 3
    with pytest.raises(OracleError, match=f"needs bits >= {need}"):
        quantize(values, bits=3)


def test_ccx_and_logical_and_decompositions():
    ref = unitary(Circuit(3, (make_op("CCX", (0, 1, 2)),)))
    assert np.allclose(unitary(Circuit(3, tuple(ccx_clifford_t(0, 1, 2)))), ref)
    u = unitary(Circuit(3, tuple(and_clifford_t(0, 1, 2))))
    assert np.allclose(u[:, :4], ref[:, :4])  # exact on the promised target-|0> subspace
    assert sum(op.name in ("T", "TDG") for op in and_clifford_t(0, 1, 2)) == 4
    assert sum(op.name in ("T", "TDG") for op in ccx_clifford_t(0, 1, 2)) == 7


def _random_mc_circuit(rng, n, n_ops):
    b = CircuitBuilder()
    b.add_register("q", n)
    for _ in range(n_ops):
        k = int(rng.integers(1, n))
        qs = rng.permutation(n)[: k + 1].tolist()
        gate = "MCX" if rng.random() < 0.5 else "MCZ"
        b.op("H", qs[-1]).op(gate, qs[-1], qs[:-1], rng.integers(0, 2, k).tolist())
    return b.build()


@pytest.mark.parametrize("seed", range(6))
def test_clean_ancilla_lowering_preserves_unitary(seed):
    rng = np.random.default_rng(seed)
    c = _random_mc_circuit(rng, 5, 6)
    low = lower(c, strategy="clean-ancilla", basis="paper")
    extra = low.num_qubits - c.num_qubits
    u = unitary(low)
    dim = 2**c.num_qubits
    # Restricted to ancillas in |0> (top bits), the lowered circuit is the original one.
    assert _equal_up_to_phase(u[:dim, :dim], unitary(c))
    max_k = max(len(op.controls) for op in c.ops)
    assert extra == max(0, max_k - 2)  # k - 2 clean ancillas for k controls


@pytest.mark.parametrize("seed", range(4))
def test_logical_and_lowering_with_measurement_feed_forward(seed):
    """Each measurement outcome branch (forced) ends in the ideal state: the uncompute is exact."""
    rng = np.random.default_rng(seed)
    c = _random_mc_circuit(rng, 4, 4)
    c = Circuit(4, c.ops + (make_op("MCZ", 3, (0, 1, 2), (1, 0, 1)), make_op("H", 0)))
    low = lower(c, strategy="logical-and", basis="paper")
    meas = [k for k, op in enumerate(low.ops) if op.name == "MEAS_X"]
    assert meas, "the logical-and lowering measures"
    start = rng.normal(size=2**c.num_qubits) + 1j * rng.normal(size=2**c.num_qubits)
    start /= np.linalg.norm(start)
    ideal = unitary(c) @ start
    big = np.zeros(2**low.num_qubits, dtype=complex)
    big[: start.size] = start
    for trial in range(4):
        forced = {k: int(rng.integers(0, 2)) for k in meas}
        try:
            psi, _ = simulate(low, initial=big, forced=forced)
        except GateError:  # a branch of probability 0
            continue
        assert _equal_up_to_phase(psi[: start.size], ideal), trial
        assert np.linalg.norm(psi[start.size:]) < 1e-9  # ancillas back in |0>


def test_no_ancilla_cannot_reach_a_basis():
    c = _random_mc_circuit(np.random.default_rng(0), 5, 3)
    c = Circuit(5, (make_op("MCX", 4, (0, 1, 2, 3)),))
    with pytest.raises(GateError, match="'no-ancilla' keeps MCX with 4 controls"):
        lower(c, strategy="no-ancilla", basis="paper")
    assert lower(c, strategy="no-ancilla", basis=None).ops[0].name == "MCX"


def test_paper_basis_only_has_paper_gates():
    c = grover_round([3.0, 1.0, 2.0, 0.5, 7.0, 1.5], 2.0, 1, oracle="comparator")
    low = lower(c, strategy="logical-and", basis="paper")
    assert {op.name for op in low.ops} <= {"CX", "SWAP", "H", "PREP_X", "PREP_Z", "MEAS_X", "MEAS_Z", "X", "Y",
                                           "Z", "S", "SDG", "T", "TDG"}


@pytest.mark.parametrize(
    "call,exc,match",
    [
        (lambda: grover_round([], 0.0, 1), OracleError, "non-empty"),
        (lambda: grover_round([1.0, float("nan")], 0.0, 1), OracleError, r"values\[1\] is nan"),
        (lambda: grover_round([1.0, float("inf")], 0.0, 1), OracleError, "finite"),
        (lambda: grover_round([1.0, 2.0], float("nan"), 1), OracleError, "threshold is NaN"),
        (lambda: grover_round([1.0, 2.0], 1.5, -1), OracleError, "iterations must be an integer >= 0"),
        (lambda: grover_round([1.0, 2.0], 1.5, 1, oracle="magic"), OracleError, "unknown oracle style 'magic'"),
        (lambda: make_op("FOO", 0), GateError, "unknown gate 'FOO'"),
        (lambda: make_op("CX", (0,)), GateError, "takes 2 target"),
        (lambda: make_op("MCX", 0, (0,)), GateError, "repeated qubits"),
        (lambda: make_op("MCX", 1, (0,), (2,)), GateError, "control_values"),
        (lambda: Circuit(2, (make_op("X", 5),)), GateError, r"uses qubit\(s\) \[5\]; allowed: 0..1"),
        (lambda: lower(Circuit(1), strategy="fast"), GateError, "unknown lowering strategy 'fast'"),
        (lambda: lower(Circuit(1), basis="ibm"), GateError, "unknown basis 'ibm'"),
        (lambda: unitary(Circuit(13)), CapacityError, "at most 12 qubits"),
        (lambda: simulate(Circuit(21)), CapacityError, "GiB"),
    ],
)
def test_bad_input(call, exc, match):
    with pytest.raises(exc, match=match):
        call()


@given(values_lists, st.lists(st.integers(-9, 9), min_size=1, max_size=4), st.sampled_from(["marked", "comparator"]))
@settings(max_examples=30, deadline=None)
def test_template_equals_fresh_build(values, thresholds, style):
    """One template reused for several thresholds gives what a fresh build gives for each."""
    from qfp_quantum import GroverTemplate

    tpl = GroverTemplate(values, 2, oracle=style)
    for t in thresholds:
        assert tpl.circuit(t).ops == grover_round(values, t, 2, oracle=style).ops
