"""qfp_app: the application layer that joins qfp_graph, qfp_quantum and qfp_env for people: the demo,
the paper's tables, the SDK sweep, count tables, scaling study, mesh pages and plots, and the CSV / JSON
writers. Nothing below it imports it (import-linter checks this in ./scripts/test).

It needs the ``viz`` and ``quantum`` extras (``pip install 'qfp[all]'``); a missing one is named here."""

from importlib.util import find_spec as _find_spec

_NEEDS = {"rich": "viz", "matplotlib": "viz", "plotly": "viz", "cirq": "quantum", "qiskit": "quantum",
          "braket": "quantum", "qdk": "quantum"}


def _installed(module: str) -> bool:
    try:
        return _find_spec(module) is not None
    except ValueError:  # in sys.modules as None: imports of it are blocked
        return False


_missing = sorted({extra for module, extra in _NEEDS.items() if not _installed(module)})
if _missing:
    raise ImportError(f"qfp_app needs the extras {_missing}: pip install 'qfp[{','.join(_missing)}]' "
                      "(or 'qfp[all]')")
