"""Masked-action RL on DijkstraExpansion-v0 with sb3-contrib's MaskablePPO (the ``rl`` extra)."""

from __future__ import annotations

import importlib

import gymnasium as gym
import numpy as np

from .errors import EnvConfigError


def _sb3(module: str):
    """An sb3-contrib / torch module, or an error naming the ``rl`` extra."""
    try:
        return importlib.import_module(module)
    except ImportError:
        raise ImportError(f"MaskablePPO training needs {module}, which is not installed: pip install 'qfp[rl]'") from None


def make_masked_env(route: str, seed: int):
    """DijkstraExpansion-v0 on ``route``, reset with ``seed``, with sb3-contrib's ActionMasker."""
    ActionMasker = _sb3("sb3_contrib.common.wrappers").ActionMasker
    env = gym.make("qfp/DijkstraExpansion-v0", route=route)
    env.reset(seed=seed)
    return ActionMasker(env, lambda e: e.unwrapped.action_masks())


def maskable_ppo(env, seed: int, n_steps: int = 256):
    """A seeded MaskablePPO on ``env`` (CPU, one torch thread; batches of 64), the one every trainer here uses."""
    torch = _sb3("torch")
    MaskablePPO = _sb3("sb3_contrib").MaskablePPO
    torch.manual_seed(seed)
    torch.set_num_threads(1)
    return MaskablePPO("MultiInputPolicy", env, n_steps=n_steps, batch_size=64, seed=seed, verbose=0, device="cpu")


def evaluate(model, env, episodes: int = 5, seed: int = 1000) -> dict:
    """Mean return, expansions and fuel regret (relative excess over the optimum) of deterministic play."""
    get_action_masks = _sb3("sb3_contrib.common.maskable.utils").get_action_masks

    returns, expansions, regrets = [], [], []
    for ep in range(episodes):
        obs, info = env.reset(seed=seed + ep)
        done, total = False, 0.0
        while not done:
            action, _ = model.predict(obs, action_masks=get_action_masks(env), deterministic=True)
            obs, r, term, trunc, info = env.step(int(action))
            total += r
            done = term or trunc
        returns.append(total)
        expansions.append(info["expansions"])
        regrets.append(info.get("regret", np.nan))
    return {"return": float(np.mean(returns)), "expansions": float(np.mean(expansions)),
            "regret": float(np.nanmean(regrets)), "optimum_expansions": int(info["optimum_expansions"])}


def train(route: str = "Philadelphia - Boston", steps: int = 2048, seed: int = 0, episodes: int = 5,
          n_steps: int = 256) -> dict:
    """Train MaskablePPO for ``steps`` environment steps; returns evaluation before and after."""
    if steps < 1 or episodes < 1:
        raise EnvConfigError(f"steps and episodes must be >= 1, got {steps}, {episodes}")
    model = maskable_ppo(make_masked_env(route, seed), seed, n_steps)
    before = evaluate(model, make_masked_env(route, seed + 1), episodes)
    model.learn(total_timesteps=steps)
    after = evaluate(model, make_masked_env(route, seed + 1), episodes)
    return {"route": route, "steps": steps, "before": before, "after": after}


def train_with_monitor(route: str = "paper", *, steps: int = 20_000, seed: int = 0, n_steps: int = 256):
    """Train MaskablePPO ``steps`` env steps; returns the return and length of every episode it
    played (SB3's Monitor), for a learning curve."""
    if steps < 1:
        raise EnvConfigError(f"steps must be >= 1, got {steps}")
    env = _sb3("stable_baselines3.common.monitor").Monitor(make_masked_env(route, seed))
    maskable_ppo(env, seed, n_steps).learn(total_timesteps=steps)
    return np.array(env.get_episode_rewards()), np.array(env.get_episode_lengths())
