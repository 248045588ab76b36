"""qfp_graph: routes from real airport and navigation data, the perturbed flight mesh,
fuel-burn weights (paper model and OpenAP), wind, and shortest-path solvers."""

from . import kernel
from .airports import Airport, airport
from .errors import FuelModelError, MeshError, QfpGraphError, RouteError, SolverError
from .fuel import (
    FuelModel,
    OpenAPModel,
    PaperCruiseModel,
    edge_fuel_kg,
    fuel_model,
    leg_fuel_kg,
    weigh,
)
from .mesh import FlightMesh, build_mesh, synthetic_mesh
from .minfinder import ClassicalMinFinder, MinFinder, MinFound
from .paper import CATEGORIES, PAPER_ROUTES, PaperRoute, RouteSpec, paper_route, route_spec
from .routes import Route, Waypoint, load_plan_file, load_route, route_from_plan, route_to_plan
from .sssp import (
    METHODS,
    NegativeWeightError,
    ShortestPath,
    UnreachableError,
    dag_distances,
    dijkstra_expansions,
    shortest_path,
)
from .wind import JetStreamWind, UniformWind, WindField

__all__ = [  # sorted
    "Airport", "CATEGORIES", "ClassicalMinFinder", "FlightMesh", "FuelModel", "FuelModelError",
    "JetStreamWind", "METHODS", "MeshError", "MinFinder", "MinFound", "NegativeWeightError",
    "OpenAPModel", "PAPER_ROUTES", "PaperCruiseModel", "PaperRoute", "QfpGraphError", "Route",
    "RouteError", "RouteSpec", "ShortestPath", "SolverError", "UniformWind", "UnreachableError",
    "Waypoint", "WindField", "airport", "build_mesh", "dag_distances", "dijkstra_expansions",
    "edge_fuel_kg", "fuel_model", "kernel", "leg_fuel_kg", "load_plan_file", "load_route",
    "paper_route", "route_from_plan", "route_spec", "route_to_plan", "shortest_path",
    "synthetic_mesh", "weigh",
]
