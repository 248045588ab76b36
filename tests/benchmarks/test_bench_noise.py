"""A noisy Grover round: the noisy emulator against Aer's density matrix of the same lowered circuit
(one marked index, 1 iteration, p2 = 1e-3 with Eagle-like T1 / T2), in one run. N = 256 when
benchmarks run (Aer: 13 qubits, about 2 minutes a round on 2 cores); N = 64 under
--benchmark-disable, so the ordinary test run stays short.

Run: .venv/bin/python -m pytest tests/benchmarks/test_bench_noise.py --benchmark-only
"""

from __future__ import annotations

import numpy as np
import pytest

from qfp_app.emulator_validation import noise_preset
from qfp_quantum import grover_round
from qfp_quantum.backends import success_probability
from qfp_quantum.noise import exact_distribution
from qfp_quantum.noise.emulator import NoisyRounds
from qfp_quantum.noise.routing import lower_for_noise


def pytest_generate_tests(metafunc):
    if "n_values" in metafunc.fixturenames:
        metafunc.parametrize("n_values", [64 if metafunc.config.getoption("benchmark_disable") else 256])


@pytest.fixture(scope="module")
def noise():
    return noise_preset(1e-3, "relaxation")


def _values(n):
    v = np.ones(n)
    v[n - 56] = 0.0
    return v


@pytest.mark.parametrize("engine", ["emulator", "qiskit-aer-dm"])
def test_noisy_round(benchmark, engine, n_values, noise):
    v = _values(n_values)
    marked = np.flatnonzero(v < 0.5)
    benchmark.group = f"noisy-round-N{n_values}"
    benchmark.extra_info.update(solver=engine, N=n_values, iterations=1, noise=noise.name)
    if engine == "emulator":
        rounds = NoisyRounds(noise, n_values, unvalidated=True)  # block channels built once per (noise, n): outside the timing

        def one_round():
            rounds._cache.clear()
            return rounds.distributions(marked, 1)[1]

        probs = benchmark.pedantic(one_round, rounds=5, iterations=1)
    else:
        c = lower_for_noise(grover_round(v, 0.5, 1))
        probs = benchmark.pedantic(exact_distribution, args=(c, noise, "qiskit"), rounds=1, iterations=1)
    ideal = success_probability(int(np.log2(n_values)), 1, 1)
    assert 0.5 * ideal < probs[marked].sum() < ideal  # noise costs part of sin^2(3 theta), not most
