"""Where results go: CSV and JSON writers, and the versions and machine a result came from."""

from __future__ import annotations

import csv
import datetime
import json
import os
import platform
from importlib import metadata
from pathlib import Path

PACKAGES = ("qfp", "numpy", "numba", "cirq-core", "qsimcirq", "qiskit", "qiskit-aer", "amazon-braket-sdk",
            "amazon-braket-default-simulator", "qdk", "gymnasium")


def write_csv(rows: list[dict], path: str | Path, *, first=()) -> Path:
    """Rows (dicts) as CSV; columns are every key seen, ``first`` ones first, then in order of appearance."""
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    keys = list(dict.fromkeys(k for r in rows for k in r))
    keys = [k for k in first if k in keys] + [k for k in keys if k not in first]
    with open(out, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=keys)
        w.writeheader()
        w.writerows(rows)
    return out


def write_json(obj, path: str | Path) -> Path:
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(obj, indent=1, default=str))
    return out


def versions() -> dict:
    """Installed versions of the packages a result depends on (None: not installed) and Python's."""
    out = {}
    for p in PACKAGES:
        try:
            out[p] = metadata.version(p)
        except metadata.PackageNotFoundError:
            out[p] = None
    out["python"] = platform.python_version()
    return out


def machine() -> dict:
    return {"platform": platform.platform(), "processor": platform.processor() or platform.machine(),
            "cpus": os.cpu_count()}


def provenance() -> dict:
    """What a timing needs beside it: versions, machine and the date (UTC)."""
    return {"versions": versions(), "machine": machine(),
            "date_utc": datetime.datetime.now(datetime.UTC).strftime("%Y-%m-%d %H:%M")}


def made_by(data: dict) -> str:
    """ "Made by `COMMAND` on N CPUs (PROCESSOR), DATE UTC." of a results file with ``command`` and
    ``provenance`` (what every generated README table ends with)."""
    prov = data["provenance"]
    return (f"Made by `{data['command']}` on {prov['machine']['cpus']} CPUs ({prov['machine']['processor']}), "
            f"{prov['date_utc']} UTC.")
