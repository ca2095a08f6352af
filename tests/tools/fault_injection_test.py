#!/usr/bin/env python3
"""Fault injection, no root needed: each command that writes files runs under a file-size limit
(RLIMIT_FSIZE with SIGXFSZ ignored, so a write past it fails with EFBIG) at several limits, so
that a different write fails each time; with standard output on /dev/full; and with SIGTERM at
seeded random moments. Every run must end in one of two ways:
  - the complete output: exit 0 and every file as a run without faults writes it (byte for
    byte; JSON files only parsed, as they hold wall-clock times);
  - a clean error: a non-zero exit, one line on stderr, no NAME.partial file or staged folder
    left anywhere, and no output put in place (or, for an interrupt that came after the
    output was in place, that output complete).
Commands: bvhsim render (with a reference cache), sweep (whole and one cell), trace record,
visits --out, bvh --json, and the report scripts (study_report.py: plot_study.py's and
make_report.py's writers) on the fixture study of tests/scripts/study_fixture.py.

  fault_injection_test.py            (BVHSIM_EXE: the bvhsim executable; BVHSIM_TEST_TMP: where
                                      the scratch folders go)
Reads:  nothing but what the commands read. Writes: scratch folders under BVHSIM_TEST_TMP.
"""
import json
import os
import random
import resource
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE_DIR = os.path.abspath(os.path.join(HERE, "..", ".."))
SCRIPTS_DIR = os.path.join(SOURCE_DIR, "scripts")
sys.path.insert(0, os.path.join(SOURCE_DIR, "tests", "scripts"))
import study_fixture  # noqa: E402

BVHSIM = os.environ.get("BVHSIM_EXE", os.path.join(SOURCE_DIR, "build", "tools", "bvhsim"))
SEED = 20261224
SIGTERM_RUNS = 2
NO_FLIP = {"BVHSIM_FLIP_SCRIPT": "/nonexistent/flip_mean.py"}
FULL = "stdout on /dev/full"
SMALL = ["--scene", "cornell", "--size", "16x12", "--ao-rays", "2"]


def limited(limit):
    """A preexec function: files may grow to LIMIT bytes; writing past it fails with EFBIG."""
    def apply():
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))
    return apply


def leftovers(folder):
    """Temporary files and folders anywhere under FOLDER (NAME.partial, .NAME.partial-PID)."""
    found = []
    for parent, dirs, files in os.walk(folder):
        found += [os.path.join(parent, n) for n in dirs + files if ".partial" in n]
    return found


def snapshot(folder):
    """{relative path: bytes} of every file under FOLDER (JSON files: None, parsed only)."""
    files = {}
    for parent, _, names in os.walk(folder):
        for name in names:
            path = os.path.join(parent, name)
            rel = os.path.relpath(path, folder)
            with open(path, "rb") as f:
                data = f.read()
            files[rel] = comparable(name, data)
    return files


class Case:
    """One command: ARGS (with {out} for its output folder), the paths it puts in place under
    {out}, whether it is a Python script, and STDOUT_FILE: a file under {out} its standard
    output goes to (compared when it succeeds, its own error otherwise)."""

    def __init__(self, name, args, outputs, script=False, env=None, stdout_file=None,
                 prints=True):
        self.name, self.args, self.outputs, self.script = name, args, outputs, script
        self.prints = prints  # writes to standard output: /dev/full must fail it
        self.env = dict(os.environ, MPLBACKEND="Agg", PYTHONDONTWRITEBYTECODE="1", **(env or {}))
        self.stdout_file = stdout_file

    def command(self, out):
        args = [a.replace("{out}", out) for a in self.args]
        if self.script:
            return [sys.executable, os.path.join(SCRIPTS_DIR, args[0]), *args[1:]]
        return [BVHSIM, *args]


class FaultInjection(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        base = os.environ.get("BVHSIM_TEST_TMP") or tempfile.gettempdir()
        os.makedirs(base, exist_ok=True)
        cls.scratch = tempfile.mkdtemp(prefix="fault_injection_", dir=base)
        cls.random = random.Random(SEED)
        cls.study = study_fixture.write_study(os.path.join(cls.scratch, "fixture"))
        cls.cell = cls.last_cell()

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.scratch, ignore_errors=True)

    @classmethod
    def last_cell(cls):
        """The last cell of the sweep's grid (--list-cells)."""
        done = subprocess.run([BVHSIM, *cls.sweep_args(), "--list-cells"], capture_output=True,
                              text=True, check=True)
        return json.loads(done.stdout.splitlines()[-1])

    @staticmethod
    def sweep_args():
        return ["sweep", "--scenes", "cornell", "--modes", "ao", "--angles", "0,30", "--size",
                "16x12", "--spp", "1", "--ao-rays", "2", "--no-timing"]

    def run_case(self, case, out, preexec=None, stdout=None, kill_after=None):
        """Runs CASE into OUT; (exit status, stderr)."""
        if stdout is None and case.stdout_file:
            with open(os.path.join(out, case.stdout_file), "wb") as target:
                return self.run_case(case, out, preexec, target, kill_after)
        process = subprocess.Popen(case.command(out), stdout=stdout or subprocess.DEVNULL,
                                   stderr=subprocess.PIPE, env=case.env, preexec_fn=preexec)
        if kill_after is not None:
            try:
                process.wait(timeout=kill_after)
            except subprocess.TimeoutExpired:
                process.send_signal(signal.SIGTERM)
        _, err = process.communicate(timeout=120)
        return process.returncode, err.decode(errors="replace")

    def reference(self, case):
        """The output of CASE without faults, and its wall time."""
        out = os.path.join(self.scratch, case.name, "reference")
        os.makedirs(out)
        start = time.monotonic()
        status, err = self.run_case(case, out)
        self.assertEqual(status, 0, f"{case.name}: {err}")
        paths = case.outputs + ([case.stdout_file] if case.stdout_file else [])
        return {p: snapshot_or_file(os.path.join(out, p)) for p in paths}, \
            time.monotonic() - start

    def check(self, case, reference, out, status, err, why):
        context = f"{case.name} ({why}): exit {status}: {err}"
        self.assertEqual(leftovers(out), [], context)
        if why == FULL and case.prints:
            self.assertNotEqual(status, 0, f"{context}: its output was lost")
        if status == 0:
            for path, expected in reference.items():
                try:
                    self.assertEqual(snapshot_or_file(os.path.join(out, path)), expected, context)
                except ValueError:
                    self.fail(f"{context}: {path} is not whole")
            return
        lines = [line for line in err.splitlines() if not line.startswith("warning")]
        interrupted = status == -signal.SIGTERM or status == 128 + signal.SIGTERM
        # Killed before its handler was installed (at start-up) it says nothing: it wrote
        # nothing either, which the checks below see.
        self.assertEqual(len(lines), 0 if interrupted and not lines else 1, context)
        self.assertNotIn("Traceback", err, context)
        for path, expected in reference.items():
            if path == case.stdout_file:
                continue  # the stream that failed, as it was when it failed
            target = os.path.join(out, path)
            if interrupted and os.path.exists(target):
                self.assertEqual(snapshot_or_file(target), expected, context)  # in place whole
            else:
                self.assertFalse(os.path.exists(target), f"{context}: {path} put in place")

    def limits(self, reference):
        """File-size limits that make different writes fail: 0, and just below each size."""
        sizes = sorted({len(data) for snap in reference.values()
                        for data in (snap.values() if isinstance(snap, dict) else [snap])
                        if data})
        picks = [0] + [max(1, size - 1) for size in sizes]
        step = max(1, len(picks) // 4)
        return sorted(set(picks[::step] + [picks[-1]]))

    def inject(self, case):
        reference, seconds = self.reference(case)
        runs = [(f"RLIMIT_FSIZE {limit}", dict(preexec=limited(limit)))
                for limit in self.limits(reference)]
        runs.append((FULL, dict(stdout="full")))
        runs += [(f"SIGTERM after {delay:.3f} s", dict(kill_after=delay))
                 for delay in sorted(self.random.uniform(0.0, seconds * 1.1)
                                     for _ in range(SIGTERM_RUNS))]
        failed = 0
        for i, (why, how) in enumerate(runs):
            out = os.path.join(self.scratch, case.name, f"run{i}")
            os.makedirs(out)
            if how.get("stdout") == "full":
                with open("/dev/full", "wb") as full:
                    status, err = self.run_case(case, out, stdout=full)
            else:
                status, err = self.run_case(case, out, preexec=how.get("preexec"),
                                            kill_after=how.get("kill_after"))
            self.check(case, reference, out, status, err, why)
            failed += status != 0
        self.assertGreater(failed, 0, f"{case.name}: no fault made it fail")

    def test_render_with_a_reference_cache(self):
        self.inject(Case("render", ["render", *SMALL, "--mode", "ao", "--spp", "1", "--no-timing",
                                    "--reference-spp", "2", "--cache-dir", "{out}/cache",
                                    "--out", "{out}/render"], ["render"], env=NO_FLIP))

    def test_render_path_traced_with_flip(self):
        self.inject(Case("render_pt", ["render", *SMALL, "--mode", "pt", "--spp", "1",
                                       "--max-bounces", "1", "--no-timing", "--out",
                                       "{out}/render"], ["render"]))

    def test_sweep_whole(self):
        self.inject(Case("sweep", [*self.sweep_args(), "--out", "{out}/sweep"], ["sweep"],
                         env=NO_FLIP))

    def test_sweep_one_cell(self):
        # --out is a work folder there: what is put in place is the cell's run directory and
        # its record.
        key = self.cell["key"]
        self.inject(Case("sweep_cell", [*self.sweep_args(), "--cell", key, "--out", "{out}/sweep"],
                         [f"sweep/{self.cell['run_dir']}", f"sweep/cells/{key}"], env=NO_FLIP))

    def test_trace_record(self):
        self.inject(Case("trace", ["trace", "record", *SMALL, "--angle", "30", "--embed-image",
                                   "--out", "{out}/ao.trace"], ["ao.trace"], prints=False))

    def test_visits_out(self):
        self.inject(Case("visits", ["visits", *SMALL, "--angle", "30", "--out", "{out}/visits"],
                         ["visits"]))

    def test_bvh_json_on_stdout(self):
        self.inject(Case("bvh", ["bvh", "--scene", "torus", "--json"], [],
                         stdout_file="bvh.json"))

    def test_every_command_checks_its_standard_output(self):
        golden = os.path.join(SOURCE_DIR, "traces", "golden", "cornell_ao_t0.trace")
        vector = os.path.join(self.scratch, "one.jsonl")
        with open(vector, "w", encoding="utf-8") as f:
            f.write('{"node_ptr": 0, "node": {"type": "triangle", "v": [[0,0,0],[1,0,0],[0,1,0]]},'
                    ' "ray": {"origin": [0.2,0.2,-1], "dir": [0,0,1], "extent": 10}}\n')
        commands = [["--help"], ["scenes"], ["scenes", "--json"], ["bvh", "--scene", "torus"],
                    ["bvh", "--scene", "torus", "--json"], ["isa", "--in", vector], ["schema"],
                    ["render", "--help"], ["trace", "info", golden], ["trace", "info", golden,
                                                                     "--json"],
                    ["trace", "replay", golden], ["timing", "--trace", golden, "--json"],
                    ["traverse", "--scene", "cornell", "--size", "16x12", "--angles", "0"]]
        for args in commands:
            with open("/dev/full", "wb") as full:
                done = subprocess.run([BVHSIM, *args], stdout=full, stderr=subprocess.PIPE,
                                      text=True, timeout=120)
            self.assertEqual(done.returncode, 2, f"{args}: {done.stderr}")
            self.assertEqual(len(done.stderr.splitlines()), 1, f"{args}: {done.stderr}")
            self.assertIn("cannot write standard output", done.stderr, args)

    def test_report_scripts(self):
        tables = [self.study["ao"], self.study["pt"]]
        self.inject(Case("study_report", ["study_report.py", *tables, "--out", "{out}/report",
                                          "--visits", self.study["visits"]], ["report"],
                         script=True))


def snapshot_or_file(path):
    """A folder's snapshot, a file's bytes (JSON: parsed only), or None when absent."""
    if os.path.isdir(path):
        return snapshot(path)
    if not os.path.exists(path):
        return None
    with open(path, "rb") as f:
        return comparable(path, f.read())


def comparable(name, data):
    """What of a file two runs share: its bytes; for JSON that it parses (it holds wall-clock
    times), for CSV its header and number of lines (its time columns differ)."""
    if name.endswith(".json"):
        json.loads(data)  # whole
        return None
    if name.endswith(".csv"):
        lines = data.decode().split("\n")
        return (lines[0], len(lines), data.endswith(b"\n"))
    return data


if __name__ == "__main__":
    unittest.main()
