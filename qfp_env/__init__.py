"""qfp_env: Gymnasium environments over the flight mesh.

Importing registers ``qfp/DijkstraExpansion-v0`` and ``qfp/FlightPath-v0``;
``gym.make("qfp_env:qfp/DijkstraExpansion-v0")`` imports and registers in one go. Both have a
native vector version: ``gym.make_vec(id, num_envs=B, vectorization_mode="vector_entry_point")``
(:class:`DijkstraExpansionVectorEnv`, :class:`FlightPathVectorEnv`).
"""

import gymnasium as gym

from .dijkstra_env import DijkstraExpansionEnv, MaskedDiscrete
from .dijkstra_vector_env import DijkstraExpansionVectorEnv
from .errors import EnvConfigError, InvalidActionError
from .flightpath_env import FlightPathEnv
from .flightpath_vector_env import FlightPathVectorEnv
from .generators import FixedRoute, PaperRoutes, WindSampler, make_generator
from .policies import (
    ClassicalPolicy,
    GreedyPolicy,
    MinFinderPolicy,
    OptimalPolicy,
    QuantumPolicy,
    run_episode,
)
from .reward import ExpansionRegretReward, RewardFn
from .state import EpisodeState

ENV_IDS = ("qfp/DijkstraExpansion-v0", "qfp/FlightPath-v0")

_ENTRY_POINTS = {
    "qfp/DijkstraExpansion-v0": ("qfp_env.dijkstra_env:DijkstraExpansionEnv",
                                 "qfp_env.dijkstra_vector_env:DijkstraExpansionVectorEnv"),
    "qfp/FlightPath-v0": ("qfp_env.flightpath_env:FlightPathEnv", "qfp_env.flightpath_vector_env:FlightPathVectorEnv"),
}
for _id, (_entry, _vector_entry) in _ENTRY_POINTS.items():
    if _id not in gym.registry:
        gym.register(id=_id, entry_point=_entry, vector_entry_point=_vector_entry)

__all__ = [
    "DijkstraExpansionEnv", "DijkstraExpansionVectorEnv", "MaskedDiscrete", "EnvConfigError", "InvalidActionError",
    "FlightPathEnv", "FlightPathVectorEnv", "FixedRoute",
    "PaperRoutes", "WindSampler", "make_generator", "ClassicalPolicy", "GreedyPolicy", "MinFinderPolicy",
    "OptimalPolicy", "QuantumPolicy", "run_episode", "ENV_IDS", "ExpansionRegretReward", "RewardFn", "EpisodeState",
]
