"""qfp_graph.seeded_uniform: numpy's seeded uniform draws, value for value, without building Generators."""

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from qfp_graph import build_mesh, load_route
from qfp_graph.mesh import build_meshes
from qfp_graph.seeded_uniform import _seed_state, fast_seeds, uniform_rows

SEEDS = st.integers(0, 2**32 - 1)


@settings(max_examples=60, deadline=None)
@given(st.lists(SEEDS, min_size=1, max_size=8), st.integers(0, 400),
       st.floats(-1e6, 1e6, allow_nan=False), st.floats(1e-9, 1e6, allow_nan=False))
def test_rows_equal_numpys_default_rng(seeds, n, low, width):
    got = uniform_rows(np.array(seeds, dtype=np.uint64), low, low + width, n)
    want = np.stack([np.random.default_rng(s).uniform(low, low + width, n) for s in seeds])
    assert got.dtype == np.float64 and np.array_equal(got, want)


@settings(max_examples=60, deadline=None)
@given(SEEDS)
def test_seeding_gives_pcg64s_state(seed):
    s_hi, s_lo, inc_hi, inc_lo = _seed_state(np.uint64(seed))
    state = np.random.PCG64(seed).state["state"]
    assert (int(s_hi) << 64 | int(s_lo), int(inc_hi) << 64 | int(inc_lo)) == (state["state"], state["inc"])


def test_only_plain_32_bit_seeds_take_the_fast_path():
    assert fast_seeds([0, 7, np.int64(2**32 - 1)]).tolist() == [0, 7, 2**32 - 1]
    for other in ([True], [-1], [2**32], [None], [np.random.default_rng(0)], [1.0], [np.random.SeedSequence(1)]):
        assert fast_seeds(other) is None, other


def test_meshes_are_the_same_on_both_paths():
    """A big seed or a Generator goes through numpy's own Generator; the mesh from an equal
    stream is the same, so both paths agree value for value."""
    route = load_route("KPHL", "KBOS")
    fast = build_meshes(route, [3, 2**32 - 1], perturbations=4)
    slow = [build_mesh(route, perturbations=4, seed=np.random.default_rng(s)) for s in (3, 2**32 - 1)]
    for i, mesh in enumerate(slow):
        assert np.array_equal(fast.positions[i], mesh.positions) and np.array_equal(fast.weights[i], mesh.weights)
