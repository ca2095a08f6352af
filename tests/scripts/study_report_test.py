#!/usr/bin/env python3
"""scripts/study_report.py, the study's report folder: two studies of different scenes written
one after the other into one out/report leave a report that names no scene of the first (no
page, table, plot or visits run of it), and a report that fails leaves the previous one whole.

Reads the fixture it writes; writes into a scratch folder (script_runner.py)."""
import json
import os
import unittest

import study_fixture
from script_runner import ScratchTestCase, run_script


def renamed(rows, scene):
    return [dict(r, scene=scene, run_dir=r["run_dir"].replace("tiny", scene)) for r in rows]


class StudyReport(ScratchTestCase):
    def write_study(self, name, scenes, lengths):
        """A study of SCENES (AO rows at the given AO lengths, PT rows) under NAME."""
        ao, pt = [], []
        for scene in scenes:
            ao += [r for r in renamed(study_fixture.ao_rows(), scene) if r["ao_length"] in lengths]
            pt += renamed(study_fixture.pt_rows(), scene)
        tables = [self.path(name, "ao", "table.json"), self.path(name, "pt", "table.json")]
        study_fixture.write_table(tables[0], ao, "ao")
        study_fixture.write_table(tables[1], pt, "pt")
        for scene in scenes:
            study_fixture.write_json(self.path(name, "visits", f"{scene}_ao30", "why.json"),
                                     {"why": f"{scene}: LOD proxies replace box fetches"})
        return tables

    def report(self, tables, name):
        return run_script("study_report.py", *tables, "--out", self.path("out", "report"),
                          "--visits", self.path(name, "visits"), "--preset", "tiny")

    def report_text(self):
        """Every file of the report: {relative path: its text, or None for a picture}."""
        files = {}
        root = self.path("out", "report")
        for parent, _, names in os.walk(root):
            for n in names:
                path = os.path.join(parent, n)
                with open(path, "rb") as f:
                    data = f.read()
                files[os.path.relpath(path, root)] = None if n.endswith(".png") else data.decode()
        return files

    def test_the_second_study_names_no_scene_of_the_first(self):
        first = self.write_study("first", ["alpha", "beta"], (0.5, 1.0, 2.0))
        done = self.report(first, "first")
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertIn("plots/ao_length.png", self.report_text())  # three lengths: drawn
        second = self.write_study("second", ["gamma"], (1.0,))
        done = self.report(second, "second")
        self.assertEqual(done.returncode, 0, done.stderr)
        files = self.report_text()
        for path, text in files.items():
            for scene in ("alpha", "beta"):
                self.assertNotIn(scene, path)
                self.assertNotIn(scene, text or "", path)
        self.assertNotIn("plots/ao_length.png", files)  # one length: not drawn, not left over
        self.assertNotIn("ao_length.png", files["index.html"])  # "AO cost against ray length"
        self.assertIn("gamma", files["summary.md"])
        self.assertRegex(files["summary.md"], r"\| plots \(the report's\) \| [0-9.]+ \|")
        with open(self.path("out", "report", "plots", "plots.json"), encoding="utf-8") as f:
            drawn = json.load(f)["plots"]
        self.assertEqual(sorted("plots/" + n for n in drawn),
                         sorted(p for p in files if p.endswith(".png")))
        self.assertEqual(sorted(p for p in files if p.startswith("visits")),
                         ["visits/gamma_ao30/why.json"])
        self.assertEqual(os.listdir(self.path("out")), ["report"])  # nothing staged is left

    def test_a_failed_report_leaves_the_previous_one(self):
        first = self.write_study("first", ["alpha"], (1.0,))
        self.assertEqual(self.report(first, "first").returncode, 0)
        before = self.report_text()
        with open(first[1], "w", encoding="utf-8") as f:
            f.write('{"rows": [')  # cut short
        done = self.report(first, "first")
        self.assert_one_line_error(done, "study_report.py: ", first[1], "not JSON")
        self.assertEqual(self.report_text(), before)
        self.assertEqual(os.listdir(self.path("out")), ["report"])

    def test_a_users_folder_is_not_replaced(self):
        os.makedirs(self.path("out", "report"))
        with open(self.path("out", "report", "notes.txt"), "w", encoding="utf-8") as f:
            f.write("mine\n")
        done = self.report(self.write_study("first", ["alpha"], (1.0,)), "first")
        self.assert_one_line_error(done, "is not an earlier output; not replacing it")
        self.assertEqual(sorted(os.listdir(self.path("out", "report"))), ["notes.txt"])
        self.assertEqual(os.listdir(self.path("out")), ["report"])


if __name__ == "__main__":
    unittest.main()
