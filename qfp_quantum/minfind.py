"""Quantum minimum finding (Dürr & Høyer 1996, arXiv:quant-ph/9607014) on any backend.

- ``method="durr-hoyer"``: the number of marked items is unknown. Each threshold stage runs the
  BBHT schedule (Boyer, Brassard, Høyer, Tapp 1998): Grover with k drawn uniformly from
  [0, m), m multiplied by lambda = 6/5 after each miss and capped at sqrt(N); a measured index
  whose value is below the threshold becomes the new threshold and m restarts at 1. It stops when
  the oracle-call budget (default 22.5 sqrt(N) + 1.4 log2(N)^2, Dürr-Høyer's bound) is spent.
- ``method="paper"``: the paper's Algorithm 2: the marked count M is computed classically,
  k = floor(pi/4 sqrt(N/M)), the most common of ``shots`` outcomes becomes the new guess when it
  improves, and it stops at the first round without improvement (or when nothing is marked).

Oracle calls count Grover iterations (each applies the oracle once); circuits count rounds run;
shots = circuits x shots per circuit.

``noise``: a :class:`~qfp_quantum.noise.NoiseModel`. On the density-matrix backends every round is
routed (or lowered, for an all-to-all model) and run under it; on ``"emulator"`` the noisy emulator
(:mod:`qfp_quantum.noise.emulator`) gives each round's outcome distribution. A measured index is
still checked classically against the threshold, so noise slows the search and never makes it
accept a larger value.
"""

from __future__ import annotations

import math
import random
from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np

from .backends import BACKENDS, NOISY_BACKENDS, emulate_counts, run
from .errors import QuantumError
from .library import ORACLES, GroverTemplate, index_qubits
from .limits import check_circuit_values, check_emulated_values, check_shots
from .noise import NoiseModel, route
from .noise.emulator import NoisyRounds, check_emulable, max_iterations
from .quantize import check_values

METHODS = ("durr-hoyer", "paper")
LAMBDA = 6 / 5


@dataclass(frozen=True)
class MinResult:
    """Index and value found, and what it cost."""

    index: int
    value: float
    oracle_calls: int
    circuits: int
    shots: int
    rounds: int
    method: str
    backend: str
    history: tuple[int, ...] = field(default=(), repr=False)  # successive guesses (indices)
    calls_to_best: int = 0  # oracle calls spent when the returned index was first measured
    noise: str | None = None  # the noise model's name, None for an ideal run

    @property
    def cost(self) -> dict[str, int]:
        return {"oracle_calls": self.oracle_calls, "circuits": self.circuits, "shots": self.shots,
                "rounds": self.rounds}


def durr_hoyer_budget(n: int) -> int:
    """22.5 sqrt(N) + 1.4 log2(N)^2 oracle calls (Dürr & Høyer's expected-time bound)."""
    return int(math.ceil(22.5 * math.sqrt(n) + 1.4 * math.log2(max(n, 2)) ** 2))


@lru_cache(maxsize=32)
def _marked_rounds(noise: NoiseModel, n_index: int) -> NoisyRounds:
    """The marked oracle's noisy rounds depend on the index width only: shared by every search."""
    return NoisyRounds(noise, 2**n_index, unvalidated=True)  # the caller checked N itself


class _Sampler:
    """One measured outcome source for rounds over fixed values: the emulator (ideal or noisy) never
    builds circuits; the SDK backends run the template's circuit, routed first under noise."""

    def __init__(self, values: np.ndarray, backend: str, oracle: str, rng: np.random.Generator,
                 noise: NoiseModel | None = None):
        self.values, self.backend, self.oracle, self.rng, self.noise = values, backend, oracle, rng, noise
        self.n_index = index_qubits(values.size)
        self._templates: dict[int, GroverTemplate] = {}
        self._routed: dict = {}
        self._rounds = None
        if noise is not None and backend == "emulator" and values.size > 1:
            self._rounds = (_marked_rounds(noise, self.n_index) if oracle == "marked"
                            else NoisyRounds(noise, values.size, oracle=oracle, values=values))

    def sample(self, threshold: float, k: int, shots: int) -> dict[int, int]:
        if self.backend == "emulator":
            marked = np.flatnonzero(self.values < threshold)
            if self._rounds is None:
                return emulate_counts(self.n_index, marked, k, shots, self.rng)
            probs = self._rounds.distributions(marked, max_iterations(self.n_index), threshold)[k]
            draws = self.rng.multinomial(shots, probs)
            return {int(i): int(draws[i]) for i in np.flatnonzero(draws)}
        if k not in self._templates:
            self._templates[k] = GroverTemplate(self.values, k, oracle=self.oracle)
        circuit = self._templates[k].circuit(threshold)
        seed = int(self.rng.integers(2**31))
        if self.noise is None:
            return run(circuit, backend=self.backend, shots=shots, seed=seed)
        key = (k, circuit.meta["marked_indices"])
        if key not in self._routed:
            self._routed[key] = route(circuit, self.noise)
        routed = self._routed[key]
        return run(routed.circuit, backend=self.backend, shots=shots, seed=seed, noise=routed.noise)


def _check(values, backend, method, oracle, shots, noise=None):
    v = check_values(values)
    if backend not in BACKENDS:
        raise QuantumError(f"unknown backend {backend!r}; allowed: {BACKENDS}")
    if method not in METHODS:
        raise QuantumError(f"unknown method {method!r}; allowed: {METHODS}")
    if oracle not in ORACLES:
        raise QuantumError(f"unknown oracle style {oracle!r}; allowed: {ORACLES}")
    check_shots(shots)
    if backend == "emulator":
        check_emulated_values(v.size)
    else:
        check_circuit_values(v.size, oracle)
    if noise is not None:
        if not isinstance(noise, NoiseModel):
            raise QuantumError(f"noise must be a qfp_quantum.noise.NoiseModel (noise_from_backend, uniform_noise), "
                               f"got {type(noise).__name__}")
        if backend != "emulator" and backend not in NOISY_BACKENDS:
            raise QuantumError(f"backend {backend!r} cannot take noise; noisy backends: "
                               f"{['emulator', *sorted(NOISY_BACKENDS)]}")
        if backend == "emulator":
            check_emulable(noise, v.size, oracle=oracle)
    return v


def bbht_stage_loop(limit: int, cap: float, draw_k, attempt) -> tuple[int, int, int, int]:
    """The BBHT schedule both Dürr-Høyer paths share: k = draw_k(m) iterations (capped by the calls
    left), ``attempt(k)`` runs one round and says whether the threshold improved; then m restarts
    at 1, else it grows by LAMBDA up to ``cap``. Returns (calls, circuits, rounds improved, calls
    spent when the last improvement came)."""
    calls = circuits = rounds = best_at = 0
    m = 1.0
    while calls < limit:
        k = min(draw_k(m), limit - calls)
        calls += k
        circuits += 1
        if attempt(k):
            rounds += 1
            best_at = calls
            m = 1.0
        else:
            m = min(LAMBDA * m, cap)
    return calls, circuits, rounds, best_at


def minimum(values, *, backend: str = "emulator", method: str = "durr-hoyer", oracle: str = "marked",
            shots: int | None = None, seed: int | np.random.Generator | None = None,
            budget: int | None = None, record: list | None = None, noise: NoiseModel | None = None) -> MinResult:
    """Index of the minimum of ``values`` by quantum minimum finding (see module docstring).

    shots: per circuit (default 1 for durr-hoyer, 64 for paper). budget: oracle calls for
    durr-hoyer (default :func:`durr_hoyer_budget`). Ties: any index holding the minimum counts.
    """
    shots = (1 if method == "durr-hoyer" else 64) if shots is None else shots
    v = _check(values, backend, method, oracle, shots, noise)
    rng = seed if isinstance(seed, np.random.Generator) else np.random.default_rng(seed)
    sampler = _Sampler(v, backend, oracle, rng, noise)
    noise_name = None if noise is None else noise.name
    n = v.size
    if n == 1:
        return MinResult(0, float(v[0]), 0, 0, 0, 0, method, backend, (0,), noise=noise_name)
    y = int(rng.integers(n))
    history = [y]

    def measure(k: int) -> int:
        """Run one round with threshold v[y] and k iterations; the most common outcome."""
        if record is not None:
            record.append((n, k, tuple(np.flatnonzero(v < v[y]).tolist())))
        counts = sampler.sample(float(v[y]), k, shots)
        return max(counts, key=counts.get)

    if method == "durr-hoyer":
        limit = durr_hoyer_budget(n) if budget is None else int(budget)
        if limit < 0:
            raise QuantumError(f"budget must be >= 0 oracle calls, got {budget}")
        cap = math.sqrt(2**sampler.n_index)
        if backend == "emulator" and shots == 1 and noise is None:
            return _durr_hoyer_emulated(v, y, limit, cap, sampler.n_index, rng, record)

        def attempt(k: int) -> bool:
            nonlocal y
            i = measure(k)
            if i < n and v[i] < v[y]:
                y = i
                history.append(y)
                return True
            return False

        calls, circuits, rounds, best_at = bbht_stage_loop(
            limit, cap, lambda m: int(rng.integers(0, max(1, math.ceil(m)))), attempt)
    else:
        calls = circuits = rounds = best_at = 0
        while True:
            marked = int(np.count_nonzero(v < v[y]))
            if marked == 0:
                break
            rounds += 1
            k = int(math.floor(math.pi / 4 * math.sqrt(2**sampler.n_index / marked)))
            i = measure(k)
            calls += k
            circuits += 1
            if not (i < n and v[i] < v[y]):
                break
            y = i
            history.append(y)
            best_at = calls
    # every Grover iteration applies the oracle once
    return MinResult(int(y), float(v[y]), calls, circuits, circuits * shots, rounds, method, backend,
                     tuple(history), best_at, noise_name)


def _durr_hoyer_emulated(v: np.ndarray, y: int, limit: int, cap: float, n_index: int,
                         rng: np.random.Generator, record: list | None = None) -> MinResult:
    """The same Dürr-Høyer loop with the emulator's distribution drawn inline, one shot a round.

    A round with M marked of 2^n and k iterations hits a marked index with probability
    sin^2((2k+1) theta); a hit is uniform over the marked indices. An unmarked outcome never
    improves the threshold, so which unmarked index it was need not be drawn.
    """
    rand = random.Random(int(rng.integers(2**63))).random
    size = 2**n_index
    history = [y]
    marked = np.flatnonzero(v < v[y]).tolist()
    theta = math.asin(math.sqrt(len(marked) / size))

    def attempt(k: int) -> bool:
        nonlocal marked, theta
        if record is not None:
            record.append((v.size, k, tuple(marked)))
        if marked and rand() < math.sin((2 * k + 1) * theta) ** 2:
            y = marked[int(rand() * len(marked))]
            history.append(y)
            marked = np.flatnonzero(v < v[y]).tolist()
            theta = math.asin(math.sqrt(len(marked) / size))
            return True
        return False

    calls, circuits, rounds, best_at = bbht_stage_loop(limit, cap, lambda m: int(rand() * math.ceil(m)), attempt)
    return MinResult(int(history[-1]), float(v[history[-1]]), calls, circuits, circuits, rounds, "durr-hoyer",
                     "emulator", tuple(history), best_at)


@dataclass(frozen=True)
class QuantumMinFound:
    """One extract-min by quantum minimum finding: ``index`` into the values given and cost counters.
    It has the fields of qfp_graph's ``MinFound``, so it satisfies the ``MinFinder`` protocol without
    qfp_quantum importing qfp_graph."""

    index: int
    cost: dict[str, float] = field(default_factory=dict)


class QuantumMinFinder:
    """qfp_graph's MinFinder protocol backed by :func:`minimum` (seeded once; reproducible runs)."""

    def __init__(self, backend: str = "emulator", method: str = "durr-hoyer", oracle: str = "marked", *,
                 shots: int | None = None, seed: int | None = 0, budget: int | None = None,
                 record: bool = False, noise: NoiseModel | None = None) -> None:
        _check([0.0], backend, method, oracle, 1 if shots is None else shots, noise)
        self.backend, self.method, self.oracle, self.shots, self.budget = backend, method, oracle, shots, budget
        self.noise = noise
        self.rng = np.random.default_rng(seed)
        self.rounds: list | None = [] if record else None  # (N, k, marked indices) of every round run

    def find_min(self, values) -> QuantumMinFound:
        res = minimum(values, backend=self.backend, method=self.method, oracle=self.oracle, shots=self.shots,
                      seed=self.rng, budget=self.budget, record=self.rounds, noise=self.noise)
        return QuantumMinFound(res.index, {"calls": 1, **res.cost})

    def __repr__(self) -> str:
        noise = "" if self.noise is None else f", noise={self.noise.name!r}"
        return f"QuantumMinFinder(backend={self.backend!r}, method={self.method!r}, oracle={self.oracle!r}{noise})"
