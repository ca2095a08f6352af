#!/usr/bin/env python3
"""scripts/bench_summary.py on tests/data/scripts/benchmarks.json (Google Benchmark's JSON, a
few runs of each family, one failed, some missing): every key of the summary, in order, with
its ratio, and bad input leaving the previous summary as it was.

Reads the fixture; writes into a scratch folder (script_runner.py)."""
import json
import os
import unittest

from script_runner import DATA_DIR, ScratchTestCase, run_script

BENCHMARKS = os.path.join(DATA_DIR, "benchmarks.json")


def entry(ratio, target, numerator, denominator, unit):
    return {"ratio": ratio, "target": target, "numerator": numerator,
            "denominator": denominator, "unit": unit}


LANES = "simulated lane instructions/s/core (single-threaded model)"
EXPECTED = {
    # cpu / Embree; the loft's ao_lod30 run (listed first) is not its ao run.
    "cpu_vs_embree_ao_loft_threads_1": entry(0.4, 0.5, 2e6, 5e6, "rays/s"),
    "cpu_vs_embree_ao_loft_threads_all": entry(0.5, 0.5, 3e6, 6e6, "rays/s"),
    # The opencl run failed (error_occurred, whatever its items_per_second): no numerator.
    "opencl_vs_cpu_ao_loft": entry(None, 1.0, None, 3e6, "rays/s"),
    # A run without run_name is found by its name.
    "cpu_vs_embree_ao_city_threads_1": entry(0.25, 0.5, 1e6, 4e6, "rays/s"),
    # Not run at all; a run without items_per_second does not count.
    "cpu_vs_embree_ao_city_threads_all": entry(None, 0.5, None, None, "rays/s"),
    "opencl_vs_cpu_ao_city": entry(None, 1.0, None, None, "rays/s"),
    "cpu_vs_embree_ao_courtyard_threads_1": entry(None, 0.5, None, None, "rays/s"),
    "cpu_vs_embree_ao_courtyard_threads_all": entry(None, 0.5, None, None, "rays/s"),
    "opencl_vs_cpu_ao_courtyard": entry(None, 1.0, None, None, "rays/s"),
    # The loft AO TimingModel run (not the full-GPU one listed first) against 50e6 per core;
    # the build against 1e6 triangles/s.
    "timing_model_lane_instructions_per_core": entry(0.2, 1.0, 1e7, 50e6, LANES),
    "bvh_build_triangles_per_second": entry(1.5, 1.0, 1.5e6, 1e6, "triangles/s"),
    "bvh_build_vs_embree": entry(0.5, 0.75, 1.5e6, 3e6, "triangles/s"),
    "bvh_build_vs_embree_city": entry(None, 0.75, None, None, "triangles/s"),
    "trace_write_instructions_per_second": entry(4e7, None, 4e7, 1.0, "instructions/s"),
    "trace_read_instructions_per_second": entry(1e8, None, 1e8, 1.0, "instructions/s"),
    "trace_replay_instructions_per_second": entry(None, None, None, 1.0, "instructions/s"),
    # The loft's frame in 2500 ms and 300 MB against 3 s and 600 MB; the courtyard's failed.
    "timing_frame_1080p_loft_seconds": entry(1.2, 1.0, 3.0, 2.5, "s: limit / wall time"),
    "timing_frame_1080p_loft_memory": entry(2.0, 1.0, 600e6, 3e8, "bytes: limit / peak resident"),
    "timing_frame_1080p_courtyard_seconds": entry(None, 1.0, 3.0, None, "s: limit / wall time"),
    "timing_frame_1080p_courtyard_memory": entry(None, 1.0, 600e6, None,
                                                 "bytes: limit / peak resident"),
    # The host, from the bench's host_* context keys (bench/host_context.cpp).
    "_machine": {"cpus": 2, "date": "2026-01-02T03:04:05+00:00", "cpu_model": "AMD EPYC",
                 "isa": "sse4.2 avx avx2 fma avx512f avx512bw avx512dq avx512vl",
                 "vector_bits": 512, "l1d_bytes": 32768, "l2_bytes": 1048576,
                 "l3_bytes": 33554432},
}


class BenchSummary(ScratchTestCase):
    def summarize(self, benchmarks=BENCHMARKS):
        return run_script("bench_summary.py", benchmarks, self.path("summary.json"))

    def read_summary(self):
        with open(self.path("summary.json"), encoding="utf-8") as f:
            return f.read()

    def test_every_key_in_order(self):
        done = self.summarize()
        self.assertEqual(done.returncode, 0, done.stderr)
        summary = json.loads(self.read_summary())
        self.assertEqual(list(summary), list(EXPECTED))
        for key, expected in EXPECTED.items():
            self.assertEqual(summary[key], expected, key)
        self.assert_no_partial_files(self.scratch)

    def test_bad_input_keeps_the_previous_summary(self):
        self.assertEqual(self.summarize().returncode, 0)
        before = self.read_summary()
        broken = self.path("broken.json")
        with open(broken, "w", encoding="utf-8") as f:
            f.write('{"benchmarks": [')
        self.assert_one_line_error(self.summarize(broken), "bench_summary.py: ", broken,
                                   "not JSON")
        with open(broken, "w", encoding="utf-8") as f:
            json.dump({"context": {}}, f)
        self.assert_one_line_error(self.summarize(broken), "missing key 'benchmarks'")
        self.assert_one_line_error(self.summarize(self.path("none.json")),
                                   "none.json: No such file or directory")
        self.assertEqual(self.read_summary(), before)
        self.assert_no_partial_files(self.scratch)

    def test_repetitions_are_summarized_by_their_median(self):
        def run(name, value, **extra):
            return dict({"name": name, "run_name": name, "run_type": "iteration",
                         "items_per_second": value}, **extra)

        def aggregate(name, kind, value, **extra):
            return dict({"name": f"{name}_{kind}", "run_name": name, "run_type": "aggregate",
                         "aggregate_name": kind, "items_per_second": value}, **extra)

        cpu = "Traversal/cpu/loft/ao/threads:1/min_time:0.500/real_time"
        embree = "Traversal/embree/loft/ao/threads:1/min_time:0.500/real_time"
        frame = "TimingFrame/loft/ao_1920x1080_exact_and_lod30/iterations:3/manual_time"
        seconds = {"time_unit": "s", "max_rss_bytes": 4e8}
        benchmarks = [run(cpu, 1e6), run(cpu, 4e6), run(cpu, 2e6),
                      aggregate(cpu, "mean", 7e6 / 3), aggregate(cpu, "median", 2e6),
                      run(embree, 5e6), run(embree, 5e6), aggregate(embree, "median", 5e6),
                      run(frame, 0.2, real_time=5.0, **seconds),
                      aggregate(frame, "mean", 0.4, real_time=2.6, **seconds),
                      aggregate(frame, "median", 0.5, real_time=2.0,
                                **dict(seconds, max_rss_bytes=3e8))]
        path = self.path("repetitions.json")
        with open(path, "w", encoding="utf-8") as f:
            json.dump({"context": {"num_cpus": 2}, "benchmarks": benchmarks}, f)
        done = self.summarize(path)
        self.assertEqual(done.returncode, 0, done.stderr)
        summary = json.loads(self.read_summary())
        self.assertEqual(summary["cpu_vs_embree_ao_loft_threads_1"],
                         entry(0.4, 0.5, 2e6, 5e6, "rays/s"))
        self.assertEqual(summary["timing_frame_1080p_loft_seconds"],
                         entry(1.5, 1.0, 3.0, 2.0, "s: limit / wall time"))
        self.assertEqual(summary["timing_frame_1080p_loft_memory"],
                         entry(2.0, 1.0, 600e6, 3e8, "bytes: limit / peak resident"))
        # A run from before the bench recorded its host: the host's keys are null.
        self.assertEqual(summary["_machine"],
                         {"cpus": 2, "date": None, "cpu_model": None, "isa": None,
                          "vector_bits": None, "l1d_bytes": None, "l2_bytes": None,
                          "l3_bytes": None})


if __name__ == "__main__":
    unittest.main()
