#!/usr/bin/env python3
"""scripts/study_bounces.py: the report's cycles per bounce. AO and untimed rows give no table;
timed path-tracing rows at their headline spp give one row each with every bounce's relative
cycles and the deepest timed bounce's saving against the frame's; the report carries it."""
import unittest

import study_fixture
from script_runner import import_scripts

import_scripts()
import make_report  # noqa: E402
import study_bounces  # noqa: E402

BOUNCES = {"relative_cycles_bounce0": 0.95, "relative_cycles_bounce1": 0.8,
           "relative_cycles_bounce2": 0.7, "relative_cycles_bounce3": None,
           "relative_cycles_bounce4plus": None}


def timed_pt_rows():
    return [dict(r, **BOUNCES) for r in study_fixture.pt_rows()]


class BouncesTable(unittest.TestCase):
    def test_no_timed_path_tracing_gives_no_table(self):
        rows = study_fixture.ao_rows() + study_fixture.pt_rows()  # PT rows without by-bounce
        self.assertEqual(study_bounces.bounce_rows(rows), [])
        self.assertEqual(study_bounces.bounces_markdown(rows), [])

    def test_one_row_per_headline_curve_with_every_bounce(self):
        rows = study_fixture.ao_rows() + timed_pt_rows()
        cells = [dict(zip(study_bounces.BOUNCES_HEADER, row))
                 for row in study_bounces.bounce_rows(rows)]
        # PT at its headline spp (2): T = 10 exact shadows and T = 30 deeper, sorted by shadows.
        self.assertEqual([(c["T"], c["shadow rays"]) for c in cells],
                         [("30", "deeper"), ("10", "exact")])
        first = cells[0]
        self.assertEqual([first[f"bounce {b}"] for b in ("0", "1", "2", "3", "4+")],
                         ["0.950", "0.800", "0.700", "n/a", "n/a"])
        # The frame's relative cycles at T = 30 are 0.8 (saving 0.2); bounce 2 saves 0.3.
        self.assertEqual(first["rel. cycles (frame)"], "0.800")
        self.assertEqual(first["deepest / frame saving"], "1.500")

    def test_a_frame_that_saves_nothing_has_no_ratio(self):
        row = dict(timed_pt_rows()[0], relative_cycles=1.0)
        self.assertIsNone(study_bounces.saving_ratio(row))
        self.assertAlmostEqual(study_bounces.saving_ratio(dict(row, relative_cycles=0.9)), 3.0)

    def test_the_report_has_the_table(self):
        rows = study_fixture.ao_rows() + timed_pt_rows()
        text = make_report.summary_markdown(rows, None, "test", {})
        self.assertIn("## Cycles per bounce", text)
        self.assertIn("about 2x", text)


if __name__ == "__main__":
    unittest.main()
