"""Run a measured IR circuit with shots on each SDK's simulators, or on an exact emulator.

``run(circuit, backend=..., shots=..., seed=...)`` returns ``{outcome: count}`` where the
outcome reads the measured classical bits as an integer (classical bit k = bit k; for a Grover
round that is the measured index).

Backends: ``cirq`` (state vector), ``cirq-dm`` (density matrix), ``qsim``, ``qiskit-aer``
(state vector), ``qiskit-aer-dm``, ``braket-sv``, ``braket-dm`` (Braket's local simulators),
``ibm:<backend>`` and ``braket:<ARN | local:NAME>`` (real devices, or the vendors' local testing
modes, through :mod:`qfp_quantum.devices`), and ``emulator``: for a Grover round with M of the 2^n
indices marked and k iterations it samples a marked index with probability sin^2((2k+1) theta),
sin theta = sqrt(M / 2^n), uniformly within the marked and the unmarked class (padding included),
which is the ideal circuit's distribution, without building or simulating it.
"""

from __future__ import annotations

import math
import os
from collections import Counter
from functools import lru_cache

import numpy as np

from .devices import is_device_backend, run_on_device
from .emit import emit
from .errors import CapacityError, QuantumError
from .extras import require
from .gates import GATES
from .ir import Circuit
from .limits import check_shots
from .noise import NoiseModel, exact_distribution


def gpu_available(backend: str) -> bool:
    """Whether ``backend``'s GPU build is installed and sees a GPU (Aer: ``available_devices()``;
    qsim: ``qsimcirq.qsim_gpu``)."""
    if backend not in GPU_BACKENDS:
        return False
    if backend == "qsim":
        return require("qsimcirq", "qsim").qsim_gpu is not None
    return "GPU" in require("qiskit_aer", "Aer").AerSimulator().available_devices()


def check_device(backend: str, device: str) -> str:
    """``device`` ("CPU" or "GPU") if ``backend`` can run on it, else a QuantumError saying why not."""
    if device not in DEVICES:
        raise QuantumError(f"device {device!r}; allowed: {DEVICES}")
    if device == "GPU":
        if backend not in GPU_BACKENDS:
            raise QuantumError(f"backend {backend!r} has no GPU build; GPU-capable backends: {sorted(GPU_BACKENDS)}")
        if not gpu_available(backend):
            raise QuantumError(f"no GPU present for {backend!r}: {GPU_BACKENDS[backend]} is not installed or sees no "
                               "GPU on this machine; run with device='CPU'")
    return device

BACKENDS = ("emulator", "cirq", "cirq-dm", "qsim", "qiskit-aer", "qiskit-aer-dm", "braket-sv", "braket-dm")
DENSITY_MATRIX = {"cirq-dm", "qiskit-aer-dm", "braket-dm"}
#: backends that take a noise model -> the SDK whose noise machinery runs it
NOISY_BACKENDS = {"cirq-dm": "cirq", "qiskit-aer-dm": "qiskit", "braket-dm": "braket"}
#: backend -> the module it runs on (each from the ``quantum`` extra)
NEEDS = {"cirq": "cirq", "cirq-dm": "cirq", "qsim": "qsimcirq", "qiskit-aer": "qiskit_aer", "qiskit-aer-dm": "qiskit_aer",
         "braket-sv": "braket.devices", "braket-dm": "braket.devices"}
MAX_DM_QUBITS = 12
#: backends with a GPU build -> how to tell it is installed
GPU_BACKENDS = {"qiskit-aer": "qiskit-aer-gpu", "qiskit-aer-dm": "qiskit-aer-gpu", "qsim": "qsimcirq built with CUDA"}
DEVICES = ("CPU", "GPU")


def _memory_bytes() -> int:
    try:
        return int(os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES"))
    except (ValueError, OSError, AttributeError):  # pragma: no cover - non-POSIX
        return 8 * 2**30


def check_capacity(num_qubits: int, backend: str) -> None:
    """Refuse a circuit too large for ``backend`` before it runs, naming the memory it needs."""
    if backend == "emulator":
        return
    dm = backend in DENSITY_MATRIX
    need = 16 * (4**num_qubits if dm else 2**num_qubits)
    if dm and num_qubits > MAX_DM_QUBITS:
        raise CapacityError(f"{backend}: a density matrix of {num_qubits} qubits needs {need / 2**30:.2f} GiB; "
                            f"density-matrix backends take at most {MAX_DM_QUBITS} qubits")
    if need > _memory_bytes() // 2:
        raise CapacityError(f"{backend}: {num_qubits} qubits need {need / 2**30:.1f} GiB of state, more than half "
                            f"of this machine's {_memory_bytes() / 2**30:.1f} GiB")


def run(circuit: Circuit, *, backend: str = "emulator", shots: int = 1024, seed: int | None = None,
        noise: NoiseModel | None = None, device: str = "CPU", confirm: bool = False) -> dict[int, int]:
    """Counts per measured outcome (int), summing to ``shots``. ``noise``: a
    :class:`~qfp_quantum.noise.NoiseModel` for the density-matrix backends (NOISY_BACKENDS); the
    circuit must already be in the model's gates and on its coupling map (``qfp_quantum.noise.route``).
    The shots are drawn, seeded, from that SDK's exact noisy distribution, readout error included.
    ``device="GPU"``: a GPU build of the simulator (GPU_BACKENDS). ``ibm:...`` / ``braket:...``
    submit and wait (a job record is kept); a real device needs ``confirm=True``."""
    if is_device_backend(backend):
        if noise is not None or device != "CPU":
            raise QuantumError(f"{backend} is a device: it brings its own noise and hardware (noise= and device= are "
                               "for simulators)")
        return run_on_device(circuit, backend, shots=check_shots(shots), seed=seed, confirm=confirm)
    if backend not in BACKENDS:
        raise QuantumError(f"unknown backend {backend!r}; allowed: {BACKENDS}, 'ibm:NAME', 'braket:ARN' or "
                           "'braket:local:NAME'")
    shots = check_shots(shots)
    check_device(backend, device)
    if not circuit.measured_clbits:
        raise QuantumError("circuit measures nothing; build it with measure=True")
    check_capacity(circuit.num_qubits, backend)
    if noise is not None and backend not in NOISY_BACKENDS:
        raise QuantumError(f"backend {backend!r} cannot take noise; noisy backends: {sorted(NOISY_BACKENDS)}")
    if backend != "emulator":
        require(NEEDS[backend], f"backend {backend!r}")
    if noise is not None:
        probs = exact_distribution(circuit, noise, NOISY_BACKENDS[backend], device=device)
        draws = np.random.default_rng(seed).multinomial(shots, probs / probs.sum())
        return {int(i): int(draws[i]) for i in np.flatnonzero(draws)}
    if backend == "emulator":
        m = circuit.meta
        if "marked_indices" not in m:
            raise QuantumError("the emulator runs Grover rounds only (a circuit from grover_round / GroverTemplate)")
        return emulate_counts(m["n_qubits_index"], m["marked_indices"], m["iterations"], shots,
                              np.random.default_rng(seed))
    return {"cirq": _cirq, "cirq-dm": _cirq, "qsim": _cirq, "qiskit-aer": _aer, "qiskit-aer-dm": _aer,
            "braket-sv": _braket, "braket-dm": _braket}[backend](circuit, backend, int(shots), seed, device)


def success_probability(n_index_qubits: int, marked: int, iterations: int) -> float:
    """sin^2((2k+1) theta), sin theta = sqrt(M / 2^n)."""
    theta = math.asin(math.sqrt(marked / 2**n_index_qubits))
    return math.sin((2 * iterations + 1) * theta) ** 2


def emulate_counts(n_index_qubits: int, marked_indices, iterations: int, shots: int,
                   rng: np.random.Generator) -> dict[int, int]:
    """Exact sampling of a Grover round's index measurement (see module docstring)."""
    size = 2**n_index_qubits
    marked = np.asarray(marked_indices, dtype=np.int64)
    p = success_probability(n_index_qubits, marked.size, iterations)
    hits = int(rng.binomial(shots, p)) if 0 < marked.size < size else (shots if marked.size == size else 0)
    out: Counter = Counter()
    if hits:
        out.update(marked[rng.integers(0, marked.size, hits)].tolist())
    if shots - hits:
        # Uniform over the unmarked indices: draw ranks among them, then map ranks to indices.
        ranks = rng.integers(0, size - marked.size, shots - hits)
        srt = np.sort(marked)
        out.update((ranks + np.searchsorted(srt - np.arange(srt.size), ranks, side="right")).tolist())
    return dict(out)


def _cirq(circuit: Circuit, backend: str, shots: int, seed, device: str = "CPU") -> dict[int, int]:
    import cirq

    c = emit(circuit, "cirq")
    if backend == "qsim":
        import qsimcirq

        sim = qsimcirq.QSimSimulator(qsimcirq.QSimOptions(use_gpu=device == "GPU"), seed=seed)
    elif backend == "cirq-dm":
        sim = cirq.DensityMatrixSimulator(seed=seed)
    else:
        sim = cirq.Simulator(seed=seed)
    res = sim.run(c, repetitions=shots)
    bits = circuit.measured_clbits
    cols = np.column_stack([res.measurements[f"c{b}"][:, 0] for b in bits])
    weights = np.array([1 << b for b in bits], dtype=np.int64)
    return dict(Counter((cols.astype(np.int64) @ weights).tolist()))


def _aer(circuit: Circuit, backend: str, shots: int, seed, device: str = "CPU") -> dict[int, int]:
    from qiskit_aer import AerSimulator

    from .emit.to_qiskit import to_qiskit

    sim = AerSimulator(method="density_matrix" if backend == "qiskit-aer-dm" else "statevector",
                       seed_simulator=seed, device=device)
    qc = to_qiskit(circuit, simulator_native=True)  # every gate native to Aer's state vector
    if backend == "qiskit-aer-dm":  # Aer's density-matrix method has no mcx: let transpile expand it
        from qiskit import transpile

        qc = transpile(qc, target=_aer_target("density_matrix", device), optimization_level=0)
    counts = sim.run(qc, shots=shots).result().get_counts()
    # Qiskit's keys are bit strings with classical bit 0 on the right, every classical bit included: keep the
    # outputs (bits that feed forward, as a measured uncompute's, are not).
    mask = sum(1 << b for b in circuit.measured_clbits)
    out: Counter = Counter()
    for k, v in counts.items():
        out[int(k.replace(" ", ""), 2) & mask] += int(v)
    return dict(out)


@lru_cache(maxsize=4)
def _aer_target(method: str, device: str):
    """Aer's Target for a simulation method, built once: AerSimulator builds a new one on every
    access, and transpile(qc, backend) reads it about 80 times a circuit (90 % of a round's time)."""
    from qiskit_aer import AerSimulator

    return AerSimulator(method=method, device=device).target


@lru_cache(maxsize=2)
def _braket_device(name: str):
    from braket.devices import LocalSimulator

    return LocalSimulator(name)


def _braket(circuit: Circuit, backend: str, shots: int, seed, device: str = "CPU") -> dict[int, int]:
    """Braket's local simulators take no seed, so qfp asks them for the exact outcome
    probabilities of the measured qubits (shots=0, Probability result type) and samples the
    shots from those with the seeded generator: reproducible, and the same distribution."""
    import warnings

    meas = [op for op in circuit.ops if GATES[op.name].kind == "measure" and GATES[op.name].basis == "Z"]
    body = Circuit(circuit.num_qubits, tuple(op for op in circuit.ops if op not in meas), circuit.registers,
                   circuit.num_clbits, circuit.name)
    bc = emit(body, "braket")
    qubits = [op.targets[0] for op in meas]
    order = sorted(qubits)  # Braket permutes a Probability over unsorted targets wrongly: ask in order
    bc.probability(target=order)
    dev = _braket_device("braket_dm" if backend == "braket-dm" else "braket_sv")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)  # "noise-free circuit on the density matrix simulator"
        raw = np.asarray(dev.run(bc, shots=0).result().values[0], dtype=float)
    # Probability is indexed big-endian over ``order``; reorder to the measurement order.
    k = len(qubits)
    probs = np.transpose(raw.reshape((2,) * k), [order.index(q) for q in qubits]).reshape(-1)
    probs = np.clip(probs, 0.0, None)
    draws = np.random.default_rng(seed).multinomial(shots, probs / probs.sum())
    out = {}
    for idx in np.flatnonzero(draws):
        bits = [(int(idx) >> (k - 1 - j)) & 1 for j in range(k)]
        out[sum(b << op.clbit for b, op in zip(bits, meas))] = int(draws[idx])
    return out
