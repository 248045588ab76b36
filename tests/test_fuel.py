import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from qfp_graph import (
    FuelModelError,
    JetStreamWind,
    OpenAPModel,
    PaperCruiseModel,
    UniformWind,
    leg_fuel_kg,
)
from qfp_graph.atmosphere import isa_density_kg_m3
from qfp_graph.fuel import A320_TAS_MS, DEFAULT_MASS_KG, edge_fuel_kg
from qfp_graph.geo import M_PER_DEG_LAT
from qfp_graph.units import FT_TO_M
from qfp_graph.wind import ground_speed_ms

OPENAP = OpenAPModel()
CRUISE = dict(tas_ms=A320_TAS_MS, gamma_rad=0.0)


#: ICAO Doc 7488 (Manual of the ICAO Standard Atmosphere) density, kg/m^3, at geopotential altitude m.
ICAO_DENSITY = {0: 1.2250, 5_000: 0.73612, 10_000: 0.41271, 11_000: 0.36392, 12_000: 0.31083}


def test_isa_against_icao_table_and_openap():
    """qfp's ISA is within 2e-5 of ICAO's table; OpenAP's aero.density (rounded constants) is 1e-4 to
    3e-4 off at cruise levels, which is why qfp keeps its own (it would move every fuel weight)."""
    import openap.aero

    h_m = np.array(list(ICAO_DENSITY), dtype=float)
    table = np.array(list(ICAO_DENSITY.values()))
    np.testing.assert_allclose(isa_density_kg_m3(h_m / FT_TO_M), table, rtol=2e-5)
    openap_err = np.abs(openap.aero.density(h_m[1:]) / table[1:] - 1)
    assert np.all(openap_err > 1e-4)


@pytest.mark.parametrize("alt_ft", [30_000, 33_000, 35_000, 37_000])
def test_models_agree_at_cruise(alt_ft):
    """With induced drag added the paper model burns 14-16 % less than OpenAP at FL300-FL370 (within
    the 20 % the docstring states); as printed in the paper (clean drag only) it burns 47-58 %."""
    ref = OPENAP.fuel_flow_kg_s(mass_kg=DEFAULT_MASS_KG, alt_ft=alt_ft, **CRUISE)
    full = PaperCruiseModel(induced_drag=True).fuel_flow_kg_s(mass_kg=DEFAULT_MASS_KG, alt_ft=alt_ft, **CRUISE)
    clean = PaperCruiseModel().fuel_flow_kg_s(mass_kg=DEFAULT_MASS_KG, alt_ft=alt_ft, **CRUISE)
    assert -0.20 <= full / ref - 1 <= -0.10
    assert 0.45 <= clean / ref <= 0.60
    # Plausible A320 cruise burn: 2000-3200 kg/h.
    assert 2000 <= ref * 3600 <= 3200


@pytest.mark.parametrize("model", [PaperCruiseModel(), PaperCruiseModel(induced_drag=True), OPENAP], ids=repr)
@given(d1=st.floats(20e3, 400e3), scale=st.floats(1.05, 3.0), alt=st.floats(20_000, 39_000))
@settings(max_examples=20, deadline=None)
def test_fuel_grows_with_distance(model, d1, scale, alt):
    start = np.array([[40.0, -80.0, alt]])
    dlon = lambda d: d / (M_PER_DEG_LAT * np.cos(np.radians(40.0)))  # noqa: E731
    f1 = leg_fuel_kg(start, np.array([[40.0, -80.0 + dlon(d1), alt]]), model)
    f2 = leg_fuel_kg(start, np.array([[40.0, -80.0 + dlon(d1 * scale), alt]]), model)
    assert f2[0] > f1[0] > 0


def test_fuel_grows_with_mass_when_climbing_and_for_openap():
    a, b = np.array([[40.0, -80.0, 20_000]]), np.array([[40.0, -79.0, 24_000]])
    for model in (PaperCruiseModel(), PaperCruiseModel(induced_drag=True), OPENAP):
        light = leg_fuel_kg(a, b, model, mass_kg=60_000)[0]
        heavy = leg_fuel_kg(a, b, model, mass_kg=75_000)[0]
        assert heavy > light, model


@pytest.mark.parametrize("model", [PaperCruiseModel(), OPENAP], ids=repr)
def test_headwind_costs_more_than_tailwind(model):
    a, b = np.array([[40.0, -80.0, 35_000]]), np.array([[40.0, -78.0, 35_000]])  # eastbound
    calm = leg_fuel_kg(a, b, model)[0]
    tail = leg_fuel_kg(a, b, model, wind=UniformWind(30.0, 0.0))[0]
    head = leg_fuel_kg(a, b, model, wind=UniformWind(-30.0, 0.0))[0]
    assert tail < calm < head
    jet = leg_fuel_kg(a, b, model, wind=JetStreamWind())[0]
    assert jet < calm


def test_wind_triangle():
    # Pure crosswind of 30 m/s at TAS 223.5: GS = sqrt(223.5^2 - 30^2).
    gs = ground_speed_ms(223.5, 90.0, 0.0, 30.0)
    assert gs == pytest.approx(np.sqrt(223.5**2 - 30**2))
    assert UniformWind.from_direction(10.0, 270.0).u_east_ms > 0  # a west wind blows towards east
    with pytest.raises(FuelModelError, match="ground speed must stay > 0"):
        ground_speed_ms(100.0, 90.0, -150.0, 0.0)


def test_edge_fuel_on_mesh_is_positive(nyc_chicago):
    for model in ("paper", "openap"):
        w = edge_fuel_kg(nyc_chicago, model, wind=JetStreamWind())
        assert w.shape == (nyc_chicago.num_edges,) and np.all(w > 0)


@pytest.mark.parametrize(
    "kwargs,match",
    [
        ({"mass_kg": -1.0}, "mass_kg must be > 0"),
        ({"mass_kg": float("nan")}, "mass_kg must be finite"),
        ({"tas_ms": 0.0}, "tas_ms must be > 0"),
        ({"tas_ms": -5.0}, "tas_ms must be > 0"),
        ({"mass_kg": np.array([64_000.0, -1.0])}, "mass_kg must be > 0, got -1.0"),  # arrays: numpy's checks
        ({"tas_ms": np.array([np.inf])}, "tas_ms must be finite"),
    ],
)
@pytest.mark.parametrize("model", [PaperCruiseModel(), OPENAP], ids=repr)
def test_bad_inputs(model, kwargs, match):
    a, b = np.array([[40.0, -80.0, 35_000]]), np.array([[40.0, -78.0, 35_000]])
    with pytest.raises(FuelModelError, match=match):
        leg_fuel_kg(a, b, model, **kwargs)


def test_nan_position_and_unknown_model():
    with pytest.raises(FuelModelError, match="finite"):
        leg_fuel_kg(np.array([[np.nan, 0, 0]]), np.array([[1.0, 0, 0]]), PaperCruiseModel())
    with pytest.raises(FuelModelError, match="unknown fuel model 'boeing'"):
        from qfp_graph import fuel_model

        fuel_model("boeing")
    with pytest.raises(FuelModelError, match="finite"):
        UniformWind(float("nan"), 0.0)


def test_leg_fuel_broadcasts_one_start_to_many_ends_and_refuses_mismatches():
    model = PaperCruiseModel()
    start, ends = np.array([[40.0, -80.0, 35_000.0]]), np.array([[41.0, -80.0, 35_000.0], [42.0, -81.0, 36_000.0]])
    both = leg_fuel_kg(start, ends, model)
    assert both.shape == (2,) and all(both[i] == leg_fuel_kg(start, ends[i:i + 1], model)[0] for i in range(2))
    with pytest.raises(FuelModelError, match="must broadcast"):
        leg_fuel_kg(np.zeros((2, 3)), np.zeros((3, 3)), model)
