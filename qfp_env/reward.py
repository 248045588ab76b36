"""Rewards of DijkstraExpansion-v0 as objects passed to the environment (Jumanji's ``RewardFn``)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Protocol, runtime_checkable

from .errors import EnvConfigError
from .state import EpisodeState


@runtime_checkable
class RewardFn(Protocol):
    """``reward(state, action, terminated) -> (reward, parts)``: called after the action was applied;
    ``parts`` (named components) go into ``info``."""

    def __call__(self, state: EpisodeState, action: int, terminated: bool) -> tuple[float, dict]:
        ...


@dataclass(frozen=True)
class ExpansionRegretReward:
    """``step_reward`` per expansion; at termination add ``-regret_coef * max(regret, 0)``, regret =
    the path's relative excess fuel over the optimum (regret_coef 100: 1 % excess = -1)."""

    step_reward: float = -1.0
    regret_coef: float = 100.0

    def __post_init__(self) -> None:
        for name in ("step_reward", "regret_coef"):
            if not math.isfinite(getattr(self, name)):
                raise EnvConfigError(f"{name} must be finite, got {getattr(self, name)}")

    def __call__(self, state: EpisodeState, action: int, terminated: bool) -> tuple[float, dict]:
        if not terminated:
            return self.step_reward, {"step_reward": self.step_reward}
        penalty = -self.regret_coef * max(state.regret, 0.0)
        return self.step_reward + penalty, {"step_reward": self.step_reward, "regret_reward": penalty}
