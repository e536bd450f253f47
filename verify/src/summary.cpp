// `tbeam summary`'s findings (summary.hpp).
#include "tbeam/verify/summary.hpp"

#include <cmath>

#include "tbeam/analytic/train_response.hpp"
#include "tbeam/analytic/wavenumber_integral.hpp"
#include "tbeam/compare/verify.hpp"
#include "tbeam/core/error.hpp"

namespace tbeam::verify {
namespace {

using compare::kQuantities;

Characteristic characteristic(const Model& m, const MovingLoad& L) {
  Model undamped = m;
  undamped.cd = 0.0;
  Characteristic c;
  c.shear_wave_speed = m.shear_wave_speed();
  c.bar_speed = m.bar_speed();
  c.omega0 = m.omega0();
  c.critical_static = analytic::critical_velocities(undamped, 0.0);
  c.critical_at_omega = analytic::critical_velocities(undamped, L.omega);
  c.resonant = analytic::resonant_frequencies(undamped, L.v, kSummaryOmegaMax);
  return c;
}

/// max |closed form − integral| / max |integral| of each quantity.
std::array<double, kQuantities> errors_against(const std::vector<analytic::ResponsePoint>& closed,
                                               const compare::Series& integral) {
  const auto e = compare::errors(compare::from_points(closed), integral, 0.0);
  std::array<double, kQuantities> out{};
  for (int k = 0; k < kQuantities; ++k) out[k] = e.q[k].rel_max;
  return out;
}

/// Within the integral's work budget ("not checked" past it).
IndependentCheck independent_check(const Model& m, const MovingLoad& L, const Summary& s) {
  IndependentCheck c;
  if (!(m.cd > 0.0)) return c;  // the integral needs damping > 0
  analytic::WavenumberIntegralResult wi;
  try {
    wi = analytic::wavenumber_integral(m, L, s.train, s.x1);
  } catch (const NumericalError& e) {  // NotChecked (budget) or a quadrature that failed
    c.outcome = IndependentCheck::Outcome::not_checked;
    c.reason = e.what();
    return c;
  }
  c.outcome = IndependentCheck::Outcome::checked;
  c.evaluations = wi.evaluations;
  const auto integral = compare::from_points(wi.points);
  c.corrected = errors_against(s.corrected, integral);
  c.paper = errors_against(s.paper, integral);
  c.supports = supported_formulation(c.corrected, c.paper);
  return c;
}

}  // namespace

Peaks peaks(const std::vector<analytic::ResponsePoint>& points) {
  Peaks pk;
  for (const auto& p : points) {
    const double v[kQuantities] = {std::abs(p.Phi), std::abs(p.Psi), std::abs(p.M), std::abs(p.V)};
    for (int q = 0; q < kQuantities; ++q)
      if (v[q] > pk[q].value) pk[q] = {v[q], p.x1};
  }
  return pk;
}

Supports supported_formulation(const std::array<double, kQuantities>& corrected,
                               const std::array<double, kQuantities>& paper) {
  // NaN-aware: a zero response (no load) or a non-finite value decides nothing.
  double wc = 0, wp = 0;
  bool judged = true;
  for (int k = 0; k < kQuantities; ++k) {
    judged = judged && std::isfinite(corrected[k]) && std::isfinite(paper[k]);
    wc = std::max(wc, corrected[k]);
    wp = std::max(wp, paper[k]);
  }
  if (!judged) return Supports::undecided;
  if (wc < wp) return Supports::corrected;
  if (wp < wc) return Supports::paper;
  return Supports::both;
}

Summary summarize(const ResolvedCase& rc, const std::vector<double>& x1) {
  const Model& m = rc.c.model;
  const MovingLoad& L = rc.load;
  Summary s;
  s.train = rc.train;
  s.undamped = characteristic(m, L);
  const analytic::TrainSolution corr(m, L, rc.train, analytic::Formulation::corrected);
  const analytic::TrainSolution pap(m, L, rc.train, analytic::Formulation::paper);
  s.waves = corr.single().wave_numbers();
  s.K_corrected = corr.single().stiffness();
  s.K_paper = pap.single().stiffness();
  s.x1 = x1;
  s.corrected = corr.sample(x1);
  s.paper = pap.sample(x1);
  s.peaks_corrected = peaks(s.corrected);
  s.peaks_paper = peaks(s.paper);
  s.peaks_single = rc.train.single() ? s.peaks_corrected : peaks(corr.single().sample(x1));
  s.printed_k_factor = 1.0 - m.m * L.v * L.v / (m.kAG() - m.N);
  s.check = independent_check(m, L, s);
  return s;
}

}  // namespace tbeam::verify
