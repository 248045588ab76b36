"""Test helper: a script of scripts/ imported as a module, so a test can call its main(argv)."""

from __future__ import annotations

import importlib.util
from pathlib import Path

SCRIPTS = Path(__file__).resolve().parents[1] / "scripts"


def load_script(name: str):
    """scripts/NAME.py as a module (not cached in sys.modules under a bare name)."""
    spec = importlib.util.spec_from_file_location(f"qfp_script_{name}", SCRIPTS / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module
