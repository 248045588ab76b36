"""The ``qfp`` command: ``qfp jobs list | status ID | fetch ID`` for device job records (written by
``qfp_quantum.devices.submit``), in this process or any later one.

Usage: qfp jobs list [--jobs-dir DIR]; qfp jobs status ID; qfp jobs fetch ID [--timeout S]
"""

from __future__ import annotations

import argparse
import json
import sys

from qfp_quantum import devices


def _parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="qfp", description="qfp device jobs")
    sub = ap.add_subparsers(dest="group", required=True)
    jobs = sub.add_parser("jobs", help="device job records").add_subparsers(dest="action", required=True)
    for name in ("list", "status", "fetch"):
        p = jobs.add_parser(name)
        p.add_argument("--jobs-dir", default=None, help="folder of records (default $QFP_JOBS_DIR or ~/.qfp/jobs)")
        if name != "list":
            p.add_argument("id", help="record id or path")
        if name == "fetch":
            p.add_argument("--timeout", type=float, default=None, help="seconds to wait (default: until done)")
    return ap


def main(argv=None) -> int:
    args = _parser().parse_args(argv)
    try:
        if args.action == "list":
            for r in devices.list_records(args.jobs_dir):
                print(f"{r.id}  {r.backend}  {r.state}  {len(r.circuits)} circuits x {r.shots} shots  {r.submitted_at}")
        elif args.action == "status":
            print(devices.job_status(args.id, jobs_dir=args.jobs_dir))
        else:
            counts = devices.fetch(args.id, timeout_s=args.timeout, jobs_dir=args.jobs_dir)
            print(json.dumps([{str(k): v for k, v in sorted(c.items())} for c in counts]))
    except devices.DeviceError as exc:
        print(f"qfp: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
