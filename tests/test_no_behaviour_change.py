"""The architecture refactor changed no result: every number below was printed by the code before it
(tests/data/before_refactor.json, made at commit 7a98b4c) and is recomputed here by today's code.
Fuel is compared to 1e-9 relative (unit constants now come from scipy.constants: 1e-11 moves);
paths, expansion counts and gate counts exactly."""

import json
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest

import qfp_env  # noqa: F401
from qfp_app.reproduce import run_routes
from qfp_app.tables import paper_route_rows, routes_markdown
from qfp_env import ClassicalPolicy, GreedyPolicy, QuantumPolicy, run_episode
from qfp_graph import PAPER_ROUTES, JetStreamWind, shortest_path, weigh
from qfp_graph.sssp import METHODS
from qfp_quantum import QuantumMinFinder

BEFORE = json.loads((Path(__file__).parent / "data" / "before_refactor.json").read_text())


def _same(a, b, rel=1e-9):
    if isinstance(a, dict):
        return a.keys() == b.keys() and all(_same(a[k], b[k], rel) for k in a)
    if isinstance(a, list | tuple):
        return len(a) == len(b) and all(_same(x, y, rel) for x, y in zip(a, b))
    if isinstance(a, float) or isinstance(b, float):
        return abs(a - b) <= rel * max(1.0, abs(a))
    return a == b


@pytest.mark.parametrize("pr", PAPER_ROUTES, ids=lambda r: r.name)
def test_routes_fuel_paths_and_expansions(paper_meshes, pr):
    before = BEFORE["routes"][pr.name]
    mesh = paper_meshes[pr.name]
    assert (mesh.num_nodes, mesh.num_edges) == (before["nodes"], before["edges"])
    assert _same(pr.route().distance_km, before["distance_km"])
    assert _same(float(mesh.weights.sum()), before["weights_sum"])
    for name, m in (("paper", mesh), ("openap", weigh(mesh, "openap")), ("paper_jet", weigh(mesh, "paper", wind=JetStreamWind()))):
        for method in METHODS:
            kw = {"min_finder": QuantumMinFinder("emulator", seed=0)} if method == "minfinder" else {}
            res = shortest_path(m, method, **kw)
            now = {"cost_kg": res.cost_kg, "path": res.path.tolist(), "expansions": res.expansions, "exact": res.exact,
                   "min_finder": {k: float(v) for k, v in res.min_finder.items()}}
            assert _same(now, before[f"{name}:{method}"]), (name, method)


def test_paper_routes_table():
    assert routes_markdown(paper_route_rows(seed=0)) == BEFORE["routes_md"]


def test_t_cnot_rows(t_cnot_rows):
    """Old rows named the compiler in "source" and the total in "total"; the numbers are the same. The
    comparator construction of that time is the "comparator-textbook" variant now (issue 15 made a
    cheaper comparison the default)."""
    rename = {"qfp:logical-and:clifford+t": "qfp:logical-and", "qfp:clean-ancilla:clifford+t": "qfp:clean-ancilla",
              "qiskit:transpile:O3": "qiskit:O3"}
    now = {(r["N"], r["oracle"], r["framework"]): r for r in t_cnot_rows}
    for old in BEFORE["t_cnot_rows"]:
        oracle = "comparator-textbook" if old["oracle"] == "comparator" else old["oracle"]
        r = now[(old["N"], oracle, rename[old["source"]])]
        assert (r["t_count"], r["cnot_count"], r["total_gates"], r["depth"], r["qubits"]) == (
            old["t_count"], old["cnot_count"], old["total"], old["depth"], old["qubits"]), old


def test_table3_runs():
    runs = run_routes(PAPER_ROUTES, seed=0)
    for run, old in zip(runs, BEFORE["table3_runs"], strict=True):
        now = {"name": run.name, "rounds": run.rounds, "oracle_calls": run.oracle_calls, "exact": run.exact,
               "gate_counts": run.gate_counts, "serial_s": run.serial_s, "critical_path_s": run.critical_path_s}
        assert _same(now, old), run.name


def test_environment_episodes():
    for route in ("New York - Chicago", "paper"):
        for wind in (None, "jet"):
            env = gym.make("qfp/DijkstraExpansion-v0", route=route, wind=wind)
            for pol_name, pol in (("classical", ClassicalPolicy()), ("quantum", QuantumPolicy("emulator", seed=0))):
                for seed in range(3):
                    r = run_episode(env, pol, seed=seed)
                    now = {"reward": r["reward"], "steps": r["steps"], "path_kg": r["info"]["path_kg"],
                           "optimum_kg": r["info"]["optimum_kg"], "path": r["info"]["path"].tolist(),
                           "reopened": r["info"]["reopened"], "optimum_expansions": r["info"]["optimum_expansions"]}
                    assert _same(now, BEFORE["env"][f"{route}|{wind}|{pol_name}|{seed}"]), (route, wind, pol_name, seed)
            obs, info = env.reset(seed=5)
            rng, total, trail, steps = np.random.default_rng(0), 0.0, [], 0
            while steps < 2000:
                steps += 1
                obs, rew, term, trunc, info = env.step(int(rng.choice(np.flatnonzero(obs["action_mask"]))))
                total += rew
                trail.append(float(obs["distance"].sum()))
                if term or trunc:
                    break
            now = {"reward": total, "steps": steps, "reopened": info["reopened"], "dsum": trail[-5:]}
            assert _same(now, BEFORE["env"][f"{route}|{wind}|random"], rel=1e-6), (route, wind)  # float32 sums
    r = run_episode(gym.make("qfp/FlightPath-v0", route="Paris - Beijing"), GreedyPolicy(), seed=0)
    assert _same({"reward": r["reward"], "steps": r["steps"]}, BEFORE["env"]["flightpath_greedy"])
