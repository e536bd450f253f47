// `bench_fem cost` (bench/fem_cost.hpp). The calibration set: the paper's rail
// at four points (the paper's case; 600 m/s, ω = 0, κ = 1 rail; 300 m/s, ω = 0,
// ξ = 0.05; 100 m/s, 2 ω_r), each with element orders 1–3, the wave filter on
// and off and 2 or 6 fitted periods, run to the planned end with Newmark (48
// runs, about a minute). The cost model's terms are linear in its constants,
// so the refit is a least-squares solve on the work each run did (its counts,
// read back from the model's terms), weighted by 1/measured.
#include "fem_cost.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cstdio>
#include <vector>

#include "tbeam/analytic/critical.hpp"
#include "tbeam/fem/cost.hpp"
#include "tbeam/fem/moving_load.hpp"
#include "uic60_rail.hpp"

namespace tbeam::bench {
namespace {

struct Point {
  const char* name;
  double v, omega_ratio, xi;
  double kappa;  ///< 0: the rail's own
};

/// One run's work (the model's counts) and its measured time.
struct Sample {
  double dof_steps, nonzero_steps, fit_evals[3], seconds, predicted;
};

Sample run(const Point& p, int order, double filter, int periods) {
  Model m = uic60_rail(Moduli::printed, 1.6e7, p.xi);
  if (p.kappa > 0) m.kappa = p.kappa;
  Model und = m;
  und.cd = 0;
  MovingLoad L;
  L.F0 = -1e4;
  L.v = p.v;
  L.omega = p.omega_ratio * analytic::lowest_resonant_frequency(und, p.v);
  fem::FemOptions o;
  o.integrator = fem::Integrator::newmark;
  o.stop = fem::StopRule::planned;
  o.element_order = order;
  o.wave_filter = filter;
  o.periods = periods;
  const auto r = fem::run_moving_load(m, L, o);
  Sample s{};
  const double dofs = r.stats.dofs, steps = static_cast<double>(r.stats.steps);
  s.dof_steps = dofs * steps;
  s.nonzero_steps = dofs * steps * fem::nonzeros_per_dof(order);
  s.fit_evals[order - 1] = r.predicted.fit / fem::kFieldSeconds[order - 1];
  s.seconds = r.stats.wall_seconds;
  s.predicted = r.predicted.total();
  return s;
}

}  // namespace

int run_cost_calibration() {
  const Point points[] = {{"paper's case", 200, 1, 0.1, 0},
                          {"v 600, omega 0, kappa 1", 600, 0, 0.1, 1.0},
                          {"v 300, omega 0, xi 0.05", 300, 0, 0.05, 0},
                          {"v 100, 2 omega_r", 100, 2, 0.1, 0}};
  std::printf("%-24s %5s %6s %7s %10s %10s %7s\n", "point", "order", "filter", "periods", "FE [s]",
              "model [s]", "ratio");
  std::vector<Sample> all;
  for (const Point& p : points)
    for (int order = 1; order <= 3; ++order)
      for (double filter : {0.0, 0.7})
        for (int periods : {2, 6}) {
          all.push_back(run(p, order, filter, periods));
          const Sample& s = all.back();
          std::printf("%-24s %5d %6.1f %7d %10.3f %10.3f %7.2f\n", p.name, order, filter, periods,
                      s.seconds, s.predicted, s.seconds / s.predicted);
        }
  std::vector<double> ratio;
  for (const auto& s : all) ratio.push_back(s.seconds / s.predicted);
  std::sort(ratio.begin(), ratio.end());
  std::printf("measured / model: median %.2f, range %.2f–%.2f over %zu runs\n",
              ratio[ratio.size() / 2], ratio.front(), ratio.back(), ratio.size());
  // The refit: seconds ≈ c_dof dof_steps + c_nz nonzero_steps + Σ_p c_field,p fit_evals_p.
  Eigen::MatrixXd A(static_cast<Eigen::Index>(all.size()), 5);
  Eigen::VectorXd b(static_cast<Eigen::Index>(all.size()));
  for (std::size_t i = 0; i < all.size(); ++i) {
    const auto& s = all[i];
    const double w = 1.0 / s.seconds;
    const auto r = static_cast<Eigen::Index>(i);
    A.row(r) << s.dof_steps * w, s.nonzero_steps * w, s.fit_evals[0] * w, s.fit_evals[1] * w,
        s.fit_evals[2] * w;
    b(r) = 1.0;
  }
  const Eigen::VectorXd c = A.colPivHouseholderQr().solve(b);
  std::printf("\n%-36s %12s %12s\n", "constant [ns]", "compiled", "refit");
  std::printf("%-36s %12.3g %12.3g\n", "kNewmarkSecondsPerDofStep",
              fem::kNewmarkSecondsPerDofStep * 1e9, c(0) * 1e9);
  std::printf("%-36s %12.3g %12.3g\n", "kNewmarkSecondsPerNonzeroStep",
              fem::kNewmarkSecondsPerNonzeroStep * 1e9, c(1) * 1e9);
  for (int p = 0; p < 3; ++p)
    std::printf("kFieldSeconds[%d] (order %d)%*s %12.3g %12.3g\n", p, p + 1, 9, "",
                fem::kFieldSeconds[p] * 1e9, c(2 + p) * 1e9);
  std::printf("(target: every ratio within 0.67–1.5; the refit within ~20 %% of the compiled)\n");
  return 0;
}

}  // namespace tbeam::bench
