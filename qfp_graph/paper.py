"""The nine routes of the paper's Table I (Tribert et al., IEEE QCNC 2024)."""

from __future__ import annotations

from dataclasses import dataclass

from .errors import RouteError
from .mesh import FlightMesh, build_mesh
from .routes import Route, load_route


@dataclass(frozen=True)
class PaperRoute:
    """One Table I row: ICAO codes, category, the paper's counts and its reported figures."""

    name: str
    origin: str
    destination: str
    category: str
    waypoints: int
    midpoints: int
    paper_distance_km: float
    paper_nodes: int
    paper_edges: int

    @property
    def layers(self) -> int:
        """Mesh layers L = waypoints + midpoints (airports included)."""
        return self.waypoints + self.midpoints

    def route(self) -> Route:
        """The route with the paper's waypoint count (offline source)."""
        return load_route(self.origin, self.destination, waypoints=self.waypoints)

    def mesh(self, *, perturbations: int = 5, seed=0, fuel=None, wind=None) -> FlightMesh:
        """The paper's mesh of this route: its waypoints and midpoints, passed explicitly."""
        return build_mesh(self.route(), perturbations=perturbations, midpoints=self.midpoints, seed=seed,
                          fuel=fuel, wind=wind)

    def expected_nodes(self, perturbations: int = 5) -> int:
        """V = (p+1)(L-2) + 2: the paper's formula (6(L-2)+2 for p = 5)."""
        return (perturbations + 1) * (self.layers - 2) + 2

    def expected_edges(self, perturbations: int = 5) -> int:
        """E = (p+1)^2 (L-3) + 2(p+1): the paper's formula (36(L-3)+12 for p = 5)."""
        c = perturbations + 1
        return c * c * (self.layers - 3) + 2 * c


SHORT, LONG, INTL = "Short Domestic", "Long Domestic", "International"
CATEGORIES = (SHORT, LONG, INTL)

PAPER_ROUTES: tuple[PaperRoute, ...] = (
    PaperRoute("Philadelphia - Boston", "KPHL", "KBOS", SHORT, 5, 4, 449.6, 44, 228),
    PaperRoute("New York - Chicago", "KJFK", "KORD", SHORT, 16, 7, 1188.5, 146, 840),
    PaperRoute("Los Angeles - Denver", "KLAX", "KDEN", SHORT, 15, 11, 1385.6, 128, 732),
    PaperRoute("Chicago - Houston", "KORD", "KIAH", LONG, 17, 12, 1490.4, 164, 948),
    PaperRoute("Washington D.C. - Las Vegas", "KDCA", "KLAS", LONG, 27, 20, 3354.6, 272, 1596),
    PaperRoute("New York - San Francisco", "KJFK", "KSFO", LONG, 31, 23, 4153.2, 314, 1848),
    PaperRoute("New York - London", "KJFK", "EGLL", INTL, 29, 14, 5541.1, 248, 1452),
    PaperRoute("Paris - Beijing", "LFPG", "ZBAA", INTL, 40, 32, 8191.3, 674, 4008),
    PaperRoute("Mumbai - Sydney", "VABB", "YSSY", INTL, 83, 31, 10162.1, 422, 2496),
)


def paper_route(name_or_pair: str) -> PaperRoute:
    """Find a paper route by name ("New York - Chicago") or "ORIG-DEST" ICAO pair."""
    key = str(name_or_pair).strip().lower()
    for r in PAPER_ROUTES:
        if key in (r.name.lower(), f"{r.origin}-{r.destination}".lower()):
            return r
    names = [r.name for r in PAPER_ROUTES]
    raise RouteError(f"unknown paper route {name_or_pair!r}; known: {names} or their ICAO pairs")


@dataclass(frozen=True)
class RouteSpec:
    """What a route name asks for: the airports and, for a paper route, the paper's counts
    (``waypoints`` None: :func:`~qfp_graph.routes.default_waypoint_count`)."""

    name: str
    origin: str
    destination: str
    waypoints: int | None = None
    midpoints: int = 0
    paper: PaperRoute | None = None

    def route(self) -> Route:
        return load_route(self.origin, self.destination, waypoints=self.waypoints)


def route_spec(text: str) -> RouteSpec:
    """Parse a paper route name or ICAO pair ("Paris - Beijing", "LFPG-ZBAA") or any other
    "ORIG-DEST" pair of ICAO codes ("KSEA-KBOS": default waypoints, no midpoints)."""
    try:
        r = paper_route(text)
        return RouteSpec(r.name, r.origin, r.destination, r.waypoints, r.midpoints, r)
    except RouteError:
        parts = [p.strip().upper() for p in str(text).split("-")]
        if len(parts) != 2 or not all(len(p) == 4 and p.isalnum() for p in parts):
            raise RouteError(f"unknown route {text!r}: give a paper route name or 'ORIG-DEST' ICAO codes; "
                             f"paper routes: {[r.name for r in PAPER_ROUTES]}") from None
        return RouteSpec(f"{parts[0]}-{parts[1]}", parts[0], parts[1])
