"""Flight routes: airports plus an ordered list of 3-D waypoints.

Sources:
- ``"offline"`` (default): the great-circle path between the two airports (airportsdata),
  each intermediate point snapped to the nearest real fix of OpenAP's navigation data,
  with a climb / cruise / descent altitude profile.
- :func:`route_from_plan` / :func:`load_plan_file`: a Flight Plan Database plan (``route.nodes``).
- :mod:`qfp_graph.fpd_client`: the live Flight Plan Database API (network and key needed).
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .airports import Airport, airport
from .errors import RouteError
from .geo import great_circle_m, intermediate_points
from .limits import MAX_WAYPOINTS, check_int
from .navdata import nearest_fixes
from .units import A320_CEILING_FT, NM_TO_M

#: Altitude-profile defaults: cruise flight level 350 (35 000 ft), climb and descent gradients.
DEFAULT_CRUISE_ALT_FT = 35_000.0
DEFAULT_CLIMB_FT_PER_NM = 300.0  # about 2.8 degrees
DEFAULT_DESCENT_FT_PER_NM = 320.0  # the "3 to 1" rule of thumb (about 3 degrees)
WAYPOINT_KINDS = ("airport", "fix", "gc", "midpoint", "plan")


@dataclass(frozen=True)
class Waypoint:
    """One point of a route: identifier, position (deg), altitude (ft) and kind.

    ``kind`` is one of ``"airport"``, ``"fix"`` (a real named fix), ``"gc"`` (a point on the
    great circle with no fix near it), ``"midpoint"`` (inserted by the mesh) or ``"plan"``
    (any node type read from a plan file).
    """

    ident: str
    lat_deg: float
    lon_deg: float
    alt_ft: float
    kind: str = "fix"

    def __post_init__(self) -> None:
        for name in ("lat_deg", "lon_deg", "alt_ft"):
            v = getattr(self, name)
            if not isinstance(v, int | float) or not math.isfinite(v):
                raise RouteError(f"waypoint {self.ident!r}: {name} must be a finite number, got {v!r}")
        if not -90.0 <= self.lat_deg <= 90.0:
            raise RouteError(f"waypoint {self.ident!r}: lat_deg must be in [-90, 90], got {self.lat_deg}")
        if not -180.0 <= self.lon_deg <= 180.0:
            raise RouteError(f"waypoint {self.ident!r}: lon_deg must be in [-180, 180], got {self.lon_deg}")
        if not -2_000.0 <= self.alt_ft <= A320_CEILING_FT:
            raise RouteError(f"waypoint {self.ident!r}: alt_ft must be in [-2000, {A320_CEILING_FT:.0f}] "
                             f"(the A320's ceiling), got {self.alt_ft}")
        if self.kind not in WAYPOINT_KINDS:
            raise RouteError(f"waypoint {self.ident!r}: kind must be one of {WAYPOINT_KINDS}, got {self.kind!r}")


@dataclass(frozen=True)
class Route:
    """Origin and destination ICAO codes and the ordered waypoints, airports included."""

    origin: str
    destination: str
    waypoints: tuple[Waypoint, ...] = field(default_factory=tuple)

    def __post_init__(self) -> None:
        object.__setattr__(self, "waypoints", tuple(self.waypoints))
        if len(self.waypoints) < 2:
            raise RouteError(
                f"route {self.origin}-{self.destination} needs at least 2 waypoints (the airports), "
                f"got {len(self.waypoints)}"
            )

    @property
    def positions(self) -> np.ndarray:
        """Waypoint positions as an (n, 3) array: lat_deg, lon_deg, alt_ft."""
        return np.array([[w.lat_deg, w.lon_deg, w.alt_ft] for w in self.waypoints])

    @property
    def distance_km(self) -> float:
        """Great-circle distance between the two airports in km."""
        a, b = self.waypoints[0], self.waypoints[-1]
        return float(great_circle_m(a.lat_deg, a.lon_deg, b.lat_deg, b.lon_deg)) / 1000.0

    @property
    def path_length_km(self) -> float:
        """Sum of the great-circle legs between consecutive waypoints in km."""
        p = self.positions
        return float(np.sum(great_circle_m(p[:-1, 0], p[:-1, 1], p[1:, 0], p[1:, 1]))) / 1000.0


def altitude_profile_ft(
    along_m: np.ndarray,
    total_m: float,
    *,
    origin_elev_ft: float,
    destination_elev_ft: float,
    cruise_alt_ft: float = DEFAULT_CRUISE_ALT_FT,
    climb_ft_per_nm: float = DEFAULT_CLIMB_FT_PER_NM,
    descent_ft_per_nm: float = DEFAULT_DESCENT_FT_PER_NM,
) -> np.ndarray:
    """Climb, cruise, descent: altitude (ft) at distances ``along_m`` (m) from the origin.

    The aircraft climbs at ``climb_ft_per_nm`` until ``cruise_alt_ft``, cruises, and descends at
    ``descent_ft_per_nm`` to the destination; on short routes the climb and descent meet below
    cruise level.
    """
    along_nm = np.asarray(along_m, dtype=float) / NM_TO_M
    to_go_nm = (total_m / NM_TO_M) - along_nm
    climb = origin_elev_ft + climb_ft_per_nm * along_nm
    descent = destination_elev_ft + descent_ft_per_nm * to_go_nm
    return np.minimum(np.minimum(climb, descent), cruise_alt_ft)


def default_waypoint_count(distance_km: float) -> int:
    """One waypoint per ~150 km, airports included, between 3 and 200. (The paper's own counts are
    ``PaperRoute.waypoints``, passed by the code that reproduces it.)"""
    return int(min(200, max(3, round(distance_km / 150.0) + 1)))


def load_route(
    origin_icao: str,
    destination_icao: str,
    *,
    waypoints: int | None = None,
    source: str = "offline",
    cruise_alt_ft: float = DEFAULT_CRUISE_ALT_FT,
    snap_radius_fraction: float = 0.3,
    plan_file: str | Path | None = None,
) -> Route:
    """Build a route between two airports given by ICAO code.

    ``waypoints`` is the total count including both airports, at most ``MAX_WAYPOINTS`` (None:
    :func:`default_waypoint_count`). ``source`` is ``"offline"`` (great circle snapped to real
    fixes) or ``"plan"`` (read ``plan_file``, a Flight Plan Database JSON plan). A great-circle
    point is snapped to the nearest unused fix within ``snap_radius_fraction`` of the waypoint
    spacing; where none is near, the point itself is kept (kind ``"gc"``).
    """
    sources = ("offline", "plan")
    if source not in sources:
        raise RouteError(f"unknown route source {source!r}; allowed: {sources}")
    a, b = airport(origin_icao), airport(destination_icao)
    if a.icao == b.icao:
        raise RouteError(f"origin and destination are the same airport ({a.icao}); a route needs two")
    if source == "plan":
        if plan_file is None:
            raise RouteError("source='plan' needs plan_file=PATH (a Flight Plan Database JSON plan)")
        route = load_plan_file(plan_file)
        if (route.origin, route.destination) != (a.icao, b.icao):
            raise RouteError(
                f"plan file {plan_file} is {route.origin}-{route.destination}, not {a.icao}-{b.icao}"
            )
        return route
    if not math.isfinite(cruise_alt_ft) or not 1_000.0 <= cruise_alt_ft <= A320_CEILING_FT:
        raise RouteError(f"cruise_alt_ft must be in [1000, {A320_CEILING_FT:.0f}] ft (the A320's ceiling), "
                         f"got {cruise_alt_ft}")
    total_m = float(great_circle_m(a.lat_deg, a.lon_deg, b.lat_deg, b.lon_deg))
    n = default_waypoint_count(total_m / 1000.0) if waypoints is None else waypoints
    n = check_int("waypoints (the two airports included)", n, 2, MAX_WAYPOINTS, RouteError)
    return _offline_route(a, b, n, total_m, cruise_alt_ft, snap_radius_fraction)


def _offline_route(a: Airport, b: Airport, n: int, total_m: float, cruise_alt_ft: float, snap: float) -> Route:
    fractions = np.linspace(0.0, 1.0, n)
    lat, lon = intermediate_points(a.lat_deg, a.lon_deg, b.lat_deg, b.lon_deg, fractions)
    spacing_m = total_m / max(n - 1, 1)
    used: set[str] = set()
    points: list[tuple[str, float, float, str]] = [(a.icao, a.lat_deg, a.lon_deg, "airport")]
    for i in range(1, n - 1):
        chosen = None
        for ident, flat, flon, _d in nearest_fixes(float(lat[i]), float(lon[i]), snap * spacing_m):
            if ident not in used:
                chosen = (ident, flat, flon, "fix")
                used.add(ident)
                break
        points.append(chosen or (f"GC{i:03d}", float(lat[i]), float(lon[i]), "gc"))
    points.append((b.icao, b.lat_deg, b.lon_deg, "airport"))
    plat = np.array([p[1] for p in points])
    plon = np.array([p[2] for p in points])
    legs = great_circle_m(plat[:-1], plon[:-1], plat[1:], plon[1:])
    along = np.concatenate([[0.0], np.cumsum(legs)])
    alt = altitude_profile_ft(
        along, float(along[-1]), origin_elev_ft=a.elevation_ft, destination_elev_ft=b.elevation_ft,
        cruise_alt_ft=cruise_alt_ft,
    )
    alt[0], alt[-1] = a.elevation_ft, b.elevation_ft
    wps = tuple(
        Waypoint(ident, float(la), float(lo), float(h), kind)
        for (ident, _, _, kind), la, lo, h in zip(points, plat, plon, alt)
    )
    return Route(a.icao, b.icao, wps)


def route_from_plan(plan: dict) -> Route:
    """Route from a Flight Plan Database plan dict: ``{"route": {"nodes": [...]}}``.

    Each node needs ``ident``, ``type``, ``lat``, ``lon`` and ``alt`` (ft). The first and last
    nodes are the airports (type ``"APT"``).
    """
    if not isinstance(plan, dict) or not isinstance(plan.get("route"), dict):
        raise RouteError("plan must be a JSON object with a 'route' object holding 'nodes'")
    nodes = plan["route"].get("nodes")
    if not isinstance(nodes, list) or len(nodes) < 2:
        raise RouteError(f"plan 'route.nodes' must be a list of at least 2 nodes, got {nodes!r:.80}")
    wps = []
    for i, node in enumerate(nodes):
        if not isinstance(node, dict):
            raise RouteError(f"plan node {i} must be an object, got {node!r:.60}")
        missing = [k for k in ("ident", "type", "lat", "lon", "alt") if k not in node]
        if missing:
            raise RouteError(f"plan node {i} ({node.get('ident', '?')}) lacks field(s) {missing}")
        try:
            lat, lon, alt = float(node["lat"]), float(node["lon"]), float(node["alt"])
        except (TypeError, ValueError) as exc:
            raise RouteError(f"plan node {i} ({node['ident']}): lat/lon/alt must be numbers ({exc})") from None
        kind = "airport" if str(node["type"]).upper() == "APT" else "plan"
        wps.append(Waypoint(str(node["ident"]), lat, lon, alt, kind))
    origin, destination = wps[0].ident.upper(), wps[-1].ident.upper()
    if wps[0].kind != "airport" or wps[-1].kind != "airport":
        raise RouteError(f"plan's first and last nodes must be airports (type 'APT'), got {origin}, {destination}")
    if origin == destination:
        raise RouteError(f"plan's origin and destination are the same airport ({origin})")
    return Route(origin, destination, tuple(wps))


def load_plan_file(path: str | Path) -> Route:
    """Read a Flight Plan Database plan JSON file (the API's plan format)."""
    p = Path(path)
    try:
        data = json.loads(p.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise RouteError(f"plan file {p} does not exist") from None
    except json.JSONDecodeError as exc:
        raise RouteError(f"plan file {p} is not valid JSON: {exc}") from None
    return route_from_plan(data)


def route_to_plan(route: Route) -> dict:
    """The inverse of :func:`route_from_plan`: a plan dict in Flight Plan Database format."""
    return {
        "fromICAO": route.origin,
        "toICAO": route.destination,
        "route": {
            "nodes": [
                {
                    "ident": w.ident,
                    "type": "APT" if w.kind == "airport" else "FIX",
                    "lat": w.lat_deg,
                    "lon": w.lon_deg,
                    "alt": w.alt_ft,
                    "name": None,
                }
                for w in route.waypoints
            ]
        },
    }
