#!/usr/bin/env python3
"""Runs a `bvhsim sweep` grid on a Dask distributed cluster and writes the same table as the
single-process sweep (docs/cli.md §4).

  scripts/cluster_sweep.py [--scheduler ADDRESS | --workers N] [--bvhsim PATH] -- SWEEP_ARGS

SWEEP_ARGS are exactly `bvhsim sweep`'s arguments, --out and --cache-dir included. The client
lists the grid's cells (`--list-cells`), skips every cell whose result is already under --out
with a valid checksum (scripts/sweep_store.py), and submits the rest as tasks: by default one
task per batch of cells that share an exact render (--tasks batch), or one per cell
(--tasks cell). A task runs `bvhsim sweep SWEEP_ARGS --cell KEY[,KEY...]` on a worker into a
temporary directory and returns the cells' files as bytes, so no shared filesystem is assumed:
workers need the bvhsim executable and the scene files at the same paths (relative paths are
taken from the client's working directory when the worker has it). References and LOD bias
renders are rendered once: the first task that needs one renders it and hands it to the
others, and the client keeps it in --cache-dir for the next run. The client writes each
finished cell under --out (run directory, record, manifest last), then assembles table.csv and
table.json with `bvhsim sweep SWEEP_ARGS --assemble`.

A worker that dies mid-task is Dask's to survive: its tasks go to other workers (tasks are
pure, so a rerun gives the same bits). A cell that fails for its own reason (bvhsim exits
non-zero, e.g. a bad scene file) is reported with its key and bvhsim's last stderr line; the
other cells complete, no table is written, and the exit status is 1. Bad usage exits 2.

Reads:  the grid (`bvhsim sweep SWEEP_ARGS --list-cells`) and the finished cells under --out.
Writes: under --out, each cell's run directory, record and manifest, then table.csv and
        table.json (`bvhsim sweep SWEEP_ARGS --assemble`); shared renders under --cache-dir.
"""
import argparse
import hashlib
import json
import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sweep_store  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PROGRESS_TOPIC = "bvhsim-cells"


def usage_error(message):
    message = message if message.endswith("(see --help)") else f"{message} (see --help)"
    print(f"cluster_sweep.py: error: {message}", file=sys.stderr)
    sys.exit(2)


# --- What runs on a worker (pickled by value with this script: workers need no copy of it).

def run_task(bvhsim, sweep_args, cwd, cells, *shared):
    """Runs `cells` (list of {key, run_dir}) in one bvhsim process in a temporary directory,
    its cache seeded with the shared renders given ({cache file name: bytes} each). Returns
    {"rc", "error", "cells": {key: {relative path: bytes}}, "shared": {id: {name: bytes}}},
    "shared" holding the shared renders the task rendered itself."""
    import shutil
    import tempfile
    worker = None
    try:
        from distributed import get_worker
        worker = get_worker()
    except (ImportError, ValueError):
        pass
    keys = [c["key"] for c in cells]
    if worker is not None:  # the client's progress line counts these cells as running
        worker.log_event(PROGRESS_TOPIC, {"cells": keys, "running": True})
    tmp = tempfile.mkdtemp(prefix="bvhsim-cells-", dir=worker.local_directory if worker else None)
    try:
        out, cache = os.path.join(tmp, "out"), os.path.join(tmp, "cache")
        os.makedirs(cache)
        given = set()
        for files in shared:
            for name, data in (files or {}).items():
                with open(os.path.join(cache, name), "wb") as f:
                    f.write(data)
                given.add(name)
        command = [bvhsim, "sweep", *sweep_args, "--cell", ",".join(keys),
                   "--out", out, "--cache-dir", cache]
        proc = subprocess.run(command, cwd=cwd if os.path.isdir(cwd) else tmp,
                              stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        lines = proc.stderr.decode(errors="replace").strip().splitlines()
        result = {"rc": proc.returncode, "error": lines[-1] if lines else "", "cells": {},
                  "shared": {}}
        for cell in cells:
            files = _cell_files(out, cell)
            if files is None:
                continue
            result["cells"][cell["key"]] = files
            record = json.loads(files[f"cells/{cell['key']}/row.json"])
            for shared_id, cache_key in record.get("shared", {}).items():
                # What this task rendered (what it was given, the client has already).
                names = [cache_key + ".ref", cache_key + ".json"]
                if cache_key + ".ref" not in given and all(
                        os.path.isfile(os.path.join(cache, n)) for n in names):
                    result["shared"][shared_id] = {n: _read(os.path.join(cache, n)) for n in names}
        return result
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
        if worker is not None:
            worker.log_event(PROGRESS_TOPIC, {"cells": keys, "running": False})


def _read(path):
    with open(path, "rb") as f:
        return f.read()


def _cell_files(out, cell):
    """A finished cell's record and run directory as {relative path: bytes}, or None."""
    record = f"cells/{cell['key']}/row.json"
    if not os.path.isfile(os.path.join(out, record)):
        return None
    files = {record: _read(os.path.join(out, record))}
    for where, _, names in os.walk(os.path.join(out, cell["run_dir"])):
        for name in names:
            path = os.path.join(where, name)
            files[os.path.relpath(path, out).replace(os.sep, "/")] = _read(path)
    return files


def pick_shared(result, shared_id):
    """One shared render's cache files out of a task's result (what later tasks wait on)."""
    return result["shared"].get(shared_id)


def hold(files):
    """The client's copy of a shared render, as a task of its own: unlike scattered data, it
    can be recomputed when the worker holding it dies."""
    return files


# --- The client.

def parse_args(argv):
    split = argv.index("--") if "--" in argv else len(argv)
    parser = argparse.ArgumentParser(
        prog="cluster_sweep.py", formatter_class=argparse.RawDescriptionHelpFormatter,
        usage="%(prog)s [--scheduler ADDRESS | --workers N] [--bvhsim PATH] [--tasks batch|cell]"
              " -- SWEEP_ARGS",
        description=__doc__)
    where = parser.add_mutually_exclusive_group()
    where.add_argument("--scheduler", metavar="ADDRESS",
                       help="an existing Dask scheduler, e.g. tcp://host:8786")
    where.add_argument("--workers", type=int, metavar="N",
                       help="a LocalCluster of N single-threaded worker processes (default: the "
                            "number of cores)")
    parser.add_argument("--bvhsim", metavar="PATH",
                        help="the bvhsim executable, at this path on every worker (default: "
                             "$BVHSIM_BUILD_DIR/tools/bvhsim or build/tools/bvhsim)")
    parser.add_argument("--tasks", choices=("batch", "cell"), default="batch",
                        help="one task per batch of cells sharing an exact render (default), or "
                             "one per cell (more parallel, each renders its own exact image)")
    parser.add_argument("--retries", type=int, default=2, metavar="K",
                        help="times a task that raised is resubmitted (default 2)")
    parser.add_argument("--worker-timeout", type=float, default=120.0, metavar="S",
                        help="how long to wait for a first worker of --scheduler (default 120)")
    args = parser.parse_args(argv[:split])
    if split == len(argv):
        usage_error("give the bvhsim sweep arguments after '--' (see --help)")
    args.sweep = argv[split + 1:]
    if args.workers is not None and args.workers < 1:
        usage_error("--workers must be at least 1")
    if args.retries < 0:
        usage_error("--retries must be at least 0")
    build = os.environ.get("BVHSIM_BUILD_DIR") or os.path.join(ROOT, "build")
    args.bvhsim = os.path.abspath(args.bvhsim or os.path.join(build, "tools", "bvhsim"))
    if not os.access(args.bvhsim, os.X_OK):
        usage_error(f"--bvhsim {args.bvhsim} is not an executable (build first, or give --bvhsim)")
    return args


def sweep_option(sweep_args, name, default):
    """The value `bvhsim sweep` takes for --name: the last one given (as --name V or
    --name=V)."""
    value = default
    for i, arg in enumerate(sweep_args):
        if arg == f"--{name}" and i + 1 < len(sweep_args):
            value = sweep_args[i + 1]
        elif arg.startswith(f"--{name}="):
            value = arg.split("=", 1)[1]
    return value


def list_cells(bvhsim, sweep_args):
    for step in ("--list-cells", "--cell", "--assemble"):
        if any(a == step or a.startswith(step + "=") for a in sweep_args):
            usage_error(f"{step} is the driver's to give; leave it out of the sweep arguments")
    proc = subprocess.run([bvhsim, "sweep", *sweep_args, "--list-cells"],
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    if proc.returncode != 0:
        lines = proc.stderr.decode(errors="replace").strip().splitlines()
        usage_error(lines[-1] if lines else f"bvhsim sweep --list-cells exited {proc.returncode}")
    return [json.loads(line) for line in proc.stdout.decode().splitlines() if line.strip()]


def make_tasks(missing, per):
    """Missing cells -> tasks (lists of cells in grid order): by batch, or one cell each."""
    tasks = {}
    for cell in missing:
        tasks.setdefault(cell["batch"] if per == "batch" else cell["key"], []).append(cell)
    return sorted(tasks.values(), key=lambda cells: cells[0]["index"])


def task_name(kind, args, text):
    digest = hashlib.sha256(json.dumps([args.bvhsim, args.sweep, text]).encode()).hexdigest()
    return f"bvhsim-{kind}-{digest[:32]}"


class Progress:
    """Cells done, running and failed: one line on stderr, redrawn on a terminal."""

    def __init__(self, total, cached):
        self.total, self.done, self.failed = total, cached, 0
        self.running_cells = set()  # from the workers' events
        self.tty = sys.stderr.isatty()
        self.last = None

    def on_event(self, event):
        """A worker's (time, {cells, running}) event: a task started or ended."""
        message = event[1]
        for key in message["cells"]:
            if message["running"]:
                self.running_cells.add(key)
            else:
                self.running_cells.discard(key)

    def show(self, force=False):
        line = (f"cells: {self.done}/{self.total} done, {len(self.running_cells)} running, "
                f"{self.failed} failed")
        if line == self.last and not force:
            return
        self.last = line
        print(("\r" + line + "\033[K") if self.tty else line, end="" if self.tty else "\n",
              file=sys.stderr, flush=True)

    def close(self):
        if self.tty and self.last:
            print(file=sys.stderr)


def submit_all(client, args, tasks, shared_store):
    """Submits the tasks; a shared render not in the cache comes from the first task that needs
    it. Returns {future: cells}."""
    cwd = os.getcwd()
    source = {}  # shared id -> future of its cache files
    futures = {}
    for cells in tasks:
        needs = []
        for shared_id in dict.fromkeys(s for c in cells for s in c["shared"]):
            if shared_id not in source:
                files = shared_store.load(shared_id)
                if files is not None:
                    source[shared_id] = client.submit(hold, files, priority=10,
                                                      key=task_name("cached", args, shared_id))
            if shared_id in source:
                needs.append(source[shared_id])
        slim = [{"key": c["key"], "run_dir": c["run_dir"]} for c in cells]
        producer = any(s not in source for c in cells for s in c["shared"])
        future = client.submit(run_task, args.bvhsim, args.sweep, cwd, slim, *needs,
                               key=task_name("cells", args, [c["key"] for c in cells]),
                               retries=args.retries, priority=1 if producer else 0)
        for shared_id in dict.fromkeys(s for c in cells for s in c["shared"]):
            if shared_id not in source:
                source[shared_id] = client.submit(pick_shared, future, shared_id,
                                                  key=task_name("shared", args, shared_id),
                                                  priority=10)
        futures[future] = cells
    return futures


def collect(futures, store, shared_store, progress):
    """Writes each finished task's cells as it comes in; returns the failures."""
    from distributed import wait
    failures = []
    stored = set()  # shared ids written to the cache in this run
    pending = set(futures)
    while pending:
        try:
            done, pending = wait(pending, timeout=0.5, return_when="FIRST_COMPLETED")
        except TimeoutError:  # nothing finished in that time: just redraw
            done = set()
        for future in done:
            cells = futures.pop(future)
            progress.running_cells.difference_update(c["key"] for c in cells)
            try:
                result = future.result()
            except Exception as error:  # noqa: BLE001 - a task that could not run at all
                result = {"rc": None, "error": f"{type(error).__name__}: {error}", "cells": {},
                          "shared": {}}
            for shared_id, files in result["shared"].items():
                if shared_id not in stored:
                    shared_store.store(shared_id, files)
                    stored.add(shared_id)
            for cell in cells:
                error = result["error"] or "no result"
                if cell["key"] in result["cells"]:
                    try:
                        store.store(cell, result["cells"][cell["key"]])
                        progress.done += 1
                        continue
                    except (OSError, ValueError) as problem:
                        error = f"cannot store its result: {problem}"
                failures.append(cell)
                progress.failed += 1
                print(("\n" if progress.tty else "") +
                      f"cell {cell['key']} ({cell['run_dir']}) failed: {error}", file=sys.stderr)
            future.release()
        progress.show()
    return failures


def connect(args):
    """A Client on a LocalCluster (--workers) or on an existing scheduler; and the cluster."""
    import logging
    from distributed import Client, LocalCluster
    if args.scheduler:
        try:
            client = Client(args.scheduler, timeout="30s")
        except (OSError, TimeoutError) as error:
            usage_error(f"cannot reach the scheduler at {args.scheduler}: {error}")
        try:
            client.wait_for_workers(1, timeout=args.worker_timeout)
        except TimeoutError:
            client.close()
            usage_error(f"no worker joined {args.scheduler} within {args.worker_timeout:g} s")
        return client, None
    cluster = LocalCluster(n_workers=args.workers or os.cpu_count() or 1, threads_per_worker=1,
                           processes=True, dashboard_address=None, silence_logs=logging.ERROR)
    return Client(cluster), cluster


def main(argv):
    args = parse_args(argv)
    out = os.path.abspath(sweep_option(args.sweep, "out", "out/sweep"))
    cache_dir = os.path.abspath(sweep_option(args.sweep, "cache-dir", "out/cache"))
    if os.path.isdir(out) and os.listdir(out) and not any(
            os.path.exists(os.path.join(out, name)) for name in ("cells", "table.json")):
        usage_error(f"--out {out} exists and is not a sweep's output directory; not writing there")
    cells = list_cells(args.bvhsim, args.sweep)
    store, shared_store = sweep_store.ResultStore(out), sweep_store.SharedStore(cache_dir)
    missing = [c for c in cells if not store.is_done(c)]
    cached = len(cells) - len(missing)
    start = time.monotonic()
    failures = []
    if missing:
        client, cluster = connect(args)
        try:
            progress = Progress(len(cells), cached)
            client.subscribe_topic(PROGRESS_TOPIC, progress.on_event)
            progress.show()
            futures = submit_all(client, args, make_tasks(missing, args.tasks), shared_store)
            failures = collect(futures, store, shared_store, progress)
            progress.close()
        finally:
            client.close()
            if cluster is not None:
                cluster.close()
    print(f"cluster_sweep: {len(cells)} cells: {cached} cached, {len(missing) - len(failures)} "
          f"run, {len(failures)} failed ({time.monotonic() - start:.1f} s)", file=sys.stderr)
    if failures:
        print(f"cluster_sweep: no table written: {len(failures)} cell(s) failed (see above)",
              file=sys.stderr)
        return 1
    proc = subprocess.run([args.bvhsim, "sweep", *args.sweep, "--assemble", "--out", out])
    return proc.returncode


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except KeyboardInterrupt:
        print("\ncluster_sweep: interrupted; the finished cells are kept, run it again to finish",
              file=sys.stderr)
        sys.exit(130)
