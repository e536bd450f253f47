#!/usr/bin/python3
"""A user's moving-load model in FEniCSx (DOLFINx 0.5), gated by tbeam.

This is the code a DOLFINx user would write for the problem tbeam solves in
closed form, and nothing of tbeam's own FE model: its mesh, element pair,
integrator, absorbing layers and load are its own. It reads the case's physical
data from a tbeam case file, runs, and hands its history to ``tbeam.verify``
in memory. Exit code: the gate's (0 pass, 1 fail, 3 cannot judge, 2 bad input).

The model, fixed frame x on [0, L], deflection w (+y up) and rotation theta of
the cross-section (counter-clockwise, theta = w' for a shear-rigid beam):

    m w_tt + c_d w_t + k_s w - k'AG (w'' - theta') + N w'' = F(t) delta(x - x_L(t))
    J theta_tt - EI theta'' - k'AG (w' - theta)             = M(t) delta(x - x_L(t))

with F(t) = r(t) F0 cos(omega t), M(t) = r(t) M0 cos(omega t), x_L(t) = x_start
+ v t and r a smooth start-up ramp (1 once the ramp has ended). Weak form, for
all test functions (dw, dtheta):

    (m w_tt + c w_t + k_s w, dw) + (J theta_tt + c_J theta_t, dtheta)
      + (EI theta', dtheta') + (k'AG (w' - theta), dw' - dtheta) - (N w', dw')
      = F dw(x_L) + M dtheta(x_L)

where c = c_d + a(x) m and c_J = a(x) J: a(x) = a_max s^3 is a mass-proportional
damping that rises over an absorbing layer at each end (s from 0 to 1 across
the layer), so the waves the start-up and the load send out are damped before
they come back. Elements: w quadratic, theta linear (P2/P1), which represents
w' - theta = 0 exactly and so does not lock. Time: the generalized-alpha method
of Chung and Hulbert (J. Appl. Mech. 60, 1993), second order, high-frequency
dissipation set by rho_inf. The point loads enter through the element's shape
functions evaluated at x_L(t).

Run it (Debian's Python, the one with DOLFINx and NumPy):

    PYTHONPATH=build/python /usr/bin/python3 examples/fenicsx/moving_load_beam.py cases/ci_harmonic.toml

docs/python.md, "A FEniCSx user's code", has its measured errors and times.
"""

import argparse
import logging
import math
import os
import sys
import time
import tomllib

import numpy as np

import tbeam

# The gate's exit codes, as the tbeam executable's (docs/verification.md).
EXIT = {"pass": 0, "fail": 1, "cannot_judge": 3}
EXIT_BAD_INPUT = 2

# The recorded times at most (every step, or every few steps).
MAX_SAMPLES = 400

# Deliberate modelling errors, to see the gate fail on a code that is wrong.
DEFECTS = {
    "none": "the model as written above",
    "foundation_stiffness": "k_s taken 3 % too stiff (a mistyped input)",
    "rotary_inertia": "J left out of the mass (an Euler-Bernoulli mass matrix on a Timoshenko beam)",
    "rotation_sign": "the rotation taken clockwise (shear strain w' + theta)",
    "reflecting_ends": "no absorbing layers: the ends reflect",
}


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("case", help="a tbeam case file (its beam, foundation and load)")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="override a case key, as tbeam's --set")
    p.add_argument("--h", type=float, default=0.0625, help="element length [m] (default 0.0625)")
    p.add_argument("--steps-per-element", type=float, default=8.0,
                   help="time steps while the load crosses one element (default 8)")
    p.add_argument("--steps-per-period", type=float, default=64.0,
                   help="at least this many steps per load period (default 64)")
    p.add_argument("--rho-inf", type=float, default=0.8,
                   help="generalized-alpha spectral radius at infinity, in [0, 1] (default 0.8)")
    p.add_argument("--settle", type=float, default=14.0,
                   help="settling time before recording, in decay times 1/(xi omega_0) (default 14)")
    p.add_argument("--layer", type=float, default=20.0, help="absorbing layer length at each end [m]")
    p.add_argument("--buffer", type=float, default=10.0,
                   help="undamped beam between a layer and the nearest recorded node [m]")
    p.add_argument("--defect", choices=sorted(DEFECTS), default="none",
                   help="a deliberate modelling error: " +
                        "; ".join(f"{k}: {v}" for k, v in DEFECTS.items()))
    p.add_argument("--junit", help="write the verdict as a JUnit report")
    p.add_argument("--json", help="write the verdict as tbeam's JSON")
    return p.parse_args(argv)


# Each option's allowed range: (test, the range as the message states it).
RANGES = {
    "h": (lambda x: x > 0, "(0, inf) m"),
    "steps_per_element": (lambda x: x >= 1, "[1, inf)"),
    "steps_per_period": (lambda x: x >= 8, "[8, inf)"),
    "rho_inf": (lambda x: 0 <= x <= 1, "[0, 1]"),
    "settle": (lambda x: x >= 0, "[0, inf)"),
    "layer": (lambda x: x > 0, "(0, inf) m"),
    "buffer": (lambda x: x >= 0, "[0, inf) m"),
}

# The largest run this code starts, in DOF-steps (~200 s on a 2-core machine).
MAX_WORK = 1e10


def check_args(a):
    """Refuses an option outside its range, naming it and the range (exit 2)."""
    for name, (ok, allowed) in RANGES.items():
        value = getattr(a, name)
        if not (math.isfinite(value) and ok(value)):
            raise ValueError(f"--{name.replace('_', '-')} = {value}: allowed {allowed}")


class Plan:
    """The run's sizes, from the case's physics (this code's own choices)."""

    def __init__(self, case, a):
        d, load = case.model, case.load
        self.v, self.omega = load["v"], load["omega"]
        if self.v <= 0:
            raise ValueError("load.v: this code runs a load moving rightward, v > 0")
        if case.train:
            raise ValueError("load.offsets: this code runs one load, not a train")
        x1_min, x1_max = case.window
        omega0 = math.sqrt(d["ks"] / d["m"])  # spring-mass frequency [rad/s]
        decay_rate = d["cd"] / (2 * d["m"])  # = xi omega_0 [1/s]
        if decay_rate <= 0:
            raise ValueError("foundation.xi: this code needs a damped foundation to settle")
        crossing = a.h / self.v  # the load's time across one element
        self.t_ramp = 2 * math.pi / omega0  # one spring-mass period
        self.t_record = self.t_ramp + a.settle / decay_rate
        if self.omega > 0:  # the gate fits the last case.periods periods
            period = 2 * math.pi / self.omega
            self.dt = min(crossing / a.steps_per_element, period / a.steps_per_period)
            duration = (case.periods + 1) * period
        else:  # a steady state that does not change in the moving frame
            self.dt = crossing / a.steps_per_element
            duration = 16 * crossing
        self.steps = math.ceil((self.t_record + duration) / self.dt)
        self.t_end = self.steps * self.dt
        # At most MAX_SAMPLES recorded times, every `stride` steps.
        self.stride = max(1, math.ceil(duration / self.dt / MAX_SAMPLES))
        self.x_start = a.layer + a.buffer - x1_min
        # The recorded nodes: every node the window passes while recording,
        # with two elements more each side for tbeam's interpolation.
        self.x_rec = (self.x_start + self.v * self.t_record + x1_min - 2 * a.h,
                      self.x_start + self.v * self.t_end + x1_max + 2 * a.h)
        length = self.x_rec[1] + a.buffer + a.layer
        self.cells = math.ceil(length / a.h)
        self.length = self.cells * a.h
        self.layer = a.layer
        self.a_max = 4.0 * omega0  # layer damping at the ends [1/s]
        work = 3 * self.cells * self.steps  # P2/P1: three DOFs per element
        if work > MAX_WORK:
            raise ValueError(f"--h = {a.h:g}: {self.cells} elements x {self.steps} steps is "
                             f"{work:.2g} DOF-steps, more than this code runs ({MAX_WORK:g}); "
                             "give a larger --h or fewer --steps-per-element")


def ramp(t, t_ramp):
    """A sin^2 ramp from 0 to 1 over t_ramp, smooth at both ends."""
    return 1.0 if t >= t_ramp else math.sin(0.5 * math.pi * t / t_ramp) ** 2


def build_model(case, plan, a):
    """The mesh, the mixed space and the assembled M, C, K (PETSc matrices)."""
    from mpi4py import MPI
    import ufl
    from dolfinx import fem, mesh
    import dolfinx.fem.petsc

    d = dict(case.model)
    if a.defect == "foundation_stiffness":
        d["ks"] *= 1.03
    if a.defect == "rotary_inertia":
        d["J"] = 0.0
    msh = mesh.create_interval(MPI.COMM_SELF, plan.cells, [0.0, plan.length])
    elem = ufl.MixedElement([ufl.FiniteElement("Lagrange", msh.ufl_cell(), 2),
                             ufl.FiniteElement("Lagrange", msh.ufl_cell(), 1)])
    W = fem.FunctionSpace(msh, elem)
    w, th = ufl.TrialFunctions(W)
    dw, dth = ufl.TestFunctions(W)
    # Every coefficient a Constant: one compiled form for every case.
    c = {k: fem.Constant(msh, float(v)) for k, v in d.items()}
    kAG, EI = c["kappa"] * c["A"] * c["G"], c["E"] * c["I"]
    a_end = 0.0 if a.defect == "reflecting_ends" else plan.a_max
    L, layer, a_max = (fem.Constant(msh, v) for v in (plan.length, plan.layer, a_end))
    sign = -1.0 if a.defect == "rotation_sign" else 1.0
    x = ufl.SpatialCoordinate(msh)[0]
    s = ufl.max_value(ufl.max_value(layer - x, x - (L - layer)), 0.0) / layer
    a_layer = a_max * s ** 3
    dx = ufl.dx(metadata={"quadrature_degree": 6})
    g = lambda u: u.dx(0)
    forms = {
        "M": (c["m"] * w * dw + c["J"] * th * dth) * dx,
        "C": ((c["cd"] + a_layer * c["m"]) * w * dw + a_layer * c["J"] * th * dth) * dx,
        "K": (c["ks"] * w * dw + EI * g(th) * g(dth) + kAG * (g(w) - sign * th) * (g(dw) - sign * dth)
              - c["N"] * g(w) * g(dw)) * dx,
    }
    jit = {"cache_dir": os.environ.get("TBEAM_EXAMPLE_JIT_CACHE", os.path.expanduser("~/.cache/fenics"))}
    mats = {}
    for name, form in forms.items():
        A = dolfinx.fem.petsc.assemble_matrix(fem.form(form, jit_params=jit))
        A.assemble()
        mats[name] = A
    return msh, W, mats


class PointLoad:
    """The load vector of unit point forces at x: the shape functions at x."""

    def __init__(self, msh, W):
        import basix
        self.W, self.h = W, None
        x = msh.geometry.x[:, 0]
        self.cell_x = x[msh.geometry.dofmap.array.reshape(-1, 2)]  # each cell's two ends
        self.left = self.cell_x.min(axis=1)
        self.order = np.argsort(self.left)
        self.elements = []
        for i in range(2):
            sub = W.sub(i)
            degree = sub.ufl_element().degree()
            self.elements.append((sub.dofmap, basix.create_element(
                basix.ElementFamily.P, basix.CellType.interval, degree,
                basix.LagrangeVariant.equispaced)))

    def shape(self, x_load, field):
        """(dofs, values): the shape functions of `field` (0: w, 1: theta) at x_load."""
        k = np.searchsorted(self.left[self.order], x_load, side="right") - 1
        cell = int(self.order[max(k, 0)])
        x0, x1 = self.cell_x[cell]
        X = (x_load - x0) / (x1 - x0)  # the reference coordinate, 0 at the cell's first vertex
        dofmap, element = self.elements[field]
        values = element.tabulate(0, np.array([[X]]))[0, 0, :, 0]
        return dofmap.cell_dofs(cell), values


class GeneralizedAlpha:
    """M a + C v + K u = f by the generalized-alpha method, one LU factorisation."""

    def __init__(self, mats, dt, rho_inf):
        from petsc4py import PETSc
        self.am = (2 * rho_inf - 1) / (rho_inf + 1)
        self.af = rho_inf / (rho_inf + 1)
        self.gamma = 0.5 - self.am + self.af
        self.beta = 0.25 * (1 - self.am + self.af) ** 2
        self.M, self.C, self.K, self.dt = mats["M"], mats["C"], mats["K"], dt
        S = self.M.copy()
        S.scale(1 - self.am)
        S.axpy((1 - self.af) * self.gamma * dt, self.C)
        S.axpy((1 - self.af) * self.beta * dt * dt, self.K)
        self.ksp = PETSc.KSP().create(PETSc.COMM_SELF)
        self.ksp.setOperators(S)
        self.ksp.setType("preonly")
        self.ksp.getPC().setType("lu")
        self.ksp.setFromOptions()
        self.u, self.v, self.a, self.a_new, self.rhs, self.x, self.y = (
            self.M.createVecRight() for _ in range(7))

    def _subtract(self, A, x):
        """rhs -= A x."""
        self.x.array[:] = x
        A.mult(self.x, self.y)
        self.rhs.axpy(-1.0, self.y)

    def step(self, f):
        """Advances one step; f is the load at t_{n+1-alpha_f} (a NumPy array)."""
        dt, am, af, g, b = self.dt, self.am, self.af, self.gamma, self.beta
        u, v, a = self.u.array, self.v.array, self.a.array
        self.rhs.array[:] = f
        self._subtract(self.M, am * a)
        self._subtract(self.C, v + (1 - af) * (1 - g) * dt * a)
        self._subtract(self.K, u + (1 - af) * (dt * v + (0.5 - b) * dt * dt * a))
        self.ksp.solve(self.rhs, self.a_new)
        an = self.a_new.array
        u += dt * v + dt * dt * ((0.5 - b) * a + b * an)
        v += dt * ((1 - g) * a + g * an)
        a[:] = an


def run(case, plan, a):
    """Runs the model; returns a tbeam.History of w and theta at the recorded nodes."""
    msh, W, mats = build_model(case, plan, a)
    load = case.load
    points = PointLoad(msh, W)
    solver = GeneralizedAlpha(mats, plan.dt, a.rho_inf)
    (V0, w_dofs), (V1, th_dofs) = W.sub(0).collapse(), W.sub(1).collapse()
    x_w = V0.tabulate_dof_coordinates()[:, 0]
    x_th = V1.tabulate_dof_coordinates()[:, 0]
    keep = np.flatnonzero((x_w >= plan.x_rec[0]) & (x_w <= plan.x_rec[1]))
    keep = keep[np.argsort(x_w[keep])]
    w_dofs, x_out = np.asarray(w_dofs)[keep], x_w[keep]
    th_order = np.argsort(x_th)
    th_dofs, x_th = np.asarray(th_dofs)[th_order], x_th[th_order]
    f = np.zeros(solver.u.getSize())
    times, w_rows, th_rows = [], [], []
    for n in range(plan.steps):
        t_load = (n + 1 - solver.af) * plan.dt
        r = ramp(t_load, plan.t_ramp) * math.cos(load["omega"] * t_load)
        x_load = plan.x_start + plan.v * t_load
        f[:] = 0.0
        for field, amplitude in ((0, load["F0"]), (1, load["M0"])):
            if amplitude != 0.0:
                dofs, values = points.shape(x_load, field)
                f[dofs] += r * amplitude * values
        solver.step(f)
        t = (n + 1) * plan.dt
        if t >= plan.t_record and (plan.steps - 1 - n) % plan.stride == 0:
            u = solver.u.array
            times.append(t)
            w_rows.append(u[w_dofs])
            # theta is linear in each cell: interpolating its nodal values is exact.
            th_rows.append(np.interp(x_out, x_th, u[th_dofs]))
    return tbeam.History(t=np.array(times), x=x_out, w=np.array(w_rows),
                         theta=np.array(th_rows), x_start=plan.x_start, h=a.h, dt=plan.dt)


def overrides(sets):
    """--set KEY=VALUE (VALUE in TOML, as tbeam's --set) as a dict of case keys."""
    out = {}
    for kv in sets:
        key, sep, value = kv.partition("=")
        if not sep:
            raise ValueError(f"--set {kv}: give KEY=VALUE")
        try:
            out[key.strip()] = tomllib.loads(f"value = {value}")["value"]
        except tomllib.TOMLDecodeError as e:
            raise ValueError(f"--set {kv}: {e}") from None
    return out


def main(argv):
    logging.disable(logging.INFO)  # the JIT's compiler command lines
    try:
        a = parse_args(argv)
        check_args(a)
        case = tbeam.load_case(a.case, set=overrides(a.set))
        plan = Plan(case, a)
    except (ValueError, OSError) as e:
        print(f"moving_load_beam: {e}", file=sys.stderr)
        return EXIT_BAD_INPUT
    print(f"{case.name}: v = {plan.v:g} m/s, omega = {plan.omega:g} rad/s; "
          f"{plan.cells} P2/P1 elements of {a.h:g} m "
          f"over {plan.length:.1f} m, {plan.steps} steps of {plan.dt:.4g} s, "
          f"generalized-alpha rho_inf = {a.rho_inf:g}; defect: {DEFECTS[a.defect]}")
    start = time.perf_counter()
    history = run(case, plan, a)
    elapsed = time.perf_counter() - start
    print(f"model: {elapsed:.1f} s, {len(history.t)} samples x {len(history.x)} nodes")
    result = tbeam.verify(case, history=history)
    for warning in result.warnings:
        print(f"warning: {warning}")
    print(result.table)
    if a.junit:
        result.to_junit(a.junit)
    if a.json:
        result.to_json(a.json)
    return EXIT[result.verdict]


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
