"""Baseline policies: ``act(obs, info) -> action``.

- :class:`MinFinderPolicy` settles the frontier node a MinFinder picks from the exact tentative
  distances (``info["distance_kg"]``): with :class:`ClassicalPolicy` or a quantum min-finder that
  finds the minimum, an episode of DijkstraExpansion-v0 is Dijkstra step for step.
- :class:`GreedyPolicy` and :class:`OptimalPolicy` for FlightPath-v0.
"""

from __future__ import annotations

import numpy as np

from qfp_graph.minfinder import ClassicalMinFinder, MinFinder
from qfp_quantum import QuantumMinFinder


class MinFinderPolicy:
    def __init__(self, min_finder: MinFinder):
        self.min_finder = min_finder
        self.cost: dict[str, float] = {}

    def act(self, obs: dict, info: dict) -> int:
        frontier = np.flatnonzero(np.asarray(obs["action_mask"]))
        found = self.min_finder.find_min(np.asarray(info["distance_kg"])[frontier])
        for k, v in found.cost.items():
            self.cost[k] = self.cost.get(k, 0) + v
        return int(frontier[found.index])


class ClassicalPolicy(MinFinderPolicy):
    def __init__(self):
        super().__init__(ClassicalMinFinder())


def QuantumPolicy(backend: str = "emulator", method: str = "durr-hoyer", oracle: str = "marked", *,
                  seed: int | None = 0, **kwargs) -> MinFinderPolicy:
    """A MinFinderPolicy over qfp_quantum's QuantumMinFinder (any backend)."""
    return MinFinderPolicy(QuantumMinFinder(backend, method, oracle, seed=seed, **kwargs))


class GreedyPolicy:
    """FlightPath-v0: the next node with the least edge fuel."""

    def act(self, obs: dict, info: dict) -> int:
        fuel = np.where(np.asarray(obs["action_mask"]) > 0, obs["next_fuel_kg"], np.inf)
        return int(np.argmin(fuel))


class OptimalPolicy:
    """FlightPath-v0: follows the solver's least-fuel path for the env's current episode."""

    def __init__(self, env):
        self.env = env.unwrapped
        self._plan: list[int] = []

    def act(self, obs: dict, info: dict) -> int:
        if info["layer"] == 0:
            self._plan = self.env.optimal_actions()
        return self._plan[info["layer"]]


def run_episode(env, policy, *, seed: int | None = None, max_steps: int = 100_000) -> dict:
    """Play one episode; returns total reward, steps and the last info."""
    obs, info = env.reset(seed=seed)
    total, steps = 0.0, 0
    while steps < max_steps:
        obs, r, term, trunc, info = env.step(policy.act(obs, info))
        total += r
        steps += 1
        if term or trunc:
            break
    return {"reward": total, "steps": steps, "info": info}
