"""The baselines table of ``qfp/DijkstraExpansion-v0`` (as environment suites such as Jumanji and
BlueSky-Gym show one): random masked play, greedy (the smallest tentative distance: Dijkstra itself),
quantum minimum finding (emulator, ideal and at two noise levels), sb3-contrib's MaskablePPO and RLlib's
PPO with its action-masking module after the same training budget in env steps, on the paper's nine routes and on random airport pairs, seeded; mean and 95 % interval of
expansions, fuel regret and return. Every episode is a cell of the sweep runner (:mod:`.sweeps`).
"""

from __future__ import annotations

import math
from functools import lru_cache
from pathlib import Path

import gymnasium as gym
import numpy as np

import qfp_env  # noqa: F401  (registers the environments)
from qfp_env import ClassicalPolicy, run_episode
from qfp_env.policies import MinFinderPolicy
from qfp_graph import PAPER_ROUTES
from qfp_quantum.noise import uniform_noise

from .noise_tolerance import CountingFinder
from .records import made_by, provenance, write_csv, write_json
from .sweeps import Grid, run_sweep

POLICIES = ("random", "greedy", "quantum", "quantum-p2=1e-3", "quantum-p2=1e-2", "maskable-ppo", "rllib-ppo")
#: RLlib PPO's env steps per training iteration (its budget is rounded up to whole iterations)
RLLIB_BATCH = 2048
NOISE = {"quantum-p2=1e-3": 1e-3, "quantum-p2=1e-2": 1e-2}
AIRPORTS = ("KATL", "KBOS", "KDEN", "KDFW", "KIAH", "KJFK", "KLAX", "KMIA", "KMSP", "KORD", "KPHX", "KSEA",
            "KSFO", "EGLL", "LFPG", "EDDF")
PPO_CAPACITY = 674  # the paper routes' largest mesh: the trained model's observation size


def random_routes(count: int, seed: int = 0) -> list[str]:
    """``count`` distinct "ORIG-DEST" pairs of AIRPORTS, drawn from ``seed``."""
    rng = np.random.default_rng(seed)
    out: list[str] = []
    while len(out) < count:
        a, b = rng.choice(len(AIRPORTS), 2, replace=False)
        pair = f"{AIRPORTS[a]}-{AIRPORTS[b]}"
        if pair not in out:
            out.append(pair)
    return out


class RandomMaskedPolicy:
    """A uniformly random valid action (seeded)."""

    def __init__(self, seed: int):
        self.rng = np.random.default_rng(seed)

    def act(self, obs: dict, info: dict) -> int:
        return int(self.rng.choice(np.flatnonzero(obs["action_mask"])))


class PPOPolicy:
    """A trained MaskablePPO model's deterministic masked action."""

    def __init__(self, model):
        self.model = model

    def act(self, obs: dict, info: dict) -> int:
        action, _ = self.model.predict(obs, action_masks=np.asarray(obs["action_mask"], bool), deterministic=True)
        return int(action)


@lru_cache(maxsize=2)
def _load_rllib(path: str):
    from qfp_env import rllib

    return rllib.RLlibPolicy(rllib.load_module(path))


def train_rllib(path, *, steps: int = 20_000, seed: int = 0, batch: int = RLLIB_BATCH) -> str:
    """RLlib PPO (action masking, 2 env runners on the native vector env) trained on the nine paper
    routes for ``steps`` env steps (whole iterations of ``batch``); the checkpoint is saved at
    ``path`` and reused when it is already there."""
    out = Path(path).resolve()
    if (out / "learner_group").exists():
        return str(out)
    from qfp_env import rllib

    batch = min(batch, steps)
    rllib.train("paper", iterations=math.ceil(steps / batch), checkpoint=str(out), seed=seed, train_batch_size=batch,
                minibatch_size=min(256, batch), num_env_runners=2, num_envs_per_env_runner=4)
    return str(out)


@lru_cache(maxsize=2)
def _load_model(path: str):
    from sb3_contrib import MaskablePPO

    return MaskablePPO.load(path, device="cpu")


def train_ppo(path, *, steps: int = 20_000, seed: int = 0) -> Path:
    """MaskablePPO trained ``steps`` env steps on the nine paper routes (route="paper"), saved at ``path``."""
    from qfp_env.train import make_masked_env, maskable_ppo

    model = maskable_ppo(make_masked_env("paper", seed), seed)
    model.learn(total_timesteps=steps)
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    model.save(out)
    return out.with_suffix(".zip") if out.suffix != ".zip" else out


def episode_cell(policy: str, route: str, seed: int, model: str = "", rllib_model: str = "") -> dict:
    """One seeded episode of ``policy`` on ``route`` (a sweep cell): expansions, fuel regret, return."""
    if policy not in POLICIES:
        raise ValueError(f"unknown policy {policy!r}; allowed: {POLICIES}")
    kw = {"capacity": PPO_CAPACITY} if policy in ("maskable-ppo", "rllib-ppo") else {}
    env = gym.make("qfp/DijkstraExpansion-v0", route=route, **kw)
    if policy == "random":
        pol = RandomMaskedPolicy(seed)
    elif policy == "greedy":
        pol = ClassicalPolicy()
    elif policy == "maskable-ppo":
        if not model:
            raise ValueError("policy 'maskable-ppo' needs model= (a path from train_ppo)")
        pol = PPOPolicy(_load_model(model))
    elif policy == "rllib-ppo":
        if not rllib_model:
            raise ValueError("policy 'rllib-ppo' needs rllib_model= (a checkpoint from train_rllib)")
        pol = _load_rllib(rllib_model)
    else:  # Dürr-Høyer on the (noisy) emulator, counting its oracle calls and the calls to each minimum
        noise = NOISE.get(policy)
        finder = CountingFinder(None if noise is None else uniform_noise(noise / 10, noise), np.random.default_rng(seed))
        pol = MinFinderPolicy(finder)
    r = run_episode(env, pol, seed=seed)
    info = r["info"]
    finder = getattr(pol, "min_finder", None)
    calls = getattr(finder, "calls", None)
    to_best = getattr(finder, "calls_to_best", None)
    return {"expansions": int(info["expansions"]), "optimum_expansions": int(info["optimum_expansions"]),
            "regret": float(info["regret"]) if info.get("regret") is not None else None,
            "return": float(r["reward"]), "reached": info.get("path_kg") is not None,
            "oracle_calls": None if calls is None else int(calls),
            "calls_to_minimum": None if to_best is None else int(to_best)}


def grid(routes: list[str], policies=POLICIES, seeds: int = 5, model: str = "", rllib_model: str = "") -> Grid:
    return Grid("baselines", "qfp_app.baselines:episode_cell",
                {"policy": list(policies), "route": list(routes), "model": [model], "rllib_model": [rllib_model]},
                seeds=seeds)


def _ci(x: list[float]) -> tuple[float, float]:
    """Mean and the half-width of its 95 % normal interval."""
    a = np.asarray(x, float)
    return float(a.mean()), float(1.959964 * a.std(ddof=1) / math.sqrt(a.size)) if a.size > 1 else 0.0


def summarize(rows: list[dict], paper: set[str]) -> list[dict]:
    out = []
    for policy in dict.fromkeys(r["policy"] for r in rows):
        for category in ("paper routes", "random routes"):
            sel = [r for r in rows if r["policy"] == policy and (r["route"] in paper) == (category == "paper routes")]
            if not sel:
                continue
            reached = [r for r in sel if r["regret"] is not None]
            e, eh = _ci([r["expansions"] / r["optimum_expansions"] for r in sel])
            g, gh = _ci([100 * r["regret"] for r in reached]) if reached else (None, None)
            ret, rh = _ci([r["return"] for r in sel])
            calls = [r["calls_to_minimum"] / r["expansions"] for r in sel if r.get("calls_to_minimum") is not None]
            c, ch = _ci(calls) if calls else (None, None)  # None, not NaN: the JSON stays standard
            out.append({"policy": policy, "routes": category, "episodes": len(sel), "reached": len(reached),
                        "expansions_ratio": e, "expansions_ci": eh, "regret_pct": g, "regret_ci": gh,
                        "return": ret, "return_ci": rh, "calls_per_expansion": c, "calls_ci": ch})
    return out


def markdown(data: dict) -> str:
    """The table of a baselines.json (its summary rows), with what made it."""
    summary = data["summary"]
    lines = ["| policy | routes | episodes (reached the destination) | expansions / Dijkstra's | fuel regret % | return "
             "| oracle calls to each minimum |", "|---|---|---|---|---|---|---|"]
    for s in summary:
        regret = "n/a" if s["regret_pct"] is None else f"{s['regret_pct']:.2f} ± {s['regret_ci']:.2f}"
        calls = "" if s["calls_per_expansion"] is None else f"{s['calls_per_expansion']:.2f} ± {s['calls_ci']:.2f}"
        lines.append(f"| {s['policy']} | {s['routes']} | {s['episodes']} ({s['reached']}) | "
                     f"{s['expansions_ratio']:.2f} ± {s['expansions_ci']:.2f} | {regret} | "
                     f"{s['return']:.1f} ± {s['return_ci']:.1f} | {calls} |")
    return ("\n".join(lines) + f"\n\nMean ± 95 % interval over seeds {data['seeds']} per route; MaskablePPO and RLlib "
            f"PPO (action masking, 2 env runners) trained {data['ppo_steps']} env steps each on the paper routes. Random "
            f"routes: {', '.join(data['random_routes'])}. {made_by(data)}\n")


def study(out_dir, *, random_count: int = 6, seeds: int = 5, ppo_steps: int = 20_000, routes=None, executor=None,
          progress=None, seed: int = 0) -> dict:
    """Train MaskablePPO and RLlib PPO, then every (policy, route, seed) episode through the sweep runner."""
    out = Path(out_dir)
    paper = [r.name for r in PAPER_ROUTES] if routes is None else list(routes)
    rand = random_routes(random_count, seed)
    model = str(train_ppo(out / "sweeps" / f"maskable_ppo_{ppo_steps}", steps=ppo_steps, seed=seed))
    rllib_model = train_rllib(out / "sweeps" / f"rllib_ppo_{ppo_steps}", steps=ppo_steps, seed=seed)
    rows = run_sweep(grid(paper + rand, seeds=seeds, model=model, rllib_model=rllib_model), out / "sweeps",
                     executor=executor, progress=progress)
    return {"rows": rows, "summary": summarize(rows, set(paper)), "seeds": seeds, "ppo_steps": ppo_steps,
            "paper_routes": paper, "random_routes": rand}


def write(result: dict, out_dir, command: str) -> list[Path]:
    out = Path(out_dir)
    rows = [{k: v for k, v in r.items() if k not in ("model", "rllib_model")} for r in result["rows"]]
    meta = {k: v for k, v in result.items() if k != "rows"}
    return [write_csv(rows, out / "baselines.csv"), write_csv(result["summary"], out / "baselines_summary.csv"),
            write_json({"rows": rows, **meta, "command": command, "provenance": provenance()}, out / "baselines.json")]
