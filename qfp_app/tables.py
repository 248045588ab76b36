"""Tables the demo and README print: the paper's routes as qfp builds them, solver comparisons."""

from __future__ import annotations

import time
from dataclasses import dataclass

from qfp_graph import PAPER_ROUTES, FlightMesh, PaperRoute, fuel_model, shortest_path, weigh
from qfp_graph.sssp import METHODS


@dataclass(frozen=True)
class RouteRow:
    """One Table I row: the paper's figures and qfp's (distance km, layers, V, E)."""

    paper: PaperRoute
    distance_km: float
    nodes: int
    edges: int
    fixes: int

    @property
    def paper_matches_formula(self) -> bool:
        return (self.paper.paper_nodes, self.paper.paper_edges) == (
            self.paper.expected_nodes(), self.paper.expected_edges())


def paper_route_rows(seed: int = 0) -> list[RouteRow]:
    """Build all nine paper meshes (p = 5, the paper's midpoints) and tabulate them."""
    rows = []
    for r in PAPER_ROUTES:
        route = r.route()
        mesh = r.mesh(seed=seed)
        fixes = sum(w.kind == "fix" for w in route.waypoints)
        rows.append(RouteRow(r, route.distance_km, mesh.num_nodes, mesh.num_edges, fixes))
    return rows


def routes_markdown(rows: list[RouteRow]) -> str:
    head = ("| Route | ICAO | Category | Distance km (paper / qfp) | Waypoints/Midpoints | "
            "Nodes/Edges paper | Nodes/Edges qfp = formula | Note |\n|---|---|---|---|---|---|---|---|\n")
    lines = []
    for x in rows:
        p = x.paper
        note = "" if x.paper_matches_formula else _mismatch_note(p)
        lines.append(
            f"| {p.name} | {p.origin}-{p.destination} | {p.category} | {p.paper_distance_km:.1f} / "
            f"{x.distance_km:.1f} | {p.waypoints}/{p.midpoints} | {p.paper_nodes}/{p.paper_edges} | "
            f"{x.nodes}/{x.edges} | {note} |"
        )
    return head + "\n".join(lines) + "\n"


def _mismatch_note(p: PaperRoute) -> str:
    """Explain a row whose printed V/E disagree with V = 6(L-2)+2, E = 36(L-3)+12."""
    twin = next((q for q in PAPER_ROUTES if (q.expected_nodes(), q.expected_edges()) == (p.paper_nodes, p.paper_edges)), None)
    if twin is not None:
        return (f"paper prints {p.paper_nodes}/{p.paper_edges}, the formula's value for {twin.name} "
                f"(L={twin.layers}); this row's L={p.layers} gives {p.expected_nodes()}/{p.expected_edges()}")
    return f"paper's V/E disagree with its formula for L={p.layers}"


def solver_rows(mesh: FlightMesh, models=("paper", "openap")) -> list[dict]:
    """Solve ``mesh`` re-weighted by each fuel model with every classical method."""
    rows = []
    for name in models:
        weighted = weigh(mesh, fuel_model(name))
        for method in METHODS:
            t0 = time.perf_counter()
            res = shortest_path(weighted, method)
            dt = time.perf_counter() - t0
            rows.append({"fuel_model": name, "method": method, "fuel_kg": res.cost_kg,
                         "expansions": res.expansions, "time_ms": dt * 1e3})
    return rows
