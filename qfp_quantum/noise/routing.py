"""Lower and route a circuit to a device's native gates and coupling map before a noisy run.

Qiskit's transpiler does it (``transpile`` with the noise model's basis and coupling map, seeded);
an all-to-all model without a basis takes qfp's own lowering instead. The routed circuit comes back
as a qfp IR circuit over the physical qubits it uses, renumbered 0..k-1, with the noise model
restricted to those qubits: that one routed circuit is what Aer, Cirq and Braket all run. The record
says which method routed it."""

from __future__ import annotations

from dataclasses import dataclass

from ..emit import emit
from ..extras import require
from ..gates import GATES
from ..ir import Circuit, Op, make_op
from ..lower import lower
from .model import NoiseError, NoiseModel

#: Qiskit instruction name -> qfp gate name, for what the transpiler returns in a device basis
FROM_QISKIT = {"x": "X", "sx": "SX", "sxdg": "SXDG", "rz": "RZ", "cx": "CX", "cz": "CZ", "h": "H", "s": "S",
               "sdg": "SDG", "t": "T", "tdg": "TDG", "y": "Y", "z": "Z", "swap": "SWAP", "reset": "PREP_Z",
               "measure": "MEAS_Z"}
TO_QISKIT = {v: k for k, v in FROM_QISKIT.items()}
ALL_TO_ALL = "qfp lower(strategy='clean-ancilla', basis='clifford+t'), all-to-all (no routing)"


@dataclass(frozen=True)
class RoutedCircuit:
    """circuit: over k qubits; physical[i]: the device qubit that circuit qubit i is; noise: the model
    restricted to those qubits; method: who routed it and how (recorded with every result)."""

    circuit: Circuit
    physical: tuple[int, ...]
    noise: NoiseModel
    method: str

    def on_device(self, num_qubits: int) -> Circuit:
        """The routed circuit over the device's own ``num_qubits`` qubits (circuit qubit i -> physical[i])."""
        ops = tuple(make_op(op.name, [self.physical[q] for q in op.targets], params=op.params, clbit=op.clbit)
                    for op in self.circuit.ops)
        return Circuit(num_qubits, ops, (), self.circuit.num_clbits, self.circuit.name)


def restrict(noise: NoiseModel, physical: tuple[int, ...]) -> NoiseModel:
    """The model on device qubits ``physical`` renumbered 0..k-1 (gate entries and coupling map too)."""
    index = {p: i for i, p in enumerate(physical)}
    gates = {}
    for (name, qs), gn in noise.gates.items():
        if qs is None:
            gates[(name, None)] = gn
        elif all(q in index for q in qs):
            gates[(name, tuple(index[q] for q in qs))] = gn
    cmap = None if noise.coupling_map is None else tuple(
        (index[a], index[b]) for a, b in noise.coupling_map if a in index and b in index)
    return NoiseModel(noise.name, tuple(noise.qubits[p] for p in physical), gates, cmap, noise.basis,
                      noise.ideal_gates, f"{noise.source}; device qubits {list(physical)}")


def from_qiskit(qc) -> tuple[Circuit, tuple[int, ...]]:
    """A transpiled QuantumCircuit as a qfp circuit over the qubits it uses (renumbered), and their
    device indices."""
    ops = []
    used: dict[int, int] = {}
    for inst in qc.data:
        name = inst.operation.name
        if name in ("barrier", "delay", "id"):
            continue
        if name not in FROM_QISKIT:
            raise NoiseError(f"the routed circuit holds {name!r}, which qfp's gate table does not know; "
                             f"expected one of {sorted(FROM_QISKIT)}")
        qs = [qc.find_bit(q).index for q in inst.qubits]
        for q in qs:
            used.setdefault(q, len(used))
        ops.append((FROM_QISKIT[name], qs, [float(p) for p in inst.operation.params],
                    [qc.find_bit(c).index for c in inst.clbits]))
    physical = tuple(sorted(used))
    index = {p: i for i, p in enumerate(physical)}
    out: list[Op] = []
    for name, qs, params, clbits in ops:
        local = [index[q] for q in qs]
        if name == "MEAS_Z":
            out.append(make_op(name, local, clbit=clbits[0]))
        else:
            out.append(make_op(name, local, params=params))
    return Circuit(max(len(physical), 1), tuple(out), (), qc.num_clbits, qc.name), physical


def lower_for_noise(circuit: Circuit) -> Circuit:
    """The lowering of every all-to-all noisy run: multi-controlled gates by a clean-ancilla Toffoli
    ladder, then Clifford+T (1- and 2-qubit gates, which a noise model has entries for)."""
    return lower(circuit, strategy="clean-ancilla", basis="clifford+t")


def route(circuit: Circuit, noise: NoiseModel, *, optimization_level: int = 1, seed: int = 0) -> RoutedCircuit:
    """``circuit`` ready for a noisy run on ``noise``: in its native basis on its coupling map
    (Qiskit's transpiler, seeded) or, for an all-to-all model without a basis (``uniform_noise``),
    lowered by qfp (:func:`lower_for_noise`, no routing needed)."""
    if noise.basis is None and noise.coupling_map is None:
        lowered = lower_for_noise(circuit)
        if lowered.num_qubits > noise.num_qubits:
            raise NoiseError(f"the lowered circuit has {lowered.num_qubits} qubits; noise model {noise.name!r} has "
                             f"{noise.num_qubits}")
        return RoutedCircuit(lowered, tuple(range(lowered.num_qubits)), noise, ALL_TO_ALL)
    if noise.basis is None:
        raise NoiseError(f"noise model {noise.name!r} has a coupling map but no native basis; give it a basis to "
                         "route to")
    if circuit.num_qubits > noise.num_qubits:
        raise NoiseError(f"circuit has {circuit.num_qubits} qubits; device {noise.name!r} has {noise.num_qubits}")
    qiskit = require("qiskit", "routing to a device")
    from qiskit.transpiler import CouplingMap

    basis = [TO_QISKIT[g] for g in noise.basis if g in TO_QISKIT and GATES[g].kind != "measure"]
    cmap = CouplingMap(list(noise.coupling_map)) if noise.coupling_map else None
    qc = qiskit.transpile(emit(circuit, "qiskit"), basis_gates=basis, coupling_map=cmap,
                          optimization_level=optimization_level, seed_transpiler=seed)
    routed, physical = from_qiskit(qc)
    method = (f"qiskit {qiskit.__version__} transpile(optimization_level={optimization_level}, "
              f"seed_transpiler={seed}) to {basis} on {noise.name}'s coupling map")
    return RoutedCircuit(routed, physical, restrict(noise, physical), method)
