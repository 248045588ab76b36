"""Airport coordinates from the airportsdata database (ICAO codes), offline."""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import airportsdata

from .errors import RouteError


@dataclass(frozen=True)
class Airport:
    """An airport: ICAO code, name, position in degrees and field elevation in ft."""

    icao: str
    name: str
    city: str
    country: str
    lat_deg: float
    lon_deg: float
    elevation_ft: float


@lru_cache(maxsize=1)
def _database() -> dict:
    return airportsdata.load("ICAO")


def airport(icao: str) -> Airport:
    """Look up an airport by its four-letter ICAO code (case-insensitive)."""
    if not isinstance(icao, str) or len(icao.strip()) != 4 or not icao.strip().isalnum():
        raise RouteError(f"ICAO airport code must be 4 letters or digits, got {icao!r}")
    code = icao.strip().upper()
    rec = _database().get(code)
    if rec is None:
        raise RouteError(f"unknown ICAO airport code {code!r}: not in the airportsdata database")
    return Airport(
        icao=code,
        name=rec["name"],
        city=rec["city"],
        country=rec["country"],
        lat_deg=float(rec["lat"]),
        lon_deg=float(rec["lon"]),
        elevation_ft=float(rec["elevation"] or 0.0),
    )
