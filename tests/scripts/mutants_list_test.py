#!/usr/bin/env python3
"""tests/mutants.json stays applicable as the tree moves: every mutant names a file that exists
and whose text holds the mutant's "from" exactly once (scripts/mutate replaces that one place),
and every mutant's name is unique.

Reads tests/mutants.json and the files it names; writes nothing."""
import json
import os
import unittest

from script_runner import SOURCE_DIR


class MutantsList(unittest.TestCase):
    def test_every_mutant_applies_to_one_place_of_an_existing_file(self):
        with open(os.path.join(SOURCE_DIR, "tests", "mutants.json"), encoding="utf-8") as f:
            data = json.load(f)
        mutants = data["mutants"] if isinstance(data, dict) else data
        self.assertGreater(len(mutants), 0)
        names = [m["name"] for m in mutants]
        self.assertEqual(len(names), len(set(names)), "mutant names must be unique")
        for mutant in mutants:
            path = os.path.join(SOURCE_DIR, mutant["file"])
            with self.subTest(mutant=mutant["name"]):
                self.assertTrue(os.path.isfile(path), f"{mutant['file']} does not exist")
                with open(path, encoding="utf-8") as f:
                    text = f.read()
                self.assertEqual(text.count(mutant["from"]), 1,
                                 f"{mutant['file']}: its 'from' text must occur exactly once")


if __name__ == "__main__":
    unittest.main()
