#!/usr/bin/env python3
"""Writes traces/golden/NAME.expected.json for each golden trace from bvhsim's own answers
(`trace info --json` and `trace replay --timing --json` with the default timing model). Run it
after a deliberate change of the model or the format, and review the diff: the golden tests
compare against these files. Usage: make_golden_expectations.py BVHSIM_EXECUTABLE"""
import json
import pathlib
import subprocess
import sys

KEEP_TIMING = ("rays", "waves", "cycles", "ra", "simt_efficiency", "instructions", "fetches")


def run(bvhsim, *args):
    return json.loads(subprocess.run([bvhsim, *args], check=True, capture_output=True, text=True).stdout)


def main(bvhsim):
    golden = pathlib.Path(__file__).resolve().parent.parent / "traces" / "golden"
    for trace in sorted(golden.glob("*.trace")):
        info = run(bvhsim, "trace", "info", str(trace), "--json")
        replay = run(bvhsim, "trace", "replay", str(trace), "--timing", "--json")
        timing = {key: replay["timing"][key] for key in KEEP_TIMING}
        timing["cache"] = {level: replay["timing"]["cache"][level] for level in ("l0", "l1", "l2")}
        expected = {"fingerprint": info["fingerprint"], "rays": info["rays"], "instructions": info["instructions"],
                    "by_ray_type": info["by_ray_type"], "timing": timing}
        path = trace.with_suffix(".expected.json")
        path.write_text(json.dumps(expected, indent=2) + "\n")
        print(f"wrote {path.name}")


if __name__ == "__main__":
    main(sys.argv[1])
