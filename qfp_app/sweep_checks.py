"""Cells that check a sweep engine's recovery (qfp_app.sweeps): importable by every worker, as a
cell function must be."""

from __future__ import annotations

import os
import time
from pathlib import Path


def slow_square(x: int, seed: int, delay_s: float = 0.0) -> dict:
    """x^2 + seed after ``delay_s`` seconds."""
    time.sleep(delay_s)
    return {"value": x * x + seed, "pid": os.getpid()}


def crash_once(x: int, marker: str) -> dict:
    """Kills its own worker process the first time it runs for ``x`` (a file ``marker``-x records it),
    then returns x^2: a cell whose worker dies mid-cell, to be retried by the engine."""
    flag = Path(f"{marker}-{x}")
    if not flag.exists():
        flag.write_text("crashed")
        os._exit(9)
    return {"value": x * x}
