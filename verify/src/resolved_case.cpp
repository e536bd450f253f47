#include "tbeam/verify/resolved_case.hpp"

#include <fmt/format.h>

#include <cmath>

#include "tbeam/analytic/critical.hpp"
#include "tbeam/core/error.hpp"

namespace tbeam::verify {
namespace {

ResolvedCase resolve_case(Case c) {
  ResolvedCase rc;
  rc.c = std::move(c);
  rc.load = rc.c.load;
  rc.formulation = analytic::parse_formulation(rc.c.formulation);
  Model undamped = rc.c.model;
  undamped.cd = 0.0;
  const auto res = analytic::resonant_frequencies(undamped, rc.load.v);
  rc.omega_r = res.empty() ? std::nan("") : res.front().omega;
  if (rc.c.has_omega_ratio()) {
    if (res.empty())
      throw InputError(
          "load.omega_ratio",
          fmt::format("no resonant frequency exists at v = {} m/s; give load.omega instead",
                      rc.load.v));
    rc.load.omega = rc.c.omega_ratio * rc.omega_r;
    if (!std::isfinite(rc.load.omega))
      throw InputError("load.omega_ratio", fmt::format("{} × omega_r = {} rad/s overflows",
                                                       rc.c.omega_ratio, rc.omega_r));
  }
  validate(rc.c.model, rc.load);
  return rc;
}

}  // namespace

ResolvedCase resolve(const std::string& path, const std::vector<std::string>& sets) {
  return resolve_case(load_case(path, sets));
}

ResolvedCase resolve_text(const std::string& toml, const std::vector<std::string>& sets,
                          const std::string& origin) {
  return resolve_case(parse_case(toml, sets, origin));
}

fem::FemOptions fem_options(const Case& c) {
  fem::FemOptions o;
  auto num = [&](const char* key, double& target) {
    auto it = c.fem_numbers.find(key);
    if (it != c.fem_numbers.end()) target = it->second;
  };
  // Integer keys with their allowed ranges (0 = automatic for samples_per_period).
  auto integer = [&](const char* key, int& target, int lo, int hi, const char* range) {
    auto it = c.fem_numbers.find(key);
    if (it == c.fem_numbers.end()) return;
    const double x = it->second;
    if (x != std::floor(x) || !(x >= lo && x <= hi))
      throw InputError(std::string("fem.") + key,
                       fmt::format("must be an integer, allowed range {}; got {}", range, x));
    target = static_cast<int>(x);
  };
  num("length", o.length);
  num("h", o.h);
  num("absorb_length", o.absorb_length);
  num("absorb_strength", o.absorb_strength);
  num("rtol", o.rtol);
  num("atol", o.atol);
  num("dt", o.dt);
  num("rho_inf", o.rho_inf);
  num("travel", o.travel);
  num("ramp", o.ramp);
  num("work_limit", o.work_limit);
  integer("periods", o.periods, 1, 1000, "[1, 1000]");
  integer("samples_per_period", o.samples_per_period, 0, 4096, "[8, 4096], or 0 for automatic");
  num("x1_min", o.x1_min);
  num("x1_max", o.x1_max);
  num("dx1", o.dx1);
  if (auto it = c.fem_texts.find("integrator"); it != c.fem_texts.end()) o.integrator = it->second;
  if (auto it = c.fem_texts.find("ida_linear_solver"); it != c.fem_texts.end())
    o.ida_linear_solver = it->second;
  if (auto it = c.fem_texts.find("defect"); it != c.fem_texts.end()) o.defect = it->second;
  fem::check(o);
  return o;
}

compare::GateOptions gate_options(const Case& c) {
  compare::GateOptions g;
  for (int k = 0; k < compare::kQuantities; ++k)
    if (auto it = c.compare_numbers.find(std::string("tol_") + compare::kQuantityNames[k]);
        it != c.compare_numbers.end())
      g.tol[k] = it->second;
  if (auto it = c.compare_texts.find("norm"); it != c.compare_texts.end()) g.norm = it->second;
  if (auto it = c.compare_texts.find("window"); it != c.compare_texts.end()) g.window = it->second;
  if (auto it = c.compare_numbers.find("exclude_elements"); it != c.compare_numbers.end())
    g.exclude_elements = it->second;
  compare::check(g);
  return g;
}

nlohmann::json fem_json(const fem::FemResult& r) {
  nlohmann::json j;
  const auto& s = r.stats;
  j["integrator"] = s.integrator;
  if (s.integrator == "ida") j["ida_linear_solver"] = s.ida_linear_solver;
  if (s.integrator == "newmark") j["rho_inf"] = s.rho_inf;
  j["dofs"] = s.dofs;
  j["steps"] = s.steps;
  j["residual_evals"] = s.residual_evals;
  j["jacobian_evals"] = s.jacobian_evals;
  j["linear_setups"] = s.linear_setups;
  j["nonlinear_iters"] = s.nonlinear_iters;
  j["nonlinear_conv_fails"] = s.nonlinear_conv_fails;
  j["error_test_fails"] = s.error_test_fails;
  j["wall_seconds"] = s.wall_seconds;
  const auto& L = r.setup.layout;
  j["layout"] = {{"length", L.length},
                 {"h", L.h},
                 {"absorb_length", L.absorb_length},
                 {"absorb_strength", L.absorb_strength},
                 {"x_start", L.x_start},
                 {"ramp", L.ramp}};
  j["time"] = {{"t_sample", r.setup.t_sample},
               {"t_end", r.setup.t_end},
               {"sample_dt", r.setup.sample_dt},
               {"newmark_dt", r.setup.dt},
               {"samples_per_period", r.setup.samples_per_period}};
  j["notes"] = r.setup.notes;
  j["warnings"] = r.setup.warnings;
  return j;
}

}  // namespace tbeam::verify
