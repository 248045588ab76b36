#!/usr/bin/env python3
"""Regenerate the README's deterministic tables from the code (or, with --check, say which differ).

Usage: .venv/bin/python scripts/update_readme.py [--check] [--only NAME ...]
"""

from __future__ import annotations

import argparse
from pathlib import Path

from rich.progress import Progress

from qfp_app.readme import SECTIONS, replace, sections

README = Path(__file__).resolve().parents[1] / "README.md"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true", help="change nothing; exit 1 if a table is out of date")
    ap.add_argument("--only", nargs="*", choices=sorted(SECTIONS), default=sorted(SECTIONS))
    args = ap.parse_args(argv)
    text = README.read_text()
    new = {}
    with Progress() as bar:
        task = bar.add_task("README tables", total=len(args.only))
        for name in args.only:
            new[name] = SECTIONS[name]()
            bar.advance(task)
    stale = [n for n in args.only if sections(text).get(n) != new[n]]
    if args.check:
        print("out of date: " + ", ".join(stale) if stale else "README tables are up to date")
        return 1 if stale else 0
    README.write_text(replace(text, new))
    print("updated: " + (", ".join(stale) or "nothing (already up to date)"))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
