#!/usr/bin/env python3
"""The paper's IBM Quito experiment (4-qubit Grover, N = 16, 1-3 iterations) on a quantum device,
through the vendors' own clients, with a dry run first and a job record that survives the process.

Default backend ibm:fake_quito: IBM Runtime's local testing mode on Quito's calibration (no account,
nothing leaves the machine). With an account: --backend ibm:<name> or braket:<ARN>, and --yes to
send. --no-wait submits and exits; --fetch ID (or `qfp jobs fetch ID`) resumes later.
Writes quito_device.{csv,json} under --out (default results/device).

Usage: .venv/bin/python scripts/quito_on_device.py [--backend B] [--shots 4000] [--seed 0] [--dry-run]
       [--yes] [--no-wait] [--fetch ID] [--jobs-dir DIR] [--out DIR]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from qfp_app import quito_device as qd
from qfp_quantum import devices


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--backend", default=qd.DEFAULT_BACKEND)
    ap.add_argument("--shots", type=int, default=4000)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--dry-run", action="store_true", help="print what would be sent, send nothing")
    ap.add_argument("--yes", action="store_true", help="confirm a submission to a real device")
    ap.add_argument("--no-wait", action="store_true", help="submit, print the record id, exit")
    ap.add_argument("--fetch", metavar="ID", help="resume: fetch the counts of an earlier submission")
    ap.add_argument("--jobs-dir", default=None)
    ap.add_argument("--out", type=Path, default=Path("results/device"))
    args = ap.parse_args(argv)
    try:
        if args.fetch:
            record = devices.load(args.fetch, args.jobs_dir)
        else:
            print(devices.dry_run(qd.quito_rounds(), args.backend, shots=args.shots, seed=args.seed))
            if args.dry_run:
                return 0
            record = qd.submit_quito(args.backend, shots=args.shots, seed=args.seed, confirm=args.yes,
                                     jobs_dir=args.jobs_dir)
            print(f"submitted: record {record.id} ({record.path}), job ids {record.job_ids}")
            if args.no_wait:
                print(f"resume with: qfp jobs fetch {record.id}  (or --fetch {record.id})")
                return 0
        counts = devices.fetch(record, timeout_s=None)
        table = qd.rows(devices.load(record.path), counts)
    except devices.ConfirmationRequired as exc:
        print(exc, file=sys.stderr)
        return 3
    except devices.DeviceError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    for r in table:
        print(f"{r['iterations']} iteration(s): P(marked) = {r['p_marked']:.4f} [{r['ci_low']:.4f}, {r['ci_high']:.4f}] "
              f"({r['shots']} shots, {r['two_qubit_gates']} two-qubit gates)")
    for path in qd.write(table, args.out, "scripts/quito_on_device.py " + " ".join(argv or sys.argv[1:])):
        print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
