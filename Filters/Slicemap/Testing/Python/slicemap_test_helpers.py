"""Helpers shared by the Python tests of this folder (not a test itself)."""
import os
import subprocess
import sys
import tempfile
import unittest


def run_slicemap(*args, env=None):
    """Run `python3 -m slicemap ARGS`; return (exit code, stdout, stderr)."""
    run = subprocess.run([sys.executable, "-m", "slicemap", *args], capture_output=True,
                         text=True, env=env or os.environ.copy(), timeout=300)
    return run.returncode, run.stdout, run.stderr


class TemporaryDirectoryTestCase(unittest.TestCase):
    """A test case whose tests each get a fresh temporary folder (self.dir)."""

    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def path(self, name):
        return os.path.join(self.dir, name)
