"""Sizes are bounded before anything is allocated; a missing optional dependency names its extra."""

import subprocess
import sys
import tracemalloc

import numpy as np
import pytest

from qfp_quantum import (
    CapacityError,
    QuantumError,
    QuantumMinFinder,
    emit,
    grover_round,
    minimum,
    run,
)
from qfp_quantum.extras import MissingExtraError
from qfp_quantum.limits import MAX_CIRCUIT_VALUES, MAX_EMULATED_VALUES, MAX_SHOTS


def _peak_bytes(call, exc, match):
    tracemalloc.start()
    try:
        with pytest.raises(exc, match=match):
            call()
        return tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()


@pytest.mark.parametrize("call,match", [
    (lambda: minimum([3.0, 1.0, 2.0], shots=10**9), r"shots=1,000,000,000 would hold about 29.8 GiB .* limit is 10,000,000"),
    (lambda: run(grover_round([3.0, 1.0], 2.0, 1), shots=MAX_SHOTS + 1), "the limit is 10,000,000 shots"),
    (lambda: QuantumMinFinder(shots=10**12), "GiB of outcomes"),
])
def test_shots_are_bounded(call, match):
    assert _peak_bytes(call, CapacityError, match) < 2**20


def test_circuit_and_emulator_sizes_are_bounded():
    big = np.broadcast_to(np.float64(1.0), (MAX_CIRCUIT_VALUES + 1,))
    peak = _peak_bytes(lambda: grover_round(big, 0.5, 1, oracle="comparator"), CapacityError,
                       r"comparator-oracle circuit over 262,145 values would hold about 2.0 GiB of IR; the limit")
    assert peak < 2 * big.size  # the bool finiteness mask of the values, nothing per value beyond it
    with pytest.raises(CapacityError, match="marked-oracle circuit over 262,145 values"):
        minimum(big, backend="qsim")
    huge = np.broadcast_to(np.float64(1.0), (MAX_EMULATED_VALUES + 1,))
    with pytest.raises(CapacityError, match=r"over 16,777,217 values needs about 0.6 GiB for its marked sets"):
        minimum(huge)
    with pytest.raises(QuantumError, match="shots must be an integer >= 1, got 0"):
        minimum([1.0, 2.0], shots=0)


def test_missing_sdk_names_the_quantum_extra(monkeypatch):
    monkeypatch.setitem(sys.modules, "cirq", None)
    with pytest.raises(MissingExtraError, match=r"emitting to cirq needs cirq, which is not installed: pip install 'qfp\[quantum\]'"):
        emit(grover_round([1.0, 2.0], 1.5, 1), "cirq")
    with pytest.raises(MissingExtraError, match=r"backend 'cirq' needs cirq, which is not installed: pip install 'qfp\[quantum\]'"):
        run(grover_round([1.0, 2.0], 1.5, 1), backend="cirq")
    # The SDK-free core and the emulator still work.
    assert minimum([3.0, 1.0, 2.0], seed=0).index == 1


def test_missing_plotly_names_the_viz_extra(monkeypatch, nyc_chicago):
    from qfp_graph.viz import MissingExtraError as GraphExtraError
    from qfp_graph.viz import mesh_figure

    monkeypatch.setitem(sys.modules, "plotly.graph_objects", None)
    with pytest.raises(GraphExtraError, match=r"pip install 'qfp\[viz\]'"):
        mesh_figure(nyc_chicago)


@pytest.mark.parametrize("blocked,extra", [("rich", "viz"), ("qiskit", "quantum")])
def test_app_layer_names_missing_extras(blocked, extra):
    code = f"import sys; sys.modules[{blocked!r}] = None; import qfp_app"
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert res.returncode != 0
    assert f"qfp_app needs the extras ['{extra}']: pip install 'qfp[{extra}]'" in res.stderr


def test_rl_training_names_the_rl_extra(monkeypatch):
    from qfp_env.train import train

    monkeypatch.setitem(sys.modules, "torch", None)
    with pytest.raises(ImportError, match=r"needs torch, which is not installed: pip install 'qfp\[rl\]'"):
        train("Philadelphia - Boston", steps=8)


def test_core_libraries_import_without_any_sdk_or_plotting_package():
    """``pip install qfp`` alone: qfp_graph, qfp_env and qfp_quantum's core import and run with every
    optional package blocked."""
    blocked = ["cirq", "qsimcirq", "qiskit", "qiskit_aer", "qiskit_ibm_runtime", "braket", "qdk", "plotly",
               "matplotlib", "rich", "stable_baselines3", "sb3_contrib"]  # openap probes pandas and torch itself
    code = ("import sys\n" + "".join(f"sys.modules[{m!r}] = None\n" for m in blocked) +
            "import gymnasium as gym, qfp_graph, qfp_quantum, qfp_env\n"
            "from qfp_env import QuantumPolicy, run_episode\n"
            "env = gym.make('qfp/DijkstraExpansion-v0')\n"
            "out = run_episode(env, QuantumPolicy('emulator'), seed=0)\n"
            "print(round(out['info']['regret'], 12), qfp_quantum.gate_counts(qfp_quantum.grover_round([3., 1., 2.], 2.5, 1)).t_count)\n")
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert res.returncode == 0, res.stderr
    assert res.stdout.split() == ["0.0", "0"]
