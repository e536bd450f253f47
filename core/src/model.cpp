#include "tbeam/core/model.hpp"

#include <fmt/format.h>

#include <limits>

#include "tbeam/core/error.hpp"
#include "tbeam/core/model_keys.hpp"

namespace tbeam {
namespace {

/// `value` within its key's declared range (model_keys.hpp).
void require_in_range(const char* field, double value) {
  const Interval& r = keys::range_of(field);
  if (std::isfinite(value) && r.contains(value)) return;
  const bool from_lo = std::isinf(r.hi) && std::isfinite(r.lo);
  const std::string relation =
      from_lo ? fmt::format(" {} {}", r.lo_open ? ">" : ">=", option_number_text(r.lo)) : "";
  throw InputError(field, fmt::format("must be a finite number{} (allowed range {}); got {}",
                                      relation, r.text(), value));
}
void require_finite(const char* field, double value) {
  if (!std::isfinite(value))
    throw InputError(field, fmt::format("must be a finite number; got {}", value));
}

}  // namespace

const Interval& keys::range_of(const char* key) {
  for (const auto& k : kKeyRanges)
    if (std::string(k.key) == key) return k.range;
  throw std::logic_error(std::string("no declared range for case key ") + key);
}

double Model::limit_speed() const {
  // S = k'AG − N − m v² ≥ kDegenerateBand (k'AG − N)  ⇔  v ≤ v_s √(1 − band); likewise for B.
  return degenerate_speed() * std::sqrt(1.0 - kDegenerateBand);
}

double Model::buckling_load() const {
  const double S = kAG(), root = std::sqrt(ks * EI());
  if (!(S > root)) return S;
  return 2.0 * root - ks * EI() / S;
}

void require_finite_derived(const char* what, double value,
                            std::initializer_list<std::pair<const char*, double>> inputs,
                            bool must_be_positive) {
  // A subnormal result of nonzero inputs is an underflow too: it has lost digits.
  const bool normal = value == 0.0 || std::abs(value) >= std::numeric_limits<double>::min();
  if (std::isfinite(value) && normal && (!must_be_positive || value > 0.0)) return;
  const std::pair<const char*, double>* worst = inputs.begin();
  for (const auto& in : inputs) {
    auto extremity = [](double x) { return x == 0.0 ? 0.0 : std::abs(std::log10(std::abs(x))); };
    if (extremity(in.second) > extremity(worst->second)) worst = &in;
  }
  std::string names;
  for (const auto& in : inputs) names += (names.empty() ? "" : ", ") + std::string(in.first);
  throw InputError(worst->first,
                   fmt::format("{} makes {} = {} ({} in double precision; it is formed from {}): "
                               "give magnitudes whose products stay within 1e-300 … 1e300",
                               worst->second, what, value,
                               std::isfinite(value) ? "underflows" : "overflows", names));
}

void validate(const Model& model) {
  require_in_range(keys::kBeamE, model.E);
  require_in_range(keys::kBeamG, model.G);
  require_in_range(keys::kBeamA, model.A);
  require_in_range(keys::kBeamI, model.I);
  require_in_range(keys::kBeamKappa, model.kappa);
  require_in_range(keys::kBeamM, model.m);
  require_in_range(keys::kBeamJ, model.J);
  require_finite(keys::kBeamN, model.N);
  require_in_range(keys::kFoundationKs, model.ks);
  require_in_range(keys::kFoundationCd, model.cd);
  const Model& m = model;
  require_finite_derived("E I", m.EI(), {{keys::kBeamE, m.E}, {keys::kBeamI, m.I}}, true);
  require_finite_derived("k'AG", m.kAG(),
                         {{keys::kBeamKappa, m.kappa}, {keys::kBeamA, m.A}, {keys::kBeamG, m.G}},
                         true);
  // The dispersion polynomial (eq 13) and the FE matrices multiply these pairwise.
  require_finite_derived("k'AG E I", m.kAG() * m.EI(),
                         {{keys::kBeamKappa, m.kappa},
                          {keys::kBeamA, m.A},
                          {keys::kBeamG, m.G},
                          {keys::kBeamE, m.E},
                          {keys::kBeamI, m.I}});
  require_finite_derived("(k'AG)^2", m.kAG() * m.kAG(),
                         {{keys::kBeamKappa, m.kappa}, {keys::kBeamA, m.A}, {keys::kBeamG, m.G}});
  require_finite_derived("k_s E I", m.ks * m.EI(),
                         {{keys::kFoundationKs, m.ks}, {keys::kBeamE, m.E}, {keys::kBeamI, m.I}},
                         true);
  require_finite_derived("k_s k'AG", m.ks * m.kAG(),
                         {{keys::kFoundationKs, m.ks},
                          {keys::kBeamKappa, m.kappa},
                          {keys::kBeamA, m.A},
                          {keys::kBeamG, m.G}});
  require_finite_derived("m k_s", m.m * m.ks, {{keys::kBeamM, m.m}, {keys::kFoundationKs, m.ks}},
                         true);
  require_finite_derived("m E I", m.m * m.EI(),
                         {{keys::kBeamM, m.m}, {keys::kBeamE, m.E}, {keys::kBeamI, m.I}});
  require_finite_derived(
      "J k'AG", m.J * m.kAG(),
      {{keys::kBeamJ, m.J}, {keys::kBeamKappa, m.kappa}, {keys::kBeamA, m.A}, {keys::kBeamG, m.G}});
  require_finite_derived("c_d^2", m.cd * m.cd, {{keys::kFoundationCd, m.cd}});
  if (!(model.N < model.kAG()))
    throw InputError(
        keys::kBeamN,
        fmt::format(
            "must be below the shear capacity k'AG = {} N (allowed range (-inf, {})); got {}",
            model.kAG(), model.kAG(), model.N));
  const double Ncr = model.buckling_load();
  if (!(model.N < Ncr))
    throw InputError(
        keys::kBeamN,
        fmt::format("{} N is at or above the buckling load of the beam on its foundation, N_cr = "
                    "2 sqrt(k_s EI) - k_s EI/(k'AG) = {} N: the beam buckles and no steady state "
                    "exists at any speed (allowed range (-inf, {}))",
                    model.N, Ncr, Ncr));
  // The characteristic speeds and frequency the closed form and every report
  // are built on (eqs 5-6 degenerate at the first two): their squares must be
  // normal positive doubles, else a speed prints as inf or 0 and the speed
  // checks compare against garbage.
  require_finite_derived("the squared shear-wave speed (k'AG - N)/m", (m.kAG() - m.N) / m.m,
                         {{keys::kBeamKappa, m.kappa},
                          {keys::kBeamA, m.A},
                          {keys::kBeamG, m.G},
                          {keys::kBeamN, m.N},
                          {keys::kBeamM, m.m}},
                         true);
  if (m.J > 0.0)
    require_finite_derived("the squared bar speed EI/J", m.EI() / m.J,
                           {{keys::kBeamE, m.E}, {keys::kBeamI, m.I}, {keys::kBeamJ, m.J}}, true);
  require_finite_derived("the squared foundation frequency k_s/m", m.ks / m.m,
                         {{keys::kFoundationKs, m.ks}, {keys::kBeamM, m.m}}, true);
  require_finite_derived(
      "the damping ratio xi = c_d/(2 sqrt(m k_s))", m.xi(),
      {{keys::kFoundationCd, m.cd}, {keys::kBeamM, m.m}, {keys::kFoundationKs, m.ks}});
}

void validate(const Model& model, const MovingLoad& load) {
  validate(model);
  require_finite(keys::kLoadF0, load.F0);
  require_finite(keys::kLoadM0, load.M0);
  // The response is linear in the load, but must stay a normal double:
  // responses ∝ F0/k_s (≈ 1e-7 of F0 for the rail) of a subnormal load vanish.
  for (const auto& [key, value] :
       {std::pair{keys::kLoadF0, load.F0}, std::pair{keys::kLoadM0, load.M0}})
    if (value != 0.0 && !(std::abs(value) >= 1e-200 && std::abs(value) <= 1e200))
      throw InputError(key, fmt::format("{} is out of range; allowed 0 or a magnitude in [1e-200, "
                                        "1e200]",
                                        value));
  require_in_range(keys::kLoadOmega, load.omega);
  require_in_range(keys::kLoadV, load.v);
  const double cs = model.shear_wave_speed();
  const double cb = model.bar_speed();
  if (!(load.v < model.limit_speed())) {
    const bool shear = cs <= cb;
    throw InputError(
        keys::kLoadV,
        fmt::format(
            "{} m/s is {} the {} speed {} = {} m/s, where the moving-frame equations (5)-(6) "
            "degenerate: the slope jump under the load grows without bound there and, within a "
            "relative {:g} of {} = 0, the closed form has lost its digits (allowed range [0, {}))",
            load.v, load.v >= model.degenerate_speed() ? "at or above" : "just below",
            shear ? "shear-wave" : "bar", shear ? "sqrt((k'AG - N)/m)" : "sqrt(EI/J)",
            model.degenerate_speed(), kDegenerateBand, shear ? "k'AG - N - m v^2" : "EI - v^2 J",
            model.limit_speed()));
  }
  const Model& m = model;
  const double w2 = load.omega * load.omega, v2 = load.v * load.v;
  require_finite_derived("m omega^2 E I", m.m * w2 * m.EI(),
                         {{keys::kLoadOmega, load.omega},
                          {keys::kBeamM, m.m},
                          {keys::kBeamE, m.E},
                          {keys::kBeamI, m.I}});
  require_finite_derived("J omega^2 k'AG", m.J * w2 * m.kAG(),
                         {{keys::kLoadOmega, load.omega},
                          {keys::kBeamJ, m.J},
                          {keys::kBeamKappa, m.kappa},
                          {keys::kBeamA, m.A},
                          {keys::kBeamG, m.G}});
  require_finite_derived("c_d omega v", m.cd * load.omega * load.v * m.m,
                         {{keys::kLoadOmega, load.omega},
                          {keys::kLoadV, load.v},
                          {keys::kFoundationCd, m.cd},
                          {keys::kBeamM, m.m}});
  require_finite_derived(
      "m v^2 E I", m.m * v2 * m.EI(),
      {{keys::kLoadV, load.v}, {keys::kBeamM, m.m}, {keys::kBeamE, m.E}, {keys::kBeamI, m.I}});
}

}  // namespace tbeam
