import json

import numpy as np
import pytest

from qfp_graph import PAPER_ROUTES, RouteError, Waypoint, load_plan_file, load_route, route_to_plan
from qfp_graph.airports import airport
from qfp_graph.fpd_client import FlightPlanDatabase
from qfp_graph.geo import great_circle_m
from qfp_graph.paper import paper_route
from qfp_graph.routes import altitude_profile_ft


@pytest.mark.parametrize("pr", PAPER_ROUTES, ids=lambda r: r.name)
def test_paper_route_distance_and_counts(pr):
    route = load_route(pr.origin, pr.destination, waypoints=pr.waypoints)
    assert len(route.waypoints) == pr.waypoints
    assert route.waypoints[0].ident == pr.origin and route.waypoints[-1].ident == pr.destination
    # Real airport coordinates reproduce the paper's distances to within 0.1 % (7.4e-4 at most measured).
    assert route.distance_km == pytest.approx(pr.paper_distance_km, rel=1e-3)
    # The snapped route stays close to the great circle: at most 3 % longer.
    assert route.distance_km <= route.path_length_km <= 1.03 * route.distance_km


def test_offline_route_snaps_to_real_fixes_and_is_3d():
    route = load_route("KJFK", "KORD", waypoints=16)
    inner = route.waypoints[1:-1]
    fixes = [w for w in inner if w.kind == "fix"]
    assert len(fixes) >= 10  # the US is dense in fixes
    assert len({w.ident for w in fixes}) == len(fixes)  # no fix used twice
    alts = route.positions[:, 2]
    assert alts.max() == pytest.approx(35_000.0)
    assert alts[0] == pytest.approx(airport("KJFK").elevation_ft)
    assert np.all(np.diff(alts[: int(np.argmax(alts)) + 1]) >= 0)  # climb, then cruise
    assert np.all(np.diff(alts[int(np.argmax(alts)):]) <= 1e-9)  # cruise, then descent


@pytest.mark.parametrize("n", [2, 3, 7, 40])
def test_waypoint_count_is_exact(n):
    assert len(load_route("KPHL", "KBOS", waypoints=n).waypoints) == n


def test_altitude_profile_short_route_never_reaches_cruise():
    along = np.linspace(0, 100_000, 11)
    alt = altitude_profile_ft(along, 100_000.0, origin_elev_ft=0, destination_elev_ft=0)
    assert alt.max() < 35_000 and alt[0] == 0 and alt[-1] == pytest.approx(0)


@pytest.mark.parametrize(
    "args,kwargs,match",
    [
        (("KXYZ", "KBOS"), {}, "unknown ICAO airport code 'KXYZ'"),
        (("JFK", "KBOS"), {}, "4 letters"),
        (("KBOS", "kbos"), {}, "same airport"),
        (("KPHL", "KBOS"), {"waypoints": 1}, r"waypoints \(the two airports included\) must be an integer in \[2, 10000\]"),
        (("KPHL", "KBOS"), {"waypoints": 2.5}, r"must be an integer in \[2, 10000\], got 2.5"),
        (("KPHL", "KBOS"), {"waypoints": 10**9}, r"must be an integer in \[2, 10000\], got 1000000000"),
        (("KPHL", "KBOS"), {"source": "web"}, "unknown route source 'web'"),
        (("KPHL", "KBOS"), {"source": "plan"}, "needs plan_file"),
        (("KPHL", "KBOS"), {"cruise_alt_ft": 90_000}, r"cruise_alt_ft must be in \[1000, 41000\] ft \(the A320's ceiling\)"),
    ],
)
def test_route_errors(args, kwargs, match):
    with pytest.raises(RouteError, match=match):
        load_route(*args, **kwargs)


def test_waypoint_validation():
    with pytest.raises(RouteError, match="lat_deg must be in"):
        Waypoint("X", 91.0, 0.0, 0.0)
    with pytest.raises(RouteError, match="finite"):
        Waypoint("X", float("nan"), 0.0, 0.0)
    with pytest.raises(RouteError, match="kind must be one of"):
        Waypoint("X", 0.0, 0.0, 0.0, "vor")


def test_plan_file_round_trip(tmp_path):
    route = load_route("KPHL", "KBOS", waypoints=6)
    f = tmp_path / "plan.json"
    f.write_text(json.dumps(route_to_plan(route)))
    back = load_plan_file(f)
    assert (back.origin, back.destination) == ("KPHL", "KBOS")
    np.testing.assert_allclose(back.positions, route.positions)
    via = load_route("KPHL", "KBOS", source="plan", plan_file=f)
    assert via.positions.shape == (6, 3)
    with pytest.raises(RouteError, match="is KPHL-KBOS, not KBOS-KPHL"):
        load_route("KBOS", "KPHL", source="plan", plan_file=f)


@pytest.mark.parametrize(
    "content,match",
    [
        ("{not json", "not valid JSON"),
        (json.dumps({"nodes": []}), "'route' object"),
        (json.dumps({"route": {"nodes": [{"ident": "KPHL"}]}}), "at least 2 nodes"),
        (json.dumps({"route": {"nodes": [{"ident": "KPHL", "type": "APT", "lat": 1, "lon": 2},
                                         {"ident": "KBOS", "type": "APT", "lat": 1, "lon": 2, "alt": 0}]}}),
         r"lacks field\(s\) \['alt'\]"),
        (json.dumps({"route": {"nodes": [{"ident": "KPHL", "type": "APT", "lat": "x", "lon": 2, "alt": 0},
                                         {"ident": "KBOS", "type": "APT", "lat": 1, "lon": 2, "alt": 0}]}}),
         "must be numbers"),
        (json.dumps({"route": {"nodes": [{"ident": "A", "type": "FIX", "lat": 1, "lon": 2, "alt": 0},
                                         {"ident": "KBOS", "type": "APT", "lat": 1, "lon": 2, "alt": 0}]}}),
         "must be airports"),
    ],
)
def test_malformed_plan_files(tmp_path, content, match):
    f = tmp_path / "bad.json"
    f.write_text(content)
    with pytest.raises(RouteError, match=match):
        load_plan_file(f)


def test_missing_plan_file(tmp_path):
    with pytest.raises(RouteError, match="does not exist"):
        load_plan_file(tmp_path / "nope.json")


def test_paper_route_lookup():
    assert paper_route("KJFK-KORD").name == "New York - Chicago"
    assert paper_route("paris - beijing").origin == "LFPG"
    with pytest.raises(RouteError, match="unknown paper route"):
        paper_route("Atlantis - Boston")


def test_live_client_needs_a_key(monkeypatch):
    monkeypatch.delenv("FPD_API_KEY", raising=False)
    with pytest.raises(RouteError, match="FPD_API_KEY"):
        FlightPlanDatabase()


def test_live_client_against_local_server():
    """The client speaks the API's format: a real HTTP server on loopback serves a plan."""
    import http.server
    import threading

    plan = route_to_plan(load_route("KPHL", "KBOS", waypoints=5))
    seen = {}

    class Handler(http.server.BaseHTTPRequestHandler):
        def do_GET(self):  # noqa: N802 (http.server API)
            seen["auth"] = self.headers.get("Authorization")
            if self.path.startswith("/search/plans"):
                body = json.dumps([{"id": 42}])
            elif self.path == "/plan/42":
                body = json.dumps(plan)
            else:
                self.send_error(404)
                return
            self.send_response(200)
            self.send_header("Content-Type", "application/json")
            self.end_headers()
            self.wfile.write(body.encode())

        def log_message(self, *args):
            pass

    server = http.server.HTTPServer(("127.0.0.1", 0), Handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    try:
        client = FlightPlanDatabase("secret", base_url=f"http://127.0.0.1:{server.server_port}", timeout_s=5)
        route = client.best_route("KPHL", "KBOS")
        assert len(route.waypoints) == 5 and route.destination == "KBOS"
        assert seen["auth"].startswith("Basic ")
        with pytest.raises(RouteError, match="HTTP 404"):
            client.route(7)
    finally:
        server.shutdown()


def test_great_circle_reference():
    # JFK-LHR is 5540 km (published great-circle distance 2991 nm).
    a, b = airport("KJFK"), airport("EGLL")
    assert great_circle_m(a.lat_deg, a.lon_deg, b.lat_deg, b.lon_deg) / 1852 == pytest.approx(2991, rel=2e-3)
