#!/usr/bin/env python3
"""scripts/check_docs.py finds every citation that does not resolve and every stated mutant
count that differs from tests/mutants.json, and passes on this repository.

Reads this repository's tracked files; writes small git repositories in scratch folders."""
import json
import os
import subprocess
import unittest

from script_runner import SOURCE_DIR, ScratchTestCase, run_script

# The section sign, spelt apart so that this file's own examples are not citations.
S = "\u00a7"


class CheckDocs(ScratchTestCase):
    def make_repo(self, files):
        for name, text in files.items():
            path = os.path.join(self.scratch, name)
            os.makedirs(os.path.dirname(path), exist_ok=True)
            with open(path, "w", encoding="utf-8") as f:
                f.write(text)
        subprocess.run(["git", "init", "-q", self.scratch], check=True)
        subprocess.run(["git", "-C", self.scratch, "add", "-A"], check=True)

    def check(self):
        return run_script("check_docs.py", "--root", self.scratch)

    def test_this_repository_passes(self):
        result = run_script("check_docs.py", "--root", SOURCE_DIR)
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)

    def test_resolving_citations_pass(self):
        self.make_repo({"docs/page.md": "# Page\n## 1. One\n### 1.2 Sub\n## 2 Two\n",
                        "src/a.cpp": f"// docs/page.md {S}1, page.md {S}1.2, page.md {S}2\n"})
        result = self.check()
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)

    def test_missing_section_and_missing_page_are_named(self):
        self.make_repo({"docs/page.md": "# Page\n## 1. One\n",
                        "src/a.cpp": f"// docs/page.md\n// {S}7 and elsewhere.md {S}1\n",
                        "scripts/tool": f"# page.md {S}3\n"})
        result = self.check()
        self.assertEqual(result.returncode, 1)
        self.assertIn(f"src/a.cpp:1: cites docs/page.md {S}7", result.stdout)
        self.assertIn(f"src/a.cpp:2: cites elsewhere.md {S}1, not a page of this repository",
                      result.stdout)
        self.assertIn(f"scripts/tool:1: cites page.md {S}3", result.stdout)

    def test_a_stated_mutant_count_must_match_the_list(self):
        mutants = {"mutants": [{"name": "a"}, {"name": "b"}]}
        self.make_repo({"tests/mutants.json": json.dumps(mutants),
                        "README.md": "applies each of the 2 listed mutants\n",
                        "tests/README.md": "3 mutants, all killed\n"})
        result = self.check()
        self.assertEqual(result.returncode, 1)
        self.assertIn("tests/README.md:1: says 3 mutants, tests/mutants.json lists 2",
                      result.stdout)
        self.assertNotIn("README.md:1: says 2", result.stdout)


if __name__ == "__main__":
    unittest.main()
