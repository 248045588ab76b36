"""Building the 4-qubit Grover round in qfp's IR and emitting it, against building the same
circuit directly with each SDK's API, in one run; and template reuse against a fresh build.

Run: .venv/bin/python -m pytest tests/benchmarks/test_bench_circuits.py --benchmark-only
"""

from __future__ import annotations

import numpy as np
import pytest

from qfp_quantum import GroverTemplate, emit, grover_round

VALUES = [7.0, 3.0, 9.0, 1.0, 4.0, 8.0, 2.0, 6.0, 5.0, 0.5, 11.0, 10.0, 12.0, 13.0, 14.0, 15.0]  # N = 16: 4 qubits
THRESHOLD = 3.5  # marks 1.0, 3.0, 2.0, 0.5
MARKED = [i for i, v in enumerate(VALUES) if v < THRESHOLD]
N_QUBITS = 4


def _cirq_direct():
    import cirq

    q = cirq.LineQubit.range(N_QUBITS)
    ops = [cirq.H.on_each(*q)]
    for i in MARKED:
        bits = [(i >> k) & 1 for k in range(N_QUBITS)]
        flip = [cirq.X(q[-1])] if not bits[-1] else []
        ops += flip + [cirq.Z.controlled(N_QUBITS - 1, control_values=bits[:-1]).on(*q)] + flip
    ops += [cirq.H.on_each(*q), cirq.X.on_each(*q), cirq.Z.controlled(N_QUBITS - 1).on(*q), cirq.X.on_each(*q),
            cirq.H.on_each(*q), cirq.measure(*q, key="m")]
    return cirq.Circuit(ops)


def _qiskit_direct():
    from qiskit import QuantumCircuit
    from qiskit.circuit.library import ZGate

    qc = QuantumCircuit(N_QUBITS, N_QUBITS)
    qc.h(range(N_QUBITS))
    for i in MARKED:
        bits = [(i >> k) & 1 for k in range(N_QUBITS)]
        state = sum(b << k for k, b in enumerate(bits[:-1]))
        if not bits[-1]:
            qc.x(N_QUBITS - 1)
        qc.append(ZGate().control(N_QUBITS - 1, ctrl_state=state, annotated=False), range(N_QUBITS))
        if not bits[-1]:
            qc.x(N_QUBITS - 1)
    qc.h(range(N_QUBITS))
    qc.x(range(N_QUBITS))
    qc.append(ZGate().control(N_QUBITS - 1, annotated=False), range(N_QUBITS))
    qc.x(range(N_QUBITS))
    qc.h(range(N_QUBITS))
    qc.measure(range(N_QUBITS), range(N_QUBITS))
    return qc


def _braket_direct():
    from braket.circuits import Circuit

    c = Circuit()
    for k in range(N_QUBITS):
        c.h(k)
    for i in MARKED:
        zeros = [k for k in range(N_QUBITS - 1) if not (i >> k) & 1]
        last_zero = not (i >> (N_QUBITS - 1)) & 1
        for k in zeros + ([N_QUBITS - 1] if last_zero else []):
            c.x(k)
        c.z(N_QUBITS - 1, control=list(range(N_QUBITS - 1)))
        for k in zeros + ([N_QUBITS - 1] if last_zero else []):
            c.x(k)
    for g in ("h", "x"):
        for k in range(N_QUBITS):
            getattr(c, g)(k)
    c.z(N_QUBITS - 1, control=list(range(N_QUBITS - 1)))
    for g in ("x", "h"):
        for k in range(N_QUBITS):
            getattr(c, g)(k)
    c.measure(list(range(N_QUBITS)))
    return c


DIRECT = {"cirq": _cirq_direct, "qiskit": _qiskit_direct, "braket": _braket_direct}


def _marked_probability(circuit, sdk: str) -> float:
    """P(a marked index) of a built 4-qubit round, from the SDK's own simulator or parser (qubit 0 = bit 0)."""
    if sdk == "qasm3":
        from qiskit.qasm3 import loads

        circuit, sdk = loads(circuit), "qiskit"
    if sdk == "qiskit":
        from qiskit.quantum_info import Statevector

        p = Statevector(circuit.remove_final_measurements(inplace=False)).probabilities()
    elif sdk == "cirq":
        import cirq

        bare = cirq.Circuit(op for op in circuit.all_operations() if not cirq.is_measurement(op))
        psi = cirq.Simulator().simulate(bare, qubit_order=cirq.LineQubit.range(N_QUBITS)).final_state_vector
        p = np.abs(psi.reshape((2,) * N_QUBITS).transpose(range(N_QUBITS - 1, -1, -1)).reshape(-1)) ** 2
    else:
        from braket.circuits import Circuit as BraketCircuit

        bare = BraketCircuit([ins for ins in circuit.instructions if type(ins.operator).__name__ != "Measure"])
        psi = bare.to_unitary()[:, 0]
        p = np.abs(psi.reshape((2,) * N_QUBITS).transpose(range(N_QUBITS - 1, -1, -1)).reshape(-1)) ** 2
    return float(p[MARKED].sum())


@pytest.mark.parametrize("sdk", ["cirq", "qiskit", "braket", "qasm3"])
def test_ir_build_and_emit(benchmark, sdk):
    benchmark.group = f"build-4q-grover-{sdk}"
    benchmark.extra_info.update(framework=sdk, solver=f"qfp-ir+emit-{sdk}", N=16, qubits=N_QUBITS)
    emit(grover_round(VALUES, THRESHOLD, 1), sdk)  # import the SDK outside the timing
    out = benchmark(lambda: emit(grover_round(VALUES, THRESHOLD, 1), sdk))
    assert np.isclose(_marked_probability(out, sdk), 1.0)  # a quarter marked: one iteration finds them


@pytest.mark.parametrize("sdk", ["cirq", "qiskit", "braket"])
def test_sdk_direct_build(benchmark, sdk):
    benchmark.group = f"build-4q-grover-{sdk}"
    benchmark.extra_info.update(framework=sdk, solver=f"{sdk}-direct", N=16, qubits=N_QUBITS)
    out = benchmark(DIRECT[sdk])
    assert np.isclose(_marked_probability(out, sdk), 1.0)  # the SDK's own build is the same search


@pytest.mark.parametrize("oracle", ["marked", "comparator"])
def test_template_reuse(benchmark, oracle):
    values = np.random.default_rng(0).normal(size=256)
    tpl = GroverTemplate(values, 1, oracle=oracle)
    thresholds = iter(np.tile(np.sort(values), 1000))
    benchmark.group = f"template-N256-{oracle}"
    benchmark.extra_info.update(solver="template", N=256, oracle=oracle)
    c = benchmark(lambda: tpl.circuit(next(thresholds)))
    assert c.num_qubits >= 8


@pytest.mark.parametrize("oracle", ["marked", "comparator"])
def test_fresh_build(benchmark, oracle):
    values = np.random.default_rng(0).normal(size=256)
    thresholds = iter(np.tile(np.sort(values), 1000))
    benchmark.group = f"template-N256-{oracle}"
    benchmark.extra_info.update(solver="fresh", N=256, oracle=oracle)
    c = benchmark(lambda: grover_round(values, next(thresholds), 1, oracle=oracle))
    assert c.num_qubits >= 8
