"""``qfp/FlightPath-v0`` as a native vector environment: ``gym.make_vec("qfp/FlightPath-v0",
num_envs=B, vectorization_mode="vector_entry_point")``.

B flights stepped by one numba kernel (:mod:`qfp_env.vector_kernel`), episodes drawn as for
:class:`~qfp_env.dijkstra_vector_env.DijkstraExpansionVectorEnv` (same seeding, autoreset modes,
``copy`` and ``background``). Sub-environment i with seed s flies exactly as the single env with
seed s (tested). Its observations are small, so they are always fresh arrays. An episode is one
edge per layer (22 steps on New York - Chicago), so a new mesh is drawn every 22 steps per
sub-environment: drawing meshes, not stepping, bounds its rate (``background=2`` or more spreads
the draws over more worker processes, where there are cores for them).
Info: ``action_mask``, ``node``, ``layer``, ``fuel_kg`` (with ``_key`` masks); ``invalid_action``
and ``message`` where an action was invalid.
"""

from __future__ import annotations

import numpy as np
from gymnasium import spaces
from gymnasium.vector import AutoresetMode
from gymnasium.vector.utils import batch_space

from .errors import EnvConfigError
from .flightpath_env import FlightPathEnv
from .generators import make_generator
from .vector_base import MaskedMultiDiscrete, MeshVectorEnv, fresh_views
from .vector_kernel import flightpath_observe, flightpath_step


class FlightPathVectorEnv(MeshVectorEnv):
    """Keyword arguments: ``num_envs``, ``autoreset_mode``, ``copy``, ``background``, ``mp_context``
    and the single env's (route, perturbations, wind, invalid_action, invalid_penalty)."""

    def __init__(self, num_envs: int = 1, route=None, *, perturbations: int = 5, wind=None,
                 invalid_action: str = "penalize", invalid_penalty: float = -1e4,
                 autoreset_mode: str | AutoresetMode = AutoresetMode.NEXT_STEP, copy: bool = True,
                 background: bool | int | None = None, mp_context: str | None = None, render_mode: str | None = None):
        generator = make_generator(route, perturbations=perturbations, wind=wind)
        self._setup(num_envs, generator, autoreset_mode=autoreset_mode, copy=copy, background=background,
                    mp_context=mp_context, invalid_action=invalid_action, invalid_penalty=invalid_penalty,
                    render_mode=render_mode, single_id="qfp/FlightPath-v0")
        single = FlightPathEnv(generator)
        b, self.width = self.num_envs, single.width
        self.single_observation_space = single.observation_space
        self.observation_space = batch_space(self.single_observation_space, b)
        self.single_action_space = spaces.Discrete(self.width)
        self.action_space = MaskedMultiDiscrete(b, self.width)
        c = int(generator.max_nodes)
        self.positions = np.zeros((b, c, 3))
        self.top_layer_ptr = np.zeros((0, 0), dtype=np.int64)
        self.top_edge_ptr = np.zeros((0, 0), dtype=np.int64)
        self.top_layers = np.zeros(0, dtype=np.int64)
        self.node = np.zeros(b, dtype=np.int64)
        self.layer_index = np.zeros(b, dtype=np.int64)
        self.fuel_kg = np.zeros(b)
        self._flags = np.zeros((2, b), dtype=np.bool_)  # invalid, terminated
        self.mask = np.zeros((b, self.width), dtype=np.int8)
        self.action_space.current_mask = self.mask

    def _add_topology(self, top) -> None:
        if not top.complete:
            raise EnvConfigError("FlightPath-v0 needs complete meshes (every layer fully connected to the next)")
        if top.num_nodes > self.positions.shape[1]:
            raise EnvConfigError(f"the generator drew a mesh of {top.num_nodes} nodes; its max_nodes is "
                                 f"{self.positions.shape[1]}")
        n = max(top.num_layers + 1, self.top_layer_ptr.shape[1])
        pad = lambda t, k: np.pad(t, ((0, 0), (0, k - t.shape[1])))  # noqa: E731
        self.top_layer_ptr = np.concatenate([pad(self.top_layer_ptr, n), pad(top.layer_ptr[None], n)])
        self.top_edge_ptr = np.concatenate([pad(self.top_edge_ptr, n), pad(top.edge_layer_ptr[None], n)])
        self.top_layers = np.append(self.top_layers, top.num_layers)

    def _start(self, group, tid) -> None:
        envs, v, e = group.envs, group.topology.num_nodes, group.topology.num_edges
        self.positions[envs, :v] = group.positions
        self.w[envs, :e] = group.weights
        self.top_id[envs] = tid
        self.node[envs], self.layer_index[envs], self.fuel_kg[envs] = 0, 0, 0.0

    def _advance(self, a, active):
        invalid, terminated = self._flags
        reward = np.empty(self.num_envs)
        flightpath_step(a, active, self.top_id, self.top_layer_ptr, self.top_edge_ptr, self.top_layers, self.w,
                        self.node, self.layer_index, self.fuel_kg, self.width, invalid, terminated, reward)
        return reward, terminated.copy(), np.zeros(self.num_envs, dtype=np.bool_), invalid.copy(), {}

    def _valid(self, a):
        inside = (a >= 0) & (a < self.width)
        return inside & (self.mask[np.arange(self.num_envs), np.where(inside, a, 0)] > 0)

    def _message(self, b: int, a: int) -> str:
        return f"action {a} is not a node of the next layer; allowed: 0..{int(self.mask[b].sum()) - 1}"

    def _observe(self) -> tuple[dict, dict]:
        b, w = self.num_envs, self.width
        v = fresh_views([("next_position", (b, w, 3), np.float32), ("position", (b, 3), np.float32),
                         ("next_fuel_kg", (b, w), np.float32), ("progress", (b, 1), np.float32),
                         ("action_mask", (b, w), np.int8), ("info_mask", (b, w), np.int8)])
        flightpath_observe(self.top_id, self.top_layer_ptr, self.top_edge_ptr, self.top_layers, self.positions, self.w,
                           self.node, self.layer_index, v["position"], v["progress"], v["next_position"],
                           v["next_fuel_kg"], v["action_mask"])
        np.copyto(self.mask, v["action_mask"])
        np.copyto(v["info_mask"], v["action_mask"])
        obs = {k: v[k] for k in ("position", "progress", "next_position", "next_fuel_kg", "action_mask")}
        info = {"action_mask": v["info_mask"], "node": self.node.copy(), "layer": self.layer_index.copy(),
                "fuel_kg": self.fuel_kg.copy()}
        for key in list(info):
            info[f"_{key}"] = self._every
        return obs, info

    def action_masks(self) -> np.ndarray:
        """(B, W) bool: the nodes of every sub-environment's next layer."""
        return self.mask.astype(bool)
