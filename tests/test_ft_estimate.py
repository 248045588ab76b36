"""Fault-tolerant estimates from qdk.qre: the models' parameters traced to their sources, and the
estimates checked against the surface code's own structure."""

import warnings

import numpy as np
import pytest

from qfp_quantum import grover_round
from qfp_quantum.errors import QuantumError
from qfp_quantum.ft_estimate import (
    MODELS,
    PRESETS,
    V2_PRESET,
    architecture,
    fault_tolerant_estimate,
)
from qfp_quantum.modalities import load_profile


@pytest.fixture(scope="module")
def estimates():
    v = np.random.default_rng(0).normal(size=16)
    c = grover_round(v, float(np.quantile(v, 0.25)), 1)
    return c, {p: fault_tolerant_estimate(c, p) for p in PRESETS}


def test_gate_based_models_carry_the_v2_presets_parameters():
    from qdk.estimator import EstimatorParams, QECScheme
    from qdk.qiskit import estimate
    from qiskit import QuantumCircuit

    qc = QuantumCircuit(2)
    qc.h(0)
    qc.t(0)
    qc.cx(0, 1)
    for model, preset in V2_PRESET.items():
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", DeprecationWarning)  # the v2 estimator, read for its presets
            params = EstimatorParams()
            params.qubit_params.name = preset
            params.qec_scheme.name = QECScheme.SURFACE_CODE
            qp = estimate(qc, params)["jobParams"]["qubitParams"]
        kw = MODELS[model][1]
        assert qp["oneQubitGateTime"] == qp["twoQubitGateTime"] == f"{kw['gate_time']} ns"
        assert qp["oneQubitMeasurementTime"] == f"{kw['measurement_time']} ns"
        assert qp["oneQubitGateErrorRate"] == qp["twoQubitGateErrorRate"] == kw["error_rate"]


def test_estimates_follow_the_surface_code_structure(estimates):
    c, est = estimates
    na = load_profile("neutral_atom")
    cycle = {"superconducting": 4 * 50e-9 + 50e-9 + 100e-9, "ion": 4 * 100e-6 + 100e-6 + 100e-6,
             # the neutral-atom code cycle from qfp's own profile: 4 CNOT layers, one H, one readout
             "neutral_atom": 4 * na.time_s("CX") + na.time_s("H") + na.time_s("MEAS_Z")}
    depths = []
    for p, e in est.items():
        d = e.code_distance
        assert d >= 3 and d % 2 == 1
        assert e.algorithm_qubits >= c.num_qubits and e.logical_qubits >= e.algorithm_qubits
        # rotated surface code: d^2 data + d^2 - 1 measure qubits per logical qubit, plus the factories
        assert e.physical_qubits == e.logical_qubits * (2 * d * d - 1) + e.physical_factory_qubits
        assert e.code_cycle_s == pytest.approx(cycle[p])
        assert 0 < e.error <= 1e-3 and e.t_states > 0
        assert e.frontier[0] == (e.physical_qubits, e.runtime_s)
        assert all(a[0] < b[0] and a[1] > b[1] for a, b in zip(e.frontier, e.frontier[1:]))  # Pareto
        depths.append(e.runtime_s / (d * e.code_cycle_s))
    assert depths == pytest.approx([depths[0]] * len(depths))  # same logical depth; only the cycle differs
    assert est["superconducting"].runtime_s < est["neutral_atom"].runtime_s < est["ion"].runtime_s


def test_tighter_budget_costs_more(estimates):
    c, est = estimates
    tight = fault_tolerant_estimate(c, "superconducting", max_error=1e-9)
    assert tight.error <= 1e-9
    assert tight.code_distance >= est["superconducting"].code_distance


def test_errors():
    c = grover_round([3.0, 1.0, 2.0, 0.0, 5.0, 7.0, 6.0, 4.0], 2.0, 1)
    with pytest.raises(QuantumError, match=r"unknown fault-tolerant preset 'photonic'; allowed: \['ion'"):
        fault_tolerant_estimate(c, "photonic")
    with pytest.raises(QuantumError, match="max_error must be in"):
        fault_tolerant_estimate(c, "ion", max_error=0)
    with pytest.raises(QuantumError, match="no fault-tolerant layout.*qdk says: Resource estimation produced zero"):
        fault_tolerant_estimate(c, "ion", max_error=1e-25)
    assert type(architecture("neutral_atom")).__name__ == "NeutralAtom"
