"""The paper's Table I (routes) and Table III (gate times by flight category), recomputed from qfp's
own runs of quantum-enhanced Dijkstra, plus the estimated full-route quantum time per modality
against the measured classical time.

Method (Table III): every Grover round that Dürr-Høyer runs (emulator) during quantum Dijkstra on a
route is rebuilt as its circuit (``grover_round`` with that round's N, iterations and marked set, the
paper's "marked" oracle), lowered to the paper's basis (logical-AND), and its X, H, CNOT and Z-measure
gates are counted; a gate's time on a route is its count summed over all rounds times the profile's
gate time. A category's value is the mean over its routes. The full-route estimate sums, over all
rounds, the serial gate time and the critical path of each round's circuit.
"""

from __future__ import annotations

import time
from collections import Counter
from dataclasses import asdict, dataclass, fields
from pathlib import Path

import numpy as np

from qfp_graph import CATEGORIES, PAPER_ROUTES, paper_route, shortest_path
from qfp_quantum import QuantumMinFinder, gate_counts, grover_round
from qfp_quantum.modalities import available_profiles, estimate, load_profile

from . import quito
from .plots import pyplot
from .sweeps import Grid, run_cells
from .tables import paper_route_rows, routes_markdown

TABLE3_GATES = ("X", "H", "CX", "MEAS_Z")
#: The paper's Table III (milliseconds), per category and technology, for X, H, CNOT, Z meas.
PAPER_TABLE3_MS = {
    "Short Domestic": {"Superconductors": (0.571, 0.0924, 0.3056, 0.0440), "Neutral Atoms": (152.3, 46.06, 157.9, 352.0),
                       "Ion Traps": (285.6, 92.40, 1667.0, 440.0)},
    "Long Domestic": {"Superconductors": (0.6314, 0.0988, 0.3439, 0.0461), "Neutral Atoms": (168.4, 49.23, 177.7, 368.8),
                      "Ion Traps": (315.7, 98.76, 1876.0, 461.0)},
    "International": {"Superconductors": (0.6355, 0.0996, 0.3065, 0.0463), "Neutral Atoms": (169.5, 49.65, 158.4, 370.4),
                      "Ion Traps": (317.7, 99.60, 1672.0, 463.0)},
}
PROFILE_TO_PAPER = {"superconducting": "Superconductors", "trapped_ion": "Ion Traps", "neutral_atom": "Neutral Atoms"}


@dataclass
class RouteRun:
    name: str
    category: str
    rounds: int
    oracle_calls: int
    exact: bool
    gate_counts: dict[str, int]
    serial_s: dict[str, float]
    critical_path_s: dict[str, float]
    classical_s: float


def _round_cost(key, profiles, cache):
    if key not in cache:
        n, k, marked = key
        values = np.ones(n)
        values[list(marked)] = 0.0
        c = grover_round(values, 0.5, k)
        counts = gate_counts(c, basis="paper").gates
        est = {p.name: estimate(c, p) for p in profiles}
        cache[key] = (counts, {nm: e.serial_s for nm, e in est.items()}, {nm: e.critical_path_s for nm, e in est.items()})
    return cache[key]


_ROUND_COSTS: dict = {}  # one process's cache of round costs (gate counts, times) by (n, k, marked)


def route_cell(route: str, seed: int = 0) -> dict:
    """One paper route (a sweep cell): quantum Dijkstra on the emulator, every round's gate counts and
    times per profile, and the measured classical heap Dijkstra; a :class:`RouteRun` as a dict."""
    r = paper_route(route)
    profiles = [load_profile(p) for p in available_profiles()]
    mesh = r.mesh(seed=seed)
    t0 = time.perf_counter()
    shortest_path(mesh, "heap")
    classical = time.perf_counter() - t0
    finder = QuantumMinFinder("emulator", seed=seed, record=True)
    q = shortest_path(mesh, "minfinder", min_finder=finder)
    counts: Counter = Counter()
    serial = dict.fromkeys((p.name for p in profiles), 0.0)
    crit = dict(serial)
    for key in finder.rounds:
        c, s, cp = _round_cost(key, profiles, _ROUND_COSTS)
        counts.update(c)
        for nm in serial:
            serial[nm] += s[nm]
            crit[nm] += cp[nm]
    return asdict(RouteRun(r.name, r.category, len(finder.rounds), int(q.min_finder["oracle_calls"]), q.exact,
                           dict(counts), serial, crit, classical))


def run_routes(routes=PAPER_ROUTES, *, seed: int = 0, progress=None, out_dir=None, executor=None) -> list[RouteRun]:
    """Every route as a cell; with ``out_dir`` through the sweep runner (streamed there, resumable,
    on ``executor`` if given), else one after another in this process."""
    grid = Grid("paper_routes", "qfp_app.reproduce:route_cell", {"route": [r.name for r in routes], "seed": [seed]})
    rows = run_cells(grid, out_dir, executor=executor, progress=progress and (lambda *_: progress()))
    keep = {f.name for f in fields(RouteRun)}
    return [RouteRun(**{k: v for k, v in row.items() if k in keep}) for row in rows]


def table3_markdown(runs: list[RouteRun]) -> str:
    """Per category and modality: qfp's mean gate time (ms) for X, H, CNOT, Z meas | the paper's value."""
    lines = ["| Category | Technology | X ms (qfp / paper) | H ms | CNOT ms | Z meas. ms |", "|---|---|---|---|---|---|"]
    for cat in CATEGORIES:
        rs = [r for r in runs if r.category == cat]
        if not rs:
            continue
        for pname in available_profiles():
            prof = load_profile(pname)
            paper = PAPER_TABLE3_MS[cat].get(PROFILE_TO_PAPER.get(pname, ""), (None,) * 4)
            cells = []
            for g, pv in zip(TABLE3_GATES, paper):
                ours = np.mean([r.gate_counts.get(g, 0) * prof.time_s(g) for r in rs]) * 1e3
                cells.append(f"{ours:.4g} / {pv if pv is not None else 'n/a'}")
            lines.append(f"| {cat} | {pname} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def route_time_markdown(runs: list[RouteRun]) -> str:
    """Estimated full-route quantum time per modality (serial / critical path) against measured classical."""
    names = available_profiles()
    head = "| Route | rounds | oracle calls | classical heap (measured) | " + " | ".join(
        f"{n} serial / critical path" for n in names) + " |"
    lines = [head, "|" + "---|" * (4 + len(names))]
    for r in runs:
        cells = [f"{r.serial_s[n]:.3g} s / {r.critical_path_s[n]:.3g} s" for n in names]
        lines.append(f"| {r.name} | {r.rounds} | {r.oracle_calls} | {r.classical_s * 1e3:.3g} ms | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def route_time_png(runs: list[RouteRun], path) -> None:
    plt = pyplot

    names = available_profiles()
    x = np.arange(len(runs))
    fig, ax = plt.subplots(figsize=(9, 4.5), dpi=110)
    width = 0.8 / (len(names) + 1)
    ax.bar(x, [r.classical_s for r in runs], width, label="classical heap Dijkstra (measured)")
    for i, n in enumerate(names, 1):
        ax.bar(x + i * width, [r.critical_path_s[n] for r in runs], width, label=f"quantum, {n} (critical path)")
    ax.set_yscale("log")
    ax.set_xticks(x + width * len(names) / 2, [r.name.replace(" - ", "-\n") for r in runs], fontsize=7)
    ax.set_ylabel("time per route (s)")
    ax.set_title("Quantum-enhanced Dijkstra (gate time only) vs classical Dijkstra")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def quito_section(rows: list[dict], png_name: str) -> list[str]:
    """The report's Figure 6 section: the table, what the numbers say, the figure."""
    shots = max(r["shots"] for r in rows)
    return [
        "## Figure 6: the IBM Quito experiment", "",
        quito.__doc__.strip().replace("\n", " "), "",
        f"Routing: {rows[0]['routing']}. Estimates from {shots} seeded shots; the ZNE row's CX and depth are the "
        "scale-5 folded circuit's. qfp's noise model has no idle-time relaxation and is Markovian, so dynamical "
        "decoupling can only add its X gates' error here; it would help against slow, coherent noise that this "
        "model (and Aer's) does not contain. Fire Opal, the paper's error suppression, is a closed service: it "
        "is not imitated.", "",
        quito.quito_markdown(rows),
        "What the numbers say (read off the rows above):", "",
        *[f"- {line}" for line in quito.findings(rows)], "",
        f"![Figure 6]({png_name})", "",
    ]


def report(out_dir, *, quick: bool = False, seed: int = 0, progress=None, executor=None) -> dict:
    """Write ``out_dir/report.md`` and its figures; quick: one route per category, Quito with 1 and 2
    iterations and fewer bootstrap rounds. The routes are sweep cells (``out_dir/sweeps``, resumable;
    on ``executor`` if given)."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    routes = [next(r for r in PAPER_ROUTES if r.category == c) for c in CATEGORIES] if quick else list(PAPER_ROUTES)
    runs = run_routes(routes, seed=seed, progress=progress, out_dir=out / "sweeps", executor=executor)
    quito_rows = quito.run_quito((1, 2) if quick else (1, 2, 3), shots=4000, seed=seed, bootstrap=20 if quick else 100)
    quito_files = quito.write_quito(quito_rows, out)
    png = out / "route_times.png"
    route_time_png(runs, png)
    md = "\n".join([
        "# qfp: the paper's tables reproduced", "",
        "## Table I: routes", "", routes_markdown(paper_route_rows(seed=seed)),
        "## Table III: gate times by flight category", "", "Method: " + __doc__.split("Method (Table III): ")[1].split(
            "The full-route")[0].strip().replace("\n", " "), "",
        "Profiles: " + "; ".join(f"{n} ({load_profile(n).description})" for n in available_profiles())
        + ". The paper took its times from Suchara et al. 2013; qfp's come from the sources each profile"
        " file cites (its header comment and every gate's ``source``).", "",
        table3_markdown(runs),
        "## Is the speed-up real? Full-route time", "",
        "Quantum time = sum over every round of its circuit's serial gate time / ASAP critical path (gates only:"
        " no readout latency, network or circuit building); classical = measured heap Dijkstra on this machine.", "",
        route_time_markdown(runs), f"![route times]({png.name})", "",
        *quito_section(quito_rows, quito_files[-1].name),
    ])
    (out / "report.md").write_text(md)
    return {"report": out / "report.md", "figure": png, "runs": runs, "quito": quito_rows, "quito_files": quito_files}
