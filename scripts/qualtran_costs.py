#!/usr/bin/env python3
"""Qualtran's own costs of the bloqs equivalent to qfp's comparator oracle, recorded as test data.

Qualtran 0.7 pins cirq-core ~= 1.7 and numpy >= 2.3 through its dependencies; qfp's mitiq pins
cirq-core < 1.7 and numpy < 2.3, so Qualtran cannot share qfp's environment. Run this script in a
separate one (python -m venv /tmp/qualtran && /tmp/qualtran/bin/pip install qualtran==0.7.0 &&
/tmp/qualtran/bin/python scripts/qualtran_costs.py); it writes tests/data/qualtran_costs.json, which
tests/test_oracle_costs.py compares with qfp's cost formulas.

Per (L, b): QROM (unary iteration), QROAMClean with block size 1 (the same load) and its adjoint
(the measurement-based clean uncompute), and LessThanConstant(b, code) for several codes (and its
adjoint at code L / 4, the comparator's uncompute), each as
Qualtran's QECGatesCost (and_bloq, toffoli, t, measurement counts).
"""

from __future__ import annotations

import datetime
import json
import sys
from importlib import metadata
from pathlib import Path

import numpy as np

SIZES = ((4, 3), (8, 4), (16, 5), (32, 6), (64, 7), (100, 7), (128, 8), (256, 9), (1000, 10), (1024, 11))
OUT = Path(__file__).resolve().parents[1] / "tests" / "data" / "qualtran_costs.json"


def _cost(bloq) -> dict:
    from qualtran.resource_counting import QECGatesCost, get_cost_value

    c = get_cost_value(bloq, QECGatesCost())
    return {k: int(getattr(c, k)) for k in ("and_bloq", "toffoli", "t", "cswap", "measurement", "clifford")
            if hasattr(c, k)}


def main() -> int:
    from qualtran.bloqs.arithmetic.comparison import LessThanConstant
    from qualtran.bloqs.data_loading.qroam_clean import QROAMClean
    from qualtran.bloqs.data_loading.qrom import QROM

    rows = []
    for L, b in SIZES:
        data = np.arange(L) % (2**b - 1)
        clean = QROAMClean.build_from_data(data, target_bitsizes=(b,))
        row = {"L": L, "b": b, "qrom": _cost(QROM.build_from_data(data, target_bitsizes=(b,))),
               "qroam_clean_k1": _cost(clean.with_log_block_sizes((0,))),
               "qroam_clean_default": _cost(clean), "qroam_clean_default_block": int(clean.block_sizes[0]),
               "qroam_clean_adjoint": _cost(clean.adjoint()),
               "less_than_constant": {str(code): _cost(LessThanConstant(b, code))
                                      for code in sorted({1, 2, 3, (1 << (b - 1)) + 1, (1 << b) - 3, L // 4})},
               "less_than_constant_adjoint": _cost(LessThanConstant(b, L // 4).adjoint())}
        rows.append(row)
        print(L, b, row["qrom"], row["qroam_clean_adjoint"], file=sys.stderr)
    OUT.write_text(json.dumps({"qualtran": metadata.version("qualtran"), "cirq-core": metadata.version("cirq-core"),
                               "date_utc": datetime.datetime.now(datetime.UTC).strftime("%Y-%m-%d"),
                               "command": "scripts/qualtran_costs.py (in a venv with qualtran==0.7.0)",
                               "rows": rows}, indent=1))
    print(f"wrote {OUT}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
