"""Benchmark fixtures: meshes and their peers' graph objects are built once per session."""

from __future__ import annotations

import pytest

from qfp_graph import PAPER_ROUTES, synthetic_mesh


@pytest.fixture(scope="session")
def paper_meshes_by_slug():
    """{slug: FlightMesh} of the nine paper routes (p = 5, the paper's midpoints, seed 0)."""
    return {_slug(r.name): r.mesh(seed=0) for r in PAPER_ROUTES}


def _slug(name: str) -> str:
    return name.lower().replace(".", "").replace(" - ", "_").replace(" ", "_")


@pytest.fixture(scope="session")
def paris_beijing(paper_meshes_by_slug):
    return paper_meshes_by_slug["paris_beijing"]


@pytest.fixture(scope="session")
def mesh_64x1000():
    """64 nodes in each of 998 intermediate layers: V = 63 874, E = 4 083 840."""
    return synthetic_mesh(1000, 64)
