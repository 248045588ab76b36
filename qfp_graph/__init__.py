"""qfp_graph: routes from real airport and navigation data, the perturbed flight mesh,
fuel-burn weights (paper model and OpenAP), wind, and shortest-path solvers."""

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
from .paper import CATEGORIES, PAPER_ROUTES, PaperRoute, paper_route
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

__all__ = [
    "Airport", "airport", "FuelModelError", "MeshError", "QfpGraphError", "RouteError", "SolverError",
    "FuelModel", "OpenAPModel", "PaperCruiseModel", "edge_fuel_kg", "fuel_model", "leg_fuel_kg", "weigh",
    "FlightMesh", "build_mesh", "synthetic_mesh", "ClassicalMinFinder", "MinFinder", "MinFound",
    "CATEGORIES", "PAPER_ROUTES", "PaperRoute", "paper_route", "Route", "Waypoint", "load_plan_file",
    "load_route", "route_from_plan", "route_to_plan", "METHODS", "NegativeWeightError", "ShortestPath",
    "UnreachableError", "shortest_path", "dag_distances", "dijkstra_expansions", "JetStreamWind",
    "UniformWind", "WindField",
]
