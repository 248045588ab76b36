"""A noise description written once: per-gate depolarizing error and duration, per-qubit T1 / T2 and
readout assignment error, the device's coupling map and native basis. Immutable; the emitters to Aer,
Cirq and Braket read the same :func:`NoiseModel.channels` list, so the three SDKs run one channel set.

Conventions. ``depolarizing`` is the Pauli error probability p of an n-qubit gate (Cirq's and
Braket's convention: each of the 4^n - 1 non-identity Paulis with probability p / (4^n - 1); Aer's
parameter is p * 4^n / (4^n - 1)). After a gate of duration t every qubit it touches relaxes:
amplitude damping gamma = 1 - exp(-t / T1), then phase damping lambda = 1 - exp(-2t / T2 + t / T1),
which together give populations decaying as exp(-t / T1) and coherences as exp(-t / T2) (needs
T2 <= 2 T1). Readout: P(read 1 | 0) = ``readout_p01``, P(read 0 | 1) = ``readout_p10``, per qubit.
Times in seconds.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from types import MappingProxyType

from ..errors import QuantumError
from ..gates import GATES
from ..ir import Circuit, Op


class NoiseError(QuantumError):
    """A noise parameter outside its domain, an unknown backend, or a circuit the model has no data for."""


def _probability(name: str, p: float) -> float:
    p = float(p)
    if not 0.0 <= p <= 1.0 or math.isnan(p):
        raise NoiseError(f"{name} must be a probability in [0, 1], got {p}")
    return p


@dataclass(frozen=True)
class QubitNoise:
    """One physical qubit: T1, T2 (s; inf: no relaxation) and readout assignment errors."""

    t1_s: float = math.inf
    t2_s: float = math.inf
    readout_p01: float = 0.0
    readout_p10: float = 0.0

    def __post_init__(self) -> None:
        if not (self.t1_s > 0 and self.t2_s > 0):
            raise NoiseError(f"T1 and T2 must be > 0 s, got T1={self.t1_s}, T2={self.t2_s}")
        if self.t2_s > 2 * self.t1_s:
            raise NoiseError(f"T2 = {self.t2_s:.3g} s exceeds 2 T1 = {2 * self.t1_s:.3g} s, which no physical qubit "
                             "allows (coherences cannot outlive twice the population decay)")
        _probability("readout_p01", self.readout_p01)
        _probability("readout_p10", self.readout_p10)


@dataclass(frozen=True)
class GateNoise:
    """One gate (on given qubits, or on any): depolarizing Pauli error probability and duration (s)."""

    depolarizing: float = 0.0
    duration_s: float = 0.0

    def __post_init__(self) -> None:
        _probability("depolarizing", self.depolarizing)
        if not (self.duration_s >= 0 and math.isfinite(self.duration_s)):
            raise NoiseError(f"duration_s must be a finite number >= 0, got {self.duration_s}")


@dataclass(frozen=True)
class Channel:
    """One noise channel after an op: kind in CHANNELS, the qubits it acts on, its parameter."""

    kind: str
    qubits: tuple[int, ...]
    p: float


CHANNELS = ("depolarizing", "amplitude_damping", "phase_damping")


@dataclass(frozen=True)
class NoiseModel:
    """qubits[q]: QubitNoise of physical qubit q. gates: {(gate, qubits) or (gate, None): GateNoise},
    the specific entry first; a gate with no entry is an error (route to the device basis first)
    unless ``ideal_gates`` lists it (virtual gates: RZ on IBM hardware). coupling_map: directed
    (control, target) pairs a two-qubit gate may use, or None (all-to-all). basis: native gate
    names, or None. source: where the numbers came from."""

    name: str
    qubits: tuple[QubitNoise, ...]
    gates: dict = field(default_factory=dict, hash=False)
    coupling_map: tuple[tuple[int, int], ...] | None = None
    basis: tuple[str, ...] | None = None
    ideal_gates: tuple[str, ...] = ()
    source: str = ""

    def __post_init__(self) -> None:
        object.__setattr__(self, "qubits", tuple(self.qubits))
        object.__setattr__(self, "gates", MappingProxyType(dict(self.gates)))  # read-only, like the rest

    @property
    def num_qubits(self) -> int:
        return len(self.qubits)

    def gate_noise(self, op: Op) -> GateNoise:
        qs = op.qubits
        hit = self.gates.get((op.name, qs), self.gates.get((op.name, None)))
        if hit is not None:
            return hit
        if op.name in self.ideal_gates:
            return GateNoise()
        known = sorted({g for g, _ in self.gates})
        raise NoiseError(f"noise model {self.name!r} has no data for {op.name} on qubits {qs}; it knows {known}"
                         f"{' on its coupling map' if self.coupling_map else ''}: route the circuit to the device "
                         "first (qfp_quantum.noise.route)")

    def channels(self, op: Op) -> list[Channel]:
        """The channels that follow ``op`` (none for measurements: readout is separate)."""
        g = GATES[op.name]
        if g.kind == "measure":
            return []
        qs = op.qubits
        if len(qs) > 2:
            raise NoiseError(f"{op.name} acts on {len(qs)} qubits; noise is defined for 1- and 2-qubit gates: lower "
                             "the circuit first (qfp_quantum.lower or qfp_quantum.noise.route)")
        bad = [q for q in qs if q >= self.num_qubits]
        if bad:
            raise NoiseError(f"{op.name} uses qubit(s) {bad}; noise model {self.name!r} has {self.num_qubits} qubits")
        gn = self.gate_noise(op)
        out = [Channel("depolarizing", qs, gn.depolarizing)] if gn.depolarizing > 0 else []
        if gn.duration_s > 0:
            for q in qs:
                gamma, lam = relaxation(self.qubits[q], gn.duration_s)
                if gamma > 0:
                    out.append(Channel("amplitude_damping", (q,), gamma))
                if lam > 0:
                    out.append(Channel("phase_damping", (q,), lam))
        return out

    def without_readout(self) -> NoiseModel:
        """The same model with perfect readout (what readout-error mitigation recovers at infinite shots)."""
        qubits = tuple(QubitNoise(q.t1_s, q.t2_s, 0.0, 0.0) for q in self.qubits)
        return NoiseModel(self.name, qubits, self.gates, self.coupling_map, self.basis, self.ideal_gates,
                          self.source + "; readout perfect")

    def readout(self, qubit: int) -> tuple[float, float]:
        """(P(read 1 | 0), P(read 0 | 1)) of a physical qubit."""
        qn = self.qubits[qubit]
        return qn.readout_p01, qn.readout_p10

    def check(self, circuit: Circuit) -> None:
        """Every op has noise data and fits the coupling map; raises NoiseError naming the first that does not."""
        if circuit.num_qubits > self.num_qubits:
            raise NoiseError(f"circuit has {circuit.num_qubits} qubits; noise model {self.name!r} has {self.num_qubits}")
        allowed = set(self.coupling_map) if self.coupling_map is not None else None
        for k, op in enumerate(circuit.ops):
            if op.condition is not None:
                raise NoiseError(f"op {k} ({op.name}) is classically conditioned; noisy runs take circuits without "
                                 "feed-forward")
            if allowed is not None and len(op.qubits) == 2 and op.qubits not in allowed:
                raise NoiseError(f"op {k} ({op.name} on {op.qubits}) is not on the coupling map of {self.name!r}: "
                                 "route the circuit first (qfp_quantum.noise.route)")
            self.channels(op)


def relaxation(qubit: QubitNoise, duration_s: float) -> tuple[float, float]:
    """(amplitude damping gamma, phase damping lambda) of ``duration_s`` on a qubit (module docstring)."""
    if duration_s <= 0:
        return 0.0, 0.0
    gamma = 1.0 - math.exp(-duration_s / qubit.t1_s)
    lam = 1.0 - math.exp(-2.0 * duration_s / qubit.t2_s + duration_s / qubit.t1_s)
    return gamma, max(lam, 0.0)


def uniform_noise(p1: float, p2: float, readout: float = 0.0, *, num_qubits: int = 32, t1_s: float = math.inf,
                  t2_s: float = math.inf, duration_1q_s: float = 0.0, duration_2q_s: float = 0.0) -> NoiseModel:
    """The same depolarizing error on every 1-qubit (p1) and 2-qubit (p2) gate, symmetric readout error
    ``readout`` on every qubit, optional T1 / T2 with gate durations; all-to-all, any basis."""
    p1, p2 = _probability("p1", p1), _probability("p2", p2)
    _probability("readout", readout)
    q = QubitNoise(t1_s, t2_s, readout, readout)
    gates = {(name, None): GateNoise(p1 if g.targets + (1 if g.multi_controlled else 0) == 1 else p2,
                                     duration_1q_s if g.targets == 1 and not g.multi_controlled else duration_2q_s)
             for name, g in GATES.items() if g.is_unitary}
    gates[("PREP_Z", None)] = GateNoise(0.0, 0.0)
    return NoiseModel(f"uniform(p1={p1:g}, p2={p2:g}, readout={readout:g})", (q,) * num_qubits, gates,
                      source="uniform preset")
