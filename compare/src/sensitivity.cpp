// What a case can detect (sensitivity.hpp).
#include "tbeam/compare/sensitivity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tbeam/compare/verify.hpp"
#include "tbeam/core/error.hpp"

namespace tbeam::compare {
namespace {

/// The gated change of each quantity from `base` to the closed form with input i × f.
std::array<double, kQuantities> change(const Model& md, const MovingLoad& L, const LoadTrain& train,
                                       analytic::Formulation form, const Series& base,
                                       std::size_t i, double f, double exclude,
                                       const GateOptions& g) {
  std::array<double, kQuantities> d;
  d.fill(std::nan(""));
  Model m = md;
  MovingLoad l = L;
  scale_physical_input(m, l, i, f);
  try {
    const Series s = closed_form(m, l, train, form, base.x1);
    const WindowErrors e = errors(s, base, g.window == Window::away ? exclude : 0.0);
    for (int k = 0; k < kQuantities; ++k)
      d[k] = g.norm == Norm::rel_max ? e.q[k].rel_max : e.q[k].rel_l2;
  } catch (const NumericalError&) {
    // the perturbed case is singular (det K = 0 on it): its change is not known
  }
  return d;
}

}  // namespace

CaseSensitivity case_sensitivity(const Model& md, const MovingLoad& L, analytic::Formulation f,
                                 const std::vector<double>& x1, double exclude,
                                 const GateOptions& g, const std::array<bool, kQuantities>& gated) {
  return case_sensitivity(md, L, LoadTrain{}, f, x1, exclude, g, gated);
}

CaseSensitivity case_sensitivity(const Model& md, const MovingLoad& L, const LoadTrain& train,
                                 analytic::Formulation f, const std::vector<double>& x1,
                                 double exclude, const GateOptions& g,
                                 const std::array<bool, kQuantities>& gated) {
  CaseSensitivity out;
  out.gated = gated;
  const Series base = closed_form(md, L, train, f, x1);
  const auto& inputs = physical_inputs();
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    InputSensitivity s;
    s.input = inputs[i];
    s.value = physical_input_value(md, L, i);
    s.zero = s.value == 0.0;
    s.per_percent = change(md, L, train, f, base, i, kSensitivityFactor, exclude, g);
    s.at_detect = change(md, L, train, f, base, i, kDetectFactor, exclude, g);
    s.margin = -std::numeric_limits<double>::infinity();
    for (int k = 0; k < kQuantities; ++k)
      if (gated[k] && !std::isnan(s.at_detect[k]))
        s.margin = std::max(s.margin, s.at_detect[k] - g.tol[k]);
    s.detectable = s.margin > 0.0;
    if (s.zero || s.margin == -std::numeric_limits<double>::infinity())
      s.margin = std::nan("");  // no error exists, or its change is not known
    if (s.detectable && !s.zero &&
        (out.smallest_margin < 0 || s.margin < out.inputs[out.smallest_margin].margin))
      out.smallest_margin = static_cast<int>(out.inputs.size());
    if (!s.zero && !s.detectable) out.undetectable.push_back(s.input.name);
    out.inputs.push_back(s);
  }
  return out;
}

}  // namespace tbeam::compare
