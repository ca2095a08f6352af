#!/usr/bin/env python3
"""The command line of every script in scripts/: --help describes it (what it reads and
writes) and exits 0; a bad command line exits 2 with argparse's error as one line on stderr
(no usage block, no traceback), naming what is wrong.

Writes nothing but a scratch folder (script_runner.py)."""
import os
import unittest

from script_runner import SCRIPTS_DIR, ScratchTestCase, run_script

# Every script with a command line; study_tables.py, study_phases.py, study_pareto.py,
# study_formats.py, study_bounces.py, report_format.py, atomic_output.py, script_cli.py and
# sweep_store.py are modules of the others.
SCRIPTS = ["bench_summary.py", "flip_mean.py", "make_golden_expectations.py", "make_report.py",
           "plot_study.py", "plot_visits.py", "print_isa_examples.py", "schema_check.py",
           "cluster_sweep.py", "study_report.py", "check_docs.py", "policy_table.py"]

# script -> [(arguments, a fragment of the error)]
BAD_COMMAND_LINES = {
    "bench_summary.py": [([], "the following arguments are required: BENCHMARKS.json"),
                         (["a.json", "b.json", "c.json"], "unrecognized arguments: c.json")],
    "flip_mean.py": [([], "give REF TEST [TEST ...] or --jobs"),
                     (["ref.png"], "give REF TEST [TEST ...] or --jobs"),
                     (["--jobs", "{"], "--jobs: not JSON"),
                     (["--jobs", '[{"tests": []}]'], '--jobs: want a list of {"reference"'),
                     (["ref.png", "test.png", "--jobs", "[]"], "not both"),
                     (["ref.png", "test.png", "--map"], "unrecognized arguments: --map"),
                     (["ref.png", "test.png", "--bogus"], "unrecognized arguments: --bogus")],
    "make_golden_expectations.py": [([], "the following arguments are required: "
                                         "BVHSIM_EXECUTABLE"),
                                    (["bvhsim", "--golden-dir", "{scratch}"], "no .trace file")],
    "make_report.py": [(["t.json"], "the following arguments are required: --plots, --out"),
                       (["t.json", "--plots", "p", "--out", "o", "--runtime", "soon"],
                        "argument --runtime: invalid float value: 'soon'"),
                       (["--plots", "p", "--out", "o"], "the following arguments are required: "
                                                        "TABLE.json")],
    "policy_table.py": [([], "the following arguments are required: TABLE.json"),
                        (["t.json", "--bogus"], "unrecognized arguments: --bogus")],
    "plot_study.py": [(["t.json"], "the following arguments are required: --out"),
                      (["--out", "o"], "the following arguments are required: TABLE.json")],
    "plot_visits.py": [([], "the following arguments are required: visits.json, --out"),
                       (["v.json", "--out"], "argument --out: expected one argument")],
    "print_isa_examples.py": [(["v.jsonl"], "the following arguments are required: "
                                            "ANSWERS.jsonl")],
    "cluster_sweep.py": [([], "give the bvhsim sweep arguments after '--'"),
                         (["--workers", "0", "--", "--scenes", "cornell"],
                          "--workers must be at least 1")],
    "check_docs.py": [(["--root"], "argument --root: expected one argument"),
                      (["--bogus"], "unrecognized arguments: --bogus")],
    "study_report.py": [(["t.json"], "the following arguments are required: --out"),
                        (["--out", "o"], "the following arguments are required: TABLE.json")],
    "schema_check.py": [([], "the following arguments are required: FILE"),
                        (["stats.json", "--schema"], "argument --schema: expected one argument")],
}


class CommandLines(ScratchTestCase):
    def test_every_script_is_listed(self):
        found = sorted(f for f in os.listdir(SCRIPTS_DIR) if f.endswith(".py"))
        modules = {"study_tables.py", "study_phases.py", "study_pareto.py", "study_formats.py",
                   "study_bounces.py", "report_format.py", "atomic_output.py", "script_cli.py",
                   "sweep_store.py"}
        self.assertEqual([f for f in found if f not in modules], sorted(SCRIPTS))
        self.assertEqual(sorted(BAD_COMMAND_LINES), sorted(SCRIPTS))

    def test_help_says_what_each_script_reads_and_writes(self):
        for script in SCRIPTS:
            with self.subTest(script=script):
                done = run_script(script, "--help")
                self.assertEqual(done.returncode, 0, done.stderr)
                self.assertTrue(done.stdout.startswith(f"usage: {script} "), done.stdout)
                self.assertIn("Reads:", done.stdout)
                self.assertIn("Writes:", done.stdout)
                self.assertIn("-h, --help", done.stdout)

    def test_a_bad_command_line_is_one_line_and_exit_status_2(self):
        for script, cases in BAD_COMMAND_LINES.items():
            for args, fragment in cases:
                args = [a.replace("{scratch}", self.scratch) for a in args]
                with self.subTest(script=script, args=args):
                    done = run_script(script, *args)
                    self.assert_one_line_error(done, f"{script}: error: ", fragment,
                                               "(see --help)")
                    self.assertEqual(done.stdout, "")


if __name__ == "__main__":
    unittest.main()
