"""What both native vector environments share: seeding as ``SyncVectorEnv``, episodes drawn per
sub-environment (:mod:`qfp_env.episode_source`), the table of mesh shapes, Gymnasium 1.x
autoreset modes, invalid-action handling and the ``_key`` masks of the batched info.

A subclass says how episodes start (``_start``), how one batched step advances (``_advance``)
and what is observed (``_observe``); ``step`` here orchestrates them.
"""

from __future__ import annotations

import math

import numpy as np
from gymnasium import spaces
from gymnasium.utils import seeding
from gymnasium.vector import AutoresetMode, VectorEnv

from qfp_graph.limits import check_int

from .dijkstra_env import check_invalid_policy
from .episode_source import MAX_WORKERS, BackgroundEpisodeSource, EpisodeSource, topology_key
from .errors import EnvConfigError, InvalidActionError

#: Autoreset modes by Gymnasium's value ("NextStep") and by name ("next_step").
AUTORESET_MODES = {**{m.value: m for m in AutoresetMode}, **{m.name.lower(): m for m in AutoresetMode}}
#: From this many sub-environments on, episodes are drawn ahead by a worker process by default.
BACKGROUND_MIN_ENVS = 256
#: Distinct mesh shapes one vector env holds (the nine paper routes are nine).
MAX_TOPOLOGIES = 1024


def fresh_views(shapes: list[tuple[str, tuple, type]]) -> dict[str, np.ndarray]:
    """New arrays of the given shapes and dtypes laid one after another in one buffer: one
    allocation per step, which the allocator reuses, instead of one per array (each of which
    would fault its pages in anew)."""
    sizes = [math.prod(shape) * np.dtype(dtype).itemsize for _, shape, dtype in shapes]  # not np.prod: 7 us a call
    buf = np.empty(sum(sizes), dtype=np.uint8)
    out, offset = {}, 0
    for (name, shape, dtype), n in zip(shapes, sizes):
        out[name] = buf[offset:offset + n].view(dtype).reshape(shape)
        offset += n
    return out


class MaskedMultiDiscrete(spaces.MultiDiscrete):
    """The batched action space: ``sample()`` without a mask draws a valid action for every
    sub-environment from the environment's current masks (as :class:`MaskedDiscrete` does)."""

    def __init__(self, num_envs: int, n: int, seed=None):
        super().__init__(np.full(num_envs, n, dtype=np.int64), seed=seed)
        self.current_mask: np.ndarray | None = None

    def sample(self, mask=None, probability=None):
        if mask is not None or probability is not None or self.current_mask is None:
            return super().sample(mask=mask, probability=probability)
        m = self.current_mask.astype(bool)
        keys = np.where(m, self.np_random.random(m.shape), -1.0)
        return np.where(m.any(axis=1), keys.argmax(axis=1), 0).astype(self.dtype)


class MeshVectorEnv(VectorEnv):
    """Base of the vector environments (see the module docstring)."""

    metadata = {"render_modes": [], "autoreset_mode": AutoresetMode.NEXT_STEP}

    def _setup(self, num_envs, generator, *, autoreset_mode, copy, background, mp_context, invalid_action,
               invalid_penalty, render_mode, single_id: str) -> None:
        self.num_envs = check_int("num_envs", num_envs, 1, 1_000_000, error=EnvConfigError)
        self.generator = generator
        mode = autoreset_mode.value if isinstance(autoreset_mode, AutoresetMode) else autoreset_mode
        if not isinstance(mode, str) or mode not in AUTORESET_MODES:
            raise EnvConfigError(f"autoreset_mode must be one of {sorted(AUTORESET_MODES)}, got {autoreset_mode!r}")
        check_invalid_policy(invalid_action, invalid_penalty)
        if render_mode is not None:
            raise EnvConfigError(f"the vector env does not render (got render_mode={render_mode!r}); render one "
                                 f"episode with gym.make({single_id!r}, render_mode=...)")
        self.render_mode = None
        self.invalid_action, self.invalid_penalty = invalid_action, float(invalid_penalty)
        self.autoreset_mode, self.copy = AUTORESET_MODES[mode], bool(copy)
        self.metadata = {**self.metadata, "autoreset_mode": self.autoreset_mode}
        b = self.num_envs
        self._autoreset = np.zeros(b, dtype=np.bool_)
        self._every = np.ones(b, dtype=np.bool_)  # the mask of info keys every sub-environment has (read-only)
        self._every.setflags(write=False)
        self._seeded = False
        self._topologies: dict[tuple[bytes, bytes, bytes], int] = {}
        self._by_object: dict[int, tuple[object, int]] = {}  # id(topology) -> (topology, row)
        self.top_id = np.zeros(b, dtype=np.int64)
        self.w = np.zeros((b, 0))  # (B, E) kg: each sub-environment's edge weights, as wide as the widest shape
        sized = hasattr(generator, "max_edges")
        if background is None:
            workers = 1 if b >= BACKGROUND_MIN_ENVS and sized else 0
        else:
            # True is one worker process, an int that many, False (or 0) none
            workers = check_int("background (episode worker processes, or a bool)",
                                int(background) if isinstance(background, bool) else background, 0, MAX_WORKERS,
                                error=EnvConfigError)
            if workers and not sized:
                raise EnvConfigError("background episode workers need a generator with max_nodes and max_edges "
                                     "(the size of their shared episode slots)")
        self.episodes = (BackgroundEpisodeSource(generator, b, workers=workers, mp_context=mp_context) if workers
                         else EpisodeSource(generator, b))

    # ------------------------------------------------------------------ subclass hooks
    def _add_topology(self, top) -> None:
        """Append ``top``'s rows to the subclass's shape tables (its id is ``len(self._topologies)``;
        ``self.w`` is already as wide as its edges)."""
        raise NotImplementedError

    def _start(self, group, tid: int) -> None:
        """Start a group of drawn episodes (:class:`~qfp_env.episode_source.EpisodeGroup`, one mesh
        shape, table row ``tid``) in its sub-environments."""
        raise NotImplementedError

    def _advance(self, a: np.ndarray, active: np.ndarray):
        """One step of the ``active`` sub-environments: (reward, terminated, truncated, invalid, extra)
        with extra = {info key: (values, mask)}."""
        raise NotImplementedError

    def _valid(self, a: np.ndarray) -> np.ndarray:
        """(B,) bool: which actions are valid now."""
        raise NotImplementedError

    def _message(self, b: int, a: int) -> str:
        raise NotImplementedError

    def _observe(self) -> tuple[dict, dict]:
        raise NotImplementedError

    # ------------------------------------------------------------------ episodes
    def _load(self, rows: np.ndarray) -> None:
        """Start the next episode of each of ``rows`` (drawn from its own rng)."""
        if rows.size:
            for group in self.episodes.take(rows):
                self._start(group, self._topology_id(group.topology))

    def _topology_id(self, top) -> int:
        """Row of ``top`` in the shape tables: the sub-environments of one mesh shape share its arrays."""
        seen = self._by_object.get(id(top))
        if seen is not None and seen[0] is top:  # the same topology object as before: skip its content key
            return seen[1]
        tid = self._topology_row(top)
        if len(self._by_object) >= MAX_TOPOLOGIES:  # a generator that makes a new object per mesh
            self._by_object.clear()
        self._by_object[id(top)] = (top, tid)
        return tid

    def _topology_row(self, top) -> int:
        key = topology_key(top)
        tid = self._topologies.get(key)
        if tid is None:
            if len(self._topologies) >= MAX_TOPOLOGIES:
                raise EnvConfigError(f"the generator drew more than {MAX_TOPOLOGIES} mesh shapes; the vector env "
                                     "keeps one table row per shape")
            if top.num_edges > self.w.shape[1]:
                self.w = np.pad(self.w, ((0, 0), (0, top.num_edges - self.w.shape[1])))
            self._add_topology(top)
            tid = self._topologies[key] = len(self._topologies)
        return tid

    def reset(self, *, seed: int | list[int | None] | None = None, options: dict | None = None):
        """Reset every sub-environment, or those of ``options["reset_mask"]`` ((B,) bool). ``seed``:
        None, an int (sub-environment i gets seed + i) or one seed (or None) per sub-environment."""
        options = dict(options or {})
        mask = options.pop("reset_mask", None)
        if options:
            raise EnvConfigError(f"unknown reset options {sorted(options)}; allowed: 'reset_mask'")
        if mask is None:
            rows = np.arange(self.num_envs)
        else:
            mask = np.asarray(mask)
            if mask.shape != (self.num_envs,) or mask.dtype != np.bool_:
                raise EnvConfigError(f"reset_mask must be a bool array of shape ({self.num_envs},), "
                                     f"got {mask.dtype} {mask.shape}")
            rows = np.flatnonzero(mask)
        if seed is not None or not self._seeded:
            seeds = self._seeds(seed)
            # Each sub-environment's rng lives in the episode source; a None seed keeps its rng going.
            self.episodes.seed({i: seeding.np_random(s)[0] for i, s in enumerate(seeds)
                                if s is not None or not self._seeded})
            self._seeded = True
        self._load(rows)
        self._autoreset[rows] = False
        return self._observe()

    def _seeds(self, seed) -> list[int | None]:
        if seed is None:
            return [None] * self.num_envs
        if isinstance(seed, (int, np.integer)):
            return [int(seed) + i for i in range(self.num_envs)]
        seeds = list(seed)
        if len(seeds) != self.num_envs:
            raise EnvConfigError(f"seed must be None, an int or {self.num_envs} seeds, got {len(seeds)}")
        return seeds

    # ------------------------------------------------------------------ step
    def step(self, actions):
        if not self._seeded:
            raise EnvConfigError("call reset() before step()")
        a = self._check_actions(actions)
        next_step = self.autoreset_mode is AutoresetMode.NEXT_STEP
        resetting = np.flatnonzero(self._autoreset) if next_step else np.zeros(0, dtype=np.int64)
        active = ~self._autoreset if next_step else np.ones(self.num_envs, dtype=np.bool_)
        if self.invalid_action == "raise":
            bad = np.flatnonzero(active & ~self._valid(a))
            if bad.size:
                b = int(bad[0])
                raise InvalidActionError(f"sub-environment {b}: {self._message(b, int(a[b]))} "
                                         f"({bad.size} invalid actions in this step; nothing was stepped)")
        self._load(resetting)
        reward, terminated, truncated, invalid, extra = self._advance(a, active)
        reward[invalid] = self.invalid_penalty
        if invalid.any():
            msgs = np.full(self.num_envs, None, dtype=object)
            for b in np.flatnonzero(invalid):
                msgs[b] = self._message(int(b), int(a[b]))
            extra.update(invalid_action=(invalid.copy(), invalid.copy()), message=(msgs, invalid.copy()))
        obs, info = self._observe()
        done = terminated | truncated
        if self.autoreset_mode is AutoresetMode.SAME_STEP and done.any():
            final_info = dict(info)
            for key, (value, m) in extra.items():
                final_info[key], final_info[f"_{key}"] = value, m
            for key in list(final_info):
                if key.startswith("_"):
                    final_info[key] = final_info[key] & done
            final_obs = np.full(self.num_envs, None, dtype=object)
            for b in np.flatnonzero(done):
                final_obs[b] = {k: v[b].copy() for k, v in obs.items()}
            self._load(np.flatnonzero(done))
            obs, info = self._observe()
            info.update(final_obs=final_obs, _final_obs=done.copy(), final_info=final_info, _final_info=done.copy())
            extra = {k: (v, m & ~done) for k, (v, m) in extra.items()}
        for key, (value, m) in extra.items():
            info[key], info[f"_{key}"] = value, m
        if next_step:
            self._autoreset = done
        return obs, reward, terminated, truncated, info

    def _check_actions(self, actions) -> np.ndarray:
        a = np.asarray(actions)
        if a.shape != (self.num_envs,) or not (np.issubdtype(a.dtype, np.integer) or a.dtype == np.bool_):
            raise InvalidActionError(f"actions must be {self.num_envs} integers (one per sub-environment), "
                                     f"got {a.dtype} array of shape {a.shape}")
        return np.ascontiguousarray(a, dtype=np.int64)

    def close_extras(self, **kwargs) -> None:
        if getattr(self, "episodes", None) is not None:  # None when the constructor refused its arguments
            self.episodes.close()
