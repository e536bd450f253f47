// What a case can detect (sensitivity.hpp).
#include "tbeam/compare/sensitivity.hpp"

#include <cmath>

#include "tbeam/compare/verify.hpp"
#include "tbeam/core/error.hpp"
#include "tbeam/core/model_keys.hpp"

namespace tbeam::compare {
namespace {

/// The case with input `i` (physical_inputs' order) times `f`; the value it had.
double perturb(Model& md, MovingLoad& L, std::size_t i, double f) {
  double* const targets[] = {&md.m, &md.J, &md.E, &md.kappa, &md.ks,  &md.cd,
                             &md.N, &L.F0, &L.M0, &L.v,      &L.omega};
  const double value = *targets[i];
  *targets[i] = value * f;
  return value;
}

/// The gated change of each quantity from `base` to the closed form with input i × f.
std::array<double, kQuantities> change(const Model& md, const MovingLoad& L,
                                       analytic::Formulation form, const Series& base,
                                       std::size_t i, double f, double exclude,
                                       const GateOptions& g) {
  std::array<double, kQuantities> d;
  d.fill(std::nan(""));
  Model m = md;
  MovingLoad l = L;
  perturb(m, l, i, f);
  try {
    const Series s = closed_form(m, l, form, base.x1);
    const WindowErrors e = errors(s, base, g.window == Window::away ? exclude : 0.0);
    for (int k = 0; k < kQuantities; ++k)
      d[k] = g.norm == Norm::rel_max ? e.q[k].rel_max : e.q[k].rel_l2;
  } catch (const NumericalError&) {
    // the perturbed case is singular (det K = 0 on it): its change is not known
  }
  return d;
}

}  // namespace

const std::vector<PhysicalInput>& physical_inputs() {
  static const std::vector<PhysicalInput> inputs = {
      {"m", keys::kBeamM},        {"J", keys::kBeamJ},          {"EI", keys::kBeamE},
      {"k'AG", keys::kBeamKappa}, {"k_s", keys::kFoundationKs}, {"c_d", keys::kFoundationCd},
      {"N", keys::kBeamN},        {"F0", keys::kLoadF0},        {"M0", keys::kLoadM0},
      {"v", keys::kLoadV},        {"omega", keys::kLoadOmega}};
  return inputs;
}

CaseSensitivity case_sensitivity(const Model& md, const MovingLoad& L, analytic::Formulation f,
                                 const std::vector<double>& x1, double exclude,
                                 const GateOptions& g, const std::array<bool, kQuantities>& gated) {
  CaseSensitivity out;
  out.gated = gated;
  const Series base = closed_form(md, L, f, x1);
  const auto& inputs = physical_inputs();
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    InputSensitivity s;
    s.input = inputs[i];
    Model m = md;
    MovingLoad l = L;
    s.value = perturb(m, l, i, 1.0);
    s.zero = s.value == 0.0;
    s.per_percent = change(md, L, f, base, i, kSensitivityFactor, exclude, g);
    s.at_detect = change(md, L, f, base, i, kDetectFactor, exclude, g);
    for (int k = 0; k < kQuantities; ++k)
      if (gated[k] && s.at_detect[k] > g.tol[k]) s.detectable = true;
    if (!s.zero && !s.detectable) out.undetectable.push_back(s.input.name);
    out.inputs.push_back(s);
  }
  return out;
}

}  // namespace tbeam::compare
