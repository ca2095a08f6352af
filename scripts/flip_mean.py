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
{"jobs": [{"flip_mean": [...]}, ...]}: several comparisons for one Python start. The comparisons
run --threads at a time (default: the CPUs this process may use): flip-evaluator's C++ core
releases the GIL, each comparison is independent, and the answers keep the order they were asked
in, so the numbers do not depend on the thread count. Called by `bvhsim render` / `bvhsim
sweep`; no simulator logic here.
"""
import concurrent.futures
import contextlib
import json
import os
import sys
import threading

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
        return flip.evaluate(reference, test, "HDR" if hdr else "LDR")
    except SystemExit:  # flip-evaluator exits on an image it cannot read
        raise ValueError(f"flip-evaluator cannot compare {reference} and {test}") from None


SAVING = threading.Lock()  # matplotlib's image writer is not documented as thread-safe


def compare_and_save(flip, imsave, job, test):
    """The mean FLIP of one test image of JOB, its error map written into the job's map_dir."""
    error_map, mean, _ = compare(flip, job["reference"], test, bool(job.get("hdr")))
    if job.get("map_dir"):
        with SAVING:
            save_map(imsave, os.path.join(job["map_dir"], "flip_" + os.path.basename(test)),
                     error_map)
    return float(mean)


def usable_cpus():
    """The CPUs this process may run on (its affinity mask, which a container narrows)."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:
        return os.cpu_count() or 1


def evaluate_jobs(flip, imsave, jobs, threads):
    """Each job's means, in job and test order, THREADS comparisons at a time. flip-evaluator's
    C++ core prints its errors to stdout, so the whole pool runs with stdout on stderr: one
    redirection, not one per comparison, which threads would undo for one another."""
    tasks = [(j, test) for j, job in enumerate(jobs) for test in job["tests"]]
    means = [[] for _ in jobs]
    with stdout_to_stderr(), concurrent.futures.ThreadPoolExecutor(max(1, threads)) as pool:
        futures = [pool.submit(compare_and_save, flip, imsave, jobs[j], test)
                   for j, test in tasks]
        for (j, _), future in zip(tasks, futures):
            means[j].append(future.result())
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
    cli.add_argument("--threads", type=int, default=0, metavar="N",
                     help="comparisons at a time (default 0: the CPUs this process may use)")
    args = cli.parse_args()
    if args.jobs is None and (args.reference is None or not args.tests):
        cli.error("give REF TEST [TEST ...] or --jobs")
    if args.jobs is not None and args.reference is not None:
        cli.error("give REF TEST [TEST ...] or --jobs, not both")
    if args.threads < 0:
        cli.error("--threads: want 0 (the usable CPUs) or more")
    jobs = parse_jobs(cli, args.jobs) if args.jobs is not None else None
    return args, jobs


def main() -> int:
    args, jobs = command_line()
    threads = args.threads or usable_cpus()
    if threads > 1:
        # One level of parallelism: the comparisons run side by side, so flip-evaluator's own
        # OpenMP threads (read when it loads) would only contend with them. Its means are the
        # same bits under any OpenMP thread count (measured: 1, 2 and 3).
        os.environ.setdefault("OMP_NUM_THREADS", "1")
    try:
        import flip_evaluator as flip
        import matplotlib.image
    except ImportError as error:
        print(json.dumps({"error": f"python package missing: {error.name}", "unavailable": True}))
        return 1
    imsave = matplotlib.image.imsave
    single = jobs is None
    if single:
        jobs = [{"reference": args.reference, "tests": args.tests, "hdr": args.hdr,
                 "map_dir": args.map_dir}]
    try:
        means = evaluate_jobs(flip, imsave, jobs, threads)
        answer = ({"flip_mean": means[0]} if single
                  else {"jobs": [{"flip_mean": m} for m in means]})
    except Exception as error:  # any failure of one comparison: the answer says why
        print(json.dumps({"error": f"FLIP failed: {one_line(error)}"}))
        return 1
    print(json.dumps(answer))
    return 0


if __name__ == "__main__":
    sys.exit(checked_main(main, "flip_mean.py"))
