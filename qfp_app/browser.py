"""Headless Chromium for looking at qfp's pages: the DOM after scripts ran, and a PNG screenshot.

Uses Debian's ``chromium`` (``apt-get install chromium``; ``.ci/run`` installs it). No network:
background networking is switched off and pages are opened from files.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import tempfile
from pathlib import Path

FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
         "--disable-quic", "--no-first-run", "--disable-background-networking", "--disable-component-update",
         "--disable-sync", "--hide-scrollbars"]


def chromium_path() -> str:
    for name in ("chromium", "chromium-browser", "google-chrome"):
        found = shutil.which(name)
        if found:
            return found
    raise FileNotFoundError("no Chromium found: install Debian's 'chromium' package (apt-get install chromium)")


def has_chromium() -> bool:
    try:
        chromium_path()
    except FileNotFoundError:
        return False
    return True


def _run(args: list[str], timeout_s: float) -> subprocess.CompletedProcess:
    with tempfile.TemporaryDirectory() as profile:
        cmd = [chromium_path(), *FLAGS, f"--user-data-dir={profile}", *args]
        return subprocess.run(cmd, capture_output=True, text=True, timeout=timeout_s,
                              env={**os.environ, "HOME": profile})


def dump_dom(page: str | Path, *, budget_ms: int = 15_000, timeout_s: float = 120) -> str:
    """The page's DOM after its scripts ran (virtual time budget ``budget_ms``)."""
    res = _run([f"--virtual-time-budget={budget_ms}", "--dump-dom", Path(page).resolve().as_uri()], timeout_s)
    if res.returncode != 0:
        raise RuntimeError(f"chromium --dump-dom failed ({res.returncode}): {res.stderr[-500:]}")
    return res.stdout


def screenshot(page: str | Path, png: str | Path, *, width: int = 1280, height: int = 800, budget_ms: int = 15_000,
               timeout_s: float = 120) -> Path:
    """Render the page and save a PNG screenshot."""
    out = Path(png).resolve()
    out.parent.mkdir(parents=True, exist_ok=True)
    res = _run([f"--virtual-time-budget={budget_ms}", f"--window-size={width},{height}", f"--screenshot={out}",
                Path(page).resolve().as_uri()], timeout_s)
    if res.returncode != 0 or not out.exists():
        raise RuntimeError(f"chromium --screenshot failed ({res.returncode}): {res.stderr[-500:]}")
    return out
