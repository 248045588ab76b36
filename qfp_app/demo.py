"""The main job behind ./scripts/demo: mesh New York - Chicago, weigh it, solve it every way."""

from __future__ import annotations

import argparse
from pathlib import Path

from rich.console import Console
from rich.table import Table

from qfp_graph import build_mesh, shortest_path
from qfp_graph.paper import route_spec
from qfp_quantum import QuantumMinFinder

from .browser import has_chromium
from .mesh_page import write_mesh_page
from .plots import plot_mesh_png
from .records import write_csv
from .tables import paper_route_rows, routes_markdown, solver_rows


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description="qfp demo: one route meshed, weighted and solved")
    ap.add_argument("--route", default="KJFK-KORD", help="paper route name, or any ORIG-DEST ICAO pair")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--out", default="out", help="output folder (CSV, PNG)")
    args = ap.parse_args(argv)
    console = Console()
    pr = route_spec(args.route)
    route = pr.route()
    mesh = build_mesh(route, perturbations=5, midpoints=pr.midpoints, seed=args.seed)
    console.print(f"[bold]{pr.name}[/]: {route.distance_km:.1f} km, {mesh}")

    rows = solver_rows(mesh)
    table = Table(title=f"{pr.name}: least-fuel path, every fuel model and method")
    for col in ("fuel model", "method", "fuel (kg)", "expansions", "time (ms)"):
        table.add_column(col, justify="right")
    for r in rows:
        table.add_row(r["fuel_model"], r["method"], f"{r['fuel_kg']:.1f}", str(r["expansions"]), f"{r['time_ms']:.2f}")
    console.print(table)

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    write_csv(rows, out / "demo_solvers.csv")
    best = shortest_path(mesh, "dag")
    png = plot_mesh_png(mesh, out / "demo_mesh.png", paths={"original route": mesh.original_path,
                                                            "least-fuel path": best.path},
                        title=f"{pr.name}: mesh (altitude by colour) and least-fuel path")

    shot = out / "mesh_screenshot.png" if has_chromium() else None  # a picture of the page, for a person
    pages = write_mesh_page(mesh, out / "mesh.html", min_finder=QuantumMinFinder("emulator", seed=args.seed),
                            screenshot=shot)
    routes = paper_route_rows(seed=args.seed)
    md = routes_markdown(routes)
    (out / "paper_routes.md").write_text(md)
    console.print("\n[bold]The paper's routes (Table I) as qfp builds them[/]")
    console.print(md)
    console.print(f"wrote {out / 'demo_solvers.csv'}, {png}, {', '.join(map(str, pages))}, {out / 'paper_routes.md'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
