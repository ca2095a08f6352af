#!/usr/bin/env python3
"""scripts/study_tables.py on the tables of study_fixture.py: loading them (and refusing what
is not a sweep table), the row selections the headline and the plots read, and the break-even
of each curve. tests/scripts/study_tables_test.py has the break-even on synthetic curves.

Reads the fixture it writes into a scratch folder (script_runner.py)."""
import os
import unittest

import study_fixture
from script_runner import ScratchTestCase, import_scripts

import_scripts()
import study_tables  # noqa: E402


def selection(rows):
    return sorted((r["mode"], r["angle"], r["ao_length"], r["spp"], r["shadow_cone"] or "")
                  for r in rows)


class StudyTablesOnAStudy(ScratchTestCase):
    def setUp(self):
        super().setUp()
        self.study = study_fixture.write_study(self.scratch)
        self.rows = study_tables.load_rows([self.study["ao"], self.study["pt"]])

    def test_load_rows_marks_each_row_with_its_table_folder(self):
        self.assertEqual(len(self.rows), 18)
        self.assertEqual([r["mode"] for r in self.rows], ["ao"] * 14 + ["pt"] * 4)
        self.assertEqual({r["table_dir"] for r in self.rows if r["mode"] == "pt"},
                         {os.path.dirname(self.study["pt"])})
        self.assertEqual(study_tables.run_path(self.rows[0], "lod.png"),
                         os.path.join(os.path.dirname(self.study["ao"]), "runs",
                                      "tiny_ao_L1_S1_T0", "lod.png"))

    def test_default_length_keeps_the_middle_ao_length_and_every_pt_row(self):
        kept = study_tables.default_length_rows(self.rows)
        self.assertEqual({r["ao_length"] for r in kept if r["mode"] == "ao"}, {1.0})
        self.assertEqual(len([r for r in kept if r["mode"] == "ao"]), 12)
        self.assertEqual(len([r for r in kept if r["mode"] == "pt"]), 4)

    def test_headline_spp_is_4_when_measured_else_the_largest(self):
        headline = study_tables.at_headline_spp(study_tables.default_length_rows(self.rows))
        self.assertEqual(selection(headline),  # AO: 4 of 1, 2, 4, 8; PT: 2 of 1, 2
                         [("ao", 0.0, 1.0, 4, ""), ("ao", 10.0, 1.0, 4, ""),
                          ("ao", 30.0, 1.0, 4, ""), ("pt", 10.0, None, 2, "exact"),
                          ("pt", 30.0, None, 2, "deeper")])

    def test_break_even_of_each_curve(self):
        evens = study_tables.break_even_by_row(self.rows)
        ao = ("tiny", "A", "ao", 1.0, "")
        self.assertEqual(evens[(ao, 10.0)], {"cost": 1000.0, "how": "exact lower throughout",
                                             "floor": "none", "floor_value": None})
        self.assertEqual(evens[(ao, 30.0)]["how"], "measured")
        self.assertEqual(evens[(ao, 30.0)]["floor"], "none")  # measured: no model, no floor
        self.assertAlmostEqual(evens[(ao, 30.0)]["cost"], study_fixture.AO30_CROSSING, places=6)
        for length in (0.5, 2.0):  # one spp: not a curve
            self.assertEqual(evens[(("tiny", "A", "ao", length, ""), 30.0)]["how"], "none")
        pt = ("tiny", "A", "pt", 0, "exact")
        self.assertEqual(evens[(pt, 10.0)]["how"], "lod lower throughout")
        self.assertIsNone(evens[(pt, 10.0)]["cost"])
        self.assertEqual(evens[(pt, 10.0)]["floor"], "fitted")  # no bias render: fitted, < 0
        self.assertAlmostEqual(evens[(pt, 10.0)]["floor_value"], -0.1, places=9)
        deeper = evens[(("tiny", "A", "pt", 0, "deeper"), 30.0)]
        self.assertEqual(deeper["how"], "extrapolated")
        self.assertEqual(deeper["floor"], "fitted")
        self.assertAlmostEqual(deeper["floor_value"], 0.05, places=9)
        self.assertAlmostEqual(deeper["cost"], study_fixture.PT_DEEPER_CROSSING, places=6)

    def test_view_names(self):
        self.assertEqual(study_tables.view_of({"view": {"name": "B"}}), "B")
        self.assertEqual(study_tables.view_of({"view": None}), "")
        self.assertEqual(study_tables.view_of({}), "")

    def test_renamed_columns_are_the_schemas_deprecated_ones(self):
        deprecated = {name: node["description"].rsplit("read ", 1)[1].rstrip(")")
                      for name, node in study_fixture.schema_row_fields().items()
                      if node.get("deprecated")}
        self.assertEqual(study_tables.RENAMED_COLUMNS, deprecated)

    def test_a_table_written_before_the_new_names_reads_them_from_the_old(self):
        path = os.path.join(self.scratch, "old", "table.json")
        rows = [dict(r) for r in study_fixture.ao_rows()[:2]]
        for r in rows:
            r["relative_fetches"] = 0.25
            for new in study_tables.RENAMED_COLUMNS.values():
                r.pop(new, None)
        study_fixture.write_table(path, rows)
        with open(path, encoding="utf-8") as f:
            table = study_fixture.json.load(f)
        for r in table["rows"]:  # as the sweep wrote them before the new columns
            for new in study_tables.RENAMED_COLUMNS.values():
                r.pop(new)
        study_fixture.write_json(path, table)
        loaded = study_tables.load_rows([path])
        self.assertEqual([r["relative_node_reads"] for r in loaded], [0.25, 0.25])
        self.assertEqual(loaded[0]["node_reads_exact"], loaded[0]["fetches_exact"])
        self.assertEqual(self.rows[0]["relative_node_reads"], 1.0)  # the fixture's own, T = 0

    def test_what_is_not_a_sweep_table_is_refused_by_name(self):
        cases = {"cut.json": '{"rows": [', "no_rows.json": '{"columns": []}',
                 "list.json": "[1, 2]", "bad_row.json": '{"rows": [1]}'}
        for name, text in cases.items():
            path = self.path(name)
            with open(path, "w", encoding="utf-8") as f:
                f.write(text)
            with self.assertRaises(ValueError) as caught:
                study_tables.load_rows([self.study["ao"], path])
            self.assertIn(path, str(caught.exception))
            self.assertIn("not JSON" if name == "cut.json" else "not a `bvhsim sweep` table",
                          str(caught.exception))


if __name__ == "__main__":
    unittest.main()
