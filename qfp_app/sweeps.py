"""One sweep runner for the studies: a declarative grid of cells, each a pure function of its
parameters (seed included), run through any ``concurrent.futures.Executor``: serially, on a local
process pool, or as Ray tasks (``engine="ray"``: a local Ray started for the run, or an existing cluster
by ``address``; Ray is the ``qfp[ray]`` extra).

Rows stream to ``OUT/NAME.jsonl`` as cells finish (one line each, flushed), beside a manifest
(``NAME.manifest.json``: the grid, the cell function, package versions, machine, date). A sweep that is
interrupted, or whose worker dies, is run again with the same call: cells already in the stream are
not recomputed, so at the end every cell is there exactly once; failed cells are recorded in
``NAME.failed.jsonl`` and retried by the next run. Ray's task retries (``max_retries``) re-run a cell
whose worker process was killed. The finished rows are also written as ``NAME.csv`` in grid order.
"""

from __future__ import annotations

import importlib
import itertools
import json
import os
from collections.abc import Callable
from concurrent.futures import Executor, Future, ProcessPoolExecutor, as_completed
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path

from .records import provenance, write_csv

ENGINES = ("serial", "process", "ray")


class SweepError(ValueError):
    """A bad grid, engine or address, or a manifest that belongs to another sweep."""


@dataclass(frozen=True)
class Grid:
    """Cells = the cartesian product of ``axes`` (name -> values, JSON-representable) x ``seeds``
    seeds (a ``seed`` axis 0 .. seeds - 1 when seeds > 0). ``fn``: "module:function" taking the cell's
    parameters as keyword arguments and returning a dict of results."""

    name: str
    fn: str
    axes: dict = field(default_factory=dict)
    seeds: int = 0

    def __post_init__(self) -> None:
        if not self.name or not all(ch.isalnum() or ch in "-_" for ch in self.name):
            raise SweepError(f"grid name must be letters, digits, '-' or '_', got {self.name!r}")
        if ":" not in self.fn:
            raise SweepError(f"fn must be 'module:function', got {self.fn!r}")
        for k, v in self.axes.items():
            if not isinstance(v, list | tuple) or not v:
                raise SweepError(f"axis {k!r} needs a non-empty list of values, got {v!r}")
        if not isinstance(self.seeds, int) or self.seeds < 0:
            raise SweepError(f"seeds must be an integer >= 0, got {self.seeds!r}")

    def cells(self) -> list[dict]:
        axes = dict(self.axes)
        if self.seeds:
            axes["seed"] = list(range(self.seeds))
        names = list(axes)
        return [dict(zip(names, combo)) for combo in itertools.product(*(axes[n] for n in names))]

    def spec(self) -> dict:
        return {"name": self.name, "fn": self.fn, "axes": {k: list(v) for k, v in self.axes.items()},
                "seeds": self.seeds}


def cell_key(cell: dict) -> str:
    """A cell's identity: its parameters as canonical JSON."""
    return json.dumps(cell, sort_keys=True, default=str)


def resolve(fn: str) -> Callable:
    module, name = fn.split(":", 1)
    try:
        return getattr(importlib.import_module(module), name)
    except (ImportError, AttributeError) as exc:
        raise SweepError(f"cell function {fn!r} cannot be imported: {exc}") from None


def run_cell(fn: str, cell: dict) -> dict:
    """One cell: ``fn(**cell)``'s results with the cell's parameters (what every engine runs); a result
    named like a parameter does not replace it, so a row always says which cell it is."""
    return {**resolve(fn)(**cell), **cell}


class RayExecutor(Executor):
    """``concurrent.futures`` over Ray tasks: each submit is one ``ray.remote`` task (retried up to
    ``max_retries`` times if its worker dies) and returns the ObjectRef's own future. Starts a local
    Ray (``num_cpus=workers``) unless ``address`` names a cluster ("auto", "ray://host:port")."""

    def __init__(self, workers: int | None = None, *, address: str | None = None, max_retries: int = 3):
        try:
            import ray
        except ImportError:
            raise SweepError("engine 'ray' needs Ray: pip install 'qfp[ray]'") from None
        self._ray = ray
        self._started = not ray.is_initialized()
        if self._started:
            kw = {"address": address} if address else {"num_cpus": workers or os.cpu_count()}
            ray.init(include_dashboard=False, log_to_driver=False, configure_logging=False, **kw)
        self._task = ray.remote(max_retries=max_retries, retry_exceptions=False)(run_cell)

    def submit(self, fn, /, *args, **kwargs) -> Future:
        if fn is not run_cell:
            raise SweepError("RayExecutor runs sweep cells (qfp_app.sweeps.run_cell) only")
        return self._task.remote(*args, **kwargs).future()

    def shutdown(self, wait: bool = True, *, cancel_futures: bool = False) -> None:
        if self._started and self._ray.is_initialized():
            self._ray.shutdown()


def add_engine_arguments(parser) -> None:
    """A study script's --engine, --workers and --address (what :func:`engine_from` reads)."""
    parser.add_argument("--engine", choices=ENGINES, default="serial")
    parser.add_argument("--workers", type=int, default=None)
    parser.add_argument("--address", default=None, help="Ray cluster: auto or ray://host:port")


@contextmanager
def engine_from(args):
    """The executor that a script's parsed --engine/--workers/--address name (None: serial), shut
    down when the block ends."""
    executor = make_executor(args.engine, args.workers, args.address)
    try:
        yield executor
    finally:
        if executor is not None:
            executor.shutdown()


def make_executor(engine: str = "serial", workers: int | None = None, address: str | None = None) -> Executor | None:
    """None for serial, a ProcessPoolExecutor, or a RayExecutor."""
    if engine not in ENGINES:
        raise SweepError(f"unknown engine {engine!r}; allowed: {ENGINES}")
    if workers is not None and (not isinstance(workers, int) or workers < 1):
        raise SweepError(f"workers must be an integer >= 1, got {workers!r}")
    if address is not None and engine != "ray":
        raise SweepError(f"address is for engine 'ray', not {engine!r}")
    if address is not None and not (address == "auto" or address.startswith("ray://") or ":" in address):
        raise SweepError(f"address must be 'auto', 'ray://host:port' or 'host:port', got {address!r}")
    if engine == "serial":
        return None
    if engine == "process":
        return ProcessPoolExecutor(workers)
    return RayExecutor(workers, address=address)


def _read_jsonl(path: Path) -> list[dict]:
    """The stream's complete rows. A line cut short by a killed process is dropped (its cell runs again)
    and the file is rewritten without it, so that the next row starts on a line of its own."""
    if not path.exists():
        return []
    text = path.read_text()
    out, bad = [], False
    for line in text.splitlines():
        try:
            out.append(json.loads(line))
        except json.JSONDecodeError:
            bad = True
    if bad or (text and not text.endswith("\n")):
        tmp = path.with_suffix(".jsonl.tmp")
        tmp.write_text("".join(json.dumps(r, default=str) + "\n" for r in out))
        os.replace(tmp, path)
    return out


def _append(path: Path, row: dict) -> None:
    with open(path, "a") as fh:
        fh.write(json.dumps(row, default=str) + "\n")
        fh.flush()
        os.fsync(fh.fileno())


def run_sweep(grid: Grid, out_dir, *, executor: Executor | None = None, progress=None) -> list[dict]:
    """Run every cell of ``grid`` not already in ``OUT/NAME.jsonl``; returns all rows in grid order.
    ``progress(done, failed, remaining)`` is called as cells finish."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    stream, failed_path = out / f"{grid.name}.jsonl", out / f"{grid.name}.failed.jsonl"
    manifest = out / f"{grid.name}.manifest.json"
    if manifest.exists():
        old = json.loads(manifest.read_text())["grid"]
        if old != grid.spec():
            raise SweepError(f"{manifest} belongs to another sweep ({old}); use another folder or name")
    else:
        manifest.write_text(json.dumps({"grid": grid.spec(), "cells": len(grid.cells()), "provenance": provenance()},
                                       indent=1))
    resolve(grid.fn)  # fail before any work if the function cannot be found
    done = {cell_key(_params(r, grid)): r for r in _read_jsonl(stream)}
    todo = [c for c in grid.cells() if cell_key(c) not in done]
    failures = 0

    def finished(cell: dict, row: dict | None, err: BaseException | None) -> None:
        nonlocal failures
        if err is None:
            _append(stream, row)
            done[cell_key(cell)] = row
        else:
            failures += 1
            _append(failed_path, {"cell": cell, "error": f"{type(err).__name__}: {err}"})
        if progress:
            progress(len(done), failures, len(grid.cells()) - len(done))

    if executor is None:
        for c in todo:
            try:
                row = run_cell(grid.fn, c)
            except Exception as exc:  # recorded, retried by the next run
                finished(c, None, exc)
            else:
                finished(c, row, None)
    else:
        futures = {executor.submit(run_cell, grid.fn, c): c for c in todo}
        for f in as_completed(futures):
            err = f.exception()
            finished(futures[f], None if err else f.result(), err)
    rows = [done[cell_key(c)] for c in grid.cells() if cell_key(c) in done]
    if len(rows) == len(grid.cells()):
        write_csv(rows, out / f"{grid.name}.csv", first=list(grid.cells()[0]))
    return rows


def run_cells(grid: Grid, out_dir=None, *, executor: Executor | None = None, progress=None) -> list[dict]:
    """The rows of every cell of ``grid``, as :func:`run_sweep` gives them: through it (streamed to
    ``out_dir``, resumable, on ``executor`` if given) when ``out_dir`` is given, else one cell after
    another in this process with nothing written, an error raised as it happens. ``progress`` as
    :func:`run_sweep`'s."""
    if out_dir is not None:
        return run_sweep(grid, out_dir, executor=executor, progress=progress)
    cells, rows = grid.cells(), []
    for c in cells:
        rows.append(run_cell(grid.fn, c))
        if progress:
            progress(len(rows), 0, len(cells) - len(rows))
    return rows


def _params(row: dict, grid: Grid) -> dict:
    names = list(grid.axes) + (["seed"] if grid.seeds else [])
    return {n: row.get(n) for n in names}
