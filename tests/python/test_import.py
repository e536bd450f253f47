"""Importing tbeam: an interpreter without NumPy is told which one to run."""

import os
import subprocess
import sys

import tbeam


def test_without_numpy_the_error_names_the_interpreter_built_for():
    # sys.modules["numpy"] = None makes `import numpy` raise ImportError, as
    # in an interpreter that has no NumPy.
    code = "import sys; sys.modules['numpy'] = None; import tbeam"
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                       env=dict(os.environ), timeout=60)
    assert p.returncode != 0
    last = p.stderr.strip().splitlines()[-1]
    assert last.startswith("ImportError: tbeam needs NumPy")
    assert sys.executable in last and tbeam._INTERPRETER in last
