"""One noise model, emitted to each SDK's own noise machinery, and the exact noisy distribution each
SDK's density-matrix simulator gives for it.

- Qiskit Aer: a ``qiskit_aer.noise.NoiseModel`` with one ``QuantumError`` per (instruction, qubits) the
  circuit uses (``depolarizing_error``, ``amplitude_damping_error``, ``phase_damping_error``, composed in
  the model's channel order) and a ``ReadoutError`` per measured qubit.
- Cirq: the circuit with ``cirq.depolarize``, ``cirq.amplitude_damp`` and ``cirq.phase_damp`` after
  each op, and measurements with a ``confusion_map`` for the readout error.
- Braket: the circuit with Braket's own noise instructions (``depolarizing``,
  ``two_qubit_depolarizing``, ``amplitude_damping``, ``phase_damping``) after each gate, for its local
  density-matrix simulator. (Not a ``braket...NoiseModel``: its gate criteria put one single-qubit
  channel on every qubit of a two-qubit gate alike, and a device's two qubits relax differently.)
  Braket's simulator has no asymmetric readout channel; qfp applies the confusion matrix to the exact
  probabilities it returns, as it samples every Braket result from them.

Exact distributions (``exact_distribution``) are over the measured classical bits (outcome = sum of
bit << clbit), readout included, from each SDK's density matrix.
"""

from __future__ import annotations

import numpy as np

from ..emit import emit
from ..extras import require
from ..gates import GATES
from ..ir import Circuit
from .model import NoiseError, NoiseModel

SDKS = ("qiskit", "cirq", "braket")


def _measurements(circuit: Circuit):
    meas = [op for op in circuit.ops if GATES[op.name].kind == "measure"]
    if not meas:
        raise NoiseError("the circuit measures nothing; noisy distributions are over measured bits")
    if any(GATES[op.name].basis != "Z" for op in meas):
        raise NoiseError("noisy runs measure in the Z basis only (lower without AND_DAG)")
    first = next(i for i, op in enumerate(circuit.ops) if GATES[op.name].kind == "measure")
    if any(GATES[op.name].kind != "measure" for op in circuit.ops[first:]):
        raise NoiseError("noisy runs take circuits that measure at the end only")
    body = Circuit(circuit.num_qubits, circuit.ops[:first], circuit.registers, circuit.num_clbits, circuit.name)
    return body, meas


def confusion(noise: NoiseModel, qubit: int) -> np.ndarray:
    """2 x 2 readout matrix, row = the qubit's value, column = what is read."""
    p01, p10 = noise.readout(qubit)
    return np.array([[1 - p01, p01], [p10, 1 - p10]])


def _apply_readout(probs_big_endian: np.ndarray, noise: NoiseModel, meas) -> np.ndarray:
    """Probabilities over the measured qubits (first listed = most significant) -> over clbit outcomes,
    each qubit's readout confusion applied."""
    k = len(meas)
    t = probs_big_endian.reshape((2,) * k)
    for j, op in enumerate(meas):
        t = np.moveaxis(np.tensordot(t, confusion(noise, op.targets[0]), axes=([j], [0])), -1, j)
    out = np.zeros(2 ** max(op.clbit for op in meas) * 2)
    for idx in range(2**k):
        bits = [(idx >> (k - 1 - j)) & 1 for j in range(k)]
        out[sum(b << op.clbit for b, op in zip(bits, meas))] += t.reshape(-1)[idx]
    return out


def _qubit_error(channel, aer):
    if channel.kind == "depolarizing":
        n = len(channel.qubits)
        return aer.depolarizing_error(channel.p * 4**n / (4**n - 1), n)
    if channel.kind == "amplitude_damping":
        return aer.amplitude_damping_error(channel.p)
    return aer.phase_damping_error(channel.p)


def aer_noise_model(circuit: Circuit, noise: NoiseModel):
    """The Aer NoiseModel of ``noise`` for the (instruction, qubits) pairs ``circuit`` uses."""
    aer = require("qiskit_aer.noise", "Aer noise models")
    from ..emit.to_qiskit import qiskit_gate

    noise.check(circuit)
    model = aer.NoiseModel()
    ident = aer.pauli_error([("I", 1.0)])
    done = set()
    for op in circuit.ops:
        g = GATES[op.name]
        # Aer keys errors by instruction and qubits, and composes a second error added for the same key:
        # one entry per (gate, qubits), whatever its angles (a gate's noise does not depend on them).
        if g.kind == "measure" or (op.name, op.qubits) in done:
            continue
        done.add((op.name, op.qubits))
        error = None
        for ch in noise.channels(op):
            e = _qubit_error(ch, aer)
            if len(op.qubits) == 2 and len(ch.qubits) == 1:  # lift onto the gate's two qubits (qubit 0 = right)
                e = ident.tensor(e) if ch.qubits[0] == op.qubits[0] else e.tensor(ident)
            error = e if error is None else error.compose(e)
        if error is not None:
            name = "reset" if g.kind == "prepare" else qiskit_gate(op.name, op.params).name
            model.add_quantum_error(error, name, list(op.qubits), warnings=False)
    for op in circuit.ops:
        if GATES[op.name].kind == "measure":
            q = op.targets[0]
            model.add_readout_error(aer.ReadoutError(confusion(noise, q)), [q], warnings=False)
    return model


def cirq_noisy_circuit(circuit: Circuit, noise: NoiseModel, *, measure: bool = True):
    """The Cirq circuit with noise channels after every op and readout confusion on its measurements."""
    cirq = require("cirq", "Cirq noise channels")
    from ..emit.to_cirq import cirq_gate

    noise.check(circuit)
    q = cirq.LineQubit.range(circuit.num_qubits)
    ops = []
    for op in circuit.ops:
        g = GATES[op.name]
        if g.kind == "measure":
            if measure:
                ops.append(cirq.measure(q[op.targets[0]], key=f"c{op.clbit}",
                                        confusion_map={(0,): confusion(noise, op.targets[0])}))
            continue
        if g.kind == "prepare":
            ops.append(cirq.ResetChannel().on(q[op.targets[0]]))
        else:
            ops.append(cirq_gate(op.name, op.params).on(*[q[i] for i in op.targets]))
        for ch in noise.channels(op):
            qs = [q[i] for i in ch.qubits]
            if ch.kind == "depolarizing":
                ops.append(cirq.depolarize(ch.p, n_qubits=len(qs)).on(*qs))
            elif ch.kind == "amplitude_damping":
                ops.append(cirq.amplitude_damp(ch.p).on(*qs))
            else:
                ops.append(cirq.phase_damp(ch.p).on(*qs))
    return cirq.Circuit(ops)


def braket_noisy_circuit(circuit: Circuit, noise: NoiseModel):
    """The Braket circuit (measurements removed) with Braket's noise instructions after every gate."""
    require("braket.circuits", "Braket noise channels")
    from braket.circuits import Circuit as BraketCircuit
    from braket.circuits import Instruction

    from ..emit.to_braket import braket_gate

    noise.check(circuit)
    bc = BraketCircuit()
    for q in range(circuit.num_qubits):
        bc.i(q)
    for op in circuit.ops:
        g = GATES[op.name]
        if g.kind != "unitary":
            if g.kind == "prepare":
                raise NoiseError("Braket circuits have no reset: run circuits without mid-circuit preparation")
            continue
        bc.add_instruction(Instruction(braket_gate(op.name, op.params), target=list(op.targets)))
        for ch in noise.channels(op):
            if ch.kind == "depolarizing":
                if len(ch.qubits) == 1:
                    bc.depolarizing(ch.qubits[0], ch.p)
                else:
                    bc.two_qubit_depolarizing(ch.qubits[0], ch.qubits[1], ch.p)
            elif ch.kind == "amplitude_damping":
                bc.amplitude_damping(ch.qubits[0], ch.p)
            else:
                bc.phase_damping(ch.qubits[0], ch.p)
    return bc


def exact_distribution(circuit: Circuit, noise: NoiseModel, sdk: str, *, device: str = "CPU") -> np.ndarray:
    """P(outcome) over the measured clbits under ``noise``, from ``sdk``'s density-matrix simulator
    (``device="GPU"``: Aer's GPU build, for ``sdk="qiskit"``)."""
    body, meas = _measurements(circuit)
    qubits = [op.targets[0] for op in meas]
    if sdk == "qiskit":
        require("qiskit_aer", "Aer's density matrix")
        from qiskit_aer import AerSimulator

        qc = emit(body, "qiskit")
        qc.save_probabilities(qubits=list(reversed(qubits)))  # Qiskit: first listed = least significant
        sim = AerSimulator(method="density_matrix", noise_model=aer_noise_model(body, noise), device=device)
        probs = np.asarray(sim.run(qc).result().data()["probabilities"], dtype=float)
    elif sdk == "cirq":
        cirq = require("cirq", "Cirq's density matrix")
        rho = cirq.DensityMatrixSimulator(dtype=np.complex128).simulate(
            cirq_noisy_circuit(body, noise, measure=False), qubit_order=cirq.LineQubit.range(body.num_qubits)
        ).final_density_matrix
        n = body.num_qubits
        full = np.real(np.diag(rho)).reshape((2,) * n)  # big-endian: qubit 0 is axis 0
        keep = list(qubits)
        drop = tuple(i for i in range(n) if i not in keep)
        marg = full.sum(axis=drop) if drop else full
        order = sorted(keep)
        probs = np.transpose(marg, [order.index(q) for q in keep]).reshape(-1)
    elif sdk == "braket":
        require("braket.devices", "Braket's density matrix")
        from braket.devices import LocalSimulator

        bc = braket_noisy_circuit(body, noise)
        order = sorted(qubits)  # Braket returns probabilities over the target qubits in ascending order
        bc.probability(target=order)
        raw = np.asarray(LocalSimulator("braket_dm").run(bc, shots=0).result().values[0], dtype=float)
        probs = np.transpose(raw.reshape((2,) * len(order)), [order.index(q) for q in qubits]).reshape(-1)
    else:
        raise NoiseError(f"unknown SDK {sdk!r}; allowed: {SDKS}")
    probs = np.clip(probs, 0.0, None)
    return _apply_readout(probs / probs.sum(), noise, meas)
