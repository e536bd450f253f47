// tbeam/compare/convergence.hpp — observed order, Richardson extrapolation and
// the Grid Convergence Index of a sequence of runs.
//
// Errors e_i against the closed form at parameters h_i (element size, rtol, dt):
//   observed order between successive runs  p_i = ln(e_i/e_{i+1}) / ln(h_i/h_{i+1})
//   least-squares slope of ln e against ln h over all runs.
// For a scalar functional f (here Re Φ(0), the deflection under the load) on
// the three finest runs h1 < h2 < h3 (Roache; Celik et al. 2008, J. Fluids Eng.
// 130, 078001): r21 = h2/h1, r32 = h3/h2, ε21 = f2 − f1, ε32 = f3 − f2,
//   p = |ln|ε32/ε21| + q(p)| / ln r21,  q(p) = ln((r21^p − s)/(r32^p − s)), s = sign(ε32/ε21)
//   f_ext = (r21^p f1 − f2)/(r21^p − 1),  GCI_fine = 1.25 |ε21/f1| / (r21^p − 1).
#pragma once

#include <optional>
#include <vector>

namespace tbeam::compare {

/// p_i for i = 0 … n−2 (NaN where an error is zero or does not decrease).
std::vector<double> observed_orders(const std::vector<double>& h, const std::vector<double>& e);
/// Least-squares slope of ln e on ln h (NaN with fewer than two usable points).
double fitted_order(const std::vector<double>& h, const std::vector<double>& e);

struct Richardson {
  double order = 0.0;         ///< apparent order p
  double extrapolated = 0.0;  ///< f_ext
  double gci_fine = 0.0;      ///< relative, with safety factor 1.25
  bool oscillatory = false;   ///< s < 0: the three values are not monotone
};

/// From values f at h (any order; the three smallest h are used). Empty with fewer than 3.
std::optional<Richardson> richardson(std::vector<double> h, std::vector<double> f);

}  // namespace tbeam::compare
