"""What the script tests share: running a script of scripts/ as its callers do (python3 PATH
ARGS, matplotlib on its non-interactive Agg backend) and a scratch folder per test.

Reads nothing; the scratch folders go under $BVHSIM_TEST_TMP (CTest sets it to the build
tree's test_tmp/), else under the system's temporary folder, and are removed after the test.
"""
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

SOURCE_DIR = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
SCRIPTS_DIR = os.path.join(SOURCE_DIR, "scripts")
DATA_DIR = os.path.join(SOURCE_DIR, "tests", "data", "scripts")


def run_script(name, *args, timeout=300):
    """scripts/NAME run with ARGS: the finished process, its output as text."""
    env = dict(os.environ, MPLBACKEND="Agg", PYTHONDONTWRITEBYTECODE="1")
    return subprocess.run([sys.executable, os.path.join(SCRIPTS_DIR, name), *map(str, args)],
                          capture_output=True, text=True, env=env, timeout=timeout)


def import_scripts():
    """Makes scripts/ importable (the scripts import their modules from their own folder)."""
    if SCRIPTS_DIR not in sys.path:
        sys.path.insert(0, SCRIPTS_DIR)


class ScratchTestCase(unittest.TestCase):
    """A test case with self.scratch, an empty folder of its own."""

    def setUp(self):
        base = os.environ.get("BVHSIM_TEST_TMP") or tempfile.gettempdir()
        os.makedirs(base, exist_ok=True)
        self.scratch = tempfile.mkdtemp(prefix=f"{type(self).__name__}_", dir=base)
        self.addCleanup(shutil.rmtree, self.scratch, ignore_errors=True)

    def path(self, *parts):
        return os.path.join(self.scratch, *parts)

    def assert_one_line_error(self, done, *fragments):
        """DONE failed with exit status 2 and one line on stderr holding every fragment."""
        self.assertEqual(done.returncode, 2, done.stderr)
        lines = done.stderr.splitlines()
        self.assertEqual(len(lines), 1, done.stderr)
        self.assertNotIn("Traceback", done.stderr)
        for fragment in fragments:
            self.assertIn(fragment, lines[0])

    def assert_no_partial_files(self, folder):
        """No NAME.partial left behind in FOLDER."""
        self.assertEqual([f for f in os.listdir(folder) if f.endswith(".partial")], [])
