#!/usr/bin/env python3
"""Copies of the 4-, 5- and 8-qubit Grover circuits that fit on Eagle, Heron and an Osprey-size
heavy-hex at once, exactly (VF2 placements + milp set packing), with and without an idle gap, and
the 4-qubit copies run under each device's calibration noise.

Writes packing.{csv,json,png} under --out (default results/) and prints the README table.
--quick: Eagle and N = 16 only.

Usage: .venv/bin/python scripts/pack_devices.py [--quick] [--out DIR]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from rich.progress import Progress

from qfp_app import packing_study as ps


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--out", type=Path, default=Path("results"))
    args = ap.parse_args(argv)
    sizes, devices = ((16,), list(ps.DEVICES)[:1]) if args.quick else (ps.SIZES, list(ps.DEVICES))
    with Progress() as bar:
        task = bar.add_task("packing", total=len(sizes) * len(devices) * 2)
        rows = ps.study(sizes, devices, progress=lambda: bar.advance(task))
    packed = [ps.packed_execution(b) for b in ([] if args.quick else [b for b in ps.DEVICES.values() if b])]
    command = "scripts/pack_devices.py" + (" --quick" if args.quick else "")
    for path in ps.write(rows, args.out, command, packed):
        print(f"wrote {path}")
    print(ps.markdown(rows))
    if packed:
        print(ps.packed_markdown(packed))
    return 0


if __name__ == "__main__":
    sys.exit(main())
