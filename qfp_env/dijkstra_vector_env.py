"""``qfp/DijkstraExpansion-v0`` as a native vector environment (Gymnasium's ``CartPoleVectorEnv``
is the model): ``gym.make_vec("qfp/DijkstraExpansion-v0", num_envs=B,
vectorization_mode="vector_entry_point")``.

B episodes live in (B, C) numpy arrays and are stepped by one numba kernel
(:mod:`qfp_env.vector_kernel`); new episodes are drawn for every sub-environment that resets in
a step at once (:func:`qfp_env.generators.draw_meshes`: the fuel of all their edges in one numpy
pass, their optima in one kernel call). Sub-environment i with seed s behaves exactly as the
single environment with seed s: same observations, rewards, terminations, truncations and info
values (tested). Observation and action spaces are the single env's, batched; the observation
always carries ``action_mask`` (B, C), also ``info["action_mask"]`` and ``action_masks()``.

Autoreset (Gymnasium 1.x ``autoreset_mode``): "next_step" (default; the step after an episode
ends resets that sub-environment, ignores its action and returns reward 0), "same_step" (the
ending step returns the new episode's first observation, the last one in ``info["final_obs"]``
and its info in ``info["final_info"]``) or "disabled" (``reset(options={"reset_mask": mask})``).
Seeds as ``SyncVectorEnv``: ``reset(seed=s)`` seeds sub-environment i with s + i, a list seeds
each one. ``copy=False`` returns the environment's own arrays, updated in place by the next step.
Info holds per-env arrays with Gymnasium's ``_key`` masks: every step ``action_mask``,
``distance_kg``, ``expansions``, ``reopened``, ``num_nodes``, ``optimum_kg``, ``optimum_expansions``;
``step_reward`` for each valid step; ``regret_reward``, ``path`` (object array of node-id arrays),
``path_kg`` and ``regret`` where an episode terminated; ``invalid_action`` and ``message`` where
an action was invalid.
"""

from __future__ import annotations

import numpy as np
from gymnasium import spaces
from gymnasium.vector import AutoresetMode
from gymnasium.vector.utils import batch_space

from .dijkstra_env import episode_options, observation_space
from .errors import EnvConfigError
from .generators import make_generator
from .reward import ExpansionRegretReward
from .vector_base import MaskedMultiDiscrete, MeshVectorEnv, fresh_views
from .vector_kernel import dijkstra_step, start_episodes


class DijkstraExpansionVectorEnv(MeshVectorEnv):
    """See the module docstring. Keyword arguments: ``num_envs``, ``autoreset_mode``, ``copy``,
    ``background`` (episodes drawn ahead by worker processes: True or 1 for one, an int for that
    many, False for none; default one from 256 sub-environments on), ``mp_context``, and the
    single env's (route, perturbations, wind, capacity, max_steps, step_reward, regret_coef,
    reward: an :class:`ExpansionRegretReward`, invalid_action, invalid_penalty)."""

    def __init__(self, num_envs: int = 1, route=None, *, perturbations: int = 5, wind=None,
                 capacity: int | None = None, max_steps: int | None = None, step_reward: float = -1.0,
                 regret_coef: float = 100.0, reward: ExpansionRegretReward | None = None,
                 invalid_action: str = "penalize", invalid_penalty: float = -100.0,
                 autoreset_mode: str | AutoresetMode = AutoresetMode.NEXT_STEP, copy: bool = True,
                 background: bool | int | None = None, mp_context: str | None = None, render_mode: str | None = None):
        generator = make_generator(route, perturbations=perturbations, wind=wind)
        capacity, max_steps, reward = episode_options(generator, capacity, max_steps, reward, step_reward, regret_coef)
        if type(reward) is not ExpansionRegretReward:
            raise EnvConfigError(f"the vector env computes ExpansionRegretReward in its kernel; got {reward!r}: for "
                                 "another reward use gym.make_vec(..., vectorization_mode='sync')")
        self.reward_fn, self.capacity, self.max_steps_arg = reward, capacity, max_steps
        self._setup(num_envs, generator, autoreset_mode=autoreset_mode, copy=copy, background=background,
                    mp_context=mp_context, invalid_action=invalid_action, invalid_penalty=invalid_penalty,
                    render_mode=render_mode, single_id="qfp/DijkstraExpansion-v0")
        b, c = self.num_envs, self.capacity
        self.single_observation_space = observation_space(c)
        self.observation_space = batch_space(self.single_observation_space, b)
        self.single_action_space = spaces.Discrete(c)
        self.action_space = MaskedMultiDiscrete(b, c)
        self.dist = np.full((b, c), np.inf)
        self.pred = np.full((b, c), -1, dtype=np.int64)
        self.frontier = np.zeros((b, c), dtype=np.int8)
        self.settled = np.zeros((b, c), dtype=np.int8)
        self.obs_distance = np.zeros((b, c), dtype=np.float32)
        self.node_mask = np.zeros((b, c), dtype=np.int8)
        self.position = np.zeros((b, c, 3), dtype=np.float32)
        self.layer = np.full((b, c), -1, dtype=np.int32)
        self.top_indptr = np.zeros((0, c + 1), dtype=np.int64)
        self.top_dst = np.zeros((0, 0), dtype=np.int64)
        for name in ("steps", "reopened", "max_steps", "num_nodes", "target", "optimum_expansions", "path_len"):
            setattr(self, name, np.zeros(b, dtype=np.int64))
        self.inv_scale, self.optimum_kg, self.path_kg = np.ones(b), np.zeros(b), np.zeros(b)
        self.path_buf = np.zeros((b, c), dtype=np.int64)
        self._flags = np.zeros((5, b), dtype=np.bool_)  # invalid, terminated, truncated, valid, ended
        self._regret, self._penalty = np.zeros(b), np.zeros(b)
        self.action_space.current_mask = self.frontier

    # ------------------------------------------------------------------ episodes
    def _add_topology(self, top) -> None:
        v, e = top.num_nodes, top.num_edges
        if v > self.capacity:
            raise EnvConfigError(f"the generator drew a mesh of {v} nodes; capacity is {self.capacity}")
        width = self.w.shape[1]
        indptr = np.full((1, self.capacity + 1), top.indptr[-1], dtype=np.int64)
        indptr[0, :v + 1] = top.indptr
        dst = np.zeros((1, width), dtype=np.int64)
        dst[0, :e] = top.edge_dst
        self.top_indptr = np.concatenate([self.top_indptr, indptr])
        self.top_dst = np.concatenate([np.pad(self.top_dst, ((0, 0), (0, width - self.top_dst.shape[1]))), dst])

    def _start(self, group, tid) -> None:
        top = group.topology
        start_episodes(group.envs, tid, group.positions, group.weights, top.layer_of, group.scale_kg, group.optimum_kg,
                       group.optimum_expansions, self.max_steps_arg or 4 * top.num_nodes, self.position, self.layer,
                       self.node_mask, self.w, self.top_id, self.inv_scale, self.optimum_kg, self.optimum_expansions,
                       self.num_nodes, self.target, self.max_steps, self.dist, self.pred, self.frontier, self.settled,
                       self.obs_distance, self.steps, self.reopened)

    # ------------------------------------------------------------------ step
    def _advance(self, a, active):
        rf, b = self.reward_fn, self.num_envs
        reward, regret, penalty = np.empty(b), self._regret, self._penalty
        dijkstra_step(a, active, self.top_id, self.top_indptr, self.top_dst, self.w, self.dist, self.pred,
                      self.frontier, self.settled, self.obs_distance, self.inv_scale, self.target, self.steps,
                      self.reopened, self.max_steps, self.optimum_kg, rf.step_reward, rf.regret_coef, self._flags,
                      reward, regret, penalty, self.path_buf, self.path_len, self.path_kg)
        invalid, terminated, truncated, valid, ended = self._flags.copy()
        extra = {"step_reward": (np.full(b, rf.step_reward), valid)}
        if ended.any():
            paths = np.full(b, None, dtype=object)
            for i in np.flatnonzero(ended).tolist():
                paths[i] = self.path_buf[i, :self.path_len[i]].copy()
            extra.update(regret_reward=(np.where(ended, penalty, 0.0), ended), path=(paths, ended),
                         path_kg=(np.where(ended, self.path_kg, 0.0), ended), regret=(np.where(ended, regret, 0.0), ended))
        return reward, terminated, truncated, invalid, extra

    def _valid(self, a):
        inside = (a >= 0) & (a < self.capacity)
        return inside & (self.frontier[np.arange(self.num_envs), np.where(inside, a, 0)] > 0)

    def _message(self, b: int, a: int) -> str:
        allowed = np.flatnonzero(self.frontier[b])
        return (f"action {a} is not a frontier node; allowed now: {allowed.tolist()[:20]}"
                f"{' ...' if allowed.size > 20 else ''} (of {allowed.size})")

    # ------------------------------------------------------------------ views
    def _observe(self) -> tuple[dict, dict]:
        """Observation and info of every sub-environment: fresh arrays (``copy=True``) or the
        environment's own."""
        own = {"distance_kg": self.dist, "position": self.position, "distance": self.obs_distance,
               "layer": self.layer, "settled": self.settled, "frontier": self.frontier, "node_mask": self.node_mask}
        if self.copy:
            v = fresh_views([(name, arr.shape, arr.dtype) for name, arr in own.items()])
            for name, arr in own.items():
                np.copyto(v[name], arr)
        else:
            v = own
        mask = v["frontier"]
        obs = {"distance": v["distance"], "settled": v["settled"], "frontier": mask, "node_mask": v["node_mask"],
               "position": v["position"], "layer": v["layer"], "action_mask": mask}
        info = {"action_mask": mask, "distance_kg": v["distance_kg"], "expansions": self.steps.copy(),
                "reopened": self.reopened.copy(), "num_nodes": self.num_nodes.copy(),
                "optimum_kg": self.optimum_kg.copy(), "optimum_expansions": self.optimum_expansions.copy()}
        for key in list(info):
            info[f"_{key}"] = self._every
        return obs, info

    def action_masks(self) -> np.ndarray:
        """(B, C) bool: the valid actions (frontier) of every sub-environment."""
        return self.frontier.astype(bool)
