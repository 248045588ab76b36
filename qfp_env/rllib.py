"""Distributed PPO with action masking on DijkstraExpansion-v0 through RLlib (extra ``rllib``).

RLlib's own action-masking module (``ActionMaskingTorchRLModule``, from RLlib's examples) reads
a Dict observation ``{"action_mask", "observations"}``: :func:`rllib_observation` maps the env's
observation onto it (the mask is the env's ``action_mask``; the features are ``distance``,
``settled``, ``frontier`` and ``node_mask``, (4 C,) float32). Env runners step the native vector
env (``gym_env_vectorize_mode="vector_entry_point"``); ``address`` runs on a Ray cluster.
Ray and torch are imported inside the functions: this module imports without them.
"""

from __future__ import annotations

import importlib
import time

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from .dijkstra_env import DijkstraExpansionEnv
from .dijkstra_vector_env import DijkstraExpansionVectorEnv
from .errors import EnvConfigError

FEATURES = ("distance", "settled", "frontier", "node_mask")
#: The name :func:`make_env` is registered under in Ray Tune's registry (what RLlib's env runners make).
RLLIB_ENV = "qfp-dijkstra-expansion-rllib"


def _rllib(module: str):
    try:
        return importlib.import_module(module)
    except ImportError:
        raise ImportError(f"RLlib training needs {module}, which is not installed: pip install 'qfp[rllib]'") from None


def rllib_observation(obs: dict) -> dict:
    """The env's observation (single (C,) or batched (B, C)) as RLlib's action-masking module reads it."""
    return {"action_mask": np.asarray(obs["action_mask"], dtype=np.float32),
            "observations": np.concatenate([np.asarray(obs[k], dtype=np.float32) for k in FEATURES], axis=-1)}


def rllib_space(capacity: int) -> spaces.Dict:
    return spaces.Dict({"action_mask": spaces.Box(0.0, 1.0, (capacity,), np.float32),
                        "observations": spaces.Box(0.0, 2.0, (len(FEATURES) * capacity,), np.float32)})


class RLlibObservation(gym.ObservationWrapper):
    """A single env with :func:`rllib_observation`'s observation."""

    def __init__(self, env):
        super().__init__(env)
        self.observation_space = rllib_space(env.unwrapped.capacity)

    def observation(self, observation):
        return rllib_observation(observation)


class RLlibVectorObservation(gym.vector.VectorObservationWrapper):
    """The native vector env with :func:`rllib_observation`'s observation."""

    def __init__(self, env):
        super().__init__(env)
        self.single_observation_space = rllib_space(env.unwrapped.capacity)
        self.observation_space = gym.vector.utils.batch_space(self.single_observation_space, env.num_envs)

    def observations(self, observations):
        return rllib_observation(observations)


def make_env(config: dict | None = None):
    """RLlib's env creator: the native vector env when ``config`` has ``num_envs`` (what RLlib's
    ``vector_entry_point`` mode passes), else the single env; other keys go to the env."""
    kw = {k: v for k, v in dict(config or {}).items() if k in _ENV_KEYS}
    if "num_envs" in (config or {}):
        return RLlibVectorObservation(DijkstraExpansionVectorEnv(int(config["num_envs"]), **kw))
    return RLlibObservation(DijkstraExpansionEnv(**kw))


_ENV_KEYS = ("route", "perturbations", "wind", "capacity", "max_steps", "step_reward", "regret_coef")


def ppo_config(route="paper", *, capacity: int | None = None, num_env_runners: int = 2,
               num_envs_per_env_runner: int = 8, train_batch_size: int = 2048, minibatch_size: int = 256,
               num_epochs: int = 4, lr: float = 3e-4, seed: int = 0):
    """An RLlib ``PPOConfig`` with RLlib's action-masking RL module, on the native vector env."""
    if num_env_runners < 0 or num_envs_per_env_runner < 1 or train_batch_size < 1:
        raise EnvConfigError(f"need num_env_runners >= 0, num_envs_per_env_runner >= 1, train_batch_size >= 1; got "
                             f"{num_env_runners}, {num_envs_per_env_runner}, {train_batch_size}")
    ppo = _rllib("ray.rllib.algorithms.ppo")
    spec = _rllib("ray.rllib.core.rl_module.rl_module").RLModuleSpec
    module = _rllib("ray.rllib.examples.rl_modules.classes.action_masking_rlm").ActionMaskingTorchRLModule
    env_config = {"route": route} | ({} if capacity is None else {"capacity": capacity})
    _rllib("ray.tune.registry").register_env(RLLIB_ENV, make_env)
    return (ppo.PPOConfig()
            .environment(env=RLLIB_ENV, env_config=env_config)
            .env_runners(num_env_runners=num_env_runners, num_envs_per_env_runner=num_envs_per_env_runner,
                         gym_env_vectorize_mode="vector_entry_point", num_cpus_per_env_runner=1)
            .training(train_batch_size_per_learner=train_batch_size, minibatch_size=minibatch_size,
                      num_epochs=num_epochs, lr=lr)
            .rl_module(rl_module_spec=spec(module_class=module,
                                           model_config={"head_fcnet_hiddens": [128, 128],
                                                         "head_fcnet_activation": "relu"}))
            .debugging(seed=seed))


def train(route="paper", *, iterations: int = 10, address: str | None = None, checkpoint: str | None = None,
          progress=None, **config_kw) -> dict:
    """Train PPO for ``iterations`` RLlib iterations; returns the learning curve (one row per
    iteration: env steps so far, mean episode return and length, seconds) and the checkpoint path.
    ``address``: an existing Ray cluster ("auto", "ray://host:port"); default a local Ray."""
    if iterations < 1:
        raise EnvConfigError(f"iterations must be >= 1, got {iterations}")
    if address is not None and not (address == "auto" or address.startswith("ray://") or ":" in address):
        raise EnvConfigError(f"address must be 'auto', 'ray://host:port' or 'host:port', got {address!r}")
    ray = _rllib("ray")
    started = not ray.is_initialized()
    if started:
        ray.init(address=address, include_dashboard=False, log_to_driver=False,
                 runtime_env={"env_vars": {"PYTHONWARNINGS": "ignore"}})
    algo = ppo_config(route, **config_kw).build_algo()
    curve, t0 = [], time.perf_counter()
    try:
        for i in range(iterations):
            res = algo.train()
            runners = res.get("env_runners", {})
            curve.append({"iteration": i + 1, "env_steps": int(res.get("num_env_steps_sampled_lifetime",
                                                                     runners.get("num_env_steps_sampled_lifetime", 0))),
                          "episode_return_mean": _num(runners.get("episode_return_mean")),
                          "episode_len_mean": _num(runners.get("episode_len_mean")),
                          "seconds": time.perf_counter() - t0})
            if progress is not None:
                progress(curve[-1])
        path = algo.save_to_path(checkpoint) if checkpoint else None
    finally:
        algo.stop()
        if started:
            ray.shutdown()
    return {"curve": curve, "checkpoint": None if path is None else str(path)}


def _num(x) -> float | None:
    return None if x is None or not np.isfinite(x) else float(x)


def load_module(checkpoint: str):
    """The trained RL module of a :func:`train` checkpoint (inference needs torch, not Ray)."""
    rl_module = _rllib("ray.rllib.core.rl_module.rl_module")
    from pathlib import Path

    path = Path(checkpoint) / "learner_group" / "learner" / "rl_module" / "default_policy"
    return rl_module.RLModule.from_checkpoint(path)


class RLlibPolicy:
    """``act(obs, info)`` of a trained module: the most likely valid action (deterministic)."""

    def __init__(self, module):
        self.module = module
        self.torch = _rllib("torch")

    def act(self, obs: dict, info: dict) -> int:
        o = rllib_observation(obs)
        batch = {"obs": {k: self.torch.as_tensor(v)[None] for k, v in o.items()}}
        with self.torch.no_grad():
            logits = self.module.forward_inference(batch)["action_dist_inputs"][0].numpy()
        return int(np.argmax(np.where(o["action_mask"] > 0, logits, -np.inf)))
