"""IR -> OpenQASM 3 text; gate names from the gate table, multi-controlled gates with ctrl/negctrl
modifiers.

Dialects: ``"stdgates"`` (``include "stdgates.inc"``: cx, ccx, sdg ...; what Qiskit's importer
and most tools read; the table's ``qasm3`` spec) and ``"braket"`` (Braket's built-in names cnot,
ccnot, si, ti, no include: Braket's parser does not ship stdgates.inc; the ``qasm3_braket`` spec).

``mcz``: ``"ctrl"`` (default) writes a multi-controlled Z as ``ctrl(k) @ z``; ``"h-mcx-h"`` writes it
as ``h t; ctrl(k) @ x ...; h t;`` (the same unitary), for tools that take multi-controlled X but not
Z: pyqasm 1.3 rejects ``ctrl(k) @ z`` for k >= 2, valid OpenQASM 3 as it is."""

from __future__ import annotations

from ..errors import EmitError
from ..gates import GATES
from ..ir import Circuit, Op, open_controls_as_x
from .common import spec

DIALECTS = {"stdgates": "qasm3", "braket": "qasm3-braket"}
MCZ_FORMS = ("ctrl", "h-mcx-h")


def _modifiers(op: Op) -> str:
    """ctrl(k) @ / negctrl(k) @ for runs of equal control values."""
    mods: list[list] = []
    for v in op.control_values:
        kind = "ctrl" if v else "negctrl"
        if mods and mods[-1][0] == kind:
            mods[-1][1] += 1
        else:
            mods.append([kind, 1])
    return " ".join(f"{k}({n}) @" if n > 1 else f"{k} @" for k, n in mods)


def _call(name: str, params, target: str) -> str:
    word = spec(GATES[name], target)
    return f"{word}({', '.join(repr(p) for p in params)})" if params else word


def _lines(op: Op, target: str, mcz: str = "ctrl") -> list[str]:
    g, t = GATES[op.name], [f"q[{i}]" for i in op.targets]
    if mcz == "h-mcx-h" and g.multi_controlled and g.controlled[1] == "Z" and len(op.controls) >= 2:
        h = f"{_call('H', (), target)} {t[0]};"
        return [h, *_lines(Op("MCX", op.targets, op.controls, op.control_values), target), h]
    if g.kind == "measure":
        return (["h " + t[0] + ";"] if g.basis == "X" else []) + [f"c[{op.clbit}] = measure {t[0]};"]
    if g.kind == "prepare":
        return [f"reset {t[0]};"] + (["h " + t[0] + ";"] if g.basis == "X" else [])
    if not g.multi_controlled:
        return [f"{_call(op.name, op.params, target)} {', '.join(t)};"]
    # Braket's to_unitary ignores negctrl (its simulator does not): zero-controls as X conjugation there.
    pieces = open_controls_as_x(op) if target == "qasm3-braket" else [op]
    out = []
    for p in pieces:
        if p.name != op.name:
            out.append(f"{_call(p.name, (), target)} q[{p.targets[0]}];")
            continue
        qubits = ", ".join([f"q[{c}]" for c in p.controls] + t)
        out.append(f"{_modifiers(p)} {_call(g.controlled[1], (), target)} {qubits};")
    return out


def to_qasm3(circuit: Circuit, dialect: str = "stdgates", *, mcz: str = "ctrl") -> str:
    if dialect not in DIALECTS:
        raise EmitError(f"unknown OpenQASM 3 dialect {dialect!r}; allowed: {tuple(DIALECTS)}")
    if mcz not in MCZ_FORMS:
        raise EmitError(f"unknown multi-controlled Z form {mcz!r}; allowed: {MCZ_FORMS}")
    target = DIALECTS[dialect]
    lines = ["OPENQASM 3.0;"] + (['include "stdgates.inc";'] if dialect == "stdgates" else [])
    lines.append(f"qubit[{circuit.num_qubits}] q;")
    if circuit.num_clbits:
        lines.append(f"bit[{circuit.num_clbits}] c;")
    for op in circuit.ops:
        body = _lines(op, target, mcz)
        if op.condition is not None:
            lines.append(f"if (c[{op.condition}]) {{ {' '.join(body)} }}")
        else:
            lines.extend(body)
    return "\n".join(lines) + "\n"
