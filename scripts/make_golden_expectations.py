#!/usr/bin/env python3
"""Writes the expectations of the golden traces from bvhsim's own answers.

Run it after a deliberate change of the model or the trace format, and review the diff: the
golden tests (tests/traces/golden_test.cpp) compare against these files.

Reads:  every DIR/NAME.trace (DIR: --golden-dir, by default traces/golden of this checkout),
        through `BVHSIM trace info --json` and `BVHSIM trace replay --timing --gpu-scale 1
        --json` (the default timing model on the full GPU: the trace's dispatches as one frame).
Writes: DIR/NAME.expected.json for each trace, written whole: the fingerprint, rays,
        instructions, rays by type and the timing counters; prints each file name written.
"""
import json
import pathlib
import subprocess
import sys

from atomic_output import checked_main, write_json
from script_cli import input_error, one_line, parser

KEEP_TIMING = ("rays", "waves", "cycles", "ra", "simt_efficiency", "instructions", "fetches")
GOLDEN_DIR = pathlib.Path(__file__).resolve().parent.parent / "traces" / "golden"


class BvhsimFailed(Exception):
    """bvhsim could not be run or did not answer."""


def run(bvhsim, *args):
    """bvhsim's JSON answer to ARGS; BvhsimFailed with its error line when it fails."""
    try:
        done = subprocess.run([bvhsim, *args], capture_output=True, text=True)
    except OSError as error:
        raise BvhsimFailed(f"cannot run {bvhsim}: {error.strerror}") from None
    if done.returncode != 0:
        why = f": {one_line(done.stderr)}" if done.stderr.strip() else ""
        raise BvhsimFailed(f"bvhsim {' '.join(args[:2])} failed (exit status {done.returncode})"
                           + why)
    return json.loads(done.stdout)


def expectations(bvhsim, trace):
    """The expected answers of one trace."""
    info = run(bvhsim, "trace", "info", str(trace), "--json")
    replay = run(bvhsim, "trace", "replay", str(trace), "--timing", "--gpu-scale", "1", "--json")
    timing = {key: replay["timing"][key] for key in KEEP_TIMING}
    timing["cache"] = {level: replay["timing"]["cache"][level] for level in ("l0", "l1", "l2")}
    return {"fingerprint": info["fingerprint"], "rays": info["rays"],
            "instructions": info["instructions"], "by_ray_type": info["by_ray_type"],
            "timing": timing}


def main():
    cli = parser(__doc__)
    cli.add_argument("bvhsim", metavar="BVHSIM_EXECUTABLE",
                     help="the bvhsim executable (e.g. build/tools/bvhsim)")
    cli.add_argument("--golden-dir", type=pathlib.Path, default=GOLDEN_DIR, metavar="DIR",
                     help="the folder of the golden traces (default: traces/golden)")
    args = cli.parse_args()
    traces = sorted(args.golden_dir.glob("*.trace"))
    if not traces:
        cli.error(f"--golden-dir: no .trace file in {args.golden_dir}")
    for trace in traces:
        try:
            expected = expectations(args.bvhsim, trace)
            path = trace.with_suffix(".expected.json")
            write_json(path, expected)
        except (BvhsimFailed, OSError, ValueError, KeyError, TypeError) as error:
            return input_error(cli.prog, error, trace.name)
        print(f"wrote {path.name}")
    return 0


if __name__ == "__main__":
    sys.exit(checked_main(main, "make_golden_expectations.py"))
