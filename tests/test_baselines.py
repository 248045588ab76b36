"""The baselines table (scripts/baselines.py): every policy runs through the sweep runner, the numbers
hold what the policies are (greedy is Dijkstra: no regret, Dijkstra's expansions), and the README's
table is the committed run, some of whose episodes are replayed here."""

import json
from pathlib import Path

import pytest

from qfp_app import baselines as bl

from .scripts import load_script

ROOT = Path(__file__).resolve().parents[1]


def test_quick_baselines_through_the_script(tmp_path):
    pytest.importorskip("sb3_contrib")
    pytest.importorskip("ray.rllib")
    script = load_script("baselines")
    assert script.main(["--quick", "--out", str(tmp_path)]) == 0
    data = json.loads((tmp_path / "baselines.json").read_text())
    rows = data["rows"]
    assert {r["policy"] for r in rows} == set(bl.POLICIES) and len(rows) == len(bl.POLICIES) * 4 * 2
    for r in rows:
        if r["policy"] in ("greedy", "quantum", "quantum-p2=1e-3", "quantum-p2=1e-2"):
            assert r["expansions"] == r["optimum_expansions"] and r["regret"] == pytest.approx(0.0, abs=1e-12)
        if r["regret"] is not None:
            assert r["regret"] >= -1e-12
    assert all(r["oracle_calls"] > 0 for r in rows if r["policy"].startswith("quantum"))
    assert len((tmp_path / "sweeps" / "baselines.jsonl").read_text().splitlines()) == len(rows)


def test_random_routes_are_seeded_and_distinct():
    a = bl.random_routes(6, seed=0)
    assert a == bl.random_routes(6, seed=0) and len(set(a)) == 6 and a != bl.random_routes(6, seed=1)


def test_bad_policy_and_missing_model():
    with pytest.raises(ValueError, match="unknown policy 'oracle'"):
        bl.episode_cell("oracle", "Philadelphia - Boston", 0)
    with pytest.raises(ValueError, match="needs model="):
        bl.episode_cell("maskable-ppo", "Philadelphia - Boston", 0)
    with pytest.raises(ValueError, match="needs rllib_model="):
        bl.episode_cell("rllib-ppo", "Philadelphia - Boston", 0)


def test_readme_table_is_the_committed_run_and_its_episodes_replay():
    from qfp_app.readme import SECTIONS, sections

    data = json.loads((ROOT / "results" / "baselines.json").read_text())
    assert sections((ROOT / "README.md").read_text())["baselines"] == SECTIONS["baselines"]()
    assert bl.summarize(data["rows"], set(data["paper_routes"])) == data["summary"]
    for r in data["rows"][:: max(1, len(data["rows"]) // 12)]:
        if r["policy"] in ("random", "greedy", "quantum"):  # seeded: the same episode again
            again = bl.episode_cell(r["policy"], r["route"], r["seed"])
            assert (again["expansions"], again["return"]) == (r["expansions"], pytest.approx(r["return"]))
