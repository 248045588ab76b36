"""How many disjoint copies of a circuit fit on a device, exactly.

A circuit's footprint is its interaction graph (a node per qubit, an edge per pair a two-qubit gate
acts on), taken from the circuit as routed onto the device. Every placement is a subgraph
monomorphism of the footprint into the device's coupling graph (rustworkx's VF2; only the qubit set
of a placement matters); the most copies is a maximum set packing of those qubit sets, solved exactly
as an integer program (``scipy.optimize.milp``, HiGHS). With ``gap=True`` no device coupling may join
two different copies (a one-qubit idle border against crosstalk). :func:`greedy_copies` is a lower
bound only, for comparison.

Devices: any fake backend's coupling map (:func:`device_graph`), and :func:`heavy_hex`, IBM's
heavy-hex rule (rows of qubits joined by bridge qubits every 4 columns, offsets alternating), which
rebuilds Eagle's 127-qubit map exactly (R = 7 rows of 15, 4 bridges; a test checks the isomorphism
with FakeSherbrooke) and, with R = 13 rows of 27 and 7 bridges, gives 433 qubits: a reconstruction
of Osprey's published size, not an official map.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .errors import QuantumError
from .extras import require
from .gates import GATES
from .ir import Circuit

#: placements enumerated before giving up (each is a qubit set; memory ~ 100 bytes each)
MAX_PLACEMENTS = 500_000


class PackingError(QuantumError):
    """A footprint that does not fit, or a search too large to enumerate."""


@dataclass(frozen=True)
class Packing:
    """copies: the most disjoint placements (exact unless method says greedy); placements: their qubit
    sets (device indices); candidates: distinct placements found; method: how it was solved."""

    copies: int
    placements: tuple[tuple[int, ...], ...]
    candidates: int
    gap: bool
    method: str


def footprint(circuit: Circuit) -> tuple[int, list[tuple[int, int]]]:
    """(number of qubits used, undirected edges between used qubits renumbered 0..k-1) of the circuit's
    two-qubit gates; qubits touched only by one-qubit gates are nodes without edges."""
    used: dict[int, int] = {}
    edges = set()
    for op in circuit.ops:
        if GATES[op.name].kind == "measure" or op.name == "PREP_Z":
            continue
        for q in op.qubits:
            used.setdefault(q, len(used))
        if len(op.qubits) == 2:
            a, b = sorted(used[q] for q in op.qubits)
            edges.add((a, b))
        elif len(op.qubits) > 2:
            raise PackingError(f"{op.name} acts on {len(op.qubits)} qubits: route the circuit to the device first")
    return len(used), sorted(edges)


def _graph(n: int, edges):
    rx = require("rustworkx", "circuit packing")
    g = rx.PyGraph()
    g.add_nodes_from(range(n))
    g.add_edges_from_no_data(sorted({tuple(sorted(e)) for e in edges if e[0] != e[1]}))
    return g


def device_graph(name: str) -> tuple[int, list[tuple[int, int]]]:
    """(qubits, undirected couplings) of a fake backend of qiskit_ibm_runtime.fake_provider, e.g.
    "fake_sherbrooke" (Eagle, 127), "fake_torino" (Heron r1, 133), "fake_fez" (Heron r2, 156)."""
    from .noise.calibration import fake_backends

    backends = fake_backends()
    if name not in backends:
        raise PackingError(f"unknown fake backend {name!r}; known: {sorted(backends)[:8]} ... ({len(backends)})")
    b = backends[name]()
    return b.num_qubits, sorted({tuple(sorted(e)) for e in b.coupling_map.get_edges()})


def heavy_hex(rows: int, row_length: int) -> tuple[int, list[tuple[int, int]]]:
    """(qubits, couplings) of :func:`heavy_hex_layout`'s lattice."""
    n, edges, _ = heavy_hex_layout(rows, row_length)
    return n, edges


def heavy_hex_layout(rows: int, row_length: int) -> tuple[int, list[tuple[int, int]], dict[int, tuple[float, float]]]:
    """IBM's heavy-hex rule: ``rows`` rows of ``row_length`` qubits (the first row without its last
    qubit, the last without its first), joined between rows r and r+1 by a bridge qubit at columns
    0, 4, 8, ... (r even) or 2, 6, 10, ... (r odd). Numbered row by row, each row's bridges after it,
    as IBM numbers Eagle. (rows, row_length) = (7, 15): 127 qubits, FakeSherbrooke's map edge for edge;
    (13, 27): 433. Returns (qubits, couplings, {qubit: (column, row)} for drawing)."""
    if rows < 2 or row_length < 3 or row_length % 4 != 3:
        raise PackingError(f"heavy-hex needs rows >= 2 and row_length = 3 mod 4 (bridges every 4 columns), got "
                           f"rows={rows}, row_length={row_length}")
    index: dict[tuple, int] = {}
    pos: dict[int, tuple[float, float]] = {}
    edges = []
    n = 0
    for r in range(rows):
        cols = range(row_length - 1) if r == 0 else range(1, row_length) if r == rows - 1 else range(row_length)
        for c in cols:
            index[(r, c)] = n
            pos[n] = (float(c), float(-2 * r))
            if (r, c - 1) in index:
                edges.append((n - 1, n))
            n += 1
        if r < rows - 1:
            for c in range(0 if r % 2 == 0 else 2, row_length, 4):
                index[("bridge", r, c)] = n
                pos[n] = (float(c), float(-2 * r - 1))
                edges.append((index[(r, c)], n))
                n += 1
    for r in range(rows - 1):  # bridges down to the next row, once its qubits are numbered
        for c in range(0 if r % 2 == 0 else 2, row_length, 4):
            edges.append((index[("bridge", r, c)], index[(r + 1, c)]))
    return n, sorted(edges), pos


def placements(device: tuple[int, list], fp: tuple[int, list]) -> list[tuple[int, ...]]:
    """Distinct qubit sets (sorted device indices) onto which the footprint embeds (edges onto couplings)."""
    rx = require("rustworkx", "circuit packing")
    dn, de = device
    fn, fe = fp
    if fn > dn:
        raise PackingError(f"the footprint has {fn} qubits; the device has {dn}")
    g, h = _graph(dn, de), _graph(fn, fe)
    found = set()
    for mapping in rx.vf2_mapping(g, h, subgraph=True, induced=False, id_order=False):
        found.add(tuple(sorted(mapping)))
        if len(found) > MAX_PLACEMENTS:
            raise PackingError(f"more than {MAX_PLACEMENTS:,} placements of a {fn}-qubit footprint on {dn} qubits; "
                               "pack a smaller footprint")
    if not found:
        raise PackingError(f"the {fn}-qubit footprint ({len(fe)} couplings) does not embed in the device")
    return sorted(found)


def _conflicts(device, sets, gap: bool):
    """Rows of the packing constraints: per device qubit (and, with a gap, per coupling) the sets
    that touch it; each row may hold at most one chosen set."""
    dn, de = device
    touching = [[] for _ in range(dn)]
    for j, s in enumerate(sets):
        for q in s:
            touching[q].append(j)
    rows = [sorted(t) for t in touching if len(t) > 1]
    if gap:
        for a, b in de:
            both = sorted(set(touching[a]) | set(touching[b]))
            if len(both) > 1:
                rows.append(both)
    return rows


def max_copies(device: tuple[int, list], circuit_or_footprint, *, gap: bool = False) -> Packing:
    """The most disjoint copies of a footprint (or a routed circuit's) on a device, exactly (milp)."""
    from scipy.optimize import Bounds, LinearConstraint, milp
    from scipy.sparse import coo_array

    fp = footprint(circuit_or_footprint) if isinstance(circuit_or_footprint, Circuit) else circuit_or_footprint
    sets = placements(device, fp)
    rows = _conflicts(device, sets, gap)
    if not rows:  # nothing conflicts: every placement is its own copy
        return Packing(len(sets), tuple(sets), len(sets), gap, "exact (no conflicts)")
    r = np.concatenate([np.full(len(row), i) for i, row in enumerate(rows)])
    c = np.concatenate([np.asarray(row) for row in rows])
    a = coo_array((np.ones(r.size), (r, c)), shape=(len(rows), len(sets))).tocsr()
    res = milp(-np.ones(len(sets)), constraints=LinearConstraint(a, -np.inf, 1.0), integrality=np.ones(len(sets)),
               bounds=Bounds(0, 1))
    if not res.success:
        raise PackingError(f"the set-packing program did not solve: {res.message}")
    chosen = tuple(sets[j] for j in np.flatnonzero(res.x > 0.5))
    return Packing(len(chosen), chosen, len(sets), gap, "exact (VF2 placements + milp set packing, HiGHS)")


def greedy_copies(device: tuple[int, list], circuit_or_footprint, *, gap: bool = False) -> Packing:
    """A lower bound: placements taken in order while they fit (not optimal)."""
    fp = footprint(circuit_or_footprint) if isinstance(circuit_or_footprint, Circuit) else circuit_or_footprint
    sets = placements(device, fp)
    nbr = [set() for _ in range(device[0])]
    for a, b in device[1]:
        nbr[a].add(b)
        nbr[b].add(a)
    blocked: set[int] = set()
    chosen = []
    for s in sets:
        if blocked.isdisjoint(s):
            chosen.append(s)
            blocked.update(s)
            if gap:
                blocked.update(*(nbr[q] for q in s))
    return Packing(len(chosen), tuple(chosen), len(sets), gap, "greedy (a lower bound)")
