#!/usr/bin/env python3
"""scripts/make_golden_expectations.py with the built bvhsim ($BVHSIM_EXE) on a copy of the
golden traces (--golden-dir): one NAME.expected.json per trace with every key the golden test
reads, the functional answers (fingerprint, rays, instructions, rays by type) as committed in
traces/golden/; a trace bvhsim refuses is one line naming it.

Reads traces/golden/; writes into a scratch folder (script_runner.py)."""
import glob
import json
import os
import shutil
import unittest

from script_runner import SOURCE_DIR, ScratchTestCase, run_script

GOLDEN = os.path.join(SOURCE_DIR, "traces", "golden")
BVHSIM = os.environ.get("BVHSIM_EXE", "")
TIMING_KEYS = {"rays", "waves", "cycles", "ra", "simt_efficiency", "instructions", "fetches",
               "cache"}


def read_json(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f)


@unittest.skipUnless(BVHSIM, "needs BVHSIM_EXE, the built bvhsim (CTest sets it)")
class MakeGoldenExpectations(ScratchTestCase):
    def setUp(self):
        super().setUp()
        self.assertTrue(os.path.isfile(BVHSIM), f"BVHSIM_EXE={BVHSIM}: no such file")
        self.traces = sorted(glob.glob(os.path.join(GOLDEN, "*.trace")))
        for trace in self.traces:
            shutil.copy(trace, self.scratch)

    def test_one_expectation_per_trace(self):
        done = run_script("make_golden_expectations.py", BVHSIM, "--golden-dir", self.scratch)
        self.assertEqual(done.returncode, 0, done.stderr)
        names = [os.path.basename(t)[:-len(".trace")] + ".expected.json" for t in self.traces]
        self.assertEqual(done.stdout.splitlines(), [f"wrote {name}" for name in names])
        for name in names:
            with self.subTest(expectation=name):
                written = read_json(self.path(name))
                committed = read_json(os.path.join(GOLDEN, name))
                for key in ("fingerprint", "rays", "instructions", "by_ray_type"):
                    self.assertEqual(written[key], committed[key], key)
                self.assertEqual(set(written["timing"]), TIMING_KEYS)
                self.assertEqual(set(written["timing"]["cache"]), {"l0", "l1", "l2"})
        self.assert_no_partial_files(self.scratch)

    def test_a_trace_bvhsim_refuses_is_named(self):
        with open(self.path("zz_broken.trace"), "wb") as f:
            f.write(b"not a trace")
        done = run_script("make_golden_expectations.py", BVHSIM, "--golden-dir", self.scratch)
        self.assert_one_line_error(done, "make_golden_expectations.py: zz_broken.trace: ",
                                   "bvhsim trace info failed (exit status 2)")
        self.assertFalse(os.path.exists(self.path("zz_broken.expected.json")))


if __name__ == "__main__":
    unittest.main()
