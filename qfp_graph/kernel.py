"""The one relaxation kernel every solver and the environment step share (numba, cached on disk).

Arrays are a CSR graph (``indptr`` (V+1,), ``dst`` (E,), ``w`` (E,) kg) and per-node state:
``dist`` (V,) float64 kg, ``pred`` (V,) int64, ``frontier`` and ``settled`` (V,) int8. Node ids are in
topological order (layer by layer), so one pass of :func:`relax` over the nodes in id order is the
DAG solver. :func:`relax` is the core; the heap, array and DAG loops below and the environment's
step are its public variants, as networkx's ``_dijkstra_multisource`` serves its Dijkstra functions
(a complete mesh's DAG pass is the same relaxation done a layer block at a time, vectorized).
Ties break by node id everywhere: a strict ``<`` keeps the first predecessor that attains a
distance (in the DAG passes the lowest id; in Dijkstra the first settled, nodes settling in
(distance, id) order).
"""

from __future__ import annotations

import heapq

import numpy as np
from numba import njit


@njit(cache=True, nogil=True)
def relax(u, indptr, dst, w, dist, pred, frontier, settled, improved):
    """Relax ``u``'s out-edges. Nodes whose distance fell join the frontier (a settled one is
    reopened: label-correcting after a non-minimum extraction) and are written to
    ``improved[:n]``. Returns (n, reopened)."""
    du = dist[u]
    n = 0
    reopened = 0
    for e in range(indptr[u], indptr[u + 1]):
        v = dst[e]
        alt = du + w[e]
        if alt < dist[v]:
            dist[v] = alt
            pred[v] = u
            if settled[v]:
                settled[v] = 0
                reopened += 1
            frontier[v] = 1
            improved[n] = v
            n += 1
    return n, reopened


def new_state(num_nodes: int, source: int, capacity: int | None = None):
    """(dist, pred, frontier, settled, improved) for a search from ``source``; ``capacity`` >=
    num_nodes pads every array (the environment's fixed observation size)."""
    c = num_nodes if capacity is None else capacity
    dist = np.full(c, np.inf)
    dist[source] = 0.0
    pred = np.full(c, -1, dtype=np.int64)
    frontier = np.zeros(c, dtype=np.int8)
    frontier[source] = 1
    return dist, pred, frontier, np.zeros(c, dtype=np.int8), np.empty(c, dtype=np.int64)


@njit(cache=True, nogil=True)
def dag_pass(indptr, dst, w, dist, pred, frontier, settled, improved):
    """Relax every node in id (= topological) order: exact distances of any layered DAG in one
    pass over the edges."""
    for u in range(indptr.size - 1):
        relax(u, indptr, dst, w, dist, pred, frontier, settled, improved)


@njit(cache=True, nogil=True)
def dag_pass_complete(indptr, w, dist, pred, layer_ptr):
    """:func:`dag_pass` for a complete layered mesh (each layer fully connected to the next, edges
    row-major): the paper's "parallel weight update" as a min-plus product per layer. The next
    layer's distances are accumulated in a local block, which the compiler vectorizes (dist and
    w may alias as far as it knows); same values, same lowest-id predecessors."""
    for i in range(layer_ptr.size - 2):
        c, d = layer_ptr[i + 1], layer_ptr[i + 2]
        acc = dist[c:d].copy()
        arg = pred[c:d].copy()
        for u in range(layer_ptr[i], c):
            du = dist[u]
            lo = indptr[u]
            for j in range(d - c):
                alt = du + w[lo + j]
                if alt < acc[j]:
                    acc[j] = alt
                    arg[j] = u
        dist[c:d] = acc
        pred[c:d] = arg


@njit(cache=True, nogil=True)
def dijkstra_array(indptr, dst, w, dist, pred, frontier, settled, improved, target):
    """Dijkstra with an unsorted array as the queue (O(V^2)): the frontier node of least distance
    (lowest id on ties) is settled next. Returns the number of nodes settled."""
    expansions = 0
    while True:
        u = -1
        best = np.inf
        for v in range(dist.size):
            if frontier[v] and dist[v] < best:
                best = dist[v]
                u = v
        if u < 0:
            return expansions
        frontier[u] = 0
        settled[u] = 1
        expansions += 1
        if u == target:
            return expansions
        relax(u, indptr, dst, w, dist, pred, frontier, settled, improved)


@njit(cache=True, nogil=True)
def dijkstra_heap(indptr, dst, w, dist, pred, frontier, settled, improved, target):
    """Dijkstra with a binary heap of (distance, node), stale entries skipped. Returns the number
    of nodes settled."""
    heap = [(dist[v], np.int64(v)) for v in np.nonzero(frontier)[0]]
    heapq.heapify(heap)
    expansions = 0
    while heap:
        d, u = heapq.heappop(heap)
        if settled[u] or d > dist[u]:
            continue
        frontier[u] = 0
        settled[u] = 1
        expansions += 1
        if u == target:
            break
        n, _ = relax(u, indptr, dst, w, dist, pred, frontier, settled, improved)
        for i in range(n):
            v = improved[i]
            heapq.heappush(heap, (dist[v], v))
    return expansions


def path_from_pred(pred: np.ndarray, source: int, target: int) -> np.ndarray:
    """Node ids from ``source`` to ``target`` following ``pred`` back from the target."""
    path = [int(target)]
    limit = pred.size
    while path[-1] != source:
        p = int(pred[path[-1]])
        if p < 0 or len(path) > limit:
            raise ValueError(f"node {path[-1]} has no predecessor on a path from {source}")
        path.append(p)
    return np.array(path[::-1], dtype=np.int64)


@njit(cache=True, nogil=True)
def dag_distances_rows(indptr, dst, layer_ptr, w, complete, dist):
    """Exact distances of k weightings of one topology: ``w`` (k, E) kg, ``dist`` (k, V) written
    (inf where unreachable), each row as :func:`dag_pass_complete` (complete meshes) or
    :func:`dag_pass` would give it alone."""
    k, v = dist.shape
    pred = np.empty(v, dtype=np.int64)
    frontier = np.zeros(v, dtype=np.int8)
    settled = np.zeros(v, dtype=np.int8)
    improved = np.empty(v, dtype=np.int64)
    for i in range(k):
        dist[i, :] = np.inf
        dist[i, 0] = 0.0
        pred[:] = -1
        if complete:
            dag_pass_complete(indptr, w[i], dist[i], pred, layer_ptr)
        else:
            dag_pass(indptr, dst, w[i], dist[i], pred, frontier, settled, improved)
