"""examples/fenicsx/moving_load_beam.py run as its CI would run it: the
user's DOLFINx model passes the gate on cases/ci_harmonic.toml, and the same
code with a deliberate modelling error fails it on the quantity the error
moves (docs/python.md, "A FEniCSx user's code"). Exit 77 (skipped) when
DOLFINx is not installed for this interpreter."""

import json
import os
import subprocess
import sys
import tempfile

SOURCE = os.environ["TBEAM_SOURCE_DIR"]
EXAMPLE = os.path.join(SOURCE, "examples", "fenicsx", "moving_load_beam.py")
CASE = os.path.join(SOURCE, "cases", "ci_harmonic.toml")

# (defect, exit code, the verdict of Phi and of Psi, text the output must hold)
RUNS = [
    ("none", 0, "pass", "pass", "RESULT: PASS"),
    ("foundation_stiffness", 1, "fail", "fail", "RESULT: FAIL"),
    ("rotation_sign", 1, "pass", "fail", "Psi in the file fits the closed form with its sign flipped"),
]


def run(defect, out_dir):
    report = os.path.join(out_dir, f"{defect}.json")
    p = subprocess.run([sys.executable, EXAMPLE, CASE, "--defect", defect, "--json", report],
                       capture_output=True, text=True, timeout=600)
    return p, report


def main():
    try:
        import dolfinx  # noqa: F401
    except ImportError as e:
        print(f"skipped: DOLFINx is not importable by {sys.executable} ({e}); "
              "scripts/install-deps.sh installs python3-dolfinx", file=sys.stderr)
        return 77
    failures = []
    with tempfile.TemporaryDirectory() as out_dir:
        for defect, code, phi, psi, text in RUNS:
            p, report = run(defect, out_dir)
            print(p.stdout)
            if p.returncode != code:
                failures.append(f"--defect {defect}: exit {p.returncode}, expected {code}\n{p.stderr}")
                continue
            got = json.load(open(report))["quantities"]
            verdicts = (got["Phi"]["verdict"], got["Psi"]["verdict"])
            if verdicts != (phi, psi):
                failures.append(f"--defect {defect}: Phi, Psi {verdicts}, expected {(phi, psi)}")
            if text not in p.stdout:
                failures.append(f"--defect {defect}: the output lacks {text!r}")
    for f in failures:
        print(f"FAILED: {f}", file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
