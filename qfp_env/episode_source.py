"""Episodes for the vector environments, each sub-environment's drawn from its own rng, in order
(as the single environment's resets draw them).

``EpisodeSource`` draws an episode when a sub-environment resets, on the calling thread.
``BackgroundEpisodeSource`` keeps one episode ready per sub-environment, drawn ahead by a worker
process that owns the rngs: drawing one episode early changes no value, only when it is drawn,
and the second core computes the next episodes' fuel while the first steps. Requests go in
chunks (``chunk`` sub-environments at once: one numpy pass over their edges).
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


@dataclass(frozen=True, eq=False)
class Episode:
    """One drawn episode: its mesh's topology, positions (V, 3) lat_deg, lon_deg, alt_ft, weights
    (E,) kg, and scale_kg, optimum_kg, optimum_expansions (as ``EpisodeState``)."""

    topology: FlightMesh
    positions: np.ndarray
    weights: np.ndarray
    scale_kg: float
    optimum_kg: float
    optimum_expansions: int


def _draw_groups(generator, rngs) -> list[tuple[list[int], FlightMesh, np.ndarray, np.ndarray, np.ndarray,
                                                np.ndarray, np.ndarray]]:
    """(positions in ``rngs``, topology, positions (k, V, 3), weights (k, E), scale, optimum, expansions)."""
    out = []
    for idx, batch in draw_meshes(generator, rngs):
        out.append((idx, batch.topology, batch.positions, batch.weights,
                    *episode_stats(batch.topology, batch.weights)))
    return out


def _episodes(groups, n: int) -> list[Episode]:
    out: list[Episode | None] = [None] * n
    for idx, top, pos, w, scale, optimum, expansions in groups:
        for j, i in enumerate(idx):
            out[i] = Episode(top, pos[j], w[j], float(scale[j]), float(optimum[j]), int(expansions[j]))
    return out


class EpisodeSource:
    """``take(rows)``: the next episode of each sub-environment in ``rows``, drawn now."""

    def __init__(self, generator, num_envs: int):
        self.generator = generator
        self.rngs: list[np.random.Generator] = []

    def seed(self, rngs: dict[int, np.random.Generator]) -> None:
        """Replace the rngs of some sub-environments (a new list on the first call)."""
        if not self.rngs:
            self.rngs = [rngs[i] for i in range(len(rngs))]
        for i, rng in rngs.items():
            self.rngs[i] = rng

    def take(self, rows) -> list[Episode]:
        rows = [int(r) for r in rows]
        return _episodes(_draw_groups(self.generator, [self.rngs[r] for r in rows]), len(rows))

    def close(self) -> None:
        pass


def _serve(conn, generator) -> None:
    """The worker process: owns the rngs and answers every "draw" with the drawn groups; a
    topology is sent once, then named by its number."""
    rngs: dict[int, np.random.Generator] = {}
    keys: dict[tuple[bytes, bytes, bytes], int] = {}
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
            for idx, top, *arrays in _draw_groups(generator, [rngs[r] for r in rows]):
                content = (top.layer_ptr.tobytes(), top.edge_src.tobytes(), top.edge_dst.tobytes())
                new = content not in keys
                key = keys.setdefault(content, len(keys))
                groups.append((idx, key, top if new else None, *arrays))
            conn.send(("ok", rows, groups))
        except Exception as exc:  # reported to the environment's process, which raises it
            conn.send(("error", rows, f"{type(exc).__name__}: {exc}\n{traceback.format_exc()}"))


class BackgroundEpisodeSource:
    """:class:`EpisodeSource` with one episode per sub-environment drawn ahead by a worker process
    (``multiprocessing`` context ``mp_context``, default the platform's, as AsyncVectorEnv)."""

    def __init__(self, generator, num_envs: int, *, chunk: int = 32, mp_context: str | None = None):
        self.chunk = int(chunk)
        ctx = mp.get_context(mp_context)
        self._conn, child = ctx.Pipe()
        self._proc = ctx.Process(target=_serve, args=(child, generator), daemon=True, name="qfp-episodes")
        self._proc.start()
        child.close()
        self._ready: list[Episode | None] = [None] * num_envs
        self._asked = np.zeros(num_envs, dtype=np.bool_)  # drawn or being drawn, not yet taken
        self._pending: list[int] = []
        self._inflight: deque[list[int]] = deque()
        self._topologies: dict[int, FlightMesh] = {}

    def seed(self, rngs: dict[int, np.random.Generator]) -> None:
        self._drain()
        for r in rngs:
            self._ready[r] = None
            self._asked[r] = False
        drop = set(rngs)
        self._pending = [r for r in self._pending if r not in drop]
        self._conn.send(("seed", dict(rngs)))

    def take(self, rows) -> list[Episode]:
        rows = [int(r) for r in rows]
        missing = [r for r in rows if not self._asked[r]]
        if missing:  # never asked for (the first episodes): ask now, ahead of the pending ones
            drop = set(missing)
            self._pending = [r for r in self._pending if r not in drop]
            self._ask(missing)
        if any(self._ready[r] is None for r in rows):
            queued = [r for r in rows if self._ready[r] is None and r in set(self._pending)]
            if queued:
                drop = set(queued)
                self._pending = [r for r in self._pending if r not in drop]
                self._ask(queued)
            while any(self._ready[r] is None for r in rows):
                self._receive()
        episodes = [self._ready[r] for r in rows]
        for r in rows:
            self._ready[r] = None
            self._asked[r] = False
        self._pending.extend(rows)
        while len(self._pending) >= self.chunk:
            self._ask(self._pending[:self.chunk])
            self._pending = self._pending[self.chunk:]
        while self._inflight and self._conn.poll():
            self._receive()
        return episodes

    def _ask(self, rows: list[int]) -> None:
        for start in range(0, len(rows), self.chunk):
            part = rows[start:start + self.chunk]
            self._asked[part] = True
            self._inflight.append(part)
            self._conn.send(("draw", part))

    def _receive(self) -> None:
        if not self._proc.is_alive() and not self._conn.poll():
            raise EnvConfigError(f"the episode worker process died (exit code {self._proc.exitcode})")
        status, rows, payload = self._conn.recv()
        self._inflight.popleft()
        if status == "error":
            raise EnvConfigError(f"drawing episodes for sub-environments {rows[:8]} failed in the worker: {payload}")
        groups = []
        for idx, key, top, *arrays in payload:
            if top is not None:
                self._topologies[key] = top
            groups.append((idx, self._topologies[key], *arrays))
        for r, ep in zip(rows, _episodes(groups, len(rows))):
            self._ready[r] = ep

    def _drain(self) -> None:
        while self._inflight:
            self._receive()

    def close(self) -> None:
        if self._proc is not None and self._proc.is_alive():
            try:
                self._conn.send(("close",))
            except (BrokenPipeError, OSError):
                pass
            self._proc.join(timeout=5)
            if self._proc.is_alive():
                self._proc.kill()
        self._proc = None
