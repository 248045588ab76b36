"""The native vector environments against the single environments they batch.

For the same seeds and actions, every sub-environment's observations, rewards, terminations,
truncations and info values equal a single environment's stepped alongside (value for value:
the batched kernels do the same float operations), under each Gymnasium 1.x autoreset mode,
with episodes drawn in-process or ahead by the worker process, over random masked play with
invalid actions mixed in (hypothesis).
"""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.vector import AutoresetMode
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import qfp_env
from qfp_env import (
    DijkstraExpansionVectorEnv,
    EnvConfigError,
    FlightPathVectorEnv,
    InvalidActionError,
)
from qfp_env.reward import ExpansionRegretReward

DIJKSTRA, FLIGHT = "qfp/DijkstraExpansion-v0", "qfp/FlightPath-v0"
SMALL = {"route": "Philadelphia - Boston", "perturbations": 2}


def _vec(env_id, num_envs, **kw):
    return gym.make_vec(env_id, num_envs=num_envs, vectorization_mode="vector_entry_point", **kw)


def _same(a, b) -> bool:
    return np.array_equal(np.asarray(a), np.asarray(b))


def _check_sub(obs, info, i, s_obs, s_info, where: str) -> None:
    """Sub-environment i of the batched obs / info equals a single env's (keys in the single
    env's info are present with their mask set; the others are absent for i)."""
    assert set(obs) == set(s_obs), where
    for k in s_obs:
        assert _same(obs[k][i], s_obs[k]), (where, "obs", k)
    _check_info(info, i, s_info, where)


def _check_info(info, i, s_info, where: str) -> None:
    for k, v in s_info.items():
        assert k in info and info[f"_{k}"][i], (where, "missing info", k)
        assert _same(info[k][i], v), (where, "info", k, info[k][i], v)
    for k in info:
        if not k.startswith("_") and k not in s_info and k not in ("final_obs", "final_info"):
            assert not info[f"_{k}"][i], (where, "extra info", k)


def _pick(rng, mask, p_invalid, n):
    if mask.any() and rng.random() >= p_invalid:
        return int(rng.choice(np.flatnonzero(mask)))
    return int(rng.integers(-1, n + 2))


def play_both(env_id, kw, num_envs, seed, steps, mode, p_invalid, background, action_seed):
    """Step a vector env and num_envs single envs with the same actions; assert equality."""
    venv = _vec(env_id, num_envs, autoreset_mode=mode, background=background, **kw)
    singles = [gym.make(env_id, **kw).unwrapped for _ in range(num_envs)]
    try:
        obs, info = venv.reset(seed=seed)
        for i, e in enumerate(singles):
            _check_sub(obs, info, i, *e.reset(seed=seed + i), "reset")
        rng = np.random.default_rng(action_seed)
        pending = np.zeros(num_envs, dtype=bool)
        n_act = venv.single_action_space.n
        ended = 0
        for t in range(steps):
            actions = np.array([_pick(rng, obs["action_mask"][i], p_invalid, n_act) for i in range(num_envs)])
            obs, reward, term, trunc, info = venv.step(actions)
            done = np.zeros(num_envs, dtype=bool)
            for i, e in enumerate(singles):
                where = f"step {t} env {i}"
                if pending[i]:  # NEXT_STEP: this step resets env i and ignores its action
                    s_obs, s_info = e.reset()
                    assert (reward[i], term[i], trunc[i]) == (0.0, False, False), where
                    _check_sub(obs, info, i, s_obs, s_info, where)
                    continue
                s_obs, r, te, tr, s_info = e.step(int(actions[i]))
                assert (reward[i], term[i], trunc[i]) == (r, te, tr), where
                done[i] = te or tr
                if done[i] and mode == "same_step":
                    final = info["final_obs"][i]
                    assert info["_final_obs"][i] and all(_same(final[k], s_obs[k]) for k in s_obs), where
                    _check_info(info["final_info"], i, s_info, where + " final_info")
                    s_obs, s_info = e.reset()
                _check_sub(obs, info, i, s_obs, s_info, where)
            ended += int(done.sum())
            if mode == "next_step":
                pending = done
            elif mode == "disabled" and done.any():
                obs, info = venv.reset(options={"reset_mask": done})
                for i in np.flatnonzero(done):
                    _check_sub(obs, info, i, *singles[i].reset(), f"step {t} reset_mask env {i}")
        return ended
    finally:
        venv.close()


@settings(max_examples=20, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(seed=st.integers(0, 2**16), num_envs=st.integers(1, 4), mode=st.sampled_from(["next_step", "same_step",
       "disabled"]), route=st.sampled_from(["Philadelphia - Boston", "paper"]), wind=st.sampled_from([None, "jet"]),
       max_steps=st.sampled_from([None, 12]), p_invalid=st.sampled_from([0.0, 0.03]), action_seed=st.integers(0, 99))
def test_dijkstra_vector_equals_single_envs(seed, num_envs, mode, route, wind, max_steps, p_invalid, action_seed):
    kw = {"route": route, "perturbations": 2, "wind": wind, "max_steps": max_steps}
    play_both(DIJKSTRA, kw, num_envs, seed, 60, mode, p_invalid, False, action_seed)


@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(seed=st.integers(0, 2**16), num_envs=st.integers(1, 4), mode=st.sampled_from(["next_step", "same_step",
       "disabled"]), route=st.sampled_from(["New York - Chicago", "paper"]), wind=st.sampled_from([None, "uniform"]),
       p_invalid=st.sampled_from([0.0, 0.05]), action_seed=st.integers(0, 99))
def test_flightpath_vector_equals_single_envs(seed, num_envs, mode, route, wind, p_invalid, action_seed):
    kw = {"route": route, "perturbations": 2, "wind": wind}
    play_both(FLIGHT, kw, num_envs, seed, 60, mode, p_invalid, False, action_seed)


@pytest.mark.parametrize("env_id,workers", [(DIJKSTRA, True), (FLIGHT, True), (DIJKSTRA, 2), (FLIGHT, 3)])
def test_background_workers_draw_the_same_episodes(env_id, workers):
    """Episodes drawn ahead by one or several worker processes (sub-environment r is worker
    r % workers's): the same trajectories, many episodes long."""
    kw = {**SMALL, "max_steps": 15} if env_id == DIJKSTRA else SMALL
    assert play_both(env_id, kw, 5, 11, 300, "next_step", 0.02, workers, 5) > 20


def test_several_workers_share_mesh_shapes_and_reseed():
    """Each worker numbers the mesh shapes it draws itself; the env maps them to one table, and a
    reseed of some sub-environments goes to their workers (the same episodes as a fresh env)."""
    a = DijkstraExpansionVectorEnv(6, "paper", perturbations=1, background=3)
    b = DijkstraExpansionVectorEnv(6, "paper", perturbations=1, background=False)
    try:
        for venv in (a, b):
            venv.reset(seed=4)
            venv.reset(seed=[None, 9, None, None, 30, None])
        for name in ("position", "layer", "node_mask", "distance"):
            assert np.array_equal(a.reset(seed=[1, 2, 3, 4, 5, 6])[0][name], b.reset(seed=[1, 2, 3, 4, 5, 6])[0][name])
        # one number per shape across the workers, not one per worker and shape
        assert len(a.episodes._procs) == 3 and len(a.episodes._topologies) == len(a._topologies) == len(b._topologies) > 1
    finally:
        a.close()
        b.close()


@pytest.mark.parametrize("background", [-1, 65, 1.5, "2"])
def test_a_bad_worker_count_is_refused(background):
    with pytest.raises(EnvConfigError, match="background"):
        DijkstraExpansionVectorEnv(2, **SMALL, background=background)


def test_make_vec_defaults_to_the_native_env_and_spaces_hold():
    venv = gym.make_vec(DIJKSTRA, num_envs=3)
    assert isinstance(venv.unwrapped, DijkstraExpansionVectorEnv)
    assert venv.metadata["autoreset_mode"] is AutoresetMode.NEXT_STEP
    obs, info = venv.reset(seed=0)
    assert venv.observation_space.contains(obs)
    for _ in range(30):
        a = venv.action_space.sample()  # MaskedMultiDiscrete: valid actions from the current masks
        assert all(obs["action_mask"][i, a[i]] for i in range(3))
        obs, r, term, trunc, info = venv.step(a)
        assert venv.observation_space.contains(obs)
        assert "invalid_action" not in info
    fp = gym.make_vec(FLIGHT, num_envs=2)
    assert isinstance(fp.unwrapped, FlightPathVectorEnv)
    obs, _ = fp.reset(seed=1)
    assert fp.observation_space.contains(obs)


def test_seeding_as_sync_vector_env():
    a, b = _vec(DIJKSTRA, 3, **SMALL), _vec(DIJKSTRA, 3, **SMALL)
    oa, _ = a.reset(seed=[5, None, 7])
    ob, _ = b.reset(seed=[5, 9, 7])
    assert _same(oa["position"][0], ob["position"][0]) and _same(oa["position"][2], ob["position"][2])
    oc, _ = b.reset(seed=5)  # int: sub-environment i gets 5 + i
    single = gym.make(DIJKSTRA, **SMALL)
    for i in range(3):
        assert _same(oc["position"][i], single.reset(seed=5 + i)[0]["position"])
    with pytest.raises(EnvConfigError, match="3 seeds"):
        a.reset(seed=[1, 2])


def test_copy_gives_fresh_arrays_and_copy_false_the_envs_own():
    venv = _vec(DIJKSTRA, 2, **SMALL)
    obs, info = venv.reset(seed=0)
    keep = {k: v.copy() for k, v in obs.items()}
    obs2, *_ = venv.step(np.argmax(obs["action_mask"], axis=1))
    assert all(_same(obs[k], keep[k]) for k in obs)  # the step changed nothing already returned
    assert not np.shares_memory(obs["distance"], obs2["distance"])
    own = _vec(DIJKSTRA, 2, copy=False, **SMALL)
    o, _ = own.reset(seed=0)
    assert o["distance"] is own.unwrapped.obs_distance and o["action_mask"] is own.unwrapped.frontier


def test_invalid_actions_penalize_or_raise_without_stepping():
    venv = _vec(DIJKSTRA, 2, **SMALL)
    obs, _ = venv.reset(seed=0)
    obs, r, term, trunc, info = venv.step(np.array([-5, int(np.argmax(obs["action_mask"][1]))]))
    assert r[0] == -100.0 and term[0] and info["_invalid_action"][0] and not info["_invalid_action"][1]
    assert "not a frontier node" in info["message"][0]
    strict = _vec(DIJKSTRA, 2, invalid_action="raise", **SMALL)
    obs, _ = strict.reset(seed=0)
    before = (strict.unwrapped.dist.copy(), strict.unwrapped.frontier.copy(), strict.unwrapped.steps.copy())
    with pytest.raises(InvalidActionError, match="sub-environment 1: action 999"):
        strict.step(np.array([0, 999]))
    after = (strict.unwrapped.dist, strict.unwrapped.frontier, strict.unwrapped.steps)
    assert all(_same(x, y) for x, y in zip(before, after))  # nothing was stepped, env 0 included
    for bad in (np.zeros(3, dtype=int), np.zeros(2), [[0, 0]]):
        with pytest.raises(InvalidActionError, match="2 integers"):
            strict.step(bad)


@pytest.mark.parametrize("kwargs, match", [
    ({"num_envs": 0}, "num_envs"), ({"autoreset_mode": "later"}, "autoreset_mode"),
    ({"render_mode": "ansi"}, "does not render"), ({"invalid_action": "ignore"}, "invalid_action"),
    ({"reward": lambda s, a, t: (0.0, {})}, "ExpansionRegretReward"),
    ({"reward": ExpansionRegretReward(), "step_reward": -2.0}, "not both"), ({"capacity": 3}, "capacity"),
    ({"route": "Nowhere - Somewhere"}, "route"), ({"invalid_penalty": float("nan")}, "invalid_penalty"),
])
def test_bad_configuration_is_refused(kwargs, match):
    kw = {"num_envs": 2, **kwargs}
    with pytest.raises(EnvConfigError, match=match):
        DijkstraExpansionVectorEnv(**kw)


def test_bad_reset_and_step_calls():
    venv = DijkstraExpansionVectorEnv(2, **SMALL)
    with pytest.raises(EnvConfigError, match="reset"):
        venv.step(np.zeros(2, dtype=int))
    with pytest.raises(EnvConfigError, match="reset_mask"):
        venv.reset(seed=0, options={"reset_mask": np.ones(3, dtype=bool)})
    with pytest.raises(EnvConfigError, match="unknown reset options"):
        venv.reset(seed=0, options={"low": 0})


class _Failing(qfp_env.FixedRoute):
    """A generator whose third draw fails (in the worker process)."""

    def draw_batch(self, rngs):
        if any(rng.random() < 0 for rng in rngs) or getattr(self, "_draws", 0) >= 2:
            raise RuntimeError("no mesh today")
        self._draws = getattr(self, "_draws", 0) + 1
        return super().draw_batch(rngs)


def test_worker_errors_and_a_dead_worker_are_reported():
    venv = DijkstraExpansionVectorEnv(2, _Failing("Philadelphia - Boston", perturbations=1), background=True)
    with pytest.raises(EnvConfigError, match="no mesh today"):
        obs, _ = venv.reset(seed=0)  # first episodes, then the worker fails drawing the next ones
        for _ in range(200):
            obs, *_ = venv.step(np.argmax(obs["action_mask"], axis=1))
    venv.close()
    dead = DijkstraExpansionVectorEnv(2, **SMALL, background=True)
    obs, _ = dead.reset(seed=0)
    dead.episodes._procs[0].kill()
    dead.episodes._procs[0].join()
    with pytest.raises(EnvConfigError, match="episode worker process 0 died"):
        for _ in range(200):
            obs, *_ = dead.step(np.argmax(obs["action_mask"], axis=1))


def test_readme_speed_table_is_the_committed_measurement():
    """The README's table is rendered from results/env_speed.json: every run's rates are its own
    env-steps over mean times, the summary is those runs' medians and ranges, and the medians are
    the million env-steps per second and the 20x the issue asked for."""
    from pathlib import Path

    from qfp_app import env_speed
    from qfp_app.readme import load_results, sections

    data = load_results("env_speed")
    readme = (Path(__file__).resolve().parents[1] / "README.md").read_text()
    assert sections(readme)["env-speed"] == env_speed.markdown(data)
    assert len(data["runs"]) >= 3
    for run in data["runs"]:
        assert [r["solver"] for r in run] == list(env_speed.LABELS)
        for row in run:
            assert row["rate_per_s"] == pytest.approx(row["env_steps"] / row["mean_s"])
    assert env_speed.summarize(data["runs"]) == data["summary"]  # JSON keeps floats exactly
    rates = data["summary"]["rates"]
    assert rates["qfp-vector"]["median"] >= 1e6
    assert rates["qfp-vector-nocopy"]["median"] > rates["qfp-vector"]["median"]
    # the 20x, with copy=False and two episode workers (the default, with fresh arrays, is copy-bound)
    assert data["summary"]["ratios"]["nocopy_vs_single"]["median"] >= 20


def test_speed_summary_is_medians_of_per_run_ratios():
    from qfp_app import env_speed

    def run(scale_single):
        return [{"solver": s, "rate_per_s": 10.0 * (scale_single if s == "qfp-single" else 1.0)}
                for s in env_speed.LABELS]

    summary = env_speed.summarize([run(1.0), run(2.0), run(4.0)])
    assert summary["ratios"]["vector_vs_single"] == {"median": 0.5, "min": 0.25, "max": 1.0}
    assert summary["rates"]["qfp-single"] == {"median": 20.0, "min": 10.0, "max": 40.0}
    with pytest.raises(ValueError, match="at least one run"):
        env_speed.summarize([])


class _Incomplete:
    """A generator of meshes with one edge missing (FlightPath-v0 flies complete meshes only)."""

    def __init__(self):
        self.inner = qfp_env.FixedRoute("Philadelphia - Boston", perturbations=1)
        self.max_nodes, self.max_width = self.inner.max_nodes, self.inner.max_width

    def __call__(self, rng):
        from qfp_graph import FlightMesh

        m = self.inner(rng)
        return FlightMesh(m.positions, m.layer_ptr, m.edge_src[1:], m.edge_dst[1:], m.weights[1:])


def test_flightpath_vector_refuses_incomplete_meshes():
    venv = FlightPathVectorEnv(2, _Incomplete())
    with pytest.raises(EnvConfigError, match="complete meshes"):
        venv.reset(seed=0)


def _faults_while_allocating(tune: bool) -> int:
    """Minor page faults of a fresh process that allocates and frees numpy temporaries of a few
    hundred kB, as drawing a chunk of meshes does (after ``keep_freed_memory`` if ``tune``)."""
    import resource

    from qfp_env.episode_source import keep_freed_memory

    assert not tune or keep_freed_memory()  # glibc (Linux): the tuning applies
    x = np.random.default_rng(0).random(40_000)

    def chunk():  # ten 320 kB temporaries alive at once, then all freed
        parts = [np.sin(x + i) for i in range(10)]
        return sum(float(p[0]) for p in parts)

    for _ in range(5):
        chunk()
    before = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
    for _ in range(50):
        chunk()
    return resource.getrusage(resource.RUSAGE_SELF).ru_minflt - before


def test_episode_workers_keep_freed_memory():
    """The episode workers tune glibc to keep freed memory: without it, every temporary faults its
    pages in anew (hundreds of faults here), with it none do."""
    import multiprocessing as mp

    with mp.get_context("spawn").Pool(1) as pool:
        untuned = pool.apply(_faults_while_allocating, (False,))
    with mp.get_context("spawn").Pool(1) as pool:
        tuned = pool.apply(_faults_while_allocating, (True,))
    assert untuned > 200 and tuned < untuned / 20, (untuned, tuned)
