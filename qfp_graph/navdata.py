"""Real navigation fixes from OpenAP's bundled X-Plane fix database (offline)."""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np

from .geo import M_PER_DEG_LAT, great_circle_m


@dataclass(frozen=True)
class FixTable:
    """All named fixes: identifiers and positions in degrees (arrays of equal length)."""

    ident: np.ndarray
    lat_deg: np.ndarray
    lon_deg: np.ndarray


def fix_file() -> Path:
    """Path of OpenAP's fix.dat (X-Plane 'FixXP700' format: lat lon ident per line)."""
    import openap

    return Path(openap.__file__).parent / "data" / "nav" / "fix.dat"


@lru_cache(maxsize=1)
def fixes() -> FixTable:
    """Load every fix once; about 120 000 rows."""
    lats, lons, names = [], [], []
    with open(fix_file(), encoding="latin-1") as fh:
        for line in fh:
            parts = line.split()
            if len(parts) != 3:
                continue
            try:
                lat, lon = float(parts[0]), float(parts[1])
            except ValueError:
                continue
            # Lat/lon grid points ("0045E") and placeholders ("ZZZZ1") are not named fixes.
            if not parts[2].isalpha() or parts[2].startswith("ZZZZ"):
                continue
            lats.append(lat)
            lons.append(lon)
            names.append(parts[2])
    return FixTable(np.array(names), np.array(lats), np.array(lons))


def nearest_fixes(lat_deg: float, lon_deg: float, radius_m: float) -> list[tuple[str, float, float, float]]:
    """Fixes within radius_m of a point, nearest first: (ident, lat_deg, lon_deg, distance_m)."""
    table = fixes()
    box = radius_m / M_PER_DEG_LAT + 0.01
    cos_lat = max(np.cos(np.radians(lat_deg)), 0.05)
    sel = (np.abs(table.lat_deg - lat_deg) <= box) & (
        np.abs(((table.lon_deg - lon_deg + 180.0) % 360.0) - 180.0) <= box / cos_lat
    )
    idx = np.flatnonzero(sel)
    if idx.size == 0:
        return []
    d = great_circle_m(lat_deg, lon_deg, table.lat_deg[idx], table.lon_deg[idx])
    order = np.argsort(d, kind="stable")
    return [
        (str(table.ident[idx[i]]), float(table.lat_deg[idx[i]]), float(table.lon_deg[idx[i]]), float(d[i]))
        for i in order
        if d[i] <= radius_m
    ]
