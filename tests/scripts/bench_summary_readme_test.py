#!/usr/bin/env python3
"""scripts/bench_summary.py: ratios and targets from a synthetic Google Benchmark JSON, the
README's speed table between its markers, and a README without markers left untouched."""
import json
import os
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                "scripts"))
import bench_summary  # noqa: E402

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts",
                      "bench_summary.py")


def run(*args):
    """bench_summary.py ARGS as scripts/bench runs it: the finished process."""
    return subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True)


def bench(name, items_per_second):
    return {"name": name, "run_name": name, "run_type": "iteration",
            "items_per_second": items_per_second}


BENCHMARKS = {"context": {"num_cpus": 2, "date": "2026-01-01", "host_cpu_model": "AMD EPYC",
                          "host_isa": "avx2 avx512f", "host_vector_bits": "512",
                          "host_l1d_bytes": "32768", "host_l2_bytes": "1048576",
                          "host_l3_bytes": "33554432"},
              "benchmarks": [
                  bench("Traversal/cpu/loft/ao/threads:1/min_time:0.500/real_time", 3e6),
                  bench("Traversal/embree/loft/ao/threads:1/min_time:0.500/real_time", 10e6),
                  bench("BvhBuild/bvhsim/city/min_time:2.000/real_time", 0.9e6),
                  bench("BvhBuild/embree/city/min_time:2.000/manual_time", 1.2e6),
                  bench("TimingModel/loft/ao/real_time", 25e6)]}


class Summary(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.benchmarks = os.path.join(self.dir.name, "benchmarks.json")
        self.summary = os.path.join(self.dir.name, "summary.json")
        with open(self.benchmarks, "w") as f:
            json.dump(BENCHMARKS, f)

    def tearDown(self):
        self.dir.cleanup()

    def test_ratios_and_targets(self):
        self.assertEqual(run(self.benchmarks, self.summary).returncode, 0)
        with open(self.summary) as f:
            summary = json.load(f)
        self.assertAlmostEqual(summary["cpu_vs_embree_ao_loft_threads_1"]["ratio"], 0.3)
        self.assertEqual(summary["cpu_vs_embree_ao_loft_threads_1"]["target"], 0.5)
        self.assertAlmostEqual(summary["bvh_build_vs_embree_city"]["ratio"], 0.75)
        self.assertEqual(summary["bvh_build_vs_embree_city"]["target"], 0.75)
        self.assertIsNone(summary["cpu_vs_embree_ao_courtyard_threads_1"]["ratio"])
        self.assertAlmostEqual(summary["timing_model_lane_instructions_per_core"]["ratio"], 0.5)

    def test_readme_table_between_the_markers(self):
        readme = os.path.join(self.dir.name, "README.md")
        with open(readme, "w") as f:
            f.write(f"before\n{bench_summary.README_BEGIN}\nold table\n"
                    f"{bench_summary.README_END}\nafter\n")
        self.assertEqual(run(self.benchmarks, self.summary, "--readme", readme).returncode, 0)
        with open(readme) as f:
            text = f.read()
        self.assertNotIn("old table", text)
        self.assertTrue(text.startswith("before\n")
                        and text.endswith(f"{bench_summary.README_END}\nafter\n"))
        row = next(line for line in text.splitlines() if "cpu_vs_embree_ao_loft_threads_1" in line)
        self.assertIn("| 3 M | 10 M | rays/s | 0.3 | 0.5 | no |", row)
        row = next(line for line in text.splitlines() if "timing_model" in line)
        self.assertTrue(row.endswith("| 0.5 | 1 | no |"))
        # The table names its host: model, CPUs, extensions, vector width and caches.
        self.assertIn("Measured by `scripts/bench` on AMD EPYC, 2 CPUs (avx2 avx512f; 512-bit "
                      "vectors; L1d 32 KiB, L2 1 MiB, L3 32 MiB), 2026-01-01.", text)

    def test_readme_without_markers_is_an_error_and_unchanged(self):
        readme = os.path.join(self.dir.name, "README.md")
        with open(readme, "w") as f:
            f.write("no table here\n")
        done = run(self.benchmarks, self.summary, "--readme", readme)
        self.assertEqual(done.returncode, 2)
        self.assertIn("no speed table markers", done.stderr)
        with open(readme) as f:
            self.assertEqual(f.read(), "no table here\n")


if __name__ == "__main__":
    unittest.main()
