"""The Python module's tests (docs/python.md): the module is the build tree's
(PYTHONPATH=<build>/python), the CLI to compare with is TBEAM_BINARY, the
cases are the repository's (TBEAM_SOURCE_DIR); CTest sets all three."""

import csv
import io
import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(os.environ.get("TBEAM_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
BINARY = os.environ.get("TBEAM_BINARY", str(SOURCE / "build" / "cli" / "tbeam"))


def case_path(name):
    return str(SOURCE / "cases" / f"{name}.toml")


def cli(*args, check=True):
    """`tbeam ARGS`: (exit code, stdout, stderr)."""
    p = subprocess.run([BINARY, *args], capture_output=True, text=True, timeout=600)
    if check and p.returncode != 0:
        raise AssertionError(f"tbeam {' '.join(args)}: exit {p.returncode}\n{p.stderr}")
    return p.returncode, p.stdout, p.stderr


def cli_csv(*args):
    """A CSV the CLI writes to stdout, as columns of floats (round-trip exact
    text: float() reads back the same double)."""
    _, out, _ = cli(*args, "--csv", "-")
    rows = list(csv.reader(io.StringIO(out)))
    return {name: [float(r[i]) for r in rows[1:]] for i, name in enumerate(rows[0])}


def read_history(path):
    """A tbeam FE-history file's x_start and columns (the format's comment
    lines, then a header row)."""
    x_start, lines = None, []
    for line in pathlib.Path(path).read_text().splitlines():
        if line.startswith("#"):
            if line.replace(" ", "").startswith("#x_start="):
                x_start = float(line.split("=", 1)[1])
            continue
        lines.append(line)
    rows = list(csv.reader(lines))
    cols = {name: [float(r[i]) for r in rows[1:]] for i, name in enumerate(rows[0])}
    return x_start, cols


@pytest.fixture(scope="session")
def paper():
    import tbeam
    return tbeam.load_case(case_path("uic60_paper"))


@pytest.fixture(scope="session")
def exported_history(tmp_path_factory):
    """ci_harmonic's FE run exported in the FE-history format (0.3 s)."""
    path = tmp_path_factory.mktemp("history") / "h.csv"
    cli("fem", case_path("ci_harmonic"), "--export-history", str(path), "--csv", "/dev/null")
    return path
