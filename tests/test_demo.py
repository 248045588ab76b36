import csv

from qfp_app.demo import main
from qfp_app.tables import paper_route_rows, routes_markdown

from .images import assert_drawn


def test_demo_writes_outputs(tmp_path, capsys):
    assert main(["--out", str(tmp_path)]) == 0
    rows = list(csv.DictReader(open(tmp_path / "demo_solvers.csv")))
    assert {r["method"] for r in rows} == {"array", "heap", "dag", "minfinder"}
    assert {r["fuel_model"] for r in rows} == {"paper", "openap"}
    for model in ("paper", "openap"):
        costs = {float(r["fuel_kg"]) for r in rows if r["fuel_model"] == model}
        assert len({round(c, 6) for c in costs}) == 1  # every method finds the same fuel
    assert_drawn(tmp_path / "demo_mesh.png", size=(605, 990), min_colors=100, min_ink=0.1)
    assert_drawn(tmp_path / "mesh_screenshot.png", size=(800, 1280), min_colors=200, min_ink=0.05)
    assert "Plotly.newPlot" in (tmp_path / "mesh.html").read_text()
    assert "New York - Chicago" in capsys.readouterr().out


def test_routes_table_marks_the_swapped_rows():
    md = routes_markdown(paper_route_rows())
    lines = [line for line in md.splitlines() if line.startswith("| ") and "Route" not in line]
    assert len(lines) == 9
    flagged = [line for line in lines if "formula's value for" in line]
    assert len(flagged) == 4
    assert any("New York - Chicago" in line and "Los Angeles - Denver (L=26)" in line for line in flagged)
