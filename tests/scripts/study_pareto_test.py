#!/usr/bin/env python3
"""scripts/study_pareto.py and the break-even's LOD floor (scripts/study_tables.py): dominance on
hand-made points (both axes, ties, the exact renderer among the points), the cheapest point
per error budget, rows without a lod_policy column read as the paper's rule, two policies as
two series (and two curves, two headline rows), the measured floor used where a lod_bias
render exists and the report saying so.

Reads the fixture tables it writes; writes into a scratch folder (script_runner.py)."""
import os
import unittest

import study_fixture
from script_runner import ScratchTestCase, import_scripts, run_script

import_scripts()
import make_report  # noqa: E402
import study_pareto  # noqa: E402
import study_tables  # noqa: E402


def point(label, cycles, error, exact=False):
    """A hand-made point: COST cycles (fetches the same), ERROR on every error axis."""
    return {"label": label, "exact": exact, "policy": "exact" if exact else "paper",
            "shadow_cone": "", "angle": None if exact else 10.0, "cycles": cycles,
            "fetches": cycles, "bias_relmse": error, "relmse": error, "bias_flip": None}


class Dominance(unittest.TestCase):
    def test_a_point_worse_on_both_axes_is_dominated(self):
        flags = study_pareto.dominated_flags([(1.0, 0.1), (0.8, 0.05), (0.9, 0.2), (0.7, 0.3)])
        # (0.8, 0.05) beats (1.0, 0.1) and (0.9, 0.2) on both; (0.7, 0.3) is cheaper than all.
        self.assertEqual(flags, [True, False, True, False])

    def test_ties(self):
        # Equal points do not dominate each other; equal on one axis and better on the other
        # does.
        self.assertEqual(study_pareto.dominated_flags([(0.8, 0.1), (0.8, 0.1)]), [False, False])
        self.assertEqual(study_pareto.dominated_flags([(0.8, 0.1), (0.8, 0.05)]), [True, False])
        self.assertEqual(study_pareto.dominated_flags([(0.9, 0.1), (0.8, 0.1)]), [True, False])

    def test_a_point_without_a_figure_is_not_on_the_front(self):
        self.assertEqual(study_pareto.dominated_flags([(1.0, 0.1), None, (1.1, 0.2)]),
                         [False, None, True])

    def test_the_exact_renderer_is_a_point_of_the_front(self):
        # AO at length 1, spp 4: exact relMSE 0.25 at cost 1; a LOD configuration that costs
        # more than exact (1.05) with more error is dominated by the exact point alone.
        rows = [r for r in study_fixture.ao_rows() if r["ao_length"] == 1.0]
        rows += [dict(r, angle=5.0, relative_cycles=1.05, lod_ref_relmse=0.3)
                 for r in rows if r["angle"] == 10.0]
        (key, points), = study_pareto.fronts(rows).items()
        self.assertEqual(key, ("tiny", "A", "ao", 1.0, "radv"))
        by_label = {p["label"]: p for p in points}
        self.assertEqual(list(by_label), ["exact", "paper@0", "paper@5", "paper@10", "paper@30"])
        self.assertEqual((by_label["exact"]["cycles"], by_label["exact"]["relmse"]), (1.0, 0.25))
        self.assertTrue(by_label["paper@5"]["dominated"][("cycles", "relmse")])
        self.assertFalse(by_label["exact"]["dominated"][("cycles", "relmse")])
        # T = 0 costs what exact costs (1.0) with the same error: a tie, neither dominated.
        self.assertFalse(by_label["paper@0"]["dominated"][("cycles", "relmse")])
        # T = 10: 0.5 at 0.9 of the cost, T = 30: 0.5 at 0.8: T = 10 is dominated.
        self.assertTrue(by_label["paper@10"]["dominated"][("cycles", "relmse")])
        self.assertFalse(by_label["paper@30"]["dominated"][("cycles", "relmse")])
        # The exact renderer has no FLIP of a bias render: off that front.
        self.assertIsNone(by_label["exact"]["dominated"][("cycles", "bias_flip")])

    def test_the_exact_bias_figure_is_its_noise_at_the_bias_spp(self):
        # Exact relMSE 1 / spp: alpha = 1, so an exact render at the bias render's 64 spp holds
        # 1 / 64; the LOD points carry the bias render's own figure.
        rows = [r for r in study_fixture.ao_rows() if r["ao_length"] == 1.0]
        (_, points), = study_pareto.fronts(rows).items()
        self.assertAlmostEqual(points[0]["bias_relmse"], 1 / 64, places=12)
        self.assertTrue(points[0]["bias_estimated"])
        self.assertEqual({p["bias_relmse"] for p in points[1:]}, {0.3})


class Budgets(unittest.TestCase):
    POINTS = [point("exact", 1.0, 0.1, exact=True), point("a", 0.6, 0.4), point("b", 0.8, 0.12),
              point("c", 0.8, 0.11), point("d", 0.95, 0.1)]

    def test_the_cheapest_point_within_a_budget(self):
        def cheapest(budget):
            best = study_pareto.cheapest_within(self.POINTS, "cycles", "relmse", budget)
            return best and best["label"]
        self.assertEqual(cheapest(0.1), "d")  # at most: 0.1 is within 0.1; d costs less than exact
        self.assertEqual(cheapest(0.115), "c")
        self.assertEqual(cheapest(0.12), "c")  # b and c cost 0.8: the lower error
        self.assertEqual(cheapest(1.0), "a")
        self.assertIsNone(cheapest(0.05))

    def test_budgets_are_multiples_of_the_exact_error(self):
        answers = dict(study_pareto.budgets(self.POINTS, "cycles", ("relmse",)))
        self.assertEqual(sorted(answers), sorted(study_pareto.BUDGET_FACTORS))
        budget, best = answers[1.25]["relmse"]
        self.assertAlmostEqual(budget, 0.125)
        self.assertEqual(best["label"], "c")
        self.assertEqual(answers[4.0]["relmse"][1]["label"], "a")


class Policies(unittest.TestCase):
    def test_rows_without_lod_policy_are_the_papers(self):
        row = study_fixture.row("ao", 30.0, 4, 0.5, ao_length=1.0)
        self.assertNotIn("lod_policy", row)
        self.assertEqual(study_tables.policy_of(row), "paper")
        self.assertEqual(study_tables.policy_of(dict(row, lod_policy=None)), "paper")
        # The curve keys of today's tables are as they were; naming the default changes none.
        self.assertEqual(study_tables.series_key(row), ("tiny", "A", "ao", 1.0, ""))
        self.assertEqual(study_tables.series_key(dict(row, lod_policy="paper")),
                         study_tables.series_key(row))
        self.assertEqual(study_pareto.lod_point(row)["label"], "paper@30")

    def test_two_policies_are_two_series(self):
        paper = [r for r in study_fixture.ao_rows() if r["ao_length"] == 1.0 and r["angle"]]
        coverage = [dict(r, lod_policy="coverage:miss=pass", relative_cycles=0.7) for r in paper]
        (_, points), = study_pareto.fronts(paper + coverage).items()
        lines = study_pareto.series(points)
        self.assertEqual(list(lines), [("paper", ""), ("coverage:miss=pass", "")])
        self.assertEqual([p["label"] for p in lines[("coverage:miss=pass", "")]],
                         ["coverage:miss=pass@10", "coverage:miss=pass@30"])
        # Same errors at 0.7 of the cost: every paper point is dominated by its coverage twin.
        self.assertTrue(all(p["dominated"][("cycles", "relmse")]
                            for p in lines[("paper", "")]))
        # The break-even keeps the policies' curves apart.
        evens = study_tables.break_even_by_row(paper + coverage)
        self.assertEqual(len(evens), 4)
        self.assertIn((("tiny", "A", "ao", 1.0, "", "radv", "coverage:miss=pass"), 30.0), evens)
        # The headline: a row per policy and angle, the paper's first, each naming its policy.
        cells = [(r[3], r[4]) for r in make_report.headline_rows(paper + coverage)]
        self.assertEqual(cells, [("10", "paper"), ("30", "paper"), ("10", "coverage:miss=pass"),
                                 ("30", "coverage:miss=pass")])


def bias_curve(bias):
    """Exact error 1 / spp at 1000 cycles per spp; LOD 0.05 + 0.4 / spp at 800 per spp (spp 1,
    2: no crossing measured); BIAS the lod_bias render (spp, error) or None."""
    return {"cost": "full_gpu_cycles", "spp": [1, 2], "bias": bias,
            "exact": [(1000.0, 1.0, None), (2000.0, 0.5, None)],
            "lod": [(800.0, 0.45, None), (1600.0, 0.25, None)]}


class MeasuredFloor(unittest.TestCase):
    def test_the_bias_render_less_its_noise_is_the_floor(self):
        # The bias render at 64 spp on the LOD curve: 0.05 + 0.4 / 64. The floor is 0.05 and
        # exact meets LOD where 1000 / C = 0.05 + 320 / C: C = 13600.
        even = study_tables.break_even(bias_curve((64, 0.05 + 0.4 / 64)))
        self.assertEqual((even["how"], even["floor"]), ("extrapolated", "measured"))
        self.assertAlmostEqual(even["floor_value"], 0.05, places=12)
        self.assertAlmostEqual(even["noise"], 0.4 / 64, places=12)
        self.assertAlmostEqual(even["cost"], 680 / 0.05, places=6)

    def test_the_measured_floor_replaces_the_fitted_one(self):
        # The curve alone fits the floor 0.05; a bias render that holds only its noise
        # (0.4 / 64) says there is none: no break-even.
        fitted = study_tables.break_even(bias_curve(None))
        self.assertEqual((fitted["how"], fitted["floor"]), ("extrapolated", "fitted"))
        self.assertAlmostEqual(fitted["floor_value"], 0.05, places=12)
        within_noise = study_tables.break_even(bias_curve((64, 0.4 / 64)))
        self.assertEqual((within_noise["how"], within_noise["floor"]),
                         ("lod lower throughout", "measured"))
        self.assertIsNone(within_noise["cost"])


class ReportSaysWhichFloor(ScratchTestCase):
    def test_the_break_even_cell_names_the_measured_floor(self):
        # The fixture's PT T=30 deeper curve (LOD 0.05 + 400 / C at 1000 cycles per spp) with a
        # bias render at 64 spp on it, and PT T=10 with one below the noise its curve holds at
        # 64 spp (about 0.5 / 64): no floor.
        bias = {("pt", 30.0): 0.05 + 0.4 / 64, ("pt", 10.0): 0.001}
        rows = [dict(r, lod_bias_spp=64, lod_bias_relmse=bias[(r["mode"], r["angle"])])
                for r in study_fixture.pt_rows()]
        table = self.path("pt", "table.json")
        study_fixture.write_table(table, rows, "pt")
        plots = self.path("plots")
        os.makedirs(plots)
        done = run_script("make_report.py", table, "--plots", plots, "--out", self.path("out"))
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertIn("| 12000.000 (~12 exact spp), extrapolated (floor: measured 0.050 = "
                      "lod_bias relMSE 0.056 at 64 spp less its noise 6.25e-03) |", done.stdout)
        self.assertIn("| not reached: LOD lower at every measured cost, the lod_bias render is "
                      "within its noise (floor: measured", done.stdout)
        self.assertIn("## Pareto front: error against modeled cost", done.stdout)
        self.assertIn("| tiny A PT | paper@30 deeper | paper | 30 | deeper |", done.stdout)


if __name__ == "__main__":
    unittest.main()
