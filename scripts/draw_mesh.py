#!/usr/bin/env python3
"""Draw any route's mesh as an interactive 3-D page (Plotly, self-contained HTML).

Usage: .venv/bin/python scripts/draw_mesh.py --route "New York - Chicago" [--wind jet] [--quantum emulator]
       [--out out/mesh.html] [--screenshot out/mesh.png]
"""

from __future__ import annotations

import argparse

from qfp_app.mesh_page import write_mesh_page
from qfp_graph import JetStreamWind, UniformWind, build_mesh
from qfp_graph.paper import route_spec
from qfp_quantum import QuantumMinFinder


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--route", default="New York - Chicago", help="paper route name or ORIG-DEST ICAO pair")
    ap.add_argument("--perturbations", type=int, default=5)
    ap.add_argument("--wind", choices=["none", "jet", "west"], default="none")
    ap.add_argument("--quantum", default="emulator", help="backend for the quantum path, or 'none'")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--out", default="out/mesh.html")
    ap.add_argument("--screenshot", default=None, help="PNG path (needs Debian's chromium)")
    args = ap.parse_args(argv)
    spec = route_spec(args.route)
    wind = {"none": None, "jet": JetStreamWind(), "west": UniformWind.from_direction(60, 270)}[args.wind]
    mesh = build_mesh(spec.route(), perturbations=args.perturbations, midpoints=spec.midpoints, seed=args.seed,
                      wind=wind)
    finder = None if args.quantum == "none" else QuantumMinFinder(args.quantum, seed=args.seed)
    files = write_mesh_page(mesh, args.out, wind=wind, min_finder=finder, screenshot=args.screenshot)
    print("wrote", ", ".join(str(f) for f in files))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
