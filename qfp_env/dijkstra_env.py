"""``qfp/DijkstraExpansion-v0``: the agent is Dijkstra's priority queue.

Each step the agent names a frontier node (reached, not settled); the environment settles it
and relaxes its out-edges (vectorized). The episode terminates when the destination is settled
and is truncated after ``max_steps`` (default 4 x the mesh's node count). Choosing a node that
is not a minimum is allowed: a settled node whose distance later falls goes back to the
frontier (label-correcting), so the path found is always a real path.

Observation (a Dict of fixed-shape arrays padded to ``capacity`` nodes):
  distance   (C,) float32  tentative fuel / an upper bound of any path's fuel, in [0, 1];
                           unreached and padding = 2.0 (finite sentinel)
  settled    (C,) int8,  frontier (C,) int8,  node_mask (C,) int8 (1 for real nodes)
  position   (C, 3) float32  lat_deg, lon_deg, alt_ft (padding 0)
  layer      (C,) int32  layer index (padding -1)
  action_mask (C,) int8  = frontier; also in ``info["action_mask"]`` and ``action_masks()``.
Reward: a ``reward`` object (:mod:`qfp_env.reward`); the default, ``ExpansionRegretReward``, gives
``step_reward`` (default -1) per expansion and on termination adds
``-regret_coef * (path_kg - optimum_kg) / optimum_kg`` (default regret_coef 100: 1 % excess = -1).
The episode's whole state is one :class:`~qfp_env.state.EpisodeState` (``env.unwrapped.state``).
``info`` holds both reward parts, the exact distances (``distance_kg``, float64, inf when unreached),
``optimum_kg`` and ``optimum_expansions`` (the nodes Dijkstra itself settles on this mesh), and
at termination the path and its fuel.
Invalid action: ``invalid_action="penalize"`` (default, as PettingZoo's classic games: reward
``invalid_penalty``, the episode terminates, ``info["invalid_action"] = True``) or ``"raise"``
(InvalidActionError; for debugging).
"""

from __future__ import annotations

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from qfp_graph.kernel import path_from_pred, relax
from qfp_graph.limits import check_int
from qfp_graph.sssp import path_cost_kg
from qfp_graph.units import A320_CEILING_FT

from .errors import EnvConfigError, InvalidActionError
from .generators import make_generator
from .limits import check_capacity
from .render import lat_lon_frame
from .reward import ExpansionRegretReward, RewardFn
from .state import UNREACHED, EpisodeState

INVALID_POLICIES = ("raise", "penalize")


class MaskedDiscrete(spaces.Discrete):
    """Discrete whose ``sample()`` without a mask draws from the environment's current action mask,
    so generic code (and Gymnasium's checker) sampling the space gets valid actions."""

    def __init__(self, n: int, seed=None):
        super().__init__(n, seed=seed)
        self.current_mask: np.ndarray | None = None

    def sample(self, mask=None, probability=None):
        if mask is None and probability is None and self.current_mask is not None and self.current_mask.any():
            mask = self.current_mask
        return super().sample(mask=mask, probability=probability)


def observation_space(capacity: int) -> spaces.Dict:
    c = capacity
    return spaces.Dict({
        "distance": spaces.Box(0.0, UNREACHED, (c,), np.float32),
        "settled": spaces.MultiBinary(c),
        "frontier": spaces.MultiBinary(c),
        "node_mask": spaces.MultiBinary(c),
        "position": spaces.Box(np.tile(np.array([-90.0, -180.0, 0.0], np.float32), (c, 1)),
                               np.tile(np.array([90.0, 180.0, A320_CEILING_FT], np.float32), (c, 1)), (c, 3), np.float32),
        "layer": spaces.Box(-1, c, (c,), np.int32),
        "action_mask": spaces.MultiBinary(c),
    })


def episode_options(generator, capacity, max_steps, reward, step_reward, regret_coef):
    """The checked (capacity, max_steps, reward) of a DijkstraExpansion-v0, single or vector: capacity
    defaults to the generator's largest mesh and may not be below it; the reward is ``reward`` or an
    ``ExpansionRegretReward(step_reward, regret_coef)``, not both."""
    need = int(generator.max_nodes)
    capacity = need if capacity is None else capacity
    capacity = check_int(f"capacity (the largest mesh has {need} nodes)", capacity, need, error=EnvConfigError)
    check_capacity(capacity)
    if max_steps is not None:
        max_steps = check_int("max_steps", max_steps, 1, error=EnvConfigError)
    if reward is None:
        reward = ExpansionRegretReward(step_reward, regret_coef)
    elif (step_reward, regret_coef) != (-1.0, 100.0):
        raise EnvConfigError("give either reward= or step_reward/regret_coef, not both")
    return int(capacity), max_steps, reward


def check_invalid_policy(invalid_action: str, invalid_penalty: float) -> None:
    if invalid_action not in INVALID_POLICIES:
        raise EnvConfigError(f"invalid_action must be one of {INVALID_POLICIES}, got {invalid_action!r}")
    if not np.isfinite(invalid_penalty):
        raise EnvConfigError(f"invalid_penalty must be finite, got {invalid_penalty}")


class DijkstraExpansionEnv(gym.Env):
    """See the module docstring. Keyword arguments (all checked at construction):

    route: None (New York - Chicago), "paper" (the nine routes), a route name / "ORIG-DEST", or a
    generator object; perturbations (>= 0); wind: "none" | "uniform" | "jet" | WindSampler;
    capacity: padded node count (default: the generator's largest mesh); max_steps;
    reward: a :class:`~qfp_env.reward.RewardFn` (default ``ExpansionRegretReward(step_reward,
    regret_coef)``); invalid_action; invalid_penalty; render_mode "ansi" | "rgb_array".
    """

    metadata = {"render_modes": ["ansi", "rgb_array"], "render_fps": 8}

    def __init__(self, route=None, *, perturbations: int = 5, wind=None, capacity: int | None = None,
                 max_steps: int | None = None, step_reward: float = -1.0, regret_coef: float = 100.0,
                 reward: RewardFn | None = None, invalid_action: str = "penalize", invalid_penalty: float = -100.0,
                 render_mode: str | None = None):
        self.generator = make_generator(route, perturbations=perturbations, wind=wind)
        capacity, max_steps, reward = episode_options(self.generator, capacity, max_steps, reward, step_reward,
                                                      regret_coef)
        check_invalid_policy(invalid_action, invalid_penalty)
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise EnvConfigError(f"render_mode must be one of {self.metadata['render_modes']} or None, got {render_mode!r}")
        if not callable(reward):
            raise EnvConfigError(f"reward must be callable as reward(state, action, terminated), got {reward!r}")
        self.reward_fn = reward
        self.capacity = capacity
        self.max_steps_arg = max_steps
        self.invalid_action, self.invalid_penalty = invalid_action, float(invalid_penalty)
        self.render_mode = render_mode
        self.observation_space = observation_space(self.capacity)
        self.action_space = MaskedDiscrete(self.capacity)
        self.state: EpisodeState | None = None

    @property
    def mesh(self):
        return None if self.state is None else self.state.mesh

    # ------------------------------------------------------------------ episode
    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        self.state = st = EpisodeState.start(self.generator(self.np_random), self.capacity, self.max_steps_arg)
        self._csr = (st.mesh.indptr, st.mesh.edge_dst, st.mesh.weights)
        self._search = (st.dist, st.pred, st.frontier, st.settled, st.improved)
        self._episode_info = {"num_nodes": st.mesh.num_nodes, "optimum_kg": st.optimum_kg,
                              "optimum_expansions": st.optimum_expansions}
        self.action_space.current_mask = st.frontier
        return self._views()

    def step(self, action):
        st = self.state
        a = int(action)
        if not (0 <= a < self.capacity and st.frontier[a]):
            return self._invalid(a)
        st.steps += 1
        st.frontier[a] = 0
        st.settled[a] = 1
        terminated = a == st.mesh.target
        info_extra: dict = {}
        if terminated:
            st.path = path_from_pred(st.pred, st.mesh.source, st.mesh.target)
            st.path_kg = path_cost_kg(st.mesh, st.path)
            info_extra = {"path": st.path, "path_kg": st.path_kg, "regret": st.regret}
        else:
            st.reopened += relax(a, *self._csr, *self._search)[1]
        reward, parts = self.reward_fn(st, a, terminated)
        truncated = not terminated and st.steps >= st.max_steps
        obs, info = self._views()
        info.update(info_extra, **parts)
        return obs, float(reward), bool(terminated), bool(truncated), info

    def _invalid(self, a: int):
        allowed = np.flatnonzero(self.state.frontier)
        msg = (f"action {a} is not a frontier node; allowed now: {allowed.tolist()[:20]}"
               f"{' ...' if allowed.size > 20 else ''} (of {allowed.size})")
        if self.invalid_action == "raise":
            raise InvalidActionError(msg)
        obs, info = self._views()
        info.update(invalid_action=True, message=msg)
        return obs, self.invalid_penalty, True, False, info

    # ------------------------------------------------------------------ views
    def _views(self) -> tuple[dict, dict]:
        """Observation and info, fresh arrays on every call (Gymnasium's checker warns on reused ones);
        ``info["action_mask"]`` is the observation's own mask array."""
        st = self.state
        mask = st.frontier.copy()
        obs = {"distance": st.observed_distance(), "settled": st.settled.copy(), "frontier": st.frontier.copy(),
               "node_mask": st.node_mask.copy(), "position": st.position.copy(), "layer": st.layer.copy(),
               "action_mask": mask}
        info = {"action_mask": mask, "distance_kg": st.dist.copy(), "expansions": st.steps,
                "reopened": st.reopened, **self._episode_info}
        return obs, info

    def action_masks(self) -> np.ndarray:
        """Boolean mask of valid actions (the frontier), as sb3-contrib's MaskablePPO expects."""
        return self.state.frontier.astype(bool)

    def render(self):
        st = self.state
        if st is None:
            raise gym.error.ResetNeeded("call reset() before render()")
        v, mesh = st.mesh.num_nodes, st.mesh
        if self.render_mode == "ansi":
            reached = np.isfinite(st.dist[:v])
            best = st.dist[mesh.target]
            return (f"step {st.steps}/{st.max_steps}  settled {int(st.settled.sum())}/{v}  "
                    f"frontier {int(st.frontier.sum())}  reached {int(reached.sum())}  "
                    f"target {f'{best:.1f} kg' if np.isfinite(best) else 'unreached'}  "
                    f"optimum {st.optimum_kg:.1f} kg\n")
        if self.render_mode == "rgb_array":
            path = path_from_pred(st.pred, mesh.source, mesh.target) if np.isfinite(st.dist[mesh.target]) else None
            return lat_lon_frame(mesh.positions, {
                "node": np.arange(v), "frontier": np.flatnonzero(st.frontier[:v]),
                "settled": np.flatnonzero(st.settled[:v])}, path=path)
        return None
