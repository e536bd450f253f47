// Cases for the planner's tests: the paper's rail (printed moduli), and
// random valid cases within the keys' ranges.
#pragma once

#include <cmath>
#include <complex>
#include <random>
#include <vector>

#include "tbeam/core/model.hpp"
#include "tbeam/fem/options.hpp"
#include "tbeam/fem/plan.hpp"
#include "uic60_rail.hpp"

namespace tbeam::test {

/// UIC60 on a foundation k_s with damping ratio xi (the paper's printed moduli).
inline Model plan_rail(double ks = 1.6e7, double xi = 0.1, double N = 0.0) {
  Model m = uic60_rail(Moduli::printed, ks, xi);
  m.N = N;
  return m;
}

inline MovingLoad plan_load(double v, double omega) {
  MovingLoad L;
  L.F0 = -1e4;
  L.v = v;
  L.omega = omega;
  return L;
}

struct PlanCase {
  Model model;
  MovingLoad load;
  fem::FemOptions options;
};

/// `count` cases drawn with a fixed seed: k_s and ξ log-uniform in [5e6, 1e8]
/// N/m² and [0.01, 0.4], N in [0, 1e6] N, v log-uniform in [5, 0.9 c_shear]
/// m/s, ω = 0 or in [0.2, 3] √(k_s/m), fem.elements_per_wave automatic or in
/// [20, 100], fem.samples_per_period automatic or in [8, 24], fem.integrator
/// auto, newmark or ida, fem.domain auto or (below 300 m/s) fixed, and
/// fem.work_limit at its maximum (the plans are made, not run). The buffers
/// at the rule's fem.buffer_level, kBufferLevel: the automatic level solves
/// the FE model on beams up to 1e6 DOFs (plan/buffer_probe.hpp), which these
/// plans are not meant to; with_probed_buffers() gives it back.
inline std::vector<PlanCase> random_plan_cases(int count, unsigned seed = 21) {
  std::mt19937 rng(seed);
  auto uniform = [&](double a, double b) { return std::uniform_real_distribution<>(a, b)(rng); };
  std::vector<PlanCase> cases;
  for (int i = 0; i < count; ++i) {
    PlanCase c;
    auto log_uniform = [&](double a, double b) {
      return std::exp(uniform(std::log(a), std::log(b)));
    };
    // One draw a statement: the order of a call's arguments is unspecified (clang
    // and GCC draw them in opposite orders), the sequence of cases must not be.
    const double N = uniform(0.0, 1e6);
    const double xi = log_uniform(0.01, 0.4);
    const double ks = log_uniform(5e6, 1e8);
    c.model = plan_rail(ks, xi, N);
    const double v = log_uniform(5.0, 0.9 * c.model.shear_wave_speed());
    const double omega = uniform(0, 1) < 0.25 ? 0.0 : uniform(0.2, 3.0) * c.model.omega0();
    c.load = plan_load(v, omega);
    fem::FemOptions& o = c.options;
    if (uniform(0, 1) < 0.5) o.elements_per_wave = uniform(20.0, 100.0);
    if (uniform(0, 1) < 0.3) o.samples_per_period = static_cast<int>(uniform(8, 25));
    const double pick = uniform(0, 1);
    o.integrator = pick < 0.4   ? fem::Integrator::automatic
                   : pick < 0.7 ? fem::Integrator::newmark
                                : fem::Integrator::ida;
    if (uniform(0, 1) < 0.25 && v < 300) o.domain = fem::Domain::fixed;
    o.work_limit = 1e14;
    o.buffer_level = fem::kBufferLevel;
    cases.push_back(c);
  }
  return cases;
}

/// The same cases with fem.buffer_level automatic (the probe), those whose
/// buffers at kBufferLevel make at most `max_length` m of beam (a moving
/// beam's buffers and layers: the probe's reference), so that a unit test
/// can afford its solves.
inline std::vector<PlanCase> with_probed_buffers(std::vector<PlanCase> cases, double max_length) {
  std::vector<PlanCase> out;
  for (PlanCase& c : cases) {
    const fem::FemSetup rule = fem::plan(c.model, c.load, c.options);
    if (rule.layout.shift_elements == 0 || rule.layout.length > max_length) continue;
    c.options.buffer_level = fem::kAuto;
    out.push_back(c);
  }
  return out;
}

/// max |p| over the PDE's moving-frame wave numbers.
inline double largest_wave_number(const Model& m, const MovingLoad& L) {
  double pmax = 0;
  for (auto p : fem::pde_wave_numbers(m, L)) pmax = std::max(pmax, std::abs(p));
  return pmax;
}

/// The slowest decay rate [1/m] of the roots with Re p < 0 (ahead of the load,
/// front) or Re p ≥ 0 (behind it, rear).
inline double slowest_decay(const Model& m, const MovingLoad& L, bool front) {
  double decay = INFINITY;
  for (auto p : fem::pde_wave_numbers(m, L))
    if ((p.real() < 0) == front) decay = std::min(decay, std::abs(p.real()));
  return decay;
}

}  // namespace tbeam::test
