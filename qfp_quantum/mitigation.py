"""Error mitigation on noisy routed circuits, each technique from the library that implements it:

- readout-error mitigation: mitiq's REM (the tensored inverse of each measured qubit's confusion
  matrix, from the noise model, applied to the measured bitstrings);
- zero-noise extrapolation: mitiq's unitary folding at random gates (seeded) to noise scale factors
  (1, 3, 5 by default) and its Richardson extrapolation back to zero;
- dynamical decoupling: Qiskit's ``PadDynamicalDecoupling`` (X X in every idle window, ALAP schedule
  with the fake backend's own instruction durations).

Estimates carry a 95 % interval: Wilson's for a raw binomial proportion, and a seeded parametric
bootstrap (resampled counts pushed through the same mitigation) for mitigated ones.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from functools import partial

import numpy as np

from .emit import emit
from .errors import QuantumError
from .extras import require
from .ir import Circuit
from .noise.model import NoiseModel
from .noise.routing import RoutedCircuit, from_qiskit
from .noise.to_sdks import confusion, exact_distribution


@dataclass(frozen=True)
class Estimate:
    """A probability estimate and its 95 % interval; shots per circuit (0: exact, no sampling)."""

    value: float
    low: float
    high: float
    shots: int
    method: str


def wilson(k: int, n: int, z: float = 1.959964) -> tuple[float, float]:
    """Wilson score interval of k successes in n trials."""
    if n <= 0:
        raise QuantumError(f"an interval needs n >= 1 trials, got {n}")
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return max(centre - half, 0.0), min(centre + half, 1.0)


def _sample(probs: np.ndarray, shots: int, rng: np.random.Generator) -> np.ndarray:
    return rng.multinomial(shots, probs / probs.sum()).astype(float)


def _measured(circuit: Circuit) -> list[tuple[int, int]]:
    """(qubit, clbit) of every measurement, in clbit order."""
    return sorted(((op.targets[0], op.clbit) for op in circuit.ops if op.name == "MEAS_Z"), key=lambda qc: qc[1])


def readout_mitigate(counts: np.ndarray, circuit: Circuit, noise: NoiseModel) -> np.ndarray:
    """Mitigated probabilities over clbit outcomes from raw ``counts`` (indexed by outcome) with mitiq's
    tensored inverse confusion matrix (clipped to the probability simplex by mitiq)."""
    rem = require("mitiq.rem", "readout-error mitigation")
    from mitiq import MeasurementResult

    meas = _measured(circuit)
    k = len(meas)
    # mitiq's bitstrings: bit i is clbit i (most significant first in its tensored matrices)
    inverse = rem.generate_tensored_inverse_confusion_matrix(k, [confusion(noise, q) for q, _ in meas])
    strings = [[(idx >> c) & 1 for _, c in meas] for idx, n in enumerate(counts) for _ in range(int(n))]
    mitigated = rem.mitigate_measurements(MeasurementResult(strings), inverse)
    out = np.zeros(2**k)
    for bits in mitigated.result:
        out[sum(int(b) << c for b, (_, c) in zip(bits, meas))] += 1
    return out / out.sum()


def folded(routed: RoutedCircuit, scale_factors=(1, 3, 5), seed: int = 0) -> list[Circuit]:
    """The routed circuit folded (G -> G G^dagger G at random gates, mitiq) to each noise scale factor."""
    zne = require("mitiq.zne.scaling", "zero-noise extrapolation")
    fold = partial(zne.fold_gates_at_random, seed=seed)
    qc = emit(routed.circuit, "qiskit")
    out = []
    for s in scale_factors:
        c, physical = from_qiskit(fold(qc, float(s)) if s != 1 else qc)
        if physical != tuple(range(routed.circuit.num_qubits)):
            raise QuantumError(f"folding moved the circuit to qubits {physical}")
        out.append(c)
    return out


def richardson(scale_factors, values) -> float:
    """mitiq's Richardson extrapolation of ``values`` measured at ``scale_factors`` to scale 0."""
    inference = require("mitiq.zne.inference", "zero-noise extrapolation")
    return float(inference.RichardsonFactory.extrapolate(list(map(float, scale_factors)), list(map(float, values))))


def dynamical_decoupling(routed: RoutedCircuit, backend_name: str) -> Circuit:
    """The routed circuit with Qiskit's X-X dynamical decoupling in its idle windows, scheduled on the
    fake backend's instruction durations (the delays themselves are idle time: dropped on import)."""
    require("qiskit", "dynamical decoupling")
    from qiskit.circuit.library import XGate
    from qiskit.transpiler import PassManager
    from qiskit.transpiler.passes import ALAPScheduleAnalysis, PadDynamicalDecoupling

    from .noise.calibration import _resolve

    backend = _resolve(backend_name)()
    durations = backend.target.durations()
    pm = PassManager([ALAPScheduleAnalysis(durations), PadDynamicalDecoupling(durations, [XGate(), XGate()])])
    c, physical = from_qiskit(pm.run(emit(routed.on_device(backend.num_qubits), "qiskit")))
    if physical != routed.physical:
        raise QuantumError(f"dynamical decoupling touched qubits {physical}, not the circuit's {routed.physical}")
    return c


def bootstrap(probs: np.ndarray, shots: int, estimator: Callable[[np.ndarray], float], *, rounds: int = 200,
              seed: int = 0) -> Estimate:
    """Sample ``shots`` from ``probs``, estimate, and a seeded parametric-bootstrap 95 % interval."""
    rng = np.random.default_rng(seed)
    counts = _sample(probs, shots, rng)
    value = estimator(counts)
    boot = [estimator(_sample(counts, shots, rng)) for _ in range(rounds)]
    lo, hi = np.percentile(boot, [2.5, 97.5])
    return Estimate(float(value), float(lo), float(hi), shots, f"parametric bootstrap ({rounds} rounds)")


def success_estimate(probs: np.ndarray, outcome: int, shots: int, seed: int = 0) -> Estimate:
    """P(outcome) from ``shots`` samples of ``probs`` with Wilson's interval."""
    k = int(_sample(probs, shots, np.random.default_rng(seed))[outcome])
    lo, hi = wilson(k, shots)
    return Estimate(k / shots, lo, hi, shots, "Wilson")


def zne_estimate(routed: RoutedCircuit, outcome: int, sdk: str, shots: int, *, scale_factors=(1, 3, 5),
                 seed: int = 0, rounds: int = 200) -> Estimate:
    """Zero-noise-extrapolated P(outcome): each folded circuit sampled ``shots`` times on ``sdk``'s noisy
    density matrix, Richardson-extrapolated; the interval bootstraps every scale's counts."""
    dists = [exact_distribution(c, routed.noise, sdk) for c in folded(routed, scale_factors, seed)]
    rng = np.random.default_rng(seed)
    counts = [_sample(p, shots, rng) for p in dists]
    value = richardson(scale_factors, [c[outcome] / shots for c in counts])
    boot = [richardson(scale_factors, [_sample(c, shots, rng)[outcome] / shots for c in counts])
            for _ in range(rounds)]
    lo, hi = np.percentile(boot, [2.5, 97.5])
    return Estimate(value, float(lo), float(hi), shots, f"Richardson at scales {tuple(scale_factors)}, bootstrap")
