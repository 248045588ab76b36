"""The noise studies: validation of the emulator, noise tolerance of quantum Dijkstra, shots x
iterations. Their quick modes run here; the committed full runs (results/*.json) are what the README
shows, and cells of each are recomputed here and must match."""

from __future__ import annotations

import math
import runpy
from concurrent.futures import ProcessPoolExecutor

import pytest
from hypothesis import given
from hypothesis import strategies as st

from qfp_app import emulator_validation as ev
from qfp_app import noise_tolerance as nt
from qfp_app import shots_iterations as si
from qfp_app.readme import SECTIONS, load_results, sections
from tests.test_readme import README


def test_noise_tolerance_quick_sweep_is_the_same_serially_and_on_a_pool(tmp_path):
    grid = nt.grid(quick=True)
    rows = nt.sweep(grid, tmp_path / "serial")
    with ProcessPoolExecutor(2) as pool:
        assert nt.sweep(grid, tmp_path / "pool", pool) == rows
    assert rows == [nt.run_cell(c["route"], c["level"], c["seed"]) for c in grid.cells()]  # rows as the cells give
    assert all(r["regret_kg"] >= -1e-6 and (r["regret_kg"] > 1e-6 or r["optimal"]) for r in rows)
    summ = {s["level"]: s for s in nt.summarize(rows)}
    # a noisier machine needs more calls to reach each minimum; a depolarized one needs the most
    assert summ[nt.IDEAL]["calls_to_best_per_min"] < summ["0.01"]["calls_to_best_per_min"] \
        < summ[nt.DEPOLARIZED]["calls_to_best_per_min"]
    assert all(0 <= s["optimal_lo"] <= s["optimal"] <= s["optimal_hi"] <= 1 for s in summ.values())


@given(st.floats(1e-6, 0.999999))
def test_shots_needed_is_the_least_count_that_reaches_99_percent(p):
    s = si.shots_needed(p)
    assert (1 - p) ** s <= 0.01 + 1e-12
    assert s == 1 or (1 - p) ** (s - 1) > 0.01 - 1e-12


def test_shots_iterations_quick_study_and_its_limits():
    rows = si.study((16,), (nt.IDEAL, 1e-3), profiles=["superconducting"])
    ideal = [r for r in rows if r["level"] == nt.IDEAL]
    noisy = [r for r in rows if r["level"] == "0.001"]
    assert [r["iterations"] for r in ideal] == list(range(5))
    assert all(n["p_success"] < i["p_success"] for i, n in zip(ideal, noisy) if i["iterations"] > 0)
    assert si.shots_needed(0.0) == math.inf and si.shots_needed(1.0) == 1.0
    b = si.best(rows)
    assert all(r["wall_s"] <= r["wall_s_random"] for r in b)


def test_shots_iterations_through_the_sweep_runner_draws_what_the_loop_draws(tmp_path):
    """One cell per N, each replaying the rng's draws for the sizes before it: the same rows."""
    kw = {"levels": (nt.IDEAL, 1e-2), "profiles": ["trapped_ion"], "seed": 3}
    assert si.study((16, 32, 64), out_dir=tmp_path, **kw) == si.study((16, 32, 64), **kw)
    with pytest.raises(ValueError, match="not one of the study's sizes"):
        si.size_cell(8, [16, 32], ["ideal"], ["trapped_ion"])


def test_bad_inputs_of_the_studies():
    with pytest.raises(ValueError, match="unknown noise kind 'thermal'"):
        ev.noise_preset(1e-3, "thermal")
    main = runpy.run_path(str(README.parent / "scripts" / "noise_tolerance.py"))["main"]
    with pytest.raises(SystemExit):
        main(["--seeds", "1"])


# ---------------------------------------------------------------- the committed full runs
@pytest.mark.parametrize("name", ["noisy-emulator", "noise-tolerance", "shots-iterations"])
def test_readme_tables_are_the_committed_results(name):
    assert sections(README.read_text())[name] == SECTIONS[name]()


def test_committed_validation_rows_recompute_and_hold_the_tolerance():
    data = load_results("emulator_validation")
    rows, grid = data["rows"], ev.cases(quick=False, seed=0)
    assert len(rows) == len(grid)
    assert max(r["tv"] for r in rows if r["n_values"] <= ev.MAX_VALIDATED_VALUES) <= ev.TOLERANCE
    cheap = [i for i, c in enumerate(grid) if c["n_values"] <= 8 and c["oracle"] == "marked"][::7]
    for i in cheap:
        again = ev.run_case(grid[i])
        for key in ("tv", "tv_global_depolarizing", "p_marked_aer", "p_marked_emulator"):
            assert again[key] == pytest.approx(rows[i][key], abs=1e-9), (grid[i], key)


def test_committed_noise_tolerance_cells_recompute():
    data = load_results("noise_tolerance")
    some = [r for r in data["rows"] if r["route"] == "Philadelphia - Boston" and r["seed"] < 2]
    assert some
    for r in some:
        level = r["level"] if r["level"] in (nt.IDEAL, nt.DEPOLARIZED) else float(r["level"])
        assert nt.run_cell(r["route"], level, r["seed"]) == r


def test_committed_shots_iterations_rows_recompute():
    data = load_results("shots_iterations")
    stored = [r for r in data["rows"] if r["n_values"] == 16]
    levels = list(dict.fromkeys(r["level"] for r in stored))
    again = si.study((16,), [lv if lv == nt.IDEAL else float(lv) for lv in levels])
    assert len(again) == len(stored)
    for a, b in zip(again, stored):
        assert a.keys() == b.keys()
        for k in a:
            assert a[k] == pytest.approx(b[k], rel=1e-9) if isinstance(a[k], float) else a[k] == b[k], k
