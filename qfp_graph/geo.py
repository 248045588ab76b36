"""Spherical-earth geometry on arrays: distances in metres, angles in degrees."""

from __future__ import annotations

import numpy as np

EARTH_RADIUS_M = 6_371_008.8  # mean Earth radius (IUGG)
#: Metres per degree of latitude (and of longitude at the equator) on that sphere.
M_PER_DEG_LAT = EARTH_RADIUS_M * np.pi / 180.0


def great_circle_m(lat1_deg, lon1_deg, lat2_deg, lon2_deg) -> np.ndarray:
    """Haversine great-circle distance in metres (broadcasts over arrays)."""
    p1, p2 = np.radians(lat1_deg), np.radians(lat2_deg)
    return _haversine_m(p1, p2, np.cos(p1), np.cos(p2), np.asarray(lon2_deg) - np.asarray(lon1_deg))


def great_circle_edges_m(lat_deg: np.ndarray, lon_deg: np.ndarray, src: np.ndarray, dst: np.ndarray) -> np.ndarray:
    """:func:`great_circle_m` from node ``src`` to node ``dst`` of (..., N) node arrays, along the
    last axis: the same values, with the cosines computed once per node instead of per edge."""
    p = np.radians(lat_deg)
    cos_p = np.cos(p)
    return _haversine_m(np.take(p, src, axis=-1), np.take(p, dst, axis=-1), np.take(cos_p, src, axis=-1),
                        np.take(cos_p, dst, axis=-1), np.take(lon_deg, dst, axis=-1) - np.take(lon_deg, src, axis=-1))


def _haversine_m(p1, p2, cos_p1, cos_p2, dlon_deg) -> np.ndarray:
    dl = np.radians(dlon_deg)
    a = np.sin((p2 - p1) / 2) ** 2 + cos_p1 * cos_p2 * np.sin(dl / 2) ** 2
    return 2 * EARTH_RADIUS_M * np.arcsin(np.sqrt(np.clip(a, 0.0, 1.0)))


def initial_bearing_deg(lat1_deg, lon1_deg, lat2_deg, lon2_deg) -> np.ndarray:
    """Initial true course from point 1 to point 2, degrees clockwise from north in [0, 360)."""
    p1, p2 = np.radians(lat1_deg), np.radians(lat2_deg)
    dl = np.radians(np.asarray(lon2_deg) - np.asarray(lon1_deg))
    y = np.sin(dl) * np.cos(p2)
    x = np.cos(p1) * np.sin(p2) - np.sin(p1) * np.cos(p2) * np.cos(dl)
    return np.degrees(np.arctan2(y, x)) % 360.0


def _to_xyz(lat_deg, lon_deg) -> np.ndarray:
    p, lam = np.radians(lat_deg), np.radians(lon_deg)
    return np.stack([np.cos(p) * np.cos(lam), np.cos(p) * np.sin(lam), np.sin(p)], axis=-1)


def intermediate_points(lat1_deg, lon1_deg, lat2_deg, lon2_deg, fractions) -> tuple[np.ndarray, np.ndarray]:
    """Points at the given fractions (0..1) of the great circle from 1 to 2: (lat_deg, lon_deg)."""
    f = np.asarray(fractions, dtype=float)
    a, b = _to_xyz(lat1_deg, lon1_deg), _to_xyz(lat2_deg, lon2_deg)
    omega = np.arccos(np.clip(np.dot(a, b), -1.0, 1.0))
    if omega < 1e-12:
        return np.full(f.shape, float(lat1_deg)), np.full(f.shape, float(lon1_deg))
    s = np.sin(omega)
    pts = (np.sin((1 - f) * omega) / s)[:, None] * a + (np.sin(f * omega) / s)[:, None] * b
    lat = np.degrees(np.arctan2(pts[:, 2], np.hypot(pts[:, 0], pts[:, 1])))
    lon = np.degrees(np.arctan2(pts[:, 1], pts[:, 0]))
    return lat, lon
