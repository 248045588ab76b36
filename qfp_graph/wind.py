"""Wind fields and the wind triangle: ground speed from true airspeed, track and wind."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import numpy as np

from .errors import FuelModelError
from .units import KT_TO_MS


class WindField(Protocol):
    """Anything that gives the wind (m/s, towards east and towards north) at points."""

    def wind_uv_ms(self, lat_deg: np.ndarray, lon_deg: np.ndarray, alt_ft: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        ...


@dataclass(frozen=True)
class UniformWind:
    """The same wind everywhere: ``u_east_ms`` towards east, ``v_north_ms`` towards north (m/s)."""

    u_east_ms: float = 0.0
    v_north_ms: float = 0.0

    def __post_init__(self) -> None:
        if not (np.isfinite(self.u_east_ms) and np.isfinite(self.v_north_ms)):
            raise FuelModelError(f"wind components must be finite, got {self.u_east_ms}, {self.v_north_ms}")

    @classmethod
    def from_direction(cls, speed_kt: float, from_deg: float) -> UniformWind:
        """Meteorological convention: wind blowing *from* ``from_deg`` (0 = north) at ``speed_kt``."""
        if not np.isfinite(speed_kt) or speed_kt < 0:
            raise FuelModelError(f"wind speed_kt must be finite and >= 0, got {speed_kt}")
        to = np.radians(from_deg + 180.0)
        s = speed_kt * KT_TO_MS
        return cls(float(s * np.sin(to)), float(s * np.cos(to)))

    def wind_uv_ms(self, lat_deg, lon_deg, alt_ft):
        shape = np.broadcast(np.asarray(lat_deg), np.asarray(alt_ft)).shape
        return np.full(shape, self.u_east_ms), np.full(shape, self.v_north_ms)


@dataclass(frozen=True)
class JetStreamWind:
    """A synthetic westerly jet: Gaussian in latitude and altitude around a core.

    u = peak_kt * exp(-((lat - core_lat_deg)/width_deg)^2 - ((alt - core_alt_ft)/depth_ft)^2), v = 0.
    Defaults follow a typical winter polar-front jet: ~120 kt core near 40 N, FL350.
    """

    peak_kt: float = 120.0
    core_lat_deg: float = 40.0
    width_deg: float = 6.0
    core_alt_ft: float = 35_000.0
    depth_ft: float = 12_000.0

    def __post_init__(self) -> None:
        vals = (self.peak_kt, self.core_lat_deg, self.width_deg, self.core_alt_ft, self.depth_ft)
        if not all(np.isfinite(vals)) or self.width_deg <= 0 or self.depth_ft <= 0:
            raise FuelModelError(f"jet stream needs finite values and width_deg, depth_ft > 0, got {vals}")

    def wind_uv_ms(self, lat_deg, lon_deg, alt_ft):
        lat, alt = np.asarray(lat_deg, dtype=float), np.asarray(alt_ft, dtype=float)
        shape = np.exp(-(((lat - self.core_lat_deg) / self.width_deg) ** 2) - ((alt - self.core_alt_ft) / self.depth_ft) ** 2)
        return self.peak_kt * KT_TO_MS * shape, np.zeros_like(shape)


@dataclass(frozen=True)
class StackedWind:
    """One wind field per mesh of a batch: row i of the (k, ...) point arrays is evaluated by
    ``winds[i]`` (what that mesh alone would get)."""

    winds: tuple

    def wind_uv_ms(self, lat_deg, lon_deg, alt_ft):
        lat, lon, alt = (np.asarray(x, dtype=float) for x in (lat_deg, lon_deg, alt_ft))
        if lat.ndim < 1 or lat.shape[0] != len(self.winds):
            raise FuelModelError(f"StackedWind of {len(self.winds)} fields got points of shape {lat.shape}")
        u, v = np.empty_like(lat), np.empty_like(lat)
        for i, wind in enumerate(self.winds):
            u[i], v[i] = wind.wind_uv_ms(lat[i], lon[i], alt[i])
        return u, v


def ground_speed_ms(tas_ms, track_deg, u_east_ms, v_north_ms) -> np.ndarray:
    """Wind triangle: ground speed (m/s) along ``track_deg`` holding that track against the wind.

    GS = sqrt(TAS^2 - crosswind^2) + tailwind. Raises where the wind makes the track unflyable.
    """
    tr = np.radians(track_deg)
    along = np.asarray(u_east_ms) * np.sin(tr) + np.asarray(v_north_ms) * np.cos(tr)
    cross = np.asarray(u_east_ms) * np.cos(tr) - np.asarray(v_north_ms) * np.sin(tr)
    tas = np.asarray(tas_ms, dtype=float)
    under = tas**2 - cross**2
    gs = np.sqrt(np.maximum(under, 0.0)) + along
    if np.any(under <= 0) or np.any(gs <= 0):
        worst = float(np.min(gs)) if gs.size else 0.0
        raise FuelModelError(
            f"wind too strong for true airspeed {float(np.min(tas)):.1f} m/s: ground speed would be {worst:.1f} m/s; "
            "ground speed must stay > 0"
        )
    return gs
