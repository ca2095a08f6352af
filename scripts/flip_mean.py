#!/usr/bin/env python3
"""Mean FLIP (NVIDIA flip-evaluator, 67 pixels per degree) of test images against a reference.

Usage: flip_mean.py REF.png TEST.png [TEST2.png ...] [--map-dir DIR] [--hdr]
       flip_mean.py --jobs JSON
LDR-FLIP of sRGB PNGs by default; with --hdr, HDR-FLIP of linear EXRs (flip-evaluator's own
exposure range and its default tone mapper). Prints one JSON object: {"flip_mean": [m1, ...]}
(or {"error": "..."}) on stdout. With --map-dir, writes each FLIP error map (magma colour map)
as DIR/flip_<test file name>. --jobs takes a JSON list of {"reference", "tests", "hdr",
"map_dir"} and prints {"jobs": [{"flip_mean": [...]}, ...]}: several comparisons for one
Python start. Called by `bvhsim render` / `bvhsim sweep`; no simulator logic here.
"""
import argparse
import json
import os
import sys


def evaluate(flip, imsave, reference, tests, hdr, map_dir):
    means = []
    for test in tests:
        error_map, mean, _ = flip.evaluate(reference, test, "HDR" if hdr else "LDR")
        means.append(float(mean))
        if map_dir:
            imsave(os.path.join(map_dir, "flip_" + os.path.basename(test)), error_map.clip(0.0, 1.0))
    return means


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("reference", nargs="?")
    parser.add_argument("tests", nargs="*")
    parser.add_argument("--map-dir", default="")
    parser.add_argument("--hdr", action="store_true", help="HDR-FLIP of linear EXR files")
    parser.add_argument("--jobs", help="a JSON list of comparisons")
    args = parser.parse_args()
    if args.jobs is None and (args.reference is None or not args.tests):
        parser.error("give REF TEST [TEST ...] or --jobs")
    try:
        import flip_evaluator as flip
        import matplotlib.image
    except ImportError as error:
        print(json.dumps({"error": f"python package missing: {error.name}"}))
        return 1
    imsave = matplotlib.image.imsave
    if args.jobs is None:
        print(json.dumps({"flip_mean": evaluate(flip, imsave, args.reference, args.tests, args.hdr, args.map_dir)}))
        return 0
    jobs = json.loads(args.jobs)
    answers = [{"flip_mean": evaluate(flip, imsave, job["reference"], job["tests"], bool(job.get("hdr")),
                                      job.get("map_dir", ""))} for job in jobs]
    print(json.dumps({"jobs": answers}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
