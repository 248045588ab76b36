"""RLlib PPO with RLlib's action-masking module on DijkstraExpansion-v0 (extra ``rllib``): the
observation mapping, the env creator's two shapes, a one-iteration smoke run through the learning
curves script with two env runners on a local Ray, and the trained module playing only valid actions."""

from __future__ import annotations

import json

import gymnasium as gym
import numpy as np
import pytest

from qfp_env import (
    EnvConfigError,
    rllib,  # imports without Ray; training needs the rllib extra, which ./scripts/test installs
    run_episode,
)

from .scripts import load_script


def test_observation_mapping_and_env_creator():
    single = rllib.make_env({"route": "Philadelphia - Boston"})
    obs, _ = single.reset(seed=0)
    assert single.observation_space.contains(obs)
    raw = single.unwrapped._views()[0]
    assert np.array_equal(obs["action_mask"], raw["action_mask"].astype(np.float32))
    assert np.array_equal(obs["observations"][: raw["distance"].size], raw["distance"])
    vec = rllib.make_env({"route": "Philadelphia - Boston", "num_envs": 3})
    vobs, _ = vec.reset(seed=0)
    assert vec.observation_space.contains(vobs) and vobs["observations"].shape == (3, obs["observations"].size)
    assert np.array_equal(vobs["observations"][0], obs["observations"])  # sub-env 0, seed 0: the same episode
    vec.close()


def test_bad_training_arguments():
    with pytest.raises(EnvConfigError, match="num_env_runners"):
        rllib.ppo_config(num_env_runners=-1)
    with pytest.raises(EnvConfigError, match="iterations"):
        rllib.train(iterations=0)
    with pytest.raises(EnvConfigError, match="address must be"):
        rllib.train(iterations=1, address="cluster")


def test_one_iteration_with_two_env_runners_writes_learning_curves(tmp_path):
    pytest.importorskip("sb3_contrib")
    script = load_script("learning_curves")
    assert script.main(["--quick", "--out", str(tmp_path)]) == 0
    data = json.loads((tmp_path / "learning_curves.json").read_text())
    rows = data["rows"]
    assert {r["trainer"] for r in rows} == {"maskable-ppo", "rllib-ppo"}
    rl = [r for r in rows if r["trainer"] == "rllib-ppo"]
    # one iteration of a 512-step batch: RLlib samples whole env steps on each of 2 runners x 4 sub-envs
    assert len(rl) == 1 and 512 <= rl[0]["env_steps"] < 512 + 2 * 4 and rl[0]["episode_return_mean"] < 0
    ppo = [r for r in rows if r["trainer"] == "maskable-ppo"]
    assert ppo and all(b["env_steps"] > a["env_steps"] for a, b in zip(ppo, ppo[1:]))
    assert (tmp_path / "learning_curves.png").stat().st_size > 5_000
    assert (tmp_path / "learning_curves.csv").read_text().count("\n") == len(rows) + 1
    assert data["rllib_checkpoint"] == "rllib_ppo"
    policy = rllib.RLlibPolicy(rllib.load_module(str(tmp_path / data["rllib_checkpoint"])))
    env = gym.make("qfp/DijkstraExpansion-v0", route="Philadelphia - Boston", invalid_action="raise")
    out = run_episode(env, policy, seed=3)  # raises on any invalid action
    assert out["info"].get("path_kg") is not None or out["steps"] == env.unwrapped.state.max_steps


def test_readme_summary_is_the_committed_run():
    from pathlib import Path

    from qfp_app import learning_curves
    from qfp_app.readme import load_results, sections

    data = load_results("learning_curves")
    readme = (Path(__file__).resolve().parents[1] / "README.md").read_text()
    assert sections(readme)["learning-curves"] == learning_curves.markdown(data)
    assert {r["trainer"] for r in data["rows"]} == {"maskable-ppo", "rllib-ppo"}
    assert data["rllib_iterations"] == sum(r["trainer"] == "rllib-ppo" for r in data["rows"])
