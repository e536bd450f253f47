// FE integrators side by side: per-step cost per DOF at 4k…64k DOF (is it O(n)?)
// and time-to-accuracy against the closed form on the paper's rail
// (v = 200 m/s, ω = ω_r, ξ = 0.1, Φ on |x1| ≤ 5 m). Runs take seconds, so this is
// a plain timing program (each configuration once), not a Google Benchmark loop.
//   build/bench/bench_fem [all|steps|accuracy]   (about nine minutes for all)
//   build/bench/bench_fem hard   the FE hard points of docs/fem.md with the
//   defaults: worst gated error over tolerance against the 0.5 margin, FE time
//   against its target (120 s at v <= 0.75 c_shear, xi >= 0.01; 300 s at
//   xi = 0.005; 1 s for the paper's case), side by side (about 17 minutes)
//   build/bench/bench_fem cost   the cost model (tbeam/fem/cost.hpp) against the
//   measured FE time on its calibration set, and its constants refitted
//   (about a minute; bench/fem_cost.hpp)
//   build/bench/bench_fem orders   the two-node and the three-node element
//   above the speed anchor, each with its automatic mesh and step, side by
//   side (about 8 minutes)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "fem_cost.hpp"
#include "tbeam/analytic/critical.hpp"
#include "tbeam/analytic/response.hpp"
#include "tbeam/compare/verify.hpp"
#include "tbeam/core/error.hpp"
#include "tbeam/fem/moving_load.hpp"
#include "uic60_rail.hpp"

using namespace tbeam;

namespace {

Model rail() {
  return uic60_rail(Moduli::printed, 1.6e7, 0.1);
}

/// max |Φ_FE − Φ| / max |Φ| over the window, the load point included.
double phi_error(const fem::FemResult& r, const compare::Series& exact) {
  return compare::errors(compare::from_fem(r), exact, 0.0).q[0].rel_max;
}

/// One hard point: the paper's rail with these values changed.
struct HardPoint {
  const char* name;
  double v, omega_ratio, xi, F0, M0, ks;
};

/// One hard point's run with these options: the worst gated error over its
/// tolerance, the FE time, DOFs and the element order; false (and `why`) when
/// the plan is refused or the gate cannot judge.
struct PointRun {
  double worst = 0, seconds = 0;
  double model = 0, bound = 0;  ///< the cost model over the work run; the plan's (planned end)
  int dofs = 0, order = 0;
  std::string why;
};
bool run_point(const HardPoint& p, const fem::FemOptions& o, PointRun& out) {
  Model m = uic60_rail(Moduli::printed, p.ks, p.xi);
  Model und = m;
  und.cd = 0;
  MovingLoad L;
  L.F0 = p.F0;
  L.M0 = p.M0;
  L.v = p.v;
  L.omega = p.omega_ratio * analytic::lowest_resonant_frequency(und, p.v);
  fem::FemResult r;
  try {
    r = fem::run_moving_load(m, L, o);
  } catch (const InputError& e) {
    out.why = std::string("refused: ") + std::string(e.what()).substr(0, 100);
    return false;
  }
  const compare::GateOptions gate;
  const auto v = compare::verify(m, L, compare::from_fem(r), r.setup.layout.h, gate);
  if (v.gate.verdict == compare::Verdict::cannot_judge) {
    out.why = "cannot judge: " + v.gate.reason;
    return false;
  }
  out.worst = 0.0;  // the gated norm over its tolerance, the worst quantity
  for (int k = 0; k < 4; ++k) out.worst = std::max(out.worst, v.gate.value[k] / gate.tol[k]);
  out.seconds = r.stats.wall_seconds;
  out.model = r.predicted.total();
  out.bound = r.setup.work.predicted_seconds;
  out.dofs = r.stats.dofs;
  out.order = r.setup.layout.element_order;
  return true;
}

/// The hard points with the defaults, side by side with their targets. A
/// refused plan (fem.work_limit) is printed as refused, not timed.
int run_hard_points() {
  const HardPoint points[] = {
      {"paper's case", 200, 1, 0.1, -1e4, 0, 1.6e7},
      {"v 700, omega_r", 700, 1, 0.1, -1e4, 0, 1.6e7},
      {"v 700, omega 0", 700, 0, 0.1, -1e4, 0, 1.6e7},
      {"M0 alone, v 700, omega 0", 700, 0, 0.1, 0, 1e3, 1.6e7},
      {"v 1000, omega 0", 1000, 0, 0.1, -1e4, 0, 1.6e7},
      {"v 1000, omega_r", 1000, 1, 0.1, -1e4, 0, 1.6e7},
      {"v 1300, omega_r", 1300, 1, 0.1, -1e4, 0, 1.6e7},
      {"3 omega_r", 200, 3, 0.1, -1e4, 0, 1.6e7},
      {"4 omega_r", 200, 4, 0.1, -1e4, 0, 1.6e7},
      {"v 900, omega 0, xi 0.3", 900, 0, 0.3, -1e4, 0, 1.6e7},
      {"k_s 1e8, v 870, omega 0", 870, 0, 0.1, -1e4, 0, 1e8},
      {"xi 0.02, omega_r", 200, 1, 0.02, -1e4, 0, 1.6e7},
      {"xi 0.02, v 548, omega 0", 548, 0, 0.02, -1e4, 0, 1.6e7},
      {"xi 0.005, omega_r", 200, 1, 0.005, -1e4, 0, 1.6e7},
      {"xi 0.005, v 570, omega 0", 570, 0, 0.005, -1e4, 0, 1.6e7},
      {"xi 0.01, v 800, omega 0", 800, 0, 0.01, -1e4, 0, 1.6e7},
      {"v 1050, omega 0", 1050, 0, 0.1, -1e4, 0, 1.6e7},
      {"v 1050, omega_r", 1050, 1, 0.1, -1e4, 0, 1.6e7},
  };
  std::printf("%-26s %9s %7s %9s %9s %7s %5s %7s %9s %9s\n", "point", "worst/tol", "/0.5", "FE [s]",
              "target", "ratio", "order", "DOFs", "FE/model", "FE/bound");
  for (const HardPoint& p : points) {
    const double c_shear = uic60_rail(Moduli::printed, p.ks, p.xi).shear_wave_speed();
    const double target = p.v == 200 && p.omega_ratio == 1 && p.xi == 0.1 ? 1.0
                          : p.xi < 0.01                                   ? 300.0
                          : p.v <= 0.75 * c_shear                         ? 120.0
                                                                          : 0.0;
    PointRun r;
    if (!run_point(p, fem::FemOptions{}, r)) {
      std::printf("%-26s %s\n", p.name, r.why.c_str());
      continue;
    }
    std::printf("%-26s %9.3f %7.2f %9.1f %9s %7s %5d %7d %9.2f %9.2f\n", p.name, r.worst,
                r.worst / 0.5, r.seconds,
                target > 0 ? std::to_string(static_cast<int>(target)).c_str() : "-",
                target > 0 ? std::to_string(r.seconds / target).substr(0, 5).c_str() : "-", r.order,
                r.dofs, r.seconds / r.model, r.seconds / r.bound);
  }
  std::printf(
      "(targets: worst/tol <= 0.5 and FE time <= target: ratios <= 1; FE/model: the cost model\n"
      " over the work run, target 0.67-1.5; FE/bound: the share of the plan's prediction to\n"
      " the planned end a stop on evidence took)\n");
  return 0;
}

/// The two-node element against the automatic three-node one above the speed
/// anchor, each with its own automatic mesh and step, side by side.
int run_orders() {
  const HardPoint points[] = {
      {"v 800, omega_r", 800, 1, 0.1, -1e4, 0, 1.6e7},
      {"v 900, omega 0, xi 0.3", 900, 0, 0.3, -1e4, 0, 1.6e7},
      {"v 1000, omega 0", 1000, 0, 0.1, -1e4, 0, 1.6e7},
      {"v 1000, omega_r", 1000, 1, 0.1, -1e4, 0, 1.6e7},
      {"v 1300, omega_r", 1300, 1, 0.1, -1e4, 0, 1.6e7},
  };
  std::printf("%-24s %17s %17s %13s %9s\n", "point", "order 1: worst, s", "order 2: worst, s",
              "time 2/1", "DOFs 2/1");
  for (const HardPoint& p : points) {
    PointRun r[2];
    bool ran[2];
    for (int k = 0; k < 2; ++k) {
      fem::FemOptions o;
      o.element_order = k + 1;
      ran[k] = run_point(p, o, r[k]);
    }
    auto cell = [](bool ok, const PointRun& x) {
      if (!ok) return x.why.substr(0, 7);  // "refused" or "cannot "
      char b[64];
      std::snprintf(b, sizeof b, "%.3f, %.1f", x.worst, x.seconds);
      return std::string(b);
    };
    const bool both = ran[0] && ran[1];
    std::printf(
        "%-24s %17s %17s %13s %9s\n", p.name, cell(ran[0], r[0]).c_str(),
        cell(ran[1], r[1]).c_str(),
        both ? std::to_string(r[1].seconds / r[0].seconds).substr(0, 5).c_str() : "-",
        both ? std::to_string(static_cast<double>(r[1].dofs) / r[0].dofs).substr(0, 5).c_str()
             : "-");
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string part = argc > 1 ? argv[1] : "all";
  if (part == "hard") return run_hard_points();
  if (part == "orders") return run_orders();
  if (part == "cost") return bench::run_cost_calibration();
  if (part != "all" && part != "steps" && part != "accuracy") {
    std::fprintf(stderr, "usage: bench_fem [all|steps|accuracy|hard|orders|cost]\n");
    return 2;
  }
  const Model m = rail();
  Model und = m;
  und.cd = 0;
  MovingLoad L;
  L.F0 = -1e4;
  L.v = 200;
  L.omega = analytic::lowest_resonant_frequency(und, 200.0);
  std::vector<double> window;  // FemOptions' x1 grid below: -5 … 5 m, step 0.1
  for (int i = 0; i <= 100; ++i) window.push_back(-5.0 + 0.1 * i);
  const auto exact = compare::closed_form(m, L, analytic::Formulation::corrected, window);

  if (part != "accuracy") {
    // 64 outputs in all, so that neither integrator's cost is dominated by
    // sampling (IDA interpolates at each output; Newmark observes at its steps).
    std::printf(
        "Per-step cost per DOF [ns] (5 m of travel, h = 0.08 m, Newmark dt = h/16v, IDA rtol = "
        "1e-4, 64 outputs)\n"
        "  ida        = reduced n x n Newton solve (KLU), tbeam's vector kernels (the default)\n"
        "  ida full   = SUNLinSol_KLU on the 2n x 2n Jacobian\n"
        "  ida libvec = reduced, SUNDIALS' own serial vector kernels (Debian: built -O0)\n");
    std::printf("%8s %10s %10s %10s %10s %10s %12s\n", "DOFs", "newmark", "ida", "ida full",
                "ida libvec", "ida steps", "ida/newmark");
    for (int dofs : {4000, 8000, 16000, 32000, 64000}) {
      double cost[4];
      long ida_steps = 0;
      for (int k = 0; k < 4; ++k) {
        fem::FemOptions o;
        o.integrator = k == 0 ? fem::Integrator::newmark : fem::Integrator::ida;
        o.ida_linear_solver = k == 2 ? fem::IdaLinearSolver::full : fem::IdaLinearSolver::reduced;
        o.ida_fast_vector_ops = k != 3;
        o.rtol = 1e-4;
        o.h = 0.08;
        o.travel = 5.0;
        o.x1_min = -5;
        o.x1_max = 5;
        o.length = 0.08 * (dofs / 2 - 1);
        o.dt = o.h / (16 * L.v);
        o.periods = 1;
        o.samples_per_period = 64;
        const auto r = fem::run_moving_load(m, L, o);
        cost[k] = r.stats.wall_seconds / (static_cast<double>(r.stats.steps) * r.stats.dofs) * 1e9;
        if (k == 1) ida_steps = r.stats.steps;
      }
      std::printf("%8d %10.1f %10.1f %10.1f %10.1f %10ld %12.2f\n", dofs, cost[0], cost[1], cost[2],
                  cost[3], ida_steps, cost[1] / cost[0]);
    }
    std::printf("(target: IDA per-step cost per DOF <= 2x Newmark's; flat columns = O(n))\n\n");
  }
  if (part == "steps") return 0;

  // Each integrator gets a grid of its own settings; "fastest to" is the
  // quickest run under the bar. Newmark's default step is the sample spacing of
  // the period fit, h/(16 v) (16 per element crossing); coarser steps
  // interpolate the samples (cubic Hermite), as IDA does with its own.
  std::printf("Time to accuracy (full run, default layout per h)\n");
  std::printf("%10s %8s %14s %10s %12s %10s\n", "integrator", "h [m]", "setting", "wall [s]",
              "Phi error", "steps");
  struct Best {
    double t1 = 1e300, t01 = 1e300;
  } best[2];
  // IDA's cost at fixed rtol grows as 1/h (its steps follow the load's time
  // scales, not the mesh), Newmark's as 1/h² (its step is tied to h): the
  // grid goes one mesh finer than the coarsest one under 0.1 %.
  for (double h : {0.08, 0.04, 0.03}) {
    for (double f : {4.0, 2.0, 1.0}) {
      fem::FemOptions o;
      o.integrator = fem::Integrator::newmark;
      o.h = h;
      o.x1_min = -5;
      o.x1_max = 5;
      o.dt = f * h / (16 * L.v);  // the default is h/(16 v): 16 samples per element crossing
      const auto r = fem::run_moving_load(m, L, o);
      const double e = phi_error(r, exact);
      char setting[32];
      std::snprintf(setting, sizeof setting, "dt h/16v x%.2f", f);
      std::printf("%10s %8.3g %14s %10.3f %12.3e %10ld\n", "newmark", h, setting,
                  r.stats.wall_seconds, e, r.stats.steps);
      if (e < 1e-2) best[0].t1 = std::min(best[0].t1, r.stats.wall_seconds);
      if (e < 1e-3) best[0].t01 = std::min(best[0].t01, r.stats.wall_seconds);
    }
    for (double rtol : {1e-4, 3e-5, 1e-5, 5e-6, 2e-6}) {
      fem::FemOptions o;
      o.integrator = fem::Integrator::ida;
      o.h = h;
      o.rtol = rtol;
      o.x1_min = -5;
      o.x1_max = 5;
      const auto r = fem::run_moving_load(m, L, o);
      const double e = phi_error(r, exact);
      char setting[32];
      std::snprintf(setting, sizeof setting, "rtol %.0e", rtol);
      std::printf("%10s %8.3g %14s %10.3f %12.3e %10ld\n", "ida", h, setting, r.stats.wall_seconds,
                  e, r.stats.steps);
      if (e < 1e-2) best[1].t1 = std::min(best[1].t1, r.stats.wall_seconds);
      if (e < 1e-3) best[1].t01 = std::min(best[1].t01, r.stats.wall_seconds);
    }
  }
  auto show = [](double t) {
    return t < 1e299 ? std::to_string(t).substr(0, 6) : std::string("not reached");
  };
  std::printf("\n%-28s %12s %12s %10s\n", "fastest to", "newmark [s]", "ida [s]", "ida/newmark");
  std::printf("%-28s %12s %12s %10.2f\n", "1 % error", show(best[0].t1).c_str(),
              show(best[1].t1).c_str(), best[1].t1 / best[0].t1);
  std::printf("%-28s %12s %12s %10.2f\n", "0.1 % error", show(best[0].t01).c_str(),
              show(best[1].t01).c_str(), best[1].t01 / best[0].t01);
  std::printf("(target: IDA time-to-0.1 %% <= 2x Newmark's)\n");
  return 0;
}
