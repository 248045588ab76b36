"""The 3-D mesh page: figure structure in Python, then the real page in headless Chromium."""

import re
from pathlib import Path

import numpy as np
import pytest

from qfp_app.browser import chromium_path, dump_dom, screenshot
from qfp_app.mesh_page import route_paths, write_mesh_html, write_mesh_page
from qfp_graph import JetStreamWind, shortest_path, synthetic_mesh
from qfp_graph.viz import mesh_figure
from qfp_quantum import QuantumMinFinder

from .images import assert_drawn, pixel_change

TURN = """<script>
window.addEventListener('load', function () {
  var gd = document.getElementById('qfp-mesh');
  Plotly.relayout(gd, {'scene.camera.eye': {x: -1.9, y: 0.4, z: 0.5}}).then(function () {
    document.body.setAttribute('data-turned', JSON.stringify(gd._fullLayout.scene.camera.eye));
  });
});
</script>
</body>"""


def _legend(dom: str) -> list[str]:
    return re.findall(r'class="legendtext"[^>]*>([^<]*)<', dom)


def _turned_copy(page: Path, dest: Path) -> Path:
    dest.write_text(page.read_text().replace("</body>", TURN, 1))
    return dest


def test_figure_traces(nyc_chicago):
    paths = route_paths(nyc_chicago, QuantumMinFinder(seed=0))
    fig = mesh_figure(nyc_chicago, paths, wind=JetStreamWind())
    names = [t.name for t in fig.data]
    assert names == ["edges (732)", "nodes (128)", "original route", "classical Dijkstra", "quantum Dijkstra",
                     "wind (m/s)"]
    edges = fig.data[0]
    assert np.isnan(np.asarray(edges.x, dtype=float)[2::3]).all() and len(edges.x) == 3 * 732  # one trace, NaN gaps
    z = np.asarray(fig.data[1].z)
    assert z.max() == pytest.approx(nyc_chicago.positions[:, 2].max() / 1000)  # kft
    assert "tentative fuel" in fig.data[1].text[5] and "layer" in fig.data[1].text[5]
    assert np.array_equal(paths["quantum Dijkstra"], shortest_path(nyc_chicago, "heap").path)


def test_large_mesh_edges_are_sampled():
    fig = mesh_figure(synthetic_mesh(60, 64), max_edges=10_000)
    assert fig.data[0].name == "edges (sample of 10,000 / 233,600)" and len(fig.data[0].x) == 30_000


def test_page_is_self_contained(tmp_path, nyc_chicago):
    page = write_mesh_html(mesh_figure(nyc_chicago), tmp_path / "m.html")
    text = page.read_text()
    assert not re.search(r"<script[^>]+src=", text)  # nothing fetched: plotly.js is inline
    assert "Plotly.newPlot" in text and len(text) > 3_000_000  # plotly.js embedded


def test_chromium_is_installed():
    assert Path(chromium_path()).exists(), ".ci/run installs Debian's chromium"


def test_demo_route_page_in_browser(tmp_path, nyc_chicago):
    page = write_mesh_page(nyc_chicago, tmp_path / "mesh.html", wind=JetStreamWind(),
                           min_finder=QuantumMinFinder(seed=0))[0]
    dom = dump_dom(page)
    assert _legend(dom) == ["edges (732)", "nodes (128)", "original route", "classical Dijkstra",
                            "quantum Dijkstra", "wind (m/s)"]
    assert "gl-container" in dom  # the WebGL scene was created
    shot = screenshot(page, tmp_path / "mesh.png")
    assert_drawn(shot, size=(800, 1280), min_colors=200, min_ink=0.05)
    turned = _turned_copy(page, tmp_path / "turned.html")
    dom2 = dump_dom(turned)
    assert 'data-turned="{&quot;x&quot;:-1.9' in dom2 or 'data-turned=\'{"x":-1.9' in dom2
    shot2 = screenshot(turned, tmp_path / "turned.png")
    assert_drawn(shot2, size=(800, 1280), min_colors=200, min_ink=0.05)
    # The camera turned: a large part of the picture moved (a re-render of the same view moves none).
    assert pixel_change(shot, shot2) > 0.05
    assert pixel_change(shot, screenshot(page, tmp_path / "again.png")) < 0.01


def test_64x1000_page_opens_and_turns(tmp_path):
    mesh = synthetic_mesh(1000, 64)
    page = write_mesh_html(mesh_figure(mesh, {"least-fuel path": shortest_path(mesh, "dag").path}), tmp_path / "big.html")
    dom = dump_dom(_turned_copy(page, tmp_path / "big_turned.html"), budget_ms=40_000, timeout_s=300)
    assert _legend(dom) == ["edges (sample of 150,000 / 4,083,840)", "nodes (63,874)", "least-fuel path"]
    assert "data-turned=" in dom
