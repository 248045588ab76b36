"""Fuel-burn models for an A320 with CFM56-5B4 engines, and per-edge fuel (kg) on a mesh.

Two models behind one interface (:class:`FuelModel`): the paper's closed-form cruise model
(:class:`PaperCruiseModel`, its Table II) and OpenAP's ICAO-databank model (:class:`OpenAPModel`).
Inside: SI units. Edge fuel = fuel flow (kg/s) x time on the edge (s), time = 3-D length / ground speed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from .atmosphere import isa_density_kg_m3
from .errors import FuelModelError
from .geo import great_circle_edges_m, initial_bearing_deg
from .units import FT_TO_M, G_M_S2, HOUR_S, KT_TO_MS, LB_TO_KG, LBF_TO_N, MPH_TO_MS
from .wind import WindField, ground_speed_ms

# Paper Table II: A320 / CFM56-5B4.
A320_MTOW_KG = 77_000.0
A320_MLW_KG = 64_500.0
A320_TAS_MS = 500.0 * MPH_TO_MS  # 500 mph = 223.5 m/s
A320_CD = 0.022
A320_S_M2 = 122.6
#: Mid-way between MTOW and MLW: the default constant cruise mass (kg).
DEFAULT_MASS_KG = (A320_MTOW_KG + A320_MLW_KG) / 2.0
#: CFM56-5B cruise TSFC 0.545 lb/(lbf h) (CFM56 family specifications), in kg/(N s).
CFM56_5B_TSFC_KG_PER_N_S = 0.545 * LB_TO_KG / (LBF_TO_N * HOUR_S)
#: Floor of the paper model's fuel flow: two engines at ICAO idle, 0.104 kg/s each
#: (ICAO Aircraft Engine Emissions Databank, CFM56-5B4/P idle fuel flow).
IDLE_FUEL_FLOW_KG_S = 2 * 0.104


def _check(name: str, value, *, positive: bool = True) -> np.ndarray | float:
    if type(value) in (float, int):  # plain numbers skip numpy's reductions (10x cheaper per call)
        v = float(value)
        if not math.isfinite(v):
            raise FuelModelError(f"{name} must be finite, got NaN or infinity in {value!r:.60}")
        if positive and v <= 0:
            raise FuelModelError(f"{name} must be > 0, got {v}")
        return v
    arr = np.asarray(value, dtype=float)
    if not np.all(np.isfinite(arr)):
        raise FuelModelError(f"{name} must be finite, got NaN or infinity in {value!r:.60}")
    if positive and np.any(arr <= 0):
        raise FuelModelError(f"{name} must be > 0, got {float(np.min(arr))}")
    return arr


class FuelModel(Protocol):
    """Fuel flow (kg/s, whole aircraft) for a mass, air speed, altitude and flight-path angle."""

    name: str

    def fuel_flow_kg_s(self, *, mass_kg, tas_ms, alt_ft, gamma_rad) -> np.ndarray:
        ...


@dataclass(frozen=True)
class PaperCruiseModel:
    """The paper's model: D = 1/2 rho V^2 S CD, T_req = D + m g sin(gamma), W_f = T_req TSFC.

    rho is ISA density at the altitude; T_req is floored so that W_f >= ``idle_fuel_flow_kg_s``.
    As in the paper, drag is the clean (parasite) drag only, so it burns about half what OpenAP
    does at cruise. ``induced_drag=True`` adds CL^2 / (pi e AR) (A320: AR 9.48 from its 34.10 m
    span, Oswald e 0.8), which brings it within about 20% of OpenAP.
    """

    cd: float = A320_CD
    wing_area_m2: float = A320_S_M2
    tsfc_kg_per_n_s: float = CFM56_5B_TSFC_KG_PER_N_S
    idle_fuel_flow_kg_s: float = IDLE_FUEL_FLOW_KG_S
    induced_drag: bool = False
    aspect_ratio: float = 34.10**2 / A320_S_M2
    oswald_e: float = 0.8
    name: str = "paper"

    def fuel_flow_kg_s(self, *, mass_kg, tas_ms, alt_ft, gamma_rad) -> np.ndarray:
        m = _check("mass_kg", mass_kg)
        v = _check("tas_ms", tas_ms)
        h = _check("alt_ft", alt_ft, positive=False)
        gam = _check("gamma_rad", gamma_rad, positive=False)
        q_s = 0.5 * isa_density_kg_m3(h) * v**2 * self.wing_area_m2  # dynamic pressure x area, N
        cd = self.cd
        if self.induced_drag:
            cl = m * G_M_S2 * np.cos(gam) / q_s
            cd = cd + cl**2 / (np.pi * self.oswald_e * self.aspect_ratio)
        drag_n = q_s * cd
        thrust_n = drag_n + m * G_M_S2 * np.sin(gam)
        return np.maximum(thrust_n * self.tsfc_kg_per_n_s, self.idle_fuel_flow_kg_s)


class OpenAPModel:
    """OpenAP's ``FuelFlow`` (ICAO engine databank + OpenAP drag polar), A320 / CFM56-5B4 by default."""

    name = "openap"

    def __init__(self, aircraft: str = "A320", engine: str = "CFM56-5B4") -> None:
        from openap import FuelFlow

        try:
            self._ff = FuelFlow(aircraft, eng=engine)
        except Exception as exc:  # OpenAP raises bare RuntimeError/KeyError for unknown types
            raise FuelModelError(f"OpenAP has no model for aircraft {aircraft!r} engine {engine!r}: {exc}") from None
        self.aircraft, self.engine = aircraft, engine

    def fuel_flow_kg_s(self, *, mass_kg, tas_ms, alt_ft, gamma_rad) -> np.ndarray:
        m = _check("mass_kg", mass_kg)
        v = _check("tas_ms", tas_ms)
        h = _check("alt_ft", alt_ft, positive=False)
        gam = _check("gamma_rad", gamma_rad, positive=False)
        tas_kt = v / KT_TO_MS
        vs_ft_min = v * np.sin(gam) / FT_TO_M * 60.0
        m_b, tas_b, h_b, vs_b = np.broadcast_arrays(m, tas_kt, h, vs_ft_min)
        return np.asarray(self._ff.enroute(mass=m_b, tas=tas_b, alt=h_b, vs=vs_b), dtype=float)

    def __repr__(self) -> str:
        return f"OpenAPModel({self.aircraft!r}, {self.engine!r})"


def fuel_model(name: str) -> FuelModel:
    """A fuel model by name: ``"paper"`` or ``"openap"``."""
    if name == "paper":
        return PaperCruiseModel()
    if name == "openap":
        return OpenAPModel()
    raise FuelModelError(f"unknown fuel model {name!r}; allowed: 'paper', 'openap'")


def leg_fuel_kg(
    start: np.ndarray,
    end: np.ndarray,
    model: FuelModel,
    *,
    mass_kg: float = DEFAULT_MASS_KG,
    tas_ms: float = A320_TAS_MS,
    wind: WindField | None = None,
) -> np.ndarray:
    """Fuel (kg) for legs from ``start`` to ``end``, both (n, 3) arrays of lat_deg, lon_deg, alt_ft."""
    a, b = np.atleast_2d(np.asarray(start, dtype=float)), np.atleast_2d(np.asarray(end, dtype=float))
    _check("leg start positions", a, positive=False)
    _check("leg end positions", b, positive=False)
    try:
        a, b = np.broadcast_arrays(a, b)  # one start to many ends (or the reverse), as before
    except ValueError:
        raise FuelModelError(f"leg start and end positions must broadcast, got shapes {a.shape} and {b.shape}") from None
    n = a.shape[0]
    nodes = np.concatenate([a, b]).T
    return edges_fuel_kg(nodes, np.arange(n), np.arange(n, 2 * n), model, mass_kg=mass_kg, tas_ms=tas_ms,
                         wind=wind)


def edges_fuel_kg(
    nodes: np.ndarray,
    src: np.ndarray,
    dst: np.ndarray,
    model: FuelModel,
    *,
    mass_kg: float = DEFAULT_MASS_KG,
    tas_ms: float = A320_TAS_MS,
    wind: WindField | None = None,
) -> np.ndarray:
    """Fuel (kg) of the legs from node ``src`` to node ``dst``: ``nodes`` (3, ..., N) holds lat_deg,
    lon_deg, alt_ft of N nodes (leading axes: independent meshes), src / dst (M,) node indices;
    returns (..., M). Per-node terms are computed once per node."""
    _check("mass_kg", mass_kg)
    _check("tas_ms", tas_ms)
    lat, lon, alt = (np.ascontiguousarray(x, dtype=float) for x in nodes)
    _check("node positions", lat, positive=False)
    _check("node positions", lon, positive=False)
    _check("node positions", alt, positive=False)
    ground_m = great_circle_edges_m(lat, lon, src, dst)
    alt_a, alt_b = np.take(alt, src, axis=-1), np.take(alt, dst, axis=-1)
    climb_m = (alt_b - alt_a) * FT_TO_M
    length_m = np.hypot(ground_m, climb_m)  # great circle combined with the altitude change
    gamma = np.arctan2(climb_m, ground_m)
    mid_alt = 0.5 * (alt_a + alt_b)
    if wind is None:
        gs = np.full(length_m.shape, float(tas_ms))
    else:
        lat_a, lat_b = np.take(lat, src, axis=-1), np.take(lat, dst, axis=-1)
        lon_a, lon_b = np.take(lon, src, axis=-1), np.take(lon, dst, axis=-1)
        track = initial_bearing_deg(lat_a, lon_a, lat_b, lon_b)
        u, v = wind.wind_uv_ms(0.5 * (lat_a + lat_b), 0.5 * (lon_a + lon_b), mid_alt)
        gs = ground_speed_ms(tas_ms, track, u, v)
    flow = model.fuel_flow_kg_s(mass_kg=mass_kg, tas_ms=tas_ms, alt_ft=mid_alt, gamma_rad=gamma)
    return flow * length_m / gs


def edge_fuel_kg(mesh, model: FuelModel | str = "paper", *, mass_kg: float = DEFAULT_MASS_KG,
                 tas_ms: float = A320_TAS_MS, wind: WindField | None = None) -> np.ndarray:
    """(E,) kg of fuel on every edge of ``mesh`` (a :class:`qfp_graph.mesh.FlightMesh`)."""
    m = fuel_model(model) if isinstance(model, str) else model
    return edges_fuel_kg(mesh.positions.T, mesh.edge_src, mesh.edge_dst, m, mass_kg=mass_kg, tas_ms=tas_ms, wind=wind)


def weigh(mesh, model: FuelModel | str = "paper", **kwargs):
    """The same mesh with weights from ``model`` (kwargs: mass_kg, tas_ms, wind)."""
    return mesh.with_weights(edge_fuel_kg(mesh, model, **kwargs))
