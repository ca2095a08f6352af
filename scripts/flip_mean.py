#!/usr/bin/env python3
"""Mean FLIP (NVIDIA flip-evaluator, 67 pixels per degree) of test images against a reference.

Usage: flip_mean.py REF.png TEST.png [TEST2.png ...] [--map-dir DIR] [--hdr]
LDR-FLIP of sRGB PNGs by default; with --hdr, HDR-FLIP of linear EXRs (flip-evaluator's own
exposure range and its default tone mapper).
Prints one JSON object: {"flip_mean": [m1, m2, ...]} (or {"error": "..."}) on stdout. With
--map-dir, writes each FLIP error map (magma colour map) as DIR/flip_<test file name>.
Called by `bvhsim render` / `bvhsim sweep`; no simulator logic here.
"""
import argparse
import json
import os
import sys


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("reference")
    parser.add_argument("tests", nargs="+")
    parser.add_argument("--map-dir", default="")
    parser.add_argument("--hdr", action="store_true", help="HDR-FLIP of linear EXR files")
    args = parser.parse_args()
    try:
        import flip_evaluator as flip
        import matplotlib.image
    except ImportError as error:
        print(json.dumps({"error": f"python package missing: {error.name}"}))
        return 1
    means = []
    for test in args.tests:
        error_map, mean, _ = flip.evaluate(args.reference, test, "HDR" if args.hdr else "LDR")
        means.append(float(mean))
        if args.map_dir:
            name = "flip_" + os.path.basename(test)
            matplotlib.image.imsave(os.path.join(args.map_dir, name), error_map.clip(0.0, 1.0))
    print(json.dumps({"flip_mean": means}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
