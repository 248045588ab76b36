"""Shared fixtures: the nine paper meshes are built once per session."""

from __future__ import annotations

import pytest

from qfp_graph import PAPER_ROUTES


@pytest.fixture(scope="session", autouse=True)
def jobs_dir(tmp_path_factory):
    """Device job records of every test (the README's examples included) go to a temporary folder,
    never to ~/.qfp/jobs."""
    mp = pytest.MonkeyPatch()
    path = tmp_path_factory.mktemp("qfp-jobs")
    mp.setenv("QFP_JOBS_DIR", str(path))
    yield path
    mp.undo()


@pytest.fixture(scope="session")
def paper_meshes():
    """{route name: FlightMesh} for the paper's nine routes (p = 5, its midpoints, seed 0)."""
    return {r.name: r.mesh(perturbations=5, seed=0) for r in PAPER_ROUTES}


@pytest.fixture(scope="session")
def nyc_chicago(paper_meshes):
    return paper_meshes["New York - Chicago"]


@pytest.fixture(scope="session")
def t_cnot_rows():
    """The T / CNOT table's rows (qfp's lowerings and Qiskit O3, N = 4 ... 256), computed once: the
    README check and the no-behaviour-change check both read them (about 30 s, Qiskit's O3 at N = 256)."""
    from qfp_app.count_table import count_rows

    return count_rows((4, 8, 16, 32, 64, 128, 256), levels=(3,))
