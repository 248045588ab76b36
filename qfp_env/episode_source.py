"""Episodes for the vector environments, each sub-environment's drawn from its own rng, in order
(as the single environment's resets draw them).

``EpisodeSource`` draws an episode when a sub-environment resets, on the calling thread.
``BackgroundEpisodeSource`` keeps one episode ready per sub-environment, drawn ahead by a worker
process that owns the rngs: drawing one episode early changes no value, only when it is drawn,
and the second core computes the next episodes' fuel while the first steps. Requests go in
chunks (``chunk`` sub-environments at once: one numpy pass over their edges); the episodes come
back through shared memory, one slot per sub-environment, and only their names through a pipe.
"""

from __future__ import annotations

import multiprocessing as mp
import traceback
from collections import deque
from dataclasses import dataclass

import numpy as np

from qfp_graph import FlightMesh

from .errors import EnvConfigError
from .generators import draw_meshes
from .state import episode_stats

#: Sub-environments whose next episodes a worker draws in one request (one numpy pass).
DRAW_CHUNK = 32
#: Most episode worker processes one vector env starts.
MAX_WORKERS = 64


@dataclass(frozen=True, eq=False)
class EpisodeGroup:
    """Drawn episodes of one mesh shape, for sub-environments ``envs`` (k,): the topology,
    positions (k, V, 3) float32 lat_deg, lon_deg, alt_ft, weights (k, E) kg, and scale_kg, optimum_kg,
    optimum_expansions (k,) (as ``EpisodeState``)."""

    envs: np.ndarray
    topology: FlightMesh
    positions: np.ndarray
    weights: np.ndarray
    scale_kg: np.ndarray
    optimum_kg: np.ndarray
    optimum_expansions: np.ndarray


def topology_key(top: FlightMesh) -> tuple[bytes, bytes, bytes]:
    """A mesh shape's identity by content (layers and edges), for tables keyed by shape."""
    return top.layer_ptr.tobytes(), top.edge_src.tobytes(), top.edge_dst.tobytes()


def draw_groups(generator, envs, rngs) -> list[EpisodeGroup]:
    """The next episode of each sub-environment in ``envs`` from its rng (``rngs``, in order)."""
    envs = np.asarray(envs, dtype=np.int64)
    out = []
    for idx, batch in draw_meshes(generator, rngs):
        out.append(EpisodeGroup(envs[idx], batch.topology, batch.positions.astype(np.float32), batch.weights,
                                *episode_stats(batch.topology, batch.weights)))
    return out


class EpisodeSource:
    """``take(rows)``: the next episode of each sub-environment in ``rows``, drawn now (positions
    as float32, as the vector envs observe them and as the background source stores them)."""

    def __init__(self, generator, num_envs: int):
        self.generator = generator
        self.rngs: list[np.random.Generator | None] = [None] * num_envs

    def seed(self, rngs: dict[int, np.random.Generator]) -> None:
        """Replace the rngs of some sub-environments."""
        for i, rng in rngs.items():
            self.rngs[i] = rng

    def take(self, rows) -> list[EpisodeGroup]:
        return draw_groups(self.generator, rows, [self.rngs[r] for r in rows])

    def close(self) -> None:
        pass


class _Slots:
    """Each sub-environment's next episode in shared memory: positions (B, V, 3) float32 (the
    vector envs observe them as float32), weights (B, E) kg, stats (B, 3) scale_kg, optimum_kg,
    optimum_expansions. The worker writes row r only after the environment took r's last one."""

    def __init__(self, num_envs: int, max_nodes: int, max_edges: int, name: str | None = None):
        from multiprocessing import shared_memory

        self.shape = (num_envs, max_nodes, max_edges)
        sizes = (num_envs * max_nodes * 3 * 4, num_envs * max_edges * 8, num_envs * 3 * 8)
        self.shm = shared_memory.SharedMemory(name=name, create=name is None, size=sum(sizes))
        buf = self.shm.buf
        self.positions = np.ndarray((num_envs, max_nodes, 3), np.float32, buf, 0)
        self.weights = np.ndarray((num_envs, max_edges), np.float64, buf, sizes[0])
        self.stats = np.ndarray((num_envs, 3), np.float64, buf, sizes[0] + sizes[1])

    def close(self, unlink: bool = False) -> None:
        del self.positions, self.weights, self.stats
        self.shm.close()
        if unlink:
            self.shm.unlink()


def keep_freed_memory(trim_bytes: int = 64 << 20) -> bool:
    """Tune glibc's allocator in this process to keep freed memory (up to ``trim_bytes`` at the top
    of the heap, and blocks under 32 MiB from the heap, not fresh maps). By default glibc hands
    memory back to the OS as soon as a little more than the last large block is free, so each
    mesh's numpy temporaries (a few hundred kB for a chunk of meshes) fault their pages in anew:
    18 page faults a mesh, a third of drawing it (measured, 2026-12-14). Called in the episode
    workers, which are qfp's own processes; False where the C library is not glibc."""
    import ctypes

    try:
        mallopt = ctypes.CDLL("libc.so.6").mallopt
    except (OSError, AttributeError):  # macOS, musl, Windows: nothing to tune
        return False
    m_trim_threshold, m_mmap_threshold = -1, -3  # glibc's malloc.h
    return bool(mallopt(m_trim_threshold, int(trim_bytes)) and mallopt(m_mmap_threshold, 32 << 20))


def _serve(conn, generator, shape, shm_name) -> None:
    """The worker process: owns the rngs; answers every "draw" by writing the episodes into the
    shared slots and naming their mesh shapes (a topology is sent once, then by its number)."""
    keep_freed_memory()
    slots = _Slots(*shape, name=shm_name)
    rngs: dict[int, np.random.Generator] = {}
    keys: dict[tuple[bytes, bytes, bytes], int] = {}
    try:
        while True:
            msg = conn.recv()
            if msg[0] == "close":
                return
            if msg[0] == "seed":
                rngs.update(msg[1])
                continue
            rows = msg[1]
            try:
                groups = []
                for g in draw_groups(generator, rows, [rngs[r] for r in rows]):
                    top = g.topology
                    v, e = top.num_nodes, top.num_edges
                    slots.positions[g.envs, :v] = g.positions
                    slots.weights[g.envs, :e] = g.weights
                    slots.stats[g.envs] = np.stack([g.scale_kg, g.optimum_kg, g.optimum_expansions], axis=1)
                    content = topology_key(top)
                    new = content not in keys
                    key = keys.setdefault(content, len(keys))
                    groups.append((key, top if new else None, g.envs))
                conn.send(("ok", rows, groups))
            except Exception as exc:  # reported to the environment's process, which raises it
                conn.send(("error", rows, f"{type(exc).__name__}: {exc}\n{traceback.format_exc()}"))
    except (EOFError, OSError):  # the environment's process went away
        return
    finally:
        slots.close()


class BackgroundEpisodeSource:
    """:class:`EpisodeSource` with one episode per sub-environment drawn ahead by ``workers``
    worker processes (``multiprocessing`` context ``mp_context``, default the platform's, as
    AsyncVectorEnv) into shared memory; sub-environment r belongs to worker r % workers, which owns
    its rng. The generator needs ``max_nodes`` and ``max_edges``."""

    def __init__(self, generator, num_envs: int, *, workers: int = 1, chunk: int = DRAW_CHUNK,
                 mp_context: str | None = None):
        self.chunk, self.workers = int(chunk), int(workers)
        if not 1 <= self.workers <= MAX_WORKERS:
            raise EnvConfigError(f"workers must be 1 ... {MAX_WORKERS} episode worker processes, got {workers!r}")
        self._slots = _Slots(num_envs, int(generator.max_nodes), int(generator.max_edges))
        ctx = mp.get_context(mp_context)
        self._conns, self._procs = [], []
        for w in range(self.workers):
            conn, child = ctx.Pipe()
            proc = ctx.Process(target=_serve, args=(child, generator, self._slots.shape, self._slots.shm.name),
                               daemon=True, name=f"qfp-episodes-{w}")
            proc.start()
            child.close()
            self._conns.append(conn)
            self._procs.append(proc)
        self._ready = np.full(num_envs, -1, dtype=np.int64)  # mesh-shape number of the episode in slot r
        self._asked = np.zeros(num_envs, dtype=np.bool_)  # drawn or being drawn, not yet taken
        self._pending: list[list[int]] = [[] for _ in range(self.workers)]
        self._inflight: list[deque[list[int]]] = [deque() for _ in range(self.workers)]
        self._topologies: dict[int, FlightMesh] = {}
        # Mesh shapes, numbered by content across the workers (each worker numbers the shapes it draws).
        self._numbers: dict[tuple[int, int], int] = {}  # (worker, the worker's key) -> number
        self._by_content: dict[tuple[bytes, bytes, bytes], int] = {}

    def seed(self, rngs: dict[int, np.random.Generator]) -> None:
        for w in range(self.workers):
            self._drain(w)
        for r in rngs:
            self._ready[r] = -1
            self._asked[r] = False
        self._unpend(list(rngs))
        for w in range(self.workers):
            mine = {r: g for r, g in rngs.items() if r % self.workers == w}
            if mine:
                self._send(w, ("seed", mine))

    def take(self, rows) -> list[EpisodeGroup]:
        rows = np.asarray(rows, dtype=np.int64)
        missing = rows[~self._asked[rows]].tolist()
        if missing:  # never asked for (the first episodes): ask now, ahead of the pending ones
            self._unpend(missing)
            self._ask(missing)
        if (self._ready[rows] < 0).any():
            pending = [set(p) for p in self._pending]
            queued = [r for r in rows.tolist() if self._ready[r] < 0 and r in pending[r % self.workers]]
            if queued:
                self._unpend(queued)
                self._ask(queued)
            for r in rows.tolist():
                while self._ready[r] < 0:
                    self._receive(r % self.workers)
        keys = self._ready[rows]
        out = []
        one = keys.min() == keys.max()
        for key in [int(keys[0])] if one else np.unique(keys).tolist():
            envs = rows if one else rows[keys == key]
            top = self._topologies[key]
            v, e = top.num_nodes, top.num_edges
            stats = self._slots.stats[envs]
            out.append(EpisodeGroup(envs, top, self._slots.positions[envs, :v], self._slots.weights[envs, :e],
                                    stats[:, 0], stats[:, 1], stats[:, 2].astype(np.int64)))
        self._ready[rows] = -1
        self._asked[rows] = False
        for r in rows.tolist():
            self._pending[r % self.workers].append(r)
        for w, pending in enumerate(self._pending):
            while len(pending) >= self.chunk:
                self._ask_worker(w, pending[:self.chunk])
                del pending[:self.chunk]
        # Replies are read when a row needs them (they are a few hundred bytes; the pipe holds many).
        return out

    def _unpend(self, rows: list[int]) -> None:
        drop = set(rows)
        for w, pending in enumerate(self._pending):
            self._pending[w] = [r for r in pending if r not in drop]

    def _ask(self, rows: list[int]) -> None:
        for w in range(self.workers):
            mine = [r for r in rows if r % self.workers == w]
            for start in range(0, len(mine), self.chunk):
                self._ask_worker(w, mine[start:start + self.chunk])

    def _ask_worker(self, w: int, rows: list[int]) -> None:
        if rows:
            self._asked[rows] = True
            self._inflight[w].append(rows)
            self._send(w, ("draw", rows))

    def _send(self, w: int, msg) -> None:
        try:
            self._conns[w].send(msg)
        except (BrokenPipeError, OSError):
            raise self._died(w) from None

    def _died(self, w: int) -> EnvConfigError:
        self._procs[w].join(timeout=1)
        return EnvConfigError(f"episode worker process {w} died (exit code {self._procs[w].exitcode}); "
                              "make a new environment")

    def _receive(self, w: int) -> None:
        try:
            status, rows, payload = self._conns[w].recv()
        except (EOFError, OSError):
            raise self._died(w) from None
        self._inflight[w].popleft()
        if status == "error":
            raise EnvConfigError(f"drawing episodes for sub-environments {rows[:8]} failed in the worker: {payload}")
        for key, top, envs in payload:
            if top is not None:  # a shape this worker had not drawn; another worker may have
                number = self._by_content.setdefault(topology_key(top), len(self._by_content))
                self._numbers[(w, key)] = number
                self._topologies[number] = top
            self._ready[envs] = self._numbers[(w, key)]

    def _drain(self, w: int) -> None:
        while self._inflight[w]:
            self._receive(w)

    def close(self) -> None:
        if self._procs:
            for conn, proc in zip(self._conns, self._procs):
                if proc.is_alive():
                    try:
                        conn.send(("close",))
                    except (BrokenPipeError, OSError):
                        pass
            for proc in self._procs:
                proc.join(timeout=5)
                if proc.is_alive():
                    proc.kill()
            self._procs = []
            self._slots.close(unlink=True)
