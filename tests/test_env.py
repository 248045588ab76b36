"""Gymnasium environments: checker, vector envs, masks, policies reproducing Dijkstra, errors."""

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import qfp_env
from qfp_env import (
    ClassicalPolicy,
    EnvConfigError,
    ExpansionRegretReward,
    GreedyPolicy,
    InvalidActionError,
    OptimalPolicy,
    PaperRoutes,
    QuantumPolicy,
    run_episode,
)
from qfp_graph import PAPER_ROUTES, ClassicalMinFinder, shortest_path

IDS = list(qfp_env.ENV_IDS)


@pytest.mark.parametrize("env_id", IDS)
def test_check_env_on_default_kwargs(env_id):
    """Gymnasium's and Stable-Baselines3's checkers on ``gym.make(id)`` with no keyword argument."""
    from stable_baselines3.common.env_checker import check_env as sb3_check_env

    check_env(gym.make(env_id).unwrapped)
    with pytest.warns(UserWarning, match="different from the unwrapped"):
        check_env(gym.make(env_id))
    sb3_check_env(gym.make(env_id), warn=True)


@pytest.mark.parametrize("env_id", IDS)
def test_module_prefixed_id(env_id):
    assert gym.make(f"qfp_env:{env_id}").unwrapped.spec.id == env_id


@pytest.mark.parametrize("pr", PAPER_ROUTES, ids=lambda r: r.name)
def test_classical_policy_is_dijkstra_on_every_route(pr):
    env = gym.make("qfp/DijkstraExpansion-v0", route=pr.name)
    out = run_episode(env, ClassicalPolicy(), seed=1)
    mesh = env.unwrapped.mesh
    ref = shortest_path(mesh, "minfinder", min_finder=ClassicalMinFinder())
    assert out["info"]["path_kg"] == pytest.approx(ref.cost_kg, rel=1e-12)
    assert out["info"]["expansions"] == ref.expansions == out["steps"]
    assert np.array_equal(out["info"]["path"], ref.path)
    assert out["info"]["regret"] == pytest.approx(0.0, abs=1e-12)
    assert out["reward"] == pytest.approx(-ref.expansions)


@pytest.mark.parametrize("pr", PAPER_ROUTES, ids=lambda r: r.name)
def test_quantum_policy_emulator_is_dijkstra_on_every_route(pr):
    env = gym.make("qfp/DijkstraExpansion-v0", route=pr.name)
    policy = QuantumPolicy("emulator", seed=0)
    out = run_episode(env, policy, seed=2)
    ref = shortest_path(env.unwrapped.mesh, "minfinder", min_finder=ClassicalMinFinder())
    assert out["info"]["path_kg"] == pytest.approx(ref.cost_kg, rel=1e-12)
    assert out["steps"] == ref.expansions
    assert policy.cost["oracle_calls"] > 0


def test_observations_masks_and_random_masked_play():
    env = gym.make("qfp/DijkstraExpansion-v0", route="Philadelphia - Boston")
    obs, info = env.reset(seed=0)
    rng = np.random.default_rng(0)
    for _ in range(300):
        assert env.observation_space.contains(obs)
        mask = obs["action_mask"]
        assert np.array_equal(mask, info["action_mask"]) and np.array_equal(mask.astype(bool), env.unwrapped.action_masks())
        assert np.array_equal(mask, obs["frontier"]) and not np.any(mask & obs["settled"])
        reached = np.isfinite(info["distance_kg"])
        assert np.all((obs["distance"] < 2.0) == reached) and np.all(obs["distance"][reached] <= 1.0)
        obs, r, term, trunc, info = env.step(int(rng.choice(np.flatnonzero(mask))))
        if term or trunc:
            assert r <= -1.0 and "path_kg" in info and info["path_kg"] >= info["optimum_kg"] - 1e-9
            obs, info = env.reset()


def test_action_space_sample_respects_mask():
    env = gym.make("qfp/DijkstraExpansion-v0")
    obs, _ = env.reset(seed=0)
    env.step(0)
    mask = env.unwrapped.action_masks()
    assert all(mask[env.action_space.sample()] for _ in range(50))


def test_invalid_action_policies():
    """Default: the episode ends with the penalty (PettingZoo's classic games); "raise" for debugging."""
    env = gym.make("qfp/DijkstraExpansion-v0", invalid_action="raise")
    env.reset(seed=0)
    with pytest.raises(InvalidActionError, match=r"action 5 is not a frontier node; allowed now: \[0\]"):
        env.step(5)
    pen = gym.make("qfp/DijkstraExpansion-v0", invalid_penalty=-7.0)
    pen.reset(seed=0)
    _, r, term, trunc, info = pen.step(5)
    assert (r, term, trunc, info["invalid_action"]) == (-7.0, True, False, True)
    assert "action 5 is not a frontier node" in info["message"]
    fp = gym.make("qfp/FlightPath-v0", invalid_action="raise")
    fp.reset(seed=0)
    with pytest.raises(InvalidActionError, match="not a node of the next layer"):
        fp.step(-1)
    fpen = gym.make("qfp/FlightPath-v0")
    fpen.reset(seed=0)
    _, r, term, _, info = fpen.step(99)
    assert (r, term, info["invalid_action"]) == (-1e4, True, True)


def test_reset_seed_draws_the_episode():
    env = gym.make("qfp/DijkstraExpansion-v0", wind="jet")
    env.reset(seed=4)
    a = env.unwrapped.mesh
    env.reset(seed=4)
    b = env.unwrapped.mesh
    env.reset(seed=5)
    c = env.unwrapped.mesh
    assert np.array_equal(a.positions, b.positions) and np.array_equal(a.weights, b.weights)
    assert not np.array_equal(a.positions, c.positions)
    sampler = gym.make("qfp/DijkstraExpansion-v0", route="paper")
    seen = set()
    for s in range(12):
        sampler.reset(seed=s)
        seen.add(sampler.unwrapped.mesh.route.origin)
    assert len(seen) >= 4 and sampler.unwrapped.capacity == 674


@pytest.mark.parametrize("mode", ["sync", "async"])
def test_vector_envs(mode):
    venv = gym.make_vec("qfp/DijkstraExpansion-v0", num_envs=2, vectorization_mode=mode,
                        route="Philadelphia - Boston")
    try:
        obs, info = venv.reset(seed=0)
        assert obs["distance"].shape == (2, 44) and obs["position"].shape == (2, 44, 3)
        total = np.zeros(2)
        for _ in range(60):
            # After a terminal step the next call autoresets that env (Gymnasium's "next_step" mode) and
            # ignores its action; the terminal frontier may be empty.
            act = [int(np.argmax(m)) for m in obs["action_mask"]]
            obs, r, term, trunc, info = venv.step(act)
            total += r
        assert np.all(total <= -44)  # at least one full episode each (44 expansions) plus more steps
    finally:
        venv.close()


def test_render_modes():
    env = gym.make("qfp/DijkstraExpansion-v0", render_mode="rgb_array")
    env.reset(seed=0)
    first = env.render()
    assert first.shape == (240, 320, 3) and first.dtype == np.uint8
    for _ in range(14):
        mask = env.unwrapped.action_masks()
        env.step(int(np.flatnonzero(mask)[0]))
    later = env.render()
    assert not np.array_equal(first, later)
    text = gym.make("qfp/DijkstraExpansion-v0", render_mode="ansi")
    text.reset(seed=0)
    assert "settled 0/128" in text.render()
    assert set(env.metadata["render_modes"]) == {"ansi", "rgb_array"}
    fp = gym.make("qfp/FlightPath-v0", render_mode="rgb_array")
    fp.reset(seed=0)
    f0 = fp.render()
    fp.step(0)
    assert f0.shape == (240, 320, 3) and not np.array_equal(f0, fp.render())


@pytest.mark.parametrize(
    "kwargs,match",
    [
        ({"route": "Atlantis - Boston"}, "unknown route 'Atlantis - Boston'"),
        ({"route": "KXYZ-KBOS"}, "unknown ICAO airport code 'KXYZ'"),
        ({"perturbations": -1}, r"perturbations must be an integer in \[0, inf\], got -1"),
        ({"perturbations": 10**5}, r"nodes per layer has .* edges and needs about .* GiB"),
        ({"capacity": 10}, r"capacity \(the largest mesh has 128 nodes\) must be an integer in \[128, inf\], got 10"),
        ({"capacity": 10**9}, r"capacity 1,000,000,000 nodes would need about .* MiB per environment; the limit"),
        ({"reward": 3}, "reward must be callable"),
        ({"reward": ExpansionRegretReward(), "step_reward": -2.0}, "either reward= or step_reward"),
        ({"step_reward": float("nan")}, "step_reward must be finite"),
        ({"invalid_action": "ignore"}, "invalid_action must be one of"),
        ({"render_mode": "svg"}, "render_mode must be one of"),
        ({"wind": "storm"}, "wind kind must be"),
        ({"max_steps": 0}, r"max_steps must be an integer in \[1, inf\], got 0"),
    ],
)
def test_bad_kwargs_raise_at_make(kwargs, match):
    with pytest.raises(EnvConfigError, match=match):
        gym.make("qfp/DijkstraExpansion-v0", **kwargs)


def test_reward_is_an_object_passed_in():
    """A custom RewardFn sees the episode state; the default's parts add up to the reward."""
    seen = []

    def fuel_only(state, action, terminated):
        seen.append((state.steps, action, terminated))
        return (-state.path_kg if terminated else 0.0), {"fuel_reward": terminated}

    env = gym.make("qfp/DijkstraExpansion-v0", route="Philadelphia - Boston", reward=fuel_only)
    out = run_episode(env, ClassicalPolicy(), seed=0)
    assert out["reward"] == pytest.approx(-out["info"]["path_kg"]) and out["info"]["fuel_reward"] is True
    assert [s for s, _, _ in seen] == list(range(1, out["steps"] + 1)) and seen[-1][2]
    assert isinstance(env.unwrapped.state, qfp_env.EpisodeState) and env.unwrapped.state.steps == out["steps"]
    default = gym.make("qfp/DijkstraExpansion-v0", route="Philadelphia - Boston", step_reward=-0.5, regret_coef=10.0)
    obs, info = default.reset(seed=0)
    rng, total, parts = np.random.default_rng(1), 0.0, 0.0
    while True:
        obs, r, term, trunc, info = default.step(int(rng.choice(np.flatnonzero(obs["action_mask"]))))
        total += r
        parts += info["step_reward"] + info.get("regret_reward", 0.0)
        if term or trunc:
            break
    assert term and total == pytest.approx(parts)
    assert info["regret_reward"] == pytest.approx(-10.0 * info["regret"]) and info["regret"] > 0


def test_capacity_padding():
    env = gym.make("qfp/DijkstraExpansion-v0", route="Philadelphia - Boston", capacity=64)
    obs, _ = env.reset(seed=0)
    assert obs["node_mask"].sum() == 44 and obs["layer"][44:].tolist() == [-1] * 20
    out = run_episode(env, ClassicalPolicy(), seed=0)
    assert out["info"]["regret"] == pytest.approx(0.0, abs=1e-12)


@pytest.mark.parametrize("route", ["New York - Chicago", "Paris - Beijing"])
def test_flightpath_baselines(route):
    env = gym.make("qfp/FlightPath-v0", route=route, wind="jet")
    opt = run_episode(env, OptimalPolicy(env), seed=3)
    mesh = env.unwrapped.mesh
    best = shortest_path(mesh, "dag")
    assert opt["reward"] == pytest.approx(-best.cost_kg, rel=1e-9)
    assert opt["steps"] == mesh.num_layers - 1
    greedy = run_episode(env, GreedyPolicy(), seed=3)
    assert greedy["reward"] <= opt["reward"] + 1e-9
    assert greedy["info"]["node"] == mesh.target


def test_paper_routes_generator_validates():
    with pytest.raises(EnvConfigError, match="at least one route"):
        PaperRoutes([])


def test_masked_ppo_training_improves_the_return():
    """sb3-contrib MaskablePPO (the rl extra), 1024 steps on a fixed seed: the evaluated return after
    training beats the untrained policy's (measured: -106 before, about -24 after: far fewer
    expansions for a few % of fuel regret)."""
    from qfp_env.train import train

    res = train("Philadelphia - Boston", steps=1024, episodes=3, n_steps=256)
    before, after = res["before"], res["after"]
    assert after["return"] > before["return"] + 20
    assert after["expansions"] < before["expansions"]
    for r in (before, after):
        assert r["expansions"] >= 9  # at least one node per layer
        assert r["regret"] >= -1e-12


class _OneMesh:
    """A generator that always returns ``mesh`` (the env's generator protocol)."""

    def __init__(self, mesh):
        self.mesh, self.max_nodes = mesh, mesh.num_nodes

    def __call__(self, rng):
        return self.mesh


def _sparse(mesh, seed):
    """The same nodes with a random subset of the edges (every node keeps one out-edge)."""
    from qfp_graph import FlightMesh

    rng = np.random.default_rng(seed)
    keep = rng.random(mesh.num_edges) < 0.5
    keep[mesh.indptr[:-2]] = True  # first out-edge of every node but the target
    return FlightMesh(mesh.positions, mesh.layer_ptr, mesh.edge_src[keep], mesh.edge_dst[keep], mesh.weights[keep])


@pytest.mark.parametrize("kind", ["complete", "sparse"])
@pytest.mark.parametrize("seed", range(4))
def test_steps_follow_the_label_correcting_reference(paper_meshes, kind, seed):
    """Random masked play (some minimum picks, mostly random ones, so nodes get reopened) against a
    plain-Python relaxation of the same rule: settle the pick, lower every out-neighbour that
    improves, send improved settled nodes back to the frontier."""
    mesh = paper_meshes["Philadelphia - Boston"]
    mesh = mesh if kind == "complete" else _sparse(mesh, seed)
    assert mesh.complete == (kind == "complete")
    env = gym.make("qfp/DijkstraExpansion-v0", route=_OneMesh(mesh))
    obs, info = env.reset(seed=seed)
    out = {}
    for u, v, w in zip(mesh.edge_src.tolist(), mesh.edge_dst.tolist(), mesh.weights.tolist()):
        out.setdefault(u, []).append((v, w))
    dist = [np.inf] * mesh.num_nodes
    dist[0] = 0.0
    pred, settled, frontier, reopened = [-1] * mesh.num_nodes, set(), {0}, 0
    rng = np.random.default_rng(seed)
    term = False
    while not term:
        f = sorted(frontier)
        a = min(f, key=lambda x: dist[x]) if rng.random() < 0.3 else int(rng.choice(f))
        obs, _r, term, trunc, info = env.step(a)
        frontier.discard(a)
        settled.add(a)
        if a != mesh.target:
            for v, w in out.get(a, []):
                if dist[a] + w < dist[v]:
                    dist[v], pred[v] = dist[a] + w, a
                    frontier.add(v)
                    if v in settled:
                        settled.discard(v)
                        reopened += 1
        assert np.array_equal(info["distance_kg"][: mesh.num_nodes], dist)
        assert set(np.flatnonzero(obs["frontier"]).tolist()) == frontier
        assert set(np.flatnonzero(obs["settled"]).tolist()) == settled
        assert info["reopened"] == reopened and not trunc
    assert reopened > 0  # the reopen branch ran
    path = [mesh.target]
    while path[-1] != 0:
        path.append(pred[path[-1]])
    assert info["path"].tolist() == path[::-1]
    assert info["optimum_expansions"] == shortest_path(mesh, "heap").expansions
