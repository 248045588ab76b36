"""International Standard Atmosphere (ICAO Doc 7488) up to 20 km: density in kg/m^3.

Kept here rather than taken from OpenAP's ``aero.density``: OpenAP rounds the troposphere's
exponent and scale height, which puts its density 1e-4 to 3e-4 below ICAO's table at cruise
levels (ours is within 1e-5) and would move every fuel weight by as much;
``tests/test_fuel.py::test_isa_against_icao_table_and_openap`` measures both.
"""

from __future__ import annotations

import numpy as np

from .units import FT_TO_M, G_M_S2

T0_K = 288.15
P0_PA = 101_325.0
LAPSE_K_PER_M = 0.0065
R_J_PER_KG_K = 287.05287

TROPOPAUSE_M = 11_000.0


def isa_temperature_k(alt_ft) -> np.ndarray:
    h = np.asarray(alt_ft, dtype=float) * FT_TO_M
    return np.where(h < TROPOPAUSE_M, T0_K - LAPSE_K_PER_M * h, T0_K - LAPSE_K_PER_M * TROPOPAUSE_M)


def isa_pressure_pa(alt_ft) -> np.ndarray:
    h = np.asarray(alt_ft, dtype=float) * FT_TO_M
    t11 = T0_K - LAPSE_K_PER_M * TROPOPAUSE_M
    p11 = P0_PA * (t11 / T0_K) ** (G_M_S2 / (R_J_PER_KG_K * LAPSE_K_PER_M))
    tropo = P0_PA * (np.maximum(T0_K - LAPSE_K_PER_M * h, 1.0) / T0_K) ** (G_M_S2 / (R_J_PER_KG_K * LAPSE_K_PER_M))
    strato = p11 * np.exp(-G_M_S2 * (h - TROPOPAUSE_M) / (R_J_PER_KG_K * t11))
    return np.where(h < TROPOPAUSE_M, tropo, strato)


def isa_density_kg_m3(alt_ft) -> np.ndarray:
    """Air density at pressure altitude ``alt_ft`` (1.225 kg/m^3 at sea level)."""
    return isa_pressure_pa(alt_ft) / (R_J_PER_KG_K * isa_temperature_k(alt_ft))
