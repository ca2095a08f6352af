#!/usr/bin/env python3
"""scripts/make_report.py on the tiny study of study_fixture.py: the headline's rows, order and
cells (the break-even of each kind of curve among them), the compact headline, the page's
links and run table, rows.json, and a bad table leaving the previous report as it was.

Reads the fixture it writes; writes into a scratch folder (script_runner.py)."""
import json
import os
import unittest

import study_fixture
from script_runner import ScratchTestCase, import_scripts, run_script
from study_fixture import AO30_CROSSING

import_scripts()
import study_tables  # noqa: E402


def markdown_rows(text):
    """The first markdown table in TEXT as a list of {header: cell}."""
    all_lines = text.splitlines()
    first = next(i for i, line in enumerate(all_lines) if line.startswith("|"))
    lines = []
    for line in all_lines[first:]:
        if not line.startswith("|"):
            break
        lines.append(line)
    cells = [[c.strip() for c in line.strip("|").split("|")] for line in lines]
    header, body = cells[0], cells[2:]
    return [dict(zip(header, row)) for row in body]


class MakeReport(ScratchTestCase):
    def setUp(self):
        super().setUp()
        self.study = study_fixture.write_study(self.path("in"))
        self.plots = self.path("report", "plots")
        os.makedirs(self.plots)
        drawn = ["convergence.png", "sheet_pt.png"]
        for name in drawn + ["speed_error.png"]:  # linked only: any bytes will do
            with open(os.path.join(self.plots, name), "wb") as f:
                f.write(b"png")
        # As plot_study.py records them: speed_error.png is left from another run's tables.
        study_fixture.write_json(os.path.join(self.plots, "plots.json"), {
            "tables": study_tables.tables_checksums([self.study["ao"], self.study["pt"]]),
            "plots": drawn})
        self.out = self.path("report")

    def make_report(self, *extra):
        return run_script("make_report.py", self.study["ao"], self.study["pt"], "--plots",
                          self.plots, "--out", self.out, *extra)

    def read(self, name):
        with open(os.path.join(self.out, name), encoding="utf-8") as f:
            return f.read()

    def test_headline_rows_cells_and_break_even(self):
        done = self.make_report("--runtime", "42.4", "--preset", "tiny", "--visits",
                                self.study["visits"])
        self.assertEqual(done.returncode, 0, done.stderr)
        summary = self.read("summary.md")
        self.assertEqual(done.stdout, summary + "\n")  # it prints summary.md
        self.assertIn("Preset tiny. Scene(s): tiny. AO 16x8 pixels, spp 1,2,4,8, reference 64 spp,"
                      " 3 seeds; PT 16x8 pixels, spp 1,2, reference 32 spp, 3 seeds.", summary)
        rows = markdown_rows(summary)
        # The LOD rows at the middle AO length and the headline spp (AO 4 of 1 to 8, PT the
        # largest, 2), T > 0, by mode, shadow cone ('' for AO, 'deeper' before 'exact'), angle.
        self.assertEqual([(r["mode"], r["T (deg)"], r["shadow rays"], r["spp"]) for r in rows],
                         [("ao", "10", "-", "4"), ("ao", "30", "-", "4"),
                          ("pt", "30", "deeper", "2"), ("pt", "10", "exact", "2")])
        even = [r["break-even cost (full-GPU cycles)"] for r in rows]
        # Each cell says which LOD floor its figure rests on: none where the curves say it,
        # the fitted one where the PT rows have no bias render.
        self.assertEqual(even[0], "< 1000.000 (~1 exact spp): exact lower at every measured cost"
                                  " (floor: none)")
        self.assertEqual(even[1], f"{AO30_CROSSING:.3f} (~{AO30_CROSSING / 1000:.3g} exact spp),"
                                  " measured (floor: none, the curves cross)")
        self.assertEqual(even[2], "12000.000 (~12 exact spp), extrapolated (floor: fitted 0.050)")
        self.assertEqual(even[3], "not reached: LOD lower at every measured cost, no bias floor "
                                  "in the fit (floor: none)")
        self.assertEqual({r["LOD policy"] for r in rows}, {"paper"})  # no lod_policy column
        ao30 = rows[1]
        self.assertEqual(ao30["tan T"], "0.577")
        self.assertEqual(ao30["rel. cycles [band]"], "0.800 [0.750–0.850]")
        self.assertEqual(ao30["tail-dominated"], "yes")  # total_over_balanced_lod 1.3 > 1.25
        self.assertEqual(rows[0]["tail-dominated"], "no")  # 1.1
        self.assertEqual(ao30["AO rays missing"], "5.00e-03")  # below 0.01: exponent notation
        self.assertEqual(ao30["exact relMSE vs ref"], "0.250 ± 0.02")
        self.assertEqual(ao30["LOD FLIP vs ref"], "0.250")  # no interval: no ±
        self.assertEqual(ao30["exact mean bias"], "1.00e-03 ± 2.0e-03")
        self.assertEqual(ao30["lod_bias relMSE (spp)"], "0.300 (64)")
        self.assertEqual(rows[2]["rel. fetches AO"], "n/a")  # PT rows have no AO figures
        self.assertIn(f"- {study_fixture.WHY}", summary)
        self.assertIn("Study wall time: 42 s.", summary)

    def test_compact_headline(self):
        self.assertEqual(self.make_report().returncode, 0)
        rows = markdown_rows(self.read("headline.md"))
        self.assertEqual(len(rows), 4)
        self.assertEqual(len(rows[0]), 14)
        self.assertEqual(rows[1]["rel. fetches AO / all"], "0.500 / 0.600")
        self.assertEqual(rows[1]["rel. cycles [band]"], "0.800 [0.750–0.850] (tail)")
        self.assertEqual(rows[0]["rel. cycles [band]"], "0.900 [0.850–0.950]")
        self.assertEqual(rows[3]["relMSE vs ref exact / LOD"], "0.500 ± 0.02 / 0.200 ± 0.03")
        self.assertEqual(rows[2]["break-even (full-GPU cycles)"],
                         "12000.000 (~12 exact spp), extrapolated (floor: fitted 0.050)")

    def test_page_links_the_plots_present_and_every_run(self):
        done = self.make_report("--visits", self.study["visits"])
        self.assertEqual(done.returncode, 0, done.stderr)
        page = self.read("index.html")
        self.assertIn('<img src="plots/convergence.png" width="720"', page)
        self.assertNotIn("plots/speed_error.png", page)  # not drawn from these tables
        self.assertIn('<h3>PT</h3><a href="plots/sheet_pt.png">', page)
        self.assertNotIn("<h3>AO</h3>", page)
        runs = page[page.index("<h2>Every run</h2>"):]
        self.assertEqual(runs.count("<tr><td>"), 18)  # 14 AO rows and 4 PT rows
        self.assertIn("<a href='../in/study/ao/runs/tiny_ao_L1_S4_T30/stats.json'>", runs)
        # The why line, escaped, linking its run's page.
        self.assertIn("<li><a href='../in/visits/tiny_ao30/index.html'>LOD proxies replace 40 %"
                      " of the box fetches of AO rays &lt;at T=30&gt;</a></li>", page)
        self.assertIn("<td>12000.000 (~12 exact spp), extrapolated (floor: fitted 0.050)</td>",
                      page)

    def test_rows_json_holds_every_row_with_its_table_folder(self):
        self.assertEqual(self.make_report().returncode, 0)
        rows = json.loads(self.read("rows.json"))
        self.assertEqual(len(rows), 18)
        folders = {r["table_dir"] for r in rows}
        self.assertEqual(folders, {os.path.dirname(self.study["ao"]),
                                   os.path.dirname(self.study["pt"])})
        self.assert_no_partial_files(self.out)

    def test_a_bad_table_is_one_line_and_leaves_the_report(self):
        self.assertEqual(self.make_report().returncode, 0)
        before = {name: self.read(name) for name in ("summary.md", "index.html", "rows.json")}
        with open(self.study["pt"], "w", encoding="utf-8") as f:
            f.write('{"rows": [')  # cut short
        done = self.make_report()
        self.assert_one_line_error(done, "make_report.py: ", self.study["pt"], "not JSON")
        self.assertEqual({name: self.read(name) for name in before}, before)
        with open(self.study["pt"], "w", encoding="utf-8") as f:
            json.dump({"columns": []}, f)
        self.assert_one_line_error(self.make_report(), "not a `bvhsim sweep` table")

    def test_pictures_of_other_tables_are_not_linked(self):
        with open(self.study["pt"], "a", encoding="utf-8") as f:
            f.write("\n")  # another table than the one the plots were drawn from
        self.assertEqual(self.make_report().returncode, 0)
        page = self.read("index.html")
        self.assertNotIn("plots/", page)

    def test_a_missing_table_is_one_line(self):
        done = run_script("make_report.py", self.path("none.json"), "--plots", self.plots,
                          "--out", self.out)
        self.assert_one_line_error(done, "none.json: No such file or directory")


    def test_where_the_time_went_sums_the_sweeps_phases_and_the_studys_steps(self):
        for mode, seconds in (("ao", 10.0), ("pt", 30.0)):
            folder = os.path.dirname(os.path.abspath(self.study[mode]))
            with open(os.path.join(folder, "phases.json"), "w", encoding="utf-8") as f:
                json.dump({"scene_and_bvh": seconds, "references": 2 * seconds,
                           "timing_model": 1.0}, f)
        steps = self.path("steps.json")
        with open(steps, "w", encoding="utf-8") as f:
            json.dump({"ao_sweep": 40, "pt_sweep": 110, "visits": 5}, f)
        done = self.make_report("--runtime", "160", "--steps", steps)
        self.assertEqual(done.returncode, 0, done.stderr)
        summary = self.read("summary.md")
        for row in ("| scene and BVH | 40.0 | 25 % |", "| references | 80.0 | 50 % |",
                    "| of which: timing model | 2.0 | 1 % |",
                    "| the AO sweep, whole | 40.0 | 25 % |", "| node-visit reports | 5.0 | 3 % |"):
            self.assertIn(row, summary)
        self.assertNotIn("LOD bias renders", summary)  # a phase no file reports is left out
        self.assertIn("<h2>Where the time went</h2>", self.read("index.html"))

    def test_no_phase_files_no_phase_table(self):
        self.assertEqual(self.make_report().returncode, 0)
        self.assertNotIn("Where the study's wall time went", self.read("summary.md"))


if __name__ == "__main__":
    unittest.main()
