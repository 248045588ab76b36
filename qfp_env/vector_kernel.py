"""Numba kernels of the vector environments: B episodes stepped in one call.

Each kernel does for every sub-environment exactly what the single environment's step does
(same comparisons, same float operations in the same order), so a sub-environment's trajectory
equals the single environment's value for value. Arrays are (B, C) padded like the single env's;
sub-environment b has weights ``w[b]`` (E,) kg and the CSR rows ``indptr[top[b]]`` (C+1,),
``dst[top[b]]`` (E,) of its mesh shape (shared by every sub-environment of that shape).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from .state import UNREACHED


@njit(cache=True, nogil=True)
def observed(d, inv_scale):
    """One entry of the observed distance: ``EpisodeState.observed_distance`` for one node."""
    x = d * inv_scale
    return np.float32(x if x < UNREACHED else UNREACHED)


@njit(cache=True, nogil=True)
def dijkstra_step(actions, active, top, indptr_t, dst_t, w, dist, pred, frontier, settled, obs_dist, inv_scale, target,
                  steps, reopened, max_steps, optimum, step_reward, regret_coef, flags, reward, regret, penalty,
                  path_buf, path_len, path_kg):
    """Settle ``actions[b]`` in every sub-environment b with ``active[b]``, as
    ``DijkstraExpansionEnv.step`` with ``ExpansionRegretReward``. ``flags`` (5, B) gets invalid,
    terminated, truncated, valid (active and not invalid), ended (reached the target). An action
    that is not a frontier node changes nothing; settling the target writes its path
    (``path_buf[b, :path_len[b]]``), fuel (``path_kg[b]``, kg, summed along the path), ``regret``
    and the regret ``penalty``; otherwise the node's out-edges are relaxed. ``reward``: 0 where
    inactive or invalid (the caller sets the invalid penalty)."""
    n_env, cap = dist.shape
    invalid, terminated, truncated, valid, ended = flags[0], flags[1], flags[2], flags[3], flags[4]
    for b in range(n_env):
        invalid[b] = False
        terminated[b] = False
        truncated[b] = False
        valid[b] = False
        ended[b] = False
        reward[b] = 0.0
        if not active[b]:
            continue
        indptr, dst = indptr_t[top[b]], dst_t[top[b]]
        a = actions[b]
        if a < 0 or a >= cap or frontier[b, a] == 0:
            invalid[b] = True
            terminated[b] = True
            continue
        valid[b] = True
        reward[b] = step_reward
        steps[b] += 1
        frontier[b, a] = 0
        settled[b, a] = 1
        if a == target[b]:
            terminated[b] = True
            ended[b] = True
            n = 0
            u = a
            while u >= 0 and n < cap:
                path_buf[b, n] = u
                n += 1
                if u == 0:
                    break
                u = pred[b, u]
            path_buf[b, :n] = path_buf[b, :n][::-1].copy()
            path_len[b] = n
            total = 0.0
            for i in range(n - 1):
                s, t = path_buf[b, i], path_buf[b, i + 1]
                for e in range(indptr[s], indptr[s + 1]):
                    if dst[e] == t:
                        total += w[b, e]
                        break
            path_kg[b] = total
            regret[b] = (total - optimum[b]) / optimum[b] if optimum[b] > 0 else 0.0
            penalty[b] = -regret_coef * max(regret[b], 0.0)
            reward[b] = step_reward + penalty[b]
        else:
            du = dist[b, a]
            for e in range(indptr[a], indptr[a + 1]):
                v = dst[e]
                alt = du + w[b, e]
                if alt < dist[b, v]:
                    dist[b, v] = alt
                    pred[b, v] = a
                    if settled[b, v]:
                        settled[b, v] = 0
                        reopened[b] += 1
                    frontier[b, v] = 1
                    obs_dist[b, v] = observed(alt, inv_scale[b])
        truncated[b] = not terminated[b] and steps[b] >= max_steps[b]


@njit(cache=True, nogil=True)
def start_episodes(rows, tid, positions, weights, layer_of, scale_kg, optimum_kg, optimum_expansions, max_steps_each,
                   position, layer, node_mask, w, top, inv_scale, optimum, expansions, num_nodes, target, max_steps,
                   dist, pred, frontier, settled, obs_dist, steps, reopened):
    """Start drawn episodes of one mesh shape (table row ``tid``) in ``rows``: the mesh (positions
    (k, V, 3) stored as float32, as the single env's observation; weights (k, E) kg), its padding
    cleared, the per-episode numbers, and a fresh search from node 0 (``EpisodeState.start``)."""
    v, e = positions.shape[1], weights.shape[1]
    for j in range(rows.size):
        b = rows[j]
        for i in range(v):
            for x in range(3):
                position[b, i, x] = np.float32(positions[j, i, x])
            layer[b, i] = layer_of[i]
            node_mask[b, i] = 1
        position[b, v:, :] = 0.0
        layer[b, v:] = -1
        node_mask[b, v:] = 0
        w[b, :e] = weights[j]
        top[b] = tid
        inv_scale[b] = 1.0 / scale_kg[j] if scale_kg[j] > 0 else 1.0
        optimum[b] = optimum_kg[j]
        expansions[b] = optimum_expansions[j]
        num_nodes[b] = v
        target[b] = v - 1
        max_steps[b] = max_steps_each
        dist[b, :] = np.inf
        dist[b, 0] = 0.0
        pred[b, :] = -1
        frontier[b, :] = 0
        frontier[b, 0] = 1
        settled[b, :] = 0
        obs_dist[b, :] = UNREACHED
        obs_dist[b, 0] = 0.0
        steps[b] = 0
        reopened[b] = 0


@njit(cache=True, nogil=True)
def flightpath_step(actions, active, top, layer_ptr_t, eptr_t, nlayers_t, w, node, layer_idx, fuel_kg, width,
                    invalid, terminated, reward):
    """``FlightPathEnv.step`` in every active sub-environment: fly to node ``actions[b]`` of the next
    layer (reward minus the edge's kg); an action that is not a node of the next layer only sets
    ``invalid[b]``."""
    for b in range(node.size):
        invalid[b] = False
        terminated[b] = False
        reward[b] = 0.0
        if not active[b]:
            continue
        t = top[b]
        i, a = layer_idx[b], actions[b]
        n_next = layer_ptr_t[t, i + 2] - layer_ptr_t[t, i + 1] if i < nlayers_t[t] - 1 else 0
        if a < 0 or a >= width or a >= n_next:
            invalid[b] = True
            terminated[b] = True
            continue
        row = node[b] - layer_ptr_t[t, i]
        f = w[b, eptr_t[t, i] + row * n_next + a]
        node[b] = layer_ptr_t[t, i + 1] + a
        layer_idx[b] = i + 1
        fuel_kg[b] += f
        reward[b] = -f
        terminated[b] = node[b] == layer_ptr_t[t, nlayers_t[t]] - 1


@njit(cache=True, nogil=True)
def flightpath_observe(top, layer_ptr_t, eptr_t, nlayers_t, positions, w, node, layer_idx, position, progress,
                       next_position, next_fuel, mask):
    """``FlightPathEnv``'s observation of every sub-environment, written into the given arrays."""
    width = mask.shape[1]
    for b in range(node.size):
        t = top[b]
        i, n_layers = layer_idx[b], nlayers_t[t]
        for x in range(3):
            position[b, x] = np.float32(positions[b, node[b], x])
        progress[b, 0] = np.float32(i / (n_layers - 1))
        next_position[b] = 0.0
        next_fuel[b] = 0.0
        mask[b] = 0
        if i < n_layers - 1:
            lo, hi = layer_ptr_t[t, i + 1], layer_ptr_t[t, i + 2]
            n = hi - lo
            row = node[b] - layer_ptr_t[t, i]
            for j in range(min(n, width)):
                for x in range(3):
                    next_position[b, j, x] = np.float32(positions[b, lo + j, x])
                next_fuel[b, j] = np.float32(w[b, eptr_t[t, i] + row * n + j])
                mask[b, j] = 1
