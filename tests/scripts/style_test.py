#!/usr/bin/env python3
"""The Python style the scripts keep without a formatter or linter as a dependency: lines no
longer than scripts/pyproject.toml says (the C++ .clang-format's ColumnLimit), a module
docstring saying what each script reads and writes, every file opened in a `with`, and help
text for every command-line argument.

Reads scripts/*.py, tests/scripts/*.py, tests/tools/*.py and the two style files; writes
nothing."""
import ast
import glob
import os
import re
import tomllib
import unittest

from script_runner import SCRIPTS_DIR, SOURCE_DIR

SCRIPTS = sorted(glob.glob(os.path.join(SCRIPTS_DIR, "*.py")))
PYTHON_FILES = SCRIPTS + sorted(glob.glob(os.path.join(SOURCE_DIR, "tests", "scripts", "*.py"))
                                + glob.glob(os.path.join(SOURCE_DIR, "tests", "tools", "*.py")))


def parse(path):
    with open(path, encoding="utf-8") as f:
        return ast.parse(f.read(), filename=path)


def calls_to(tree, name):
    """Every call of NAME (a function) or of .NAME (a method) in TREE."""
    for node in ast.walk(tree):
        if isinstance(node, ast.Call):
            func = node.func
            if (isinstance(func, ast.Name) and func.id == name) or (
                    isinstance(func, ast.Attribute) and func.attr == name):
                yield node


def line_limit():
    with open(os.path.join(SCRIPTS_DIR, "pyproject.toml"), "rb") as f:
        config = tomllib.load(f)["tool"]
    limits = {config["black"]["line-length"], config["ruff"]["line-length"]}
    if len(limits) != 1:
        raise AssertionError(f"scripts/pyproject.toml names several line lengths: {limits}")
    return limits.pop()


class Style(unittest.TestCase):
    def test_the_line_length_is_the_cpp_one(self):
        with open(os.path.join(SOURCE_DIR, ".clang-format"), encoding="utf-8") as f:
            column_limit = int(re.search(r"^ColumnLimit:\s*(\d+)", f.read(), re.M).group(1))
        self.assertEqual(line_limit(), column_limit)

    def test_no_line_is_longer(self):
        limit = line_limit()
        long_lines = []
        for path in PYTHON_FILES:
            with open(path, encoding="utf-8") as f:
                long_lines += [f"{os.path.relpath(path, SOURCE_DIR)}:{n} ({len(line)})"
                               for n, line in enumerate(f.read().splitlines(), start=1)
                               if len(line) > limit]
        self.assertEqual(long_lines, [])

    def test_each_script_says_what_it_reads_and_writes(self):
        for path in SCRIPTS:
            with self.subTest(script=os.path.basename(path)):
                doc = ast.get_docstring(parse(path)) or ""
                self.assertRegex(doc, r"(?i)\breads\b")
                self.assertRegex(doc, r"(?i)\bwrites\b")

    def test_every_file_is_opened_in_a_with(self):
        unclosed = []
        for path in PYTHON_FILES:
            tree = parse(path)
            in_with = {id(item.context_expr) for node in ast.walk(tree)
                       if isinstance(node, ast.With) for item in node.items}
            unclosed += [f"{os.path.relpath(path, SOURCE_DIR)}:{call.lineno}"
                         for call in calls_to(tree, "open")
                         if isinstance(call.func, ast.Name) and id(call) not in in_with]
        self.assertEqual(unclosed, [])

    def test_every_argument_has_help(self):
        missing = []
        for path in SCRIPTS:
            missing += [f"{os.path.basename(path)}:{call.lineno}"
                        for call in calls_to(parse(path), "add_argument")
                        if not any(k.arg == "help" for k in call.keywords)]
        self.assertEqual(missing, [])


if __name__ == "__main__":
    unittest.main()
