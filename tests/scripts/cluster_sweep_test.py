#!/usr/bin/env python3
"""scripts/cluster_sweep.py end to end on a real Dask cluster on 127.0.0.1: a `dask scheduler`
and two single-threaded `dask worker` processes run a small grid (16 cells on the built-in
cornell and torus scenes, with references and LOD bias renders), whose table must equal the
single-process `bvhsim sweep`'s; a rerun runs nothing; damaged results and a changed setting
rerun exactly the cells they touch; a worker killed mid-task changes nothing in the table; a
bad scene file fails its own cells only (on a LocalCluster, the driver's default).

usage: cluster_sweep_test.py BVHSIM SCRATCH_DIR [unittest options]
Every process the test starts runs in its own process group and is stopped at the end.
"""
import csv
import io
import json
import os
import pathlib
import shutil
import signal
import socket
import stat
import subprocess
import sys
import time
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(os.path.dirname(HERE))
DRIVER = os.path.join(SOURCE, "scripts", "cluster_sweep.py")
BAD_SCENE = os.path.join(SOURCE, "tests", "data", "bad_input", "broken_json.gltf")
BVHSIM = SCRATCH = None  # from the command line

# 2 scenes x (ao + pt) x 2 spps x 2 angles = 16 cells, 8 batches, 4 references, 8 bias renders.
GRID = ["--scenes", "cornell,torus", "--modes", "ao,pt", "--angles", "0,30", "--spps", "1,2",
        "--size", "16x12", "--ao-rays", "2", "--max-bounces", "2", "--reference-spp", "4",
        "--bias-spp", "2", "--seeds", "2"]
# No FLIP (a Python process per run): its columns are null; every other column is compared.
ENV = dict(os.environ, BVHSIM_FLIP_SCRIPT="/nonexistent/flip_mean.py")
# What describes the run, not its result: wall-clock time, and whether the reference was
# found in the cache (on a cluster the cells after the first of a group find it there).
RUN_STATE = {"traversal_seconds_exact", "traversal_seconds_lod", "relative_time",
             "reference_reused"}


def with_angles(grid, angles):
    out = list(grid)
    out[out.index("--angles") + 1] = angles
    return out


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def stop(proc):
    """Stops a process started with start_new_session, and everything in its group."""
    if proc.poll() is None:
        for sig, wait in ((signal.SIGTERM, 10), (signal.SIGKILL, 10)):
            try:
                os.killpg(proc.pid, sig)
            except ProcessLookupError:
                break
            try:
                proc.wait(wait)
                break
            except subprocess.TimeoutExpired:
                continue
    for stream in (proc.stdout, proc.stderr):
        if stream:
            stream.close()


class Cluster:
    """A scheduler and named workers, each in its own process group."""

    def __init__(self, root):
        self.root = root
        self.address = f"tcp://127.0.0.1:{free_port()}"
        self.procs = {}
        self.start("scheduler", ["distributed.cli.dask_scheduler", "--host", "127.0.0.1",
                                 "--port", self.address.rsplit(":", 1)[1], "--no-dashboard"])

    def start(self, name, module_args):
        # The process keeps its own descriptor of the log; ours closes with the block.
        with open(os.path.join(self.root, f"{name}.log"), "wb") as log:
            self.procs[name] = subprocess.Popen([sys.executable, "-m", *module_args], env=ENV,
                                                stdout=log, stderr=subprocess.STDOUT,
                                                start_new_session=True)

    def add_worker(self, name):
        local = os.path.join(self.root, name)
        os.makedirs(local, exist_ok=True)
        self.start(name, ["distributed.cli.dask_worker", self.address, "--nthreads", "1",
                          "--no-nanny", "--name", name, "--no-dashboard",
                          "--local-directory", local])

    def wait_for_workers(self, client, count, timeout=120):
        deadline = time.monotonic() + timeout
        while len(client.scheduler_info()["workers"]) != count:
            if time.monotonic() > deadline:
                raise TimeoutError(f"the cluster did not reach {count} workers")
            time.sleep(0.2)

    def kill(self, name):
        os.killpg(self.procs[name].pid, signal.SIGKILL)
        self.procs[name].wait(30)

    def close(self):
        for proc in reversed(list(self.procs.values())):
            stop(proc)


def table_without_run_state(path):
    """table.csv's lines, the run-state columns blanked (numbers compared as their text)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header = rows[0]
    blank = [name in RUN_STATE for name in header]
    return [header] + [[("" if b else v) for b, v in zip(blank, row)] for row in rows[1:]]


class ClusterSweep(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        from distributed import Client
        shutil.rmtree(SCRATCH, ignore_errors=True)
        os.makedirs(SCRATCH)
        cls.log = os.path.join(SCRATCH, "cells.log")
        cls.slow = os.path.join(SCRATCH, "slow")
        cls.wrapper = os.path.join(SCRATCH, "bvhsim")
        # bvhsim, logging every --cell run (and 3 s slower while the file `slow` exists).
        with open(cls.wrapper, "w") as f:
            f.write("#!/bin/sh\n"
                    f'case " $* " in *" --cell "*) echo "$*" >> "{cls.log}";'
                    f' [ -f "{cls.slow}" ] && sleep 3;; esac\n'
                    f'exec "{BVHSIM}" "$@"\n')
        os.chmod(cls.wrapper, os.stat(cls.wrapper).st_mode | stat.S_IXUSR)
        cls.cluster = Cluster(SCRATCH)
        try:
            for name in ("w1", "w2"):
                cls.cluster.add_worker(name)
            cls.client = Client(cls.cluster.address, timeout="60s")
            cls.cluster.wait_for_workers(cls.client, 2)
            cls.single = cls.single_process(GRID, "single")
        except BaseException:
            cls.tearDownClass()
            raise

    @classmethod
    def tearDownClass(cls):
        if getattr(cls, "client", None):
            cls.client.close()
        cls.cluster.close()

    @staticmethod
    def single_process(grid, name):
        out = os.path.join(SCRATCH, name)
        proc = subprocess.run([BVHSIM, "sweep", *grid, "--out", out, "--cache-dir",
                               out + "_cache"], env=ENV, stdout=subprocess.DEVNULL,
                              stderr=subprocess.PIPE)
        if proc.returncode != 0:
            raise AssertionError(f"bvhsim sweep failed: {proc.stderr.decode()}")
        return os.path.join(out, "table.csv")

    def drive(self, grid, name, where=None, timeout=300):
        """Runs the driver; returns (exit status, stderr, the --cell keys it ran)."""
        if os.path.exists(self.log):
            os.remove(self.log)
        out = os.path.join(SCRATCH, name)
        command = [sys.executable, DRIVER, *(where or ["--scheduler", self.cluster.address]),
                   "--bvhsim", self.wrapper, "--", *grid, "--out", out,
                   "--cache-dir", out + "_cache"]
        proc = subprocess.run(command, env=ENV, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                              timeout=timeout)
        return proc.returncode, proc.stderr.decode(), self.ran()

    def ran(self):
        keys = []
        if os.path.exists(self.log):
            with open(self.log) as f:
                for line in f:
                    words = line.split()
                    keys += words[words.index("--cell") + 1].split(",")
        return keys

    def cells(self, grid):
        proc = subprocess.run([BVHSIM, "sweep", *grid, "--list-cells"], env=ENV, check=True,
                              stdout=subprocess.PIPE)
        return [json.loads(line) for line in proc.stdout.decode().splitlines()]

    def assertSameTable(self, cluster_csv, single_csv):
        self.assertEqual(table_without_run_state(cluster_csv), table_without_run_state(single_csv))

    def test_grid_rerun_damage_and_changed_setting(self):
        cells = self.cells(GRID)
        self.assertEqual(len(cells), 16)
        rc, err, ran = self.drive(GRID, "grid")
        self.assertEqual(rc, 0, err)
        self.assertEqual(sorted(ran), sorted(c["key"] for c in cells), "each cell once")
        table = os.path.join(SCRATCH, "grid", "table.csv")
        self.assertSameTable(table, self.single)
        with open(table, "rb") as f:
            first = f.read()
        for cell in cells:  # the run directories came back whole
            single_run = os.path.join(SCRATCH, "single", cell["run_dir"])
            cluster_run = os.path.join(SCRATCH, "grid", cell["run_dir"])
            self.assertEqual(sorted(os.listdir(cluster_run)), sorted(os.listdir(single_run)))
            for image in ("exact.exr", "lod.exr", "reference.exr", "lod_bias.exr"):
                with open(os.path.join(single_run, image), "rb") as a, \
                        open(os.path.join(cluster_run, image), "rb") as b:
                    self.assertEqual(a.read(), b.read(), f"{cell['run_dir']}/{image}")

        # Run again: nothing is submitted, and the table comes out the same.
        manifest = os.path.join(SCRATCH, "grid", "cells", cells[0]["key"], "manifest.json")
        stamp = os.stat(manifest).st_mtime_ns
        rc, err, ran = self.drive(GRID, "grid")
        self.assertEqual(rc, 0, err)
        self.assertEqual(ran, [])
        self.assertIn("16 cells: 16 cached, 0 run, 0 failed", err)
        self.assertEqual(os.stat(manifest).st_mtime_ns, stamp)
        with open(table, "rb") as f:
            self.assertEqual(f.read(), first)

        # A truncated run file, an altered record and a missing manifest: those cells rerun.
        damaged = [cells[3], cells[8], cells[13]]
        stats = os.path.join(SCRATCH, "grid", damaged[0]["run_dir"], "stats.json")
        with open(stats, "r+b") as f:
            f.truncate(os.path.getsize(stats) // 2)
        record = os.path.join(SCRATCH, "grid", "cells", damaged[1]["key"], "row.json")
        with open(record, "r+b") as f:
            f.write(b"X")
        os.remove(os.path.join(SCRATCH, "grid", "cells", damaged[2]["key"], "manifest.json"))
        rc, err, ran = self.drive(GRID, "grid")
        self.assertEqual(rc, 0, err)
        self.assertEqual(sorted(ran), sorted(c["key"] for c in damaged))
        self.assertSameTable(table, self.single)

        # Another angle: only the T = 20 cells run; the references come from the cache.
        changed = with_angles(GRID, "0,20")
        rc, err, ran = self.drive(changed, "grid")
        self.assertEqual(rc, 0, err)
        self.assertEqual(sorted(ran), sorted(c["key"] for c in self.cells(changed)
                                             if c["angle"] == 20))
        self.assertIn("16 cells: 8 cached, 8 run, 0 failed", err)
        self.assertSameTable(table, self.single_process(changed, "single_changed"))
        with open(table, newline="") as f:
            rows = list(csv.DictReader(f))
        self.assertTrue(all(r["reference_reused"] == "true" for r in rows if r["angle"] == "20.0"))

    def test_killed_worker_changes_nothing(self):
        pathlib.Path(self.slow).touch()
        if os.path.exists(self.log):
            os.remove(self.log)
        out = os.path.join(SCRATCH, "killed")
        driver = subprocess.Popen(
            [sys.executable, DRIVER, "--scheduler", self.cluster.address, "--bvhsim",
             self.wrapper, "--", *GRID, "--out", out, "--cache-dir", out + "_cache"],
            env=ENV, stdout=subprocess.PIPE, stderr=subprocess.PIPE, start_new_session=True)
        try:
            victim, task = self.busy_worker(timeout=120)
            time.sleep(1.0)  # inside the wrapper's 3 s: the cell is mid-run
            self.cluster.kill(victim)
            os.remove(self.slow)
            _, err = driver.communicate(timeout=300)
        finally:
            stop(driver)
            if os.path.exists(self.slow):
                os.remove(self.slow)
        self.assertEqual(driver.returncode, 0, err.decode())
        self.assertSameTable(os.path.join(out, "table.csv"), self.single)
        ran = self.ran()
        self.assertEqual(len(set(ran)), 16)
        self.assertGreater(len(ran), 16, f"the task on {victim} ({task}) ran again elsewhere")
        self.cluster.add_worker(victim + "b")  # two workers again for the other tests
        self.cluster.wait_for_workers(self.client, 2)

    def busy_worker(self, timeout):
        """The name of a worker running a cell task, and the task."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            workers = self.client.scheduler_info()["workers"]
            for address, keys in self.client.processing().items():
                for key in keys:
                    if str(key).startswith("bvhsim-cells-") and address in workers:
                        return workers[address]["name"], key
            time.sleep(0.1)
        raise TimeoutError("no cell task started")

    def test_bad_scene_fails_its_cells_and_the_rest_complete(self):
        grid = ["--scenes", f"cornell,{BAD_SCENE}", "--modes", "ao", "--angles", "0,30",
                "--spp", "1", "--size", "16x12", "--ao-rays", "2"]
        cells = self.cells(grid)
        rc, err, ran = self.drive(grid, "bad_scene", where=["--workers", "2", "--tasks", "cell"])
        self.assertEqual(rc, 1, err)
        for cell in cells:
            manifest = os.path.join(SCRATCH, "bad_scene", "cells", cell["key"], "manifest.json")
            if cell["scene"] == "cornell":
                self.assertTrue(os.path.exists(manifest), cell["run_dir"])
            else:
                self.assertFalse(os.path.exists(manifest))
                self.assertIn(f"cell {cell['key']} ({cell['run_dir']}) failed: bvhsim sweep: "
                              f"{cell['error']}", err)
        self.assertIn("4 cells: 0 cached, 2 run, 2 failed", err)
        self.assertEqual(sorted(ran), sorted(c["key"] for c in cells))
        with open(self.log) as f:
            self.assertEqual(len(f.readlines()), 4, "one task per cell")
        self.assertFalse(os.path.exists(os.path.join(SCRATCH, "bad_scene", "table.csv")))

    def test_bad_usage_exits_two_with_one_line(self):
        cases = [
            [DRIVER, "--workers", "2"],  # no sweep arguments
            [DRIVER, "--workers", "0", "--", *GRID],
            [DRIVER, "--bvhsim", os.path.join(SCRATCH, "nothing"), "--", *GRID],
            [DRIVER, "--bvhsim", BVHSIM, "--", *GRID, "--modes", "ao,xray"],
            [DRIVER, "--bvhsim", BVHSIM, "--", *GRID, "--list-cells"],
            [DRIVER, "--bvhsim", BVHSIM, "--", *GRID, "--out", HERE],  # not a sweep's
        ]
        for case in cases:
            proc = subprocess.run([sys.executable, *case], env=ENV, stdout=subprocess.PIPE,
                                  stderr=subprocess.PIPE, timeout=120)
            err = proc.stderr.decode()
            self.assertEqual(proc.returncode, 2, case)
            self.assertEqual(err.count("\n"), 1, f"{case}: {err}")
        proc = subprocess.run([sys.executable, DRIVER, "--scheduler", "tcp://127.0.0.1:1",
                               "--workers", "2", "--", *GRID], stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, timeout=120)
        self.assertEqual(proc.returncode, 2, "--scheduler and --workers exclude each other")


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    BVHSIM, SCRATCH = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    unittest.main(argv=[sys.argv[0], *sys.argv[3:]], buffer=False)
