"""Unit conversions and physical constants, each defined once: units from ``scipy.constants``
(CODATA / exact SI definitions), the atmosphere's constants from OpenAP's ``aero`` module."""

from __future__ import annotations

from scipy import constants as _c

FT_TO_M = _c.foot  # 0.3048 m, exact
NM_TO_M = _c.nautical_mile  # 1852 m, exact
KT_TO_MS = _c.knot  # 1852 / 3600 m/s
MPH_TO_MS = _c.mile / _c.hour  # 0.44704 m/s
LB_TO_KG = _c.pound  # 0.45359237 kg, exact
LBF_TO_N = _c.pound_force  # 4.4482216152605 N
HOUR_S = _c.hour
G_M_S2 = _c.g  # standard gravity 9.80665 m/s^2 (also ISA's g0)
#: A320 service ceiling (Airbus, A320 Aircraft Characteristics): the highest cruise level, waypoint,
#: mesh node and observed altitude qfp allows.
A320_CEILING_FT = 41_000.0
