"""qfp_env: Gymnasium environments over the flight mesh.

Importing registers ``qfp/DijkstraExpansion-v0`` and ``qfp/FlightPath-v0``;
``gym.make("qfp_env:qfp/DijkstraExpansion-v0")`` imports and registers in one go.
"""

import gymnasium as gym

from .dijkstra_env import DijkstraExpansionEnv, MaskedDiscrete
from .errors import EnvConfigError, InvalidActionError
from .flightpath_env import FlightPathEnv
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

for _id, _entry in zip(ENV_IDS, ("qfp_env.dijkstra_env:DijkstraExpansionEnv", "qfp_env.flightpath_env:FlightPathEnv")):
    if _id not in gym.registry:
        gym.register(id=_id, entry_point=_entry)

__all__ = [
    "DijkstraExpansionEnv", "MaskedDiscrete", "EnvConfigError", "InvalidActionError", "FlightPathEnv", "FixedRoute",
    "PaperRoutes", "WindSampler", "make_generator", "ClassicalPolicy", "GreedyPolicy", "MinFinderPolicy",
    "OptimalPolicy", "QuantumPolicy", "run_episode", "ENV_IDS", "ExpansionRegretReward", "RewardFn", "EpisodeState",
]
