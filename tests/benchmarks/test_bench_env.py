"""Steps per second of qfp/DijkstraExpansion-v0 (New York - Chicago) against CartPole-v1, both
through gym.make, in one run; and vector-env throughput.

Run: .venv/bin/python -m pytest tests/benchmarks/test_bench_env.py --benchmark-only
Each round plays STEPS steps (resets included); ratio of means = ratio of step rates.
"""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest

import qfp_env  # noqa: F401  (registers the environments)
from qfp_env.episode_source import DRAW_CHUNK, BackgroundEpisodeSource
from qfp_env.generators import make_generator

STEPS = 2000


def _play(env, choose):
    obs, info = env.reset(seed=0)
    for _ in range(STEPS):
        obs, _r, term, trunc, info = env.step(choose(obs))
        if term or trunc:
            obs, info = env.reset()


@pytest.mark.parametrize("env_id", ["qfp/DijkstraExpansion-v0", "CartPole-v1"])
def test_step_rate(benchmark, env_id):
    env = gym.make(env_id)
    choose = (lambda o: int(o["action_mask"].argmax())) if env_id.startswith("qfp") else (lambda o: 0)
    benchmark.group = "env-steps"
    benchmark.extra_info.update(solver=env_id, steps=STEPS)
    benchmark.pedantic(_play, args=(env, choose), rounds=10, iterations=1, warmup_rounds=1)


@pytest.mark.parametrize("mode", ["sync", "async"])
def test_vector_throughput(benchmark, mode):
    venv = gym.make_vec("qfp/DijkstraExpansion-v0", num_envs=4, vectorization_mode=mode)
    benchmark.group = "env-vector-4"
    benchmark.extra_info.update(solver=f"vector-{mode}", num_envs=4, steps=STEPS // 4)

    def play():
        obs, _ = venv.reset(seed=0)
        for _ in range(STEPS // 4):
            obs, *_ = venv.step(np.argmax(obs["action_mask"], axis=1))

    try:
        benchmark.pedantic(play, rounds=5, iterations=1, warmup_rounds=1)
    finally:
        venv.close()


# ---------------------------------------------------------------- native vector env at B = 1024
B = 1024
BATCH_STEPS = 100  # batched steps per round: 102 400 env-steps
DRAW_ROUNDS = 25  # chunks drawn per round of the episode-draw benchmark: 800 episodes


def _desynchronised(venv, seed: int = 0):
    """Reset, then end each sub-environment's first episode at a random step (an invalid action):
    afterwards episodes end, and new meshes are drawn, spread over the steps as in training."""
    obs, _ = venv.reset(seed=seed)
    stop = np.random.default_rng(seed).integers(0, 128, venv.num_envs)
    for t in range(130):
        a = np.argmax(obs["action_mask"], axis=1)
        a[stop == t] = -1
        obs, *_ = venv.step(a)
    return obs


@pytest.mark.parametrize("kind", ["qfp-single", "qfp-vector", "qfp-vector-nocopy", "cartpole-vector", "flightpath-single",
                                  "flightpath-vector", "episode-draws"])  # the single env first, on a quiet machine
def test_env_steps_b1024(benchmark, kind):
    """Env-steps per second on New York - Chicago: the native vector env at B = 1024 (first frontier
    node as the action, as the single env's benchmark; fresh arrays, and with copy=False and two
    episode workers), the single env through gym.make, and Gymnasium's CartPoleVectorEnv at the
    same B; rates = env_steps / mean.
    "episode-draws": new episodes per second from the vector env's worker process (chunks of
    DRAW_CHUNK sub-environments), the bound that drawing alone puts on the vector env's rate."""
    benchmark.group = "env-steps-1024"
    if kind == "episode-draws":
        # The vector env's own worker, asked for episodes as fast as it draws them: round-robin over
        # the sub-environments, DRAW_CHUNK at a time (each take waits for the worker, then asks anew).
        source = BackgroundEpisodeSource(make_generator(), B)
        source.seed({i: np.random.default_rng(i) for i in range(B)})
        chunks = np.arange(B).reshape(-1, DRAW_CHUNK)
        turn = {"next": 0}

        def draw():
            for _ in range(DRAW_ROUNDS):
                source.take(chunks[turn["next"] % len(chunks)])
                turn["next"] += 1

        benchmark.extra_info.update(solver=kind, episodes=DRAW_ROUNDS * DRAW_CHUNK, num_envs=B)
        try:
            # 6 warm-up rounds (150 takes, 4.7 passes over the sub-environments): past the episodes drawn
            # ahead, into the steady state where every take waits for the busy worker.
            benchmark.pedantic(draw, rounds=5, iterations=1, warmup_rounds=6)
        finally:
            source.close()
        return
    if kind.endswith("single"):
        env = gym.make("qfp/DijkstraExpansion-v0" if kind == "qfp-single" else "qfp/FlightPath-v0")
        benchmark.extra_info.update(solver=kind, env_steps=STEPS, num_envs=1)
        benchmark.pedantic(_play, args=(env, lambda o: int(o["action_mask"].argmax())), rounds=5, iterations=1,
                           warmup_rounds=1)
        return
    if kind == "flightpath-vector":
        venv = gym.make_vec("qfp/FlightPath-v0", num_envs=B, vectorization_mode="vector_entry_point")
        state = {"obs": venv.reset(seed=0)[0]}
        choose = lambda o: np.argmax(o["action_mask"], axis=1)  # noqa: E731
    elif kind.startswith("qfp-vector"):
        # copy=False returns the env's own arrays, and then the episode draws bound the rate: two worker
        # processes share them (with the main process, on this machine's two cores)
        fast = kind == "qfp-vector-nocopy"
        venv = gym.make_vec("qfp/DijkstraExpansion-v0", num_envs=B, vectorization_mode="vector_entry_point",
                            copy=not fast, background=2 if fast else None)
        state = {"obs": _desynchronised(venv)}
        choose = lambda o: np.argmax(o["action_mask"], axis=1)  # noqa: E731
    else:
        from gymnasium.envs.classic_control.cartpole import CartPoleVectorEnv

        venv = CartPoleVectorEnv(num_envs=B)
        state = {"obs": venv.reset(seed=0)[0]}
        zeros = np.zeros(B, dtype=np.int64)
        choose = lambda o: zeros  # noqa: E731

    episodes = {"steps": 0, "ended": 0}  # episode length under this policy, for the episode-draw bound

    def play():
        obs = state["obs"]
        for _ in range(BATCH_STEPS):
            obs, _r, term, trunc, _i = venv.step(choose(obs))
            episodes["ended"] += int(np.count_nonzero(term | trunc))
        episodes["steps"] += B * BATCH_STEPS
        state["obs"] = obs

    benchmark.extra_info.update(solver=kind, env_steps=B * BATCH_STEPS, num_envs=B)
    try:
        # 10 warm-up rounds (1 000 steps): past the episodes drawn ahead at reset, into the steady state
        # where the worker draws every new mesh.
        benchmark.pedantic(play, rounds=10, iterations=1, warmup_rounds=10)
    finally:
        venv.close()
    # env-steps per episode, the autoreset step included (each episode costs one draw)
    benchmark.extra_info["steps_per_episode"] = episodes["steps"] / max(episodes["ended"], 1)
