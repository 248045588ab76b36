"""``qfp/FlightPath-v0``: fly the mesh from origin to destination one layer at a time.

The action picks a node of the next layer (index within that layer); the reward is minus the kg
of fuel of the edge flown. Perturbation and wind are drawn per episode by the generator.

Observation (Dict, W = the generator's widest layer):
  position       (3,) float32   current lat_deg, lon_deg, alt_ft
  progress       (1,) float32   layer / (layers - 1)
  next_position  (W, 3) float32 the next layer's nodes (padding 0)
  next_fuel_kg   (W,) float32   fuel of the edge to each of them (padding 0)
  action_mask    (W,) int8      1 where the next layer has that node
"""

from __future__ import annotations

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from qfp_graph import shortest_path
from qfp_graph.units import A320_CEILING_FT

from .dijkstra_env import INVALID_POLICIES, MaskedDiscrete
from .errors import EnvConfigError, InvalidActionError
from .generators import make_generator
from .render import lat_lon_frame

MAX_EDGE_KG = 1e6


class FlightPathEnv(gym.Env):
    """Keyword arguments: route, perturbations, wind (as for DijkstraExpansion-v0),
    invalid_action ("penalize": the default, the episode ends with invalid_penalty | "raise"),
    invalid_penalty (kg-equivalent reward), render_mode."""

    metadata = {"render_modes": ["ansi", "rgb_array"], "render_fps": 4}

    def __init__(self, route=None, *, perturbations: int = 5, wind=None, invalid_action: str = "penalize",
                 invalid_penalty: float = -1e4, render_mode: str | None = None):
        self.generator = make_generator(route, perturbations=perturbations, wind=wind)
        if invalid_action not in INVALID_POLICIES:
            raise EnvConfigError(f"invalid_action must be one of {INVALID_POLICIES}, got {invalid_action!r}")
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise EnvConfigError(f"render_mode must be one of {self.metadata['render_modes']} or None, got {render_mode!r}")
        self.invalid_action, self.invalid_penalty, self.render_mode = invalid_action, float(invalid_penalty), render_mode
        w = int(self.generator.max_width)
        self.width = w
        lo3 = np.array([-90.0, -180.0, 0.0], np.float32)
        hi3 = np.array([90.0, 180.0, A320_CEILING_FT], np.float32)
        self.observation_space = spaces.Dict({
            "position": spaces.Box(lo3, hi3, (3,), np.float32),
            "progress": spaces.Box(0.0, 1.0, (1,), np.float32),
            "next_position": spaces.Box(np.tile(lo3, (w, 1)), np.tile(hi3, (w, 1)), (w, 3), np.float32),
            "next_fuel_kg": spaces.Box(0.0, MAX_EDGE_KG, (w,), np.float32),
            "action_mask": spaces.MultiBinary(w),
        })
        self.action_space = MaskedDiscrete(w)
        self.mesh = None

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        self.mesh = self.generator(self.np_random)
        self.blocks = self.mesh.layer_blocks
        self.node, self.layer_index, self.fuel_kg = self.mesh.source, 0, 0.0
        self.flown = [self.node]
        self._update_mask()
        return self._obs(), self._info()

    def _update_mask(self) -> None:
        mask = np.zeros(self.width, dtype=np.int8)
        if self.layer_index < self.mesh.num_layers - 1:
            mask[: self.blocks[self.layer_index].shape[1]] = 1
        self.mask = mask
        self.action_space.current_mask = mask

    def step(self, action):
        a = int(action)
        if not (0 <= a < self.width and self.mask[a]):
            msg = f"action {a} is not a node of the next layer; allowed: 0..{int(self.mask.sum()) - 1}"
            if self.invalid_action == "raise":
                raise InvalidActionError(msg)
            info = self._info()
            info.update(invalid_action=True, message=msg)
            return self._obs(), self.invalid_penalty, True, False, info
        i = self.layer_index
        row = self.node - int(self.mesh.layer_ptr[i])
        fuel = float(self.blocks[i][row, a])
        self.node = int(self.mesh.layer_ptr[i + 1]) + a
        self.layer_index += 1
        self.fuel_kg += fuel
        self.flown.append(self.node)
        self._update_mask()
        terminated = self.node == self.mesh.target
        return self._obs(), -fuel, terminated, False, self._info()

    def _obs(self) -> dict:
        p = self.mesh.positions
        nxt_pos = np.zeros((self.width, 3), dtype=np.float32)
        nxt_fuel = np.zeros(self.width, dtype=np.float32)
        i = self.layer_index
        if i < self.mesh.num_layers - 1:
            a, b = int(self.mesh.layer_ptr[i + 1]), int(self.mesh.layer_ptr[i + 2])
            nxt_pos[: b - a] = p[a:b]
            nxt_fuel[: b - a] = self.blocks[i][self.node - int(self.mesh.layer_ptr[i])]
        return {"position": p[self.node].astype(np.float32),
                "progress": np.array([i / (self.mesh.num_layers - 1)], dtype=np.float32),
                "next_position": nxt_pos, "next_fuel_kg": nxt_fuel, "action_mask": self.mask.copy()}

    def _info(self) -> dict:
        return {"action_mask": self.mask.copy(), "node": self.node, "layer": self.layer_index, "fuel_kg": self.fuel_kg}

    def action_masks(self) -> np.ndarray:
        return self.mask.astype(bool)

    def optimal_actions(self) -> list[int]:
        """The least-fuel flight of this episode's mesh as actions (the solver's path)."""
        path = shortest_path(self.mesh, "dag").path
        return [int(n - self.mesh.layer_ptr[k + 1]) for k, n in enumerate(path[1:])]

    def render(self):
        if self.mesh is None:
            raise gym.error.ResetNeeded("call reset() before render()")
        if self.render_mode == "ansi":
            return (f"layer {self.layer_index}/{self.mesh.num_layers - 1}  node {self.node}  "
                    f"fuel {self.fuel_kg:.1f} kg\n")
        if self.render_mode == "rgb_array":
            return lat_lon_frame(self.mesh.positions, {"node": np.arange(self.mesh.num_nodes),
                                                        "current": np.array([self.node])},
                                 path=np.array(self.flown))
        return None
