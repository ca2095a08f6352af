#!/usr/bin/env python3
"""scripts/study_formats.py: the report's node-format comparison. One format gives no table;
two give each headline row's formats side by side (the first format first, the exact frame's
cycles against the first format's); a row only one format ran is left out; the headline names
a non-radv format beside its scene."""
import unittest

import study_fixture
from script_runner import import_scripts

import_scripts()
import make_report  # noqa: E402
import study_formats  # noqa: E402


def with_format(rows, name, exact_cycles_scale=1.0, relative_cycles=None):
    out = []
    for r in rows:
        r = dict(r, bvh_format=name)
        r["full_gpu_cycles_exact"] = r["full_gpu_cycles_exact"] * exact_cycles_scale
        if relative_cycles is not None:
            r["relative_cycles"] = relative_cycles
        out.append(r)
    return out


class FormatsTable(unittest.TestCase):
    def test_one_format_gives_no_table(self):
        rows = study_fixture.ao_rows()
        self.assertEqual(study_formats.formats_rows(rows), [])
        self.assertEqual(study_formats.formats_markdown(rows), [])
        self.assertEqual(study_formats.formats_html(rows), [])

    def test_two_formats_side_by_side_first_format_first(self):
        radv = with_format(study_fixture.ao_rows(), "radv")
        amdvlk = with_format(study_fixture.ao_rows(), "amdvlk", exact_cycles_scale=0.5,
                             relative_cycles=0.75)
        table = study_formats.formats_rows(amdvlk + radv)  # amdvlk's rows come first
        header = study_formats.FORMATS_HEADER
        cells = [dict(zip(header, row)) for row in table]
        # T = 10 and 30 at the headline spp (4) and the middle AO length, each under both.
        self.assertEqual([(c["T"], c["node format"]) for c in cells],
                         [("10", "amdvlk"), ("10", "radv"), ("30", "amdvlk"), ("30", "radv")])
        # The second format's exact cycles against the first's: radv's are twice amdvlk's.
        self.assertEqual(cells[1]["exact full-GPU cycles (vs first format)"], "4000.000 (2.000)")
        self.assertEqual(cells[0]["exact full-GPU cycles (vs first format)"], "2000.000")
        self.assertTrue(cells[0]["rel. cycles [band]"].startswith("0.750"))
        self.assertIn("## Node formats", study_formats.formats_markdown(amdvlk + radv))

    def test_the_bytes_cell_reads_the_memory_columns(self):
        row = {"node_bytes_per_ray_exact": 1243.5, "node_bytes_per_ray_lod": 843.8,
               "dram_bytes_per_ray_exact": 22.5, "dram_bytes_per_ray_lod": 6.53}
        self.assertEqual(study_formats.bytes_cell(row), "1244 → 844 (22.5 → 6.5)")
        self.assertEqual(study_formats.bytes_cell(dict(row, node_bytes_per_ray_lod=None)), "n/a")

    def test_a_row_only_one_format_ran_is_left_out(self):
        radv = with_format(study_fixture.ao_rows(), "radv")
        amdvlk = [r for r in with_format(study_fixture.ao_rows(), "amdvlk") if r["angle"] != 10.0]
        cells = [dict(zip(study_formats.FORMATS_HEADER, row))
                 for row in study_formats.formats_rows(radv + amdvlk)]
        self.assertEqual({c["T"] for c in cells}, {"30"})

    def test_the_headline_names_a_non_radv_format_beside_its_scene(self):
        rows = with_format(study_fixture.ao_rows(), "radv")
        rows += with_format(study_fixture.ao_rows(), "amdvlk")
        scenes = [row[0] for row in make_report.headline_rows(rows)]
        self.assertEqual(sorted(set(scenes)), ["tiny", "tiny (amdvlk)"])


if __name__ == "__main__":
    unittest.main()
