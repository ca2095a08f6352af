#!/usr/bin/env python3
"""scripts/plot_study.py on the tiny study of study_fixture.py (matplotlib's Agg backend): which
plots it draws, each a PNG whose size says how many panels or lines it has, and which it
leaves out when the rows cannot fill them.

Reads the fixture it writes; writes into a scratch folder (script_runner.py)."""
import json
import os
import struct
import unittest

import study_fixture
from script_runner import ScratchTestCase, run_script


def png_size(path):
    """(width, height) in pixels from the PNG's IHDR chunk."""
    with open(path, "rb") as f:
        head = f.read(24)
    if head[:8] != b"\x89PNG\r\n\x1a\n" or head[12:16] != b"IHDR":
        raise AssertionError(f"{path}: not a PNG")
    return struct.unpack(">II", head[16:24])


class PlotStudy(ScratchTestCase):
    def plot(self, *tables):
        done = run_script("plot_study.py", *tables, "--out", self.path("plots"))
        self.assertEqual(done.returncode, 0, done.stderr)
        with open(self.path("plots", "plots.json"), encoding="utf-8") as f:
            drawn = json.load(f)["plots"]
        pictures = sorted(n for n in os.listdir(self.path("plots")) if n != "plots.json")
        self.assertEqual(sorted(drawn), pictures, "the manifest lists every picture drawn")
        return {name: png_size(self.path("plots", name)) for name in pictures}

    def test_every_plot_of_a_full_study(self):
        study = study_fixture.write_study(self.path("in"))
        sizes = self.plot(study["ao"], study["pt"])
        self.assertEqual(sizes, {
            "angle.png": (1540, 418),  # 3 panels, 14 x 3.8 inches at 110 dpi
            "ao_length.png": (1100, 418),  # three AO lengths: drawn
            "speed_error.png": (1100, 418),
            # A panel per curve with two spps or more: AO at the middle length, PT with shadow
            # rays exact and deeper (the AO lengths 0.5 and 2 have one spp): 3 x 5.2 inches.
            "convergence.png": (1716, 440),
            # A line of three fronts per panel: AO at each of the three lengths, PT: 3 x 5.4 by
            # 4 x 3.9 inches.
            "pareto.png": (1782, 1716),
            # The exact line and one per angle (0, 10, 30) at the middle AO length, 100 dpi.
            "sheet_ao.png": (1280, 760),
            "sheet_pt.png": (1280, 380),  # PT with shadow rays exact: one angle (10)
        })

    def test_plots_the_rows_cannot_fill_are_left_out(self):
        rows = [r for r in study_fixture.ao_rows() if r["spp"] == 4 and r["ao_length"] == 1.0]
        table = self.path("in", "table.json")
        study_fixture.write_table(table, rows)
        sizes = self.plot(table)
        # One spp: no convergence curve; one AO length: no length plot; no PT rows: no sheet;
        # a Pareto front of one panel (exact and T = 0, 10, 30).
        self.assertEqual(sorted(sizes), ["angle.png", "pareto.png", "sheet_ao.png",
                                         "speed_error.png"])
        self.assertEqual(sizes["pareto.png"], (1782, 429))

    def test_a_second_run_leaves_no_picture_of_the_first(self):
        study = study_fixture.write_study(self.path("in"))
        self.assertIn("ao_length.png", self.plot(study["ao"], study["pt"]))
        rows = [r for r in study_fixture.ao_rows() if r["spp"] == 4 and r["ao_length"] == 1.0]
        table = self.path("in", "one_length.json")
        study_fixture.write_table(table, rows)
        # The same folder: the first run's length plot, convergence and PT sheet are gone.
        self.assertEqual(sorted(self.plot(table)), ["angle.png", "pareto.png", "sheet_ao.png",
                                                    "speed_error.png"])

    def test_no_errors_against_a_reference_no_pareto_front(self):
        rows = [dict(r, exact_ref_relmse=None, lod_ref_relmse=None, lod_bias_relmse=None)
                for r in study_fixture.ao_rows() if r["spp"] == 4 and r["ao_length"] == 1.0]
        table = self.path("in", "table.json")
        study_fixture.write_table(table, rows)
        self.assertNotIn("pareto.png", self.plot(table))

    def test_a_bad_table_is_one_line_and_writes_nothing(self):
        table = self.path("table.json")
        with open(table, "w", encoding="utf-8") as f:
            json.dump({"rows": [{"scene": "tiny"}]}, f)
        done = run_script("plot_study.py", table, "--out", self.path("plots"))
        self.assert_one_line_error(done, "not a `bvhsim sweep` table of this version: rows[0].view")
        self.assertFalse(os.path.exists(self.path("plots")))


if __name__ == "__main__":
    unittest.main()
