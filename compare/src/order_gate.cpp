// The order-of-accuracy gate (order_gate.hpp states the rules).
#include "tbeam/compare/order_gate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "tbeam/compare/convergence.hpp"
#include "tbeam/core/error.hpp"

namespace tbeam::compare {
namespace {

/// A formal order from text: finite, in (0, 10].
double formal_order(const std::string& text, const std::string& field) {
  char* end = nullptr;
  const double p = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !(p > 0 && p <= 10))
    throw InputError(field, fmt::format("the formal order {} is outside (0, 10]", text));
  return p;
}

int quantity_index(const std::string& name, const std::string& field) {
  for (int k = 0; k < kQuantities; ++k)
    if (name == kQuantityNames[k]) return k;
  throw InputError(field, fmt::format("'{}' is not a quantity: allowed Phi, Psi, M, V", name));
}

/// Why errors `e` (coarse to fine) give no order, or empty.
std::string unusable_errors(const std::vector<double>& r, const std::vector<double>& e,
                            const std::vector<double>& floor) {
  for (std::size_t i = 0; i < e.size(); ++i) {
    if (i < floor.size() && e[i] <= floor[i])  // false for NaN: not known
      return fmt::format(
          "the error at {:.4g} is {:.3g}, not above the run's steadiness floor "
          "{:.3g}: the start-up transient may be what is measured (a longer "
          "run: fem.travel for tbeam's own)",
          r[i], e[i], floor[i]);
    if (!std::isfinite(e[i])) return fmt::format("the error at {:.4g} is not finite", r[i]);
    if (!(e[i] >= kOrderErrorFloor))
      return fmt::format(
          "the error at {:.4g} is {:.3g}, below {:.0e}: at the closed form's own "
          "accuracy, where no order can be measured (coarsen the series)",
          r[i], e[i], kOrderErrorFloor);
  }
  return {};
}

/// The slope over runs [first, n) of the series.
double range_slope(const std::vector<double>& r, const std::vector<double>& e, std::size_t first) {
  const std::vector<double> rr(r.begin() + static_cast<long>(first), r.end());
  const std::vector<double> ee(e.begin() + static_cast<long>(first), e.end());
  return fitted_order(rr, ee);
}

QuantityOrder judge_quantity(const std::vector<double>& r, const std::vector<double>& e,
                             const std::vector<double>& floor, double P, double band) {
  QuantityOrder q;
  q.judged = true;
  q.successive = observed_orders(r, e);
  q.observed = std::nan("");
  if (const std::string why = unusable_errors(r, e, floor); !why.empty()) {
    q.reason = why;
    return q;
  }
  const std::size_t m = q.successive.size();  // n − 1 ≥ 2
  const double finest = q.successive[m - 1], next = q.successive[m - 2];
  if (finest < kStallOrder) {
    q.reason = fmt::format(
        "the error stalls ({:.3g} at {:.4g}, successive order {:.2f}): another error dominates "
        "that this parameter does not refine (in a dt study the mesh's, in an h study a fixed "
        "step's); refine it too, or with this one",
        e.back(), r.back(), finest);
    return q;
  }
  if (!(std::abs(finest - next) <= band)) {
    q.reason = fmt::format(
        "not in the asymptotic range: the two finest successive orders {:.2f} and {:.2f} differ "
        "by more than the band {:.2g} (refine further, or the code has two competing errors)",
        next, finest, band);
    return q;
  }
  q.range_first = m - 2;
  while (q.range_first > 0 && std::abs(q.successive[q.range_first - 1] - finest) <= band)
    --q.range_first;
  q.observed = range_slope(r, e, q.range_first);
  const bool within = std::abs(q.observed - P) <= band;
  q.verdict = within ? Verdict::pass : Verdict::fail;
  if (!within)
    q.reason = fmt::format(
        "observed order {:.2f} (least squares over runs {}–{}) is not within "
        "{:.2g} of the formal order {:.3g}",
        q.observed, q.range_first + 1, r.size(), band, P);
  return q;
}

}  // namespace

OrderGateOptions parse_formal_orders(const std::string& text, const std::string& field) {
  OrderGateOptions o;
  if (text.find('=') == std::string::npos) {
    const double p = formal_order(text, field);
    for (auto& f : o.formal) f = p;
    o.all = true;
    return o;
  }
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) {
    const auto eq = item.find('=');
    if (eq == std::string::npos)
      throw InputError(field, fmt::format("'{}' is not QUANTITY=ORDER (e.g. Phi=2,M=1)", item));
    const int k = quantity_index(item.substr(0, eq), field);
    if (o.formal[k]) throw InputError(field, fmt::format("{} is given twice", kQuantityNames[k]));
    o.formal[k] = formal_order(item.substr(eq + 1), field);
  }
  return o;
}

OrderGateResult judge_orders(const std::vector<double>& r,
                             const std::array<std::vector<double>, kQuantities>& e,
                             const std::array<bool, kQuantities>& present,
                             const OrderGateOptions& options, const ErrorFloors& floors) {
  OrderGateResult out;
  if (r.size() < kMinOrderRuns) {
    out.reason = fmt::format(
        "{} runs: an order study needs at least {} (two successive orders "
        "show whether the series is in its asymptotic range)",
        r.size(), kMinOrderRuns);
    return out;
  }
  for (std::size_t i = 0; i < r.size(); ++i)
    if (!std::isfinite(r[i]) || !(r[i] > 0) || (i > 0 && !(r[i] < r[i - 1]))) {
      out.reason = fmt::format(
          "the runs' parameters must be finite, > 0 and strictly "
          "decreasing from coarse to fine (run {}: {})",
          i + 1, r[i]);
      return out;
    }
  for (int k = 0; k < kQuantities; ++k)
    if (options.formal[k] && present[k])
      out.q[k] = judge_quantity(r, e[k], floors[k], *options.formal[k], options.band);
  settle_order_verdict(out);
  return out;
}

void settle_order_verdict(OrderGateResult& g) {
  bool any_fail = false, any_cannot = false, any_judged = false;
  g.reason.clear();
  for (int k = 0; k < kQuantities; ++k) {
    if (!g.q[k].judged) continue;
    any_judged = true;
    const bool fails = g.q[k].verdict == Verdict::fail;
    const bool cannot = g.q[k].verdict == Verdict::cannot_judge;
    if ((fails && !any_fail) || (cannot && !any_fail && !any_cannot))
      g.reason = fmt::format("{}: {}", kQuantityNames[k], g.q[k].reason);
    any_fail = any_fail || fails;
    any_cannot = any_cannot || cannot;
  }
  if (!any_judged) {
    g.verdict = Verdict::cannot_judge;
    g.reason = "no quantity given a formal order is given by the runs";
    return;
  }
  g.verdict = any_fail ? Verdict::fail : any_cannot ? Verdict::cannot_judge : Verdict::pass;
}

}  // namespace tbeam::compare
