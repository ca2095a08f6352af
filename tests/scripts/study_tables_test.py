#!/usr/bin/env python3
"""scripts/study_tables.py: the break-even cost of equal-cost curves on synthetic curves with a
known crossing (exact error 1 / cost; LOD 0.8x the cost per spp with a bias floor; a frame with
fixed costs).

Reads and writes nothing; tests/scripts/study_tables_rows_test.py reads fixture tables."""
import math
import os
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import study_tables  # noqa: E402


def curve(spps, bias, noise=1.0):
    # Per spp s: exact costs s with error noise / s; LOD costs 0.8 s with error bias + noise / s.
    return {"cost": "cycles", "spp": spps,
            "exact": [(s, noise / s, None) for s in spps],
            "lod": [(0.8 * s, bias + noise / s, None) for s in spps]}


class BreakEven(unittest.TestCase):
    def test_measured_crossing(self):
        # 1 / C = 0.05 + 0.8 / C  =>  C = 4, inside spps 1..16.
        even = study_tables.break_even(curve([1, 2, 4, 8, 16], 0.05))
        self.assertEqual(even["how"], "measured")
        self.assertAlmostEqual(even["cost"], 4.0, delta=0.4)

    def test_extrapolated_beyond_the_measured_spps(self):
        even = study_tables.break_even(curve([1, 2], 0.05))
        self.assertEqual(even["how"], "extrapolated")
        self.assertAlmostEqual(even["cost"], 4.0, places=6)  # the model is exact here

    def test_a_frame_with_fixed_costs_reads_spp_from_the_cost_line(self):
        # Exact costs 500 + 1000 s with error 1 / s, LOD 400 + 800 s with 0.05 + 0.4 / s (spp
        # 1, 2: no crossing measured). They meet where 1000 / (C - 500) = 0.05 + 320 / (C - 400):
        # 0.05 C^2 - 725 C + 250000 = 0, the root beyond the measured costs.
        spps = [1, 2]
        c = {"cost": "cycles", "spp": spps, "bias": None,
             "exact": [(500 + 1000 * s, 1.0 / s, None) for s in spps],
             "lod": [(400 + 800 * s, 0.05 + 0.4 / s, None) for s in spps]}
        even = study_tables.break_even(c)
        self.assertEqual((even["how"], even["floor"]), ("extrapolated", "fitted"))
        self.assertAlmostEqual(even["cost"], (725 + math.sqrt(725 ** 2 - 0.2 * 250000)) / 0.1,
                               places=6)

    def test_no_bias_no_break_even(self):
        even = study_tables.break_even(curve([1, 2, 4], 0.0))
        self.assertEqual(even["how"], "lod lower throughout")

    def test_one_point_is_not_a_curve(self):
        self.assertEqual(study_tables.break_even(curve([4], 0.05))["how"], "none")

    def test_exact_lower_throughout(self):
        even = study_tables.break_even(curve([1, 2, 4], 2.0))
        self.assertEqual(even["how"], "exact lower throughout")

    def test_tail_flag(self):
        self.assertTrue(study_tables.tail_dominated({"total_over_balanced_lod": 1.3}))
        self.assertFalse(study_tables.tail_dominated({"total_over_balanced_lod": 1.2}))
        self.assertFalse(study_tables.tail_dominated({}))

    def test_curves_read_rows_by_spp(self):
        rows = [{"scene": "s", "mode": "ao", "ao_length": 1.0, "angle": 30.0, "spp": spp,
                 "full_gpu_cycles_exact": 10 * spp, "full_gpu_cycles_lod": 8 * spp,
                 "exact_ref_relmse": 1.0 / spp, "lod_ref_relmse": 0.1 + 1.0 / spp,
                 "exact_ref_relmse_ci95": 0.01, "lod_ref_relmse_ci95": None}
                for spp in (4, 1, 2)]
        (key, c), = study_tables.curves(rows).items()
        self.assertEqual(c["spp"], [1, 2, 4])
        self.assertEqual(c["exact"][0], (10, 1.0, 0.01))
        self.assertEqual(c["lod"][2], (32, 0.35, None))
        self.assertEqual(c["cost"], "full_gpu_cycles")

    def test_without_full_gpu_cycles_the_cost_is_node_reads(self):
        rows = [{"scene": "s", "mode": "ao", "ao_length": 1.0, "angle": 30.0, "spp": spp,
                 "cycles_exact": 10 * spp, "cycles_lod": 8 * spp, "node_reads_exact": 100 * spp,
                 "node_reads_lod": 90 * spp, "exact_ref_relmse": 1.0 / spp,
                 "lod_ref_relmse": 2.0 / spp}
                for spp in (1, 2)]
        (key, c), = study_tables.curves(rows).items()
        self.assertEqual(c["cost"], "node_reads")
        self.assertEqual(c["exact"][1][0], 200)


if __name__ == "__main__":
    unittest.main()
