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
Reward: ``step_reward`` (default -1) per expansion; on termination add
``-regret_coef * (path_kg - optimum_kg) / optimum_kg`` (default regret_coef 100: 1 % excess = -1).
``info`` holds both parts, the exact distances (``distance_kg``, float64, inf when unreached),
``optimum_kg`` and ``optimum_expansions`` (the nodes Dijkstra itself settles on this mesh), and
at termination the path and its fuel.
Invalid action: ``invalid_action="raise"`` (default, InvalidActionError) or ``"penalize"``
(reward ``invalid_penalty``, episode terminates, ``info["invalid_action"] = True``).
"""

from __future__ import annotations

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from qfp_graph import dag_distances, dijkstra_expansions
from qfp_graph.sssp import path_cost_kg

from .errors import EnvConfigError, InvalidActionError
from .generators import make_generator
from .render import lat_lon_frame

UNREACHED = 2.0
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
                               np.tile(np.array([90.0, 180.0, 60_000.0], np.float32), (c, 1)), (c, 3), np.float32),
        "layer": spaces.Box(-1, c, (c,), np.int32),
        "action_mask": spaces.MultiBinary(c),
    })


class DijkstraExpansionEnv(gym.Env):
    """See the module docstring. Keyword arguments (all checked at construction):

    route: None (New York - Chicago), "paper" (the nine routes), a route name / "ORIG-DEST", or a
    generator object; perturbations (>= 0); wind: "none" | "uniform" | "jet" | WindSampler;
    capacity: padded node count (default: the generator's largest mesh); max_steps;
    step_reward; regret_coef; invalid_action; invalid_penalty; render_mode "ansi" | "rgb_array".
    """

    metadata = {"render_modes": ["ansi", "rgb_array"], "render_fps": 8}

    def __init__(self, route=None, *, perturbations: int = 5, wind=None, capacity: int | None = None,
                 max_steps: int | None = None, step_reward: float = -1.0, regret_coef: float = 100.0,
                 invalid_action: str = "raise", invalid_penalty: float = -100.0, render_mode: str | None = None):
        self.generator = make_generator(route, perturbations=perturbations, wind=wind)
        need = int(self.generator.max_nodes)
        if capacity is None:
            capacity = need
        if isinstance(capacity, bool) or not isinstance(capacity, int | np.integer) or capacity < need:
            raise EnvConfigError(f"capacity must be an integer >= the largest mesh's {need} nodes, got {capacity!r}")
        if invalid_action not in INVALID_POLICIES:
            raise EnvConfigError(f"invalid_action must be one of {INVALID_POLICIES}, got {invalid_action!r}")
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise EnvConfigError(f"render_mode must be one of {self.metadata['render_modes']} or None, got {render_mode!r}")
        if max_steps is not None and (not isinstance(max_steps, int | np.integer) or max_steps < 1):
            raise EnvConfigError(f"max_steps must be an integer >= 1, got {max_steps!r}")
        for name, val in (("step_reward", step_reward), ("regret_coef", regret_coef), ("invalid_penalty", invalid_penalty)):
            if not np.isfinite(val):
                raise EnvConfigError(f"{name} must be finite, got {val}")
        self.capacity = int(capacity)
        self.max_steps_arg = max_steps
        self.step_reward, self.regret_coef = float(step_reward), float(regret_coef)
        self.invalid_action, self.invalid_penalty = invalid_action, float(invalid_penalty)
        self.render_mode = render_mode
        self.observation_space = observation_space(self.capacity)
        self.action_space = MaskedDiscrete(self.capacity)
        self.mesh = None

    # ------------------------------------------------------------------ episode
    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        mesh = self.generator(self.np_random)
        self.mesh = mesh
        v, c = mesh.num_nodes, self.capacity
        self._indptr = mesh.indptr.tolist()
        self._dst, self._w = mesh.edge_dst, mesh.weights
        self._contiguous, self._target = mesh.complete, mesh.target
        self.dist = np.full(c, np.inf)
        self.dist[mesh.source] = 0.0
        self.pred = np.full(c, -1, dtype=np.int64)
        self.settled = np.zeros(c, dtype=np.int8)
        self.frontier = np.zeros(c, dtype=np.int8)
        self.frontier[mesh.source] = 1
        self.node_mask = np.zeros(c, dtype=np.int8)
        self.node_mask[:v] = 1
        self.position = np.zeros((c, 3), dtype=np.float32)
        self.position[:v] = mesh.positions
        self.layer = np.full(c, -1, dtype=np.int32)
        self.layer[:v] = mesh.layer_of
        # Any path takes one edge per layer: the sum of the layers' heaviest edges bounds its fuel.
        self.scale = float(np.maximum.reduceat(mesh.weights, mesh.edge_layer_ptr[:-1]).sum())
        self._inv_scale = 1.0 / self.scale if self.scale > 0 else 0.0
        exact = dag_distances(mesh)  # the optimum's fuel and Dijkstra's own expansion count
        self.optimum_kg = float(exact[mesh.target])
        self.optimum_expansions = dijkstra_expansions(mesh, exact)
        self.dist_norm = np.full(c, UNREACHED, dtype=np.float32)  # the observation's distance, kept in step
        self.dist_norm[mesh.source] = 0.0
        self.steps = 0
        self.max_steps = self.max_steps_arg or 4 * v
        self.reopened = 0
        # Complete meshes, as Python lists for the step: each node's layer, the layer offsets, whether a
        # layer has been reached, and its settled count (no reopen check while that is 0).
        self._layer_list = mesh.layer_of.tolist()
        self._lptr = mesh.layer_ptr.tolist()
        self._reached = [True] + [False] * (mesh.num_layers - 1)
        self._settled_in_layer = [0] * mesh.num_layers
        self._episode_info = {"num_nodes": v, "optimum_kg": self.optimum_kg,
                              "optimum_expansions": self.optimum_expansions}
        self.action_space.current_mask = self.frontier
        return self._views()

    def step(self, action):
        a = int(action)
        if not (0 <= a < self.capacity and self.frontier[a]):
            return self._invalid(a)
        self.steps += 1
        self.frontier[a] = 0
        self.settled[a] = 1
        reward = self.step_reward
        terminated = a == self._target
        info_extra: dict = {}
        if not terminated:
            lo = self._indptr[a]
            if self._contiguous:  # complete mesh: the out-neighbours are all of the next layer
                la = self._layer_list[a]
                self._settled_in_layer[la] += 1
                b, e = self._lptr[la + 1], self._lptr[la + 2]
                alt = self.dist[a] + self._w[lo:lo + e - b]
                v = slice(b, e)
                dist = self.dist[v]
                if not self._reached[la + 1]:
                    # The first expansion in a layer reaches the whole next layer at once, so it is
                    # unreached and unsettled and every finite alt improves it: plain slice writes.
                    self._reached[la + 1] = True
                    dist[:] = alt
                    self.dist_norm[v] = alt * self._inv_scale
                    self.pred[v] = a
                    self.frontier[v] = 1
                else:
                    better = alt < dist
                    lay = la + 1
                    if self._settled_in_layer[lay]:
                        settled = self.settled[v]
                        reopen = settled.astype(bool) & better
                        n = int(np.count_nonzero(reopen))
                        if n:
                            self.reopened += n
                            self._settled_in_layer[lay] -= n
                            settled[reopen] = 0
                    np.copyto(dist, alt, where=better)
                    np.copyto(self.dist_norm[v], alt * self._inv_scale, where=better)
                    np.copyto(self.pred[v], a, where=better)
                    np.copyto(self.frontier[v], 1, where=better)
            else:
                hi = self._indptr[a + 1]
                alt = self.dist[a] + self._w[lo:hi]
                v = self._dst[lo:hi]
                better = alt < self.dist[v]
                v, alt = v[better], alt[better]
                self.reopened += int(self.settled[v].sum())
                self.settled[v] = 0
                self.dist[v] = alt
                self.dist_norm[v] = alt * self._inv_scale
                self.pred[v] = a
                self.frontier[v] = 1
        else:
            path = self._path()
            cost = path_cost_kg(self.mesh, path)
            regret = (cost - self.optimum_kg) / self.optimum_kg if self.optimum_kg > 0 else 0.0
            penalty = -self.regret_coef * max(regret, 0.0)
            reward += penalty
            info_extra = {"path": path, "path_kg": cost, "regret": regret, "regret_reward": penalty}
        truncated = not terminated and self.steps >= self.max_steps
        obs, info = self._views()
        info.update(info_extra, step_reward=self.step_reward)
        return obs, float(reward), bool(terminated), bool(truncated), info

    def _invalid(self, a: int):
        allowed = np.flatnonzero(self.frontier)
        msg = (f"action {a} is not a frontier node; allowed now: {allowed.tolist()[:20]}"
               f"{' ...' if allowed.size > 20 else ''} (of {allowed.size})")
        if self.invalid_action == "raise":
            raise InvalidActionError(msg)
        obs, info = self._views()
        info.update(invalid_action=True, message=msg)
        return obs, self.invalid_penalty, True, False, info

    def _path(self) -> np.ndarray:
        path = [self.mesh.target]
        while path[-1] != self.mesh.source:
            path.append(int(self.pred[path[-1]]))
        return np.array(path[::-1], dtype=np.int64)

    # ------------------------------------------------------------------ views
    def _views(self) -> tuple[dict, dict]:
        """Observation and info, fresh arrays on every call (Gymnasium's checker warns on reused ones);
        ``info["action_mask"]`` is the observation's own mask array."""
        mask = self.frontier.copy()
        obs = {"distance": self.dist_norm.copy(), "settled": self.settled.copy(), "frontier": self.frontier.copy(),
               "node_mask": self.node_mask.copy(), "position": self.position.copy(), "layer": self.layer.copy(),
               "action_mask": mask}
        info = {"action_mask": mask, "distance_kg": self.dist.copy(), "expansions": self.steps,
                "reopened": self.reopened, **self._episode_info}
        return obs, info

    def action_masks(self) -> np.ndarray:
        """Boolean mask of valid actions (the frontier), as sb3-contrib's MaskablePPO expects."""
        return self.frontier.astype(bool)

    def render(self):
        if self.mesh is None:
            raise gym.error.ResetNeeded("call reset() before render()")
        v = self.mesh.num_nodes
        if self.render_mode == "ansi":
            reached = np.isfinite(self.dist[:v])
            best = self.dist[self.mesh.target]
            return (f"step {self.steps}/{self.max_steps}  settled {int(self.settled.sum())}/{v}  "
                    f"frontier {int(self.frontier.sum())}  reached {int(reached.sum())}  "
                    f"target {f'{best:.1f} kg' if np.isfinite(best) else 'unreached'}  "
                    f"optimum {self.optimum_kg:.1f} kg\n")
        if self.render_mode == "rgb_array":
            path = self._path() if np.isfinite(self.dist[self.mesh.target]) else None
            return lat_lon_frame(self.mesh.positions, {
                "node": np.arange(v), "frontier": np.flatnonzero(self.frontier[:v]),
                "settled": np.flatnonzero(self.settled[:v])}, path=path)
        return None
