"""Test utility: a circuit with mid-circuit X measurements and feed-forward made unitary by deferred
measurement, so that an equivalence checker (MQT QCEC) can compare it with a unitary reference."""

from __future__ import annotations

from qfp_quantum.gates import GATES
from qfp_quantum.ir import Circuit, Op, Register, make_op


def defer_measurements(c: Circuit) -> Circuit:
    """Each ``MEAS_X q -> m`` followed at once by ``PREP_Z q`` becomes ``H q; SWAP(q, r_m)`` with a fresh
    record qubit r_m (measure-and-reset is a swap into a fresh |0> whose content is never touched
    again); an op conditioned on m gets r_m as one more control (Z -> CZ, CZ -> a 2-control Z); at the
    end H on every record. Where the feed-forward undoes the measurement's phase exactly (a measured
    uncompute), the records end in |0>, so the result equals the original on clean ancillas."""
    ops, record, out = list(c.ops), {}, []
    n = c.num_qubits
    k = 0
    while k < len(ops):
        op = ops[k]
        g = GATES[op.name]
        if g.kind == "measure":
            nxt = ops[k + 1] if k + 1 < len(ops) else None
            if g.basis != "X" or nxt is None or nxt.name != "PREP_Z" or nxt.targets != op.targets:
                raise ValueError(f"op {k}: only X measurements followed by a reset of the same qubit are deferred")
            r = n + len(record)
            record[op.clbit] = r
            out += [make_op("H", op.targets[0]), make_op("SWAP", (op.targets[0], r))]
            k += 2
            continue
        if op.condition is not None:
            r = record[op.condition]
            if op.name == "Z":
                out.append(make_op("CZ", (r, op.targets[0])))
            elif op.name == "CZ":
                out.append(make_op("MCZ", op.targets[1], (op.targets[0], r)))
            else:
                raise ValueError(f"op {k}: conditioned {op.name} is not deferred by this utility")
        else:
            out.append(Op(op.name, op.targets, op.controls, op.control_values, op.params))
        k += 1
    out += [make_op("H", r) for r in record.values()]
    regs = tuple(c.registers) + ((Register("record", n, len(record)),) if record else ())
    return Circuit(n + len(record), tuple(out), regs, 0, c.name + "|deferred")
