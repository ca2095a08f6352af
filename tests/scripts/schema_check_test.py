#!/usr/bin/env python3
"""scripts/schema_check.py with the built bvhsim ($BVHSIM_EXE): a render's stats.json and a
timing report conform to docs/schema.json; a wrong type, an unknown field and a missing field
are each named by path, exit 1; a file the schema does not describe is one line, exit 2.

Writes into a scratch folder (script_runner.py)."""
import json
import os
import subprocess
import unittest

from script_runner import ScratchTestCase, import_scripts, run_script

BVHSIM = os.environ.get("BVHSIM_EXE", "")
import_scripts()
import schema_check  # noqa: E402  (scripts/ is importable only after import_scripts)


@unittest.skipUnless(BVHSIM, "needs BVHSIM_EXE, the built bvhsim (CTest sets it)")
class SchemaCheck(ScratchTestCase):
    def render(self):
        out = os.path.join(self.scratch, "render")
        subprocess.run([BVHSIM, "render", "--scene", "cornell", "--size", "8x8", "--angle", "30",
                        "--out", out], check=True, capture_output=True)
        return os.path.join(out, "stats.json")

    def test_written_files_conform(self):
        timing = os.path.join(self.scratch, "timing.json")
        done = subprocess.run([BVHSIM, "timing", "--scene", "cornell", "--size", "8x8",
                               "--angle", "30", "--json"], check=True, capture_output=True,
                              text=True)
        with open(timing, "w", encoding="utf-8") as f:
            f.write(done.stdout)
        check = run_script("schema_check.py", self.render(), timing)
        self.assertEqual(check.returncode, 0, check.stderr)
        self.assertEqual(len(check.stdout.splitlines()), 2)
        self.assertIn("conforms to RenderStats", check.stdout)
        self.assertIn("conforms to TimingCommandReport", check.stdout)

    def test_violations_are_named_by_path(self):
        stats_path = self.render()
        with open(stats_path, encoding="utf-8") as f:
            stats = json.load(f)
        stats["lod"]["by_ray_type"]["camera"]["rays"] = 1.5
        stats["surprise"] = True
        del stats["images"]["lod_png"]
        with open(stats_path, "w", encoding="utf-8") as f:
            json.dump(stats, f)
        check = run_script("schema_check.py", stats_path)
        self.assertEqual(check.returncode, 1)
        lines = check.stderr.splitlines()
        self.assertIn(f"{stats_path}: lod.by_ray_type.camera.rays: expected integer, got number",
                      lines)
        self.assertTrue(any(line.startswith(f"{stats_path}: surprise: not a field")
                            for line in lines), lines)
        self.assertIn(f"{stats_path}: images.lod_png: missing", lines)

    def test_an_undescribed_file_is_one_line(self):
        other = os.path.join(self.scratch, "other.json")
        with open(other, "w", encoding="utf-8") as f:
            f.write("{}")
        check = run_script("schema_check.py", other)
        self.assertEqual(check.returncode, 2)
        self.assertEqual(len(check.stderr.splitlines()), 1, check.stderr)
        self.assertIn("no file named other.json", check.stderr)

    def test_the_module_agrees_on_nullable_and_map_fields(self):
        schema = schema_check.load_schema()
        cost = {"$ref": "#/$defs/RayCost"}
        value = {"rays": 1, "box_fetches": 2, "tri_fetches": 3, "range_fetches": 0,
                 "fetches": 5, "proxies": 0, "stack_overflows": 0, "misses": 0,
                 "traversal_seconds": 0.1, "cycles": None, "wave_cycles": None}
        self.assertEqual(schema_check.violations(schema, cost, value, ""), [])
        value["misses"] = None
        self.assertEqual(schema_check.violations(schema, cost, value, ""),
                         ["misses: expected integer, got null"])


if __name__ == "__main__":
    unittest.main()
