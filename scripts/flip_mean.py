#!/usr/bin/env python3
"""Mean FLIP (NVIDIA flip-evaluator, 67 pixels per degree) of test images against a reference.

  flip_mean.py REF.png TEST.png [TEST.png ...] [--map-dir DIR] [--hdr]
  flip_mean.py --jobs JSON

Reads:  the images: sRGB PNGs, LDR-FLIP (the default); linear EXRs with --hdr, HDR-FLIP with
        flip-evaluator's own exposure range and its default tone mapper.
Writes: one JSON object on stdout: {"flip_mean": [m1, ...]}, or {"error": "..."} with exit
        status 1 when a package (then also "unavailable": true), an image or a write is
        missing or fails (flip-evaluator itself ends the process
        on an image it cannot decode: exit status 1, no answer). With --map-dir, each FLIP
        error map (magma colour map) as DIR/flip_<test file name>, written whole.
--jobs takes a JSON list of {"reference", "tests", "hdr", "map_dir"} and prints
{"jobs": [{"flip_mean": [...]}, ...]}: several comparisons for one Python start. Called by
`bvhsim render` / `bvhsim sweep`; no simulator logic here.
"""
import contextlib
import json
import os
import sys

from atomic_output import atomic_open, checked_main
from script_cli import one_line, parser


def save_map(imsave, path, error_map):
    """Writes one FLIP error map whole, in the format its file name says (png by default)."""
    image_format = os.path.splitext(path)[1][1:].lower() or "png"
    with atomic_open(path, "wb") as f:
        imsave(f, error_map.clip(0.0, 1.0), format=image_format)


@contextlib.contextmanager
def stdout_to_stderr():
    """File descriptor 1 on stderr for the block: flip-evaluator's C++ core prints its own
    errors to stdout, where only the JSON answer may go."""
    sys.stdout.flush()
    saved = os.dup(1)
    try:
        os.dup2(2, 1)
        yield
    finally:
        sys.stdout.flush()
        os.dup2(saved, 1)
        os.close(saved)


def compare(flip, reference, test, hdr):
    """flip.evaluate of one pair; a missing file is an error here, not flip-evaluator's exit."""
    for path in (reference, test):
        if not os.path.isfile(path):
            raise FileNotFoundError(f"{path}: no such image")
    try:
        with stdout_to_stderr():
            return flip.evaluate(reference, test, "HDR" if hdr else "LDR")
    except SystemExit:  # flip-evaluator exits on an image it cannot read
        raise ValueError(f"flip-evaluator cannot compare {reference} and {test}") from None


def evaluate(flip, imsave, reference, tests, hdr, map_dir):
    """The mean FLIP of each test image against the reference; their maps into MAP_DIR."""
    means = []
    for test in tests:
        error_map, mean, _ = compare(flip, reference, test, hdr)
        means.append(float(mean))
        if map_dir:
            save_map(imsave, os.path.join(map_dir, "flip_" + os.path.basename(test)), error_map)
    return means


def parse_jobs(cli, text):
    """The --jobs list, each job checked for a reference and a list of tests."""
    try:
        jobs = json.loads(text)
    except ValueError as error:
        cli.error(f"--jobs: not JSON: {error}")
    if not isinstance(jobs, list) or not all(
            isinstance(job, dict) and isinstance(job.get("reference"), str)
            and isinstance(job.get("tests"), list) for job in jobs):
        cli.error('--jobs: want a list of {"reference": FILE, "tests": [FILE, ...], ...}')
    return jobs


def command_line():
    cli = parser(__doc__)
    cli.add_argument("reference", nargs="?", metavar="REF", help="the reference image")
    cli.add_argument("tests", nargs="*", metavar="TEST", help="the images compared with REF")
    cli.add_argument("--map-dir", default="", metavar="DIR",
                     help="write each FLIP error map there as flip_<test file name>")
    cli.add_argument("--hdr", action="store_true", help="HDR-FLIP of linear EXR files")
    cli.add_argument("--jobs", metavar="JSON",
                     help='a JSON list of {"reference", "tests", "hdr", "map_dir"} comparisons')
    args = cli.parse_args()
    if args.jobs is None and (args.reference is None or not args.tests):
        cli.error("give REF TEST [TEST ...] or --jobs")
    if args.jobs is not None and args.reference is not None:
        cli.error("give REF TEST [TEST ...] or --jobs, not both")
    jobs = parse_jobs(cli, args.jobs) if args.jobs is not None else None
    return args, jobs


def main() -> int:
    args, jobs = command_line()
    try:
        import flip_evaluator as flip
        import matplotlib.image
    except ImportError as error:
        print(json.dumps({"error": f"python package missing: {error.name}", "unavailable": True}))
        return 1
    imsave = matplotlib.image.imsave
    try:
        if jobs is None:
            answer = {"flip_mean": evaluate(flip, imsave, args.reference, args.tests, args.hdr,
                                            args.map_dir)}
        else:
            answer = {"jobs": [{"flip_mean": evaluate(flip, imsave, job["reference"],
                                                      job["tests"], bool(job.get("hdr")),
                                                      job.get("map_dir", ""))}
                               for job in jobs]}
    except Exception as error:  # any failure of one comparison: the answer says why
        print(json.dumps({"error": f"FLIP failed: {one_line(error)}"}))
        return 1
    print(json.dumps(answer))
    return 0


if __name__ == "__main__":
    sys.exit(checked_main(main, "flip_mean.py"))
