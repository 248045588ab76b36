"""The README's deterministic tables, generated from the code: ``scripts/update_readme.py`` writes them
between ``<!-- generated:NAME -->`` and ``<!-- end:NAME -->`` markers, and a test checks the README's
copy against what the code computes now."""

from __future__ import annotations

import json
import re
from collections.abc import Callable
from pathlib import Path

from qfp_graph import PAPER_ROUTES

from . import (
    baselines,
    crossover,
    emulator_validation,
    env_speed,
    learning_curves,
    noise_tolerance,
    packing_study,
    quito,
    quito_device,
    sdk_sweep,
    shots_iterations,
)
from .count_table import count_rows, markdown, qroam_markdown, qroam_rows
from .records import made_by
from .reproduce import run_routes, table3_markdown
from .tables import paper_route_rows, routes_markdown

_BLOCK = re.compile(r"(<!-- generated:(?P<name>[\w-]+) [^>]*-->\n)(?P<body>.*?)(<!-- end:(?P=name) -->)", re.S)

#: section name -> the function that makes its Markdown (slow ones: Qiskit O3 at N = 256, nine routes)
SECTIONS: dict[str, Callable[[], str]] = {
    "paper-routes": lambda: routes_markdown(paper_route_rows(seed=0)),
    "t-cnot": lambda: markdown(count_rows(levels=(3,))),
    "qroam": lambda: qroam_markdown(qroam_rows()),
    "table3": lambda: table3_markdown(run_routes(PAPER_ROUTES, seed=0)),
    "braket-cost": lambda: quito_device.braket_cost_markdown(quito_device.braket_cost_rows()),
    "quito": lambda: _quito(quito.run_quito((1, 2, 3), shots=4000, seed=0, bootstrap=100)),
    # from the committed full runs (minutes to hours): the tests recompute cells of each and compare
    "noisy-emulator": lambda: _from_results("emulator_validation", lambda rows, d: emulator_validation.markdown(rows)),
    "noise-tolerance": lambda: _from_results("noise_tolerance",
                                             lambda rows, d: noise_tolerance.markdown(rows, d["published_p2"])),
    "shots-iterations": lambda: _from_results("shots_iterations", _shots),
    "crossover": lambda: _from_results("crossover", lambda rows, d: crossover.markdown(d)),
    "sdk-sweep": lambda: sdk_sweep.summary_markdown(load_results("compare")),
    "baselines": lambda: baselines.markdown(load_results("baselines")),
    "env-speed": lambda: env_speed.markdown(load_results("env_speed")),
    "learning-curves": lambda: learning_curves.markdown(load_results("learning_curves")),
    "packing": lambda: _from_results("packing", lambda rows, d: packing_study.markdown(rows) + "\n"
                                     + packing_study.packed_markdown(d["packed"])),
}
RESULTS = Path(__file__).resolve().parents[1] / "results"


def load_results(name: str) -> dict:
    """A committed result file: results/NAME.json (command, provenance, rows, ...)."""
    return json.loads((RESULTS / f"{name}.json").read_text())


def _from_results(name: str, render) -> str:
    data = load_results(name)
    text = render(data["rows"], data)
    return text + f"\n{made_by(data)}\n"


def _shots(rows: list[dict], data: dict) -> str:
    return shots_iterations.markdown(rows) + "\n" + "".join(f"- {line}\n" for line in shots_iterations.findings(rows))


def _quito(rows: list[dict]) -> str:
    return quito.quito_markdown(rows) + "\n" + "".join(f"- {line}\n" for line in quito.findings(rows))


def sections(text: str) -> dict[str, str]:
    """{name: body} of every generated block in ``text``."""
    return {m["name"]: m["body"] for m in _BLOCK.finditer(text)}


def replace(text: str, new: dict[str, str]) -> str:
    """``text`` with each named block's body replaced; an unknown name is an error."""
    missing = set(new) - set(sections(text))
    if missing:
        raise KeyError(f"README has no generated block(s) {sorted(missing)}")
    return _BLOCK.sub(lambda m: m.group(1) + new.get(m["name"], m["body"]) + m.group(4), text)
