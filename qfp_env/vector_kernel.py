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
                  steps, reopened, max_steps, invalid, terminated, truncated, path_buf, path_len, path_kg):
    """Settle ``actions[b]`` in every sub-environment b with ``active[b]``, as
    ``DijkstraExpansionEnv.step``: an action that is not a frontier node only sets ``invalid[b]``
    (nothing changes); settling the target writes its path (``path_buf[b, :path_len[b]]``) and fuel
    (``path_kg[b]``, kg, summed along the path); otherwise the node's out-edges are relaxed."""
    n_env, cap = dist.shape
    for b in range(n_env):
        invalid[b] = False
        terminated[b] = False
        truncated[b] = False
        if not active[b]:
            continue
        indptr, dst = indptr_t[top[b]], dst_t[top[b]]
        a = actions[b]
        if a < 0 or a >= cap or frontier[b, a] == 0:
            invalid[b] = True
            terminated[b] = True
            continue
        steps[b] += 1
        frontier[b, a] = 0
        settled[b, a] = 1
        if a == target[b]:
            terminated[b] = True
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
def restart(rows, dist, pred, frontier, settled, obs_dist, steps, reopened):
    """A fresh search from node 0 in each of ``rows`` (``EpisodeState.start``)."""
    for b in rows:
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
def load_rows(rows, positions, weights, layer_of, position, layer, node_mask, w):
    """Write the meshes of new episodes into ``rows``: positions (k, V, 3) (stored as float32, as
    the single env's observation), weights (k, E) kg, layer_of (V,); padding beyond V cleared."""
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
