#!/usr/bin/env python3
"""scripts/atomic_output.py: a file is replaced only once it is complete; a write that fails
halfway leaves the previous file and no NAME.partial.

Writes into a scratch folder (script_runner.py)."""
import json
import unittest

from script_runner import ScratchTestCase, import_scripts

import_scripts()
import atomic_output  # noqa: E402


class Failure(Exception):
    pass


class AtomicOutput(ScratchTestCase):
    def read(self, name, mode="r"):
        with open(self.path(name), mode) as f:
            return f.read()

    def test_the_file_appears_complete_only_when_the_block_ends(self):
        target = self.path("out.txt")
        with atomic_output.atomic_open(target) as f:
            f.write("first half, ")
            f.flush()
            self.assertEqual(self.read("out.txt.partial"), "first half, ")
            with self.assertRaises(FileNotFoundError):
                self.read("out.txt")
            f.write("second half")
        self.assertEqual(self.read("out.txt"), "first half, second half")
        self.assert_no_partial_files(self.scratch)

    def test_a_failed_write_keeps_the_previous_file(self):
        atomic_output.write_text(self.path("out.txt"), "previous\n")
        with self.assertRaises(Failure):
            with atomic_output.atomic_open(self.path("out.txt")) as f:
                f.write("half")
                raise Failure()
        self.assertEqual(self.read("out.txt"), "previous\n")
        self.assert_no_partial_files(self.scratch)

    def test_bytes_and_json(self):
        with atomic_output.atomic_open(self.path("out.bin"), "wb") as f:
            f.write(b"\x89PNG")
        self.assertEqual(self.read("out.bin", "rb"), b"\x89PNG")
        atomic_output.write_json(self.path("out.json"), {"ratio": 0.5, "text": "±"})
        self.assertEqual(self.read("out.json"), '{\n  "ratio": 0.5,\n  "text": "\\u00b1"\n}\n')
        atomic_output.write_json(self.path("rows.json"), [1], indent=1, newline=False)
        self.assertEqual(json.loads(self.read("rows.json")), [1])
        self.assertFalse(self.read("rows.json").endswith("\n"))

    def test_only_write_modes(self):
        with self.assertRaises(ValueError):
            with atomic_output.atomic_open(self.path("out.txt"), "a"):
                pass


if __name__ == "__main__":
    unittest.main()
