#!/usr/bin/env python3
"""ccx's B31 as a Timoshenko beam (CTest label `external`): the model form and
the section-force signs that `tbeam export calculix` relies on, from a static
cantilever of the rail's rectangle (height sqrt(12 I/A) along y, the deck's
orientation), L = 0.5 m, tip force P = +1 kN in +y, clamped at x = 0.
  * Tip deflection against the closed form P L^3/(3 EI) + P L/(k' G A): against
    k' = 1 the error falls at O(h^2) (measured 6.6e-4, 1.9e-4 at 20, 40
    elements); against k' = 5/6 it stalls at 2.2e-2. So B31 (expanded into
    C3D8I bricks, constant shear strain over the section) is a k' = 1 beam.
  * Section forces (*EL FILE, SECTION FORCES) at mid-span, x = L/2: tbeam's
    M = EI theta' = P (L - x) = +P L/2 is +SZX, and V = M' = -P is -SXX.
Exit 77 (skipped) without ccx."""
import math, os, re, shutil, subprocess, sys, tempfile

if not shutil.which("ccx"):
    print("ccx not installed (Debian calculix-ccx): skipped")
    sys.exit(77)
E, G, A, I = 2.0e11, 7.69e10, 7.686e-3, 3.06e-5
nu, height = E / (2 * G) - 1, math.sqrt(12 * I / A)
L, P = 0.5, 1000.0

def run(n, work):
    nodes = [f"{i + 1}, {L * i / n!r}, 0., 0." for i in range(n + 1)]
    elems = [f"{i + 1}, {i + 1}, {i + 2}" for i in range(n)]
    deck = ["*NODE, NSET=NALL", *nodes, "*ELEMENT, TYPE=B31, ELSET=EALL", *elems,
            "*MATERIAL, NAME=RAIL", "*ELASTIC", f"{E:.14g}, {nu:.14g}", "*DENSITY", "7850.",
            "*BEAM SECTION, ELSET=EALL, MATERIAL=RAIL, SECTION=RECT",
            f"{height:.14g}, {A / height:.14g}", "0., 1., 0.",
            "*BOUNDARY", "1, 1, 6", "*STEP", "*STATIC", "*CLOAD", f"{n + 1}, 2, {P!r}",
            "*NODE PRINT, NSET=NALL", "U", "*NODE FILE, OUTPUT=2D", "U",
            "*EL FILE, SECTION FORCES", "S", "*END STEP"]
    with open(os.path.join(work, "c.inp"), "w") as f:
        f.write("\n".join(deck) + "\n")
    subprocess.run(["ccx", "-i", "c"], cwd=work, check=True, stdout=subprocess.DEVNULL)
    dat = open(os.path.join(work, "c.dat")).read().splitlines()
    rows = [l.split() for l in dat if re.match(r"\s+\d+\s", l)]
    tip = float(rows[n][2])
    forces, block = {}, None
    for line in open(os.path.join(work, "c.frd")):
        if line.startswith(" -4"):
            block = line[5:13].strip()
        elif line.startswith(" -1") and block == "STRESS":
            vals = [float(line[13 + 12 * k: 25 + 12 * k]) for k in range(6)]
            forces[int(line[3:13])] = vals  # SXX SYY SZZ SXY SYZ SZX
    return tip, forces[n // 2 + 1]

eb = P * L**3 / (3 * E * I)
def err(tip, kappa): return abs(tip / (eb + P * L / (kappa * G * A)) - 1)
with tempfile.TemporaryDirectory() as work:
    (t20, _), (t40, mid) = run(20, work), run(40, work)
e20, e40 = err(t20, 1.0), err(t40, 1.0)
print(f"tip vs k'=1: {e20:.3e} (20), {e40:.3e} (40), order {math.log2(e20 / e40):.2f}; "
      f"vs k'=5/6: {err(t40, 5 / 6):.3e}")
print(f"mid-span SZX {mid[5]:.6g} (P L/2 = {P * L / 2:g}), SXX {mid[0]:.6g} (P = {P:g})")
ok = True
def check(cond, what):
    global ok
    if not cond:
        print("FAIL:", what)
        ok = False
check(math.log2(e20 / e40) > 1.5, "B31 converges at O(h^2) to the k' = 1 closed form")
check(e40 < 5e-4, "within 5e-4 of k' = 1 at 40 elements")
check(err(t40, 5 / 6) > 1e-2, "far from the k' = 5/6 closed form")
# mid-span values: nodal averages of linear fields, round-off and 6 printed digits
check(abs(mid[5] / (P * L / 2) - 1) < 1e-3, "M = +SZX")
check(abs(mid[0] / P - 1) < 1e-3, "V = -SXX")
sys.exit(0 if ok else 1)
