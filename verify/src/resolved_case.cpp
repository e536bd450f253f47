#include "tbeam/verify/resolved_case.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "tbeam/analytic/critical.hpp"
#include "tbeam/core/error.hpp"
#include "tbeam/core/model_keys.hpp"
#include "tbeam/core/output.hpp"

namespace tbeam::verify {
namespace {

ResolvedCase resolve_case(Case c) {
  ResolvedCase rc;
  rc.c = std::move(c);
  rc.load = rc.c.load;
  rc.formulation = rc.c.formulation;
  Model undamped = rc.c.model;
  undamped.cd = 0.0;
  const auto res = analytic::resonant_frequencies(undamped, rc.load.v);
  rc.omega_r = res.empty() ? std::nan("") : res.front().omega;
  if (rc.c.has_omega_ratio()) {
    if (res.empty())
      throw InputError(
          keys::kLoadOmegaRatio,
          fmt::format("no resonant frequency exists at v = {} m/s; give load.omega instead",
                      rc.load.v));
    rc.load.omega = rc.c.omega_ratio * rc.omega_r;
    if (!std::isfinite(rc.load.omega))
      throw InputError(keys::kLoadOmegaRatio, fmt::format("{} × omega_r = {} rad/s overflows",
                                                          rc.c.omega_ratio, rc.omega_r));
  }
  validate(rc.c.model, rc.load);
  rc.train = rc.c.train;
  if (rc.c.irregularity_phases) {
    std::string phases;
    for (auto& l : rc.train.loads) {
      l.phase = irregularity_phase(l.offset, rc.load.omega, rc.load.v);
      phases += (phases.empty() ? "" : ", ") + format_exact(l.phase);
    }
    if (!rc.train.single())
      rc.c.resolved.push_back(fmt::format("# load.phases = omega o_i / v = [{}]", phases));
  }
  // Every module's keys are range-checked now, whichever the command uses:
  // bad input is refused before any work.
  // a deliberate input error that would change nothing, refused here for every command
  fem::check_input_error(rc.c.model, rc.load, fem_options(rc.c));
  (void)gate_options(rc.c);
  (void)external_options(rc.c);
  return rc;
}

}  // namespace

void require_single_load(const ResolvedCase& rc, const char* what) {
  if (rc.train.single()) return;
  throw InputError(keys::kLoadOffsets,
                   fmt::format("a train of {} loads: {} takes one load at x1 = 0 (scale 1, "
                               "phase 0) here; `tbeam response` takes trains",
                               rc.train.loads.size(), what));
}

fem::FemSetup plan_fem(const ResolvedCase& rc, const fem::FemOptions& options) {
  return fem::plan(rc.c.model, rc.load, options, rc.train);
}

std::vector<OptionInfo> module_keys() {
  std::vector<OptionInfo> keys = fem::options_table().info();
  for (const auto& k : compare::gate_options_table().info()) keys.push_back(k);
  for (const auto& k : compare::external_options_table().info()) keys.push_back(k);
  return keys;
}

ResolvedCase resolve(const std::string& path, const std::vector<std::string>& sets) {
  return resolve_case(load_case(path, module_keys(), sets));
}

ResolvedCase resolve_layers(const std::string& path, const std::vector<OverrideLayer>& layers) {
  return resolve_case(load_case_layers(path, module_keys(), layers));
}

ResolvedCase resolve_text_layers(const std::string& toml, const std::vector<OverrideLayer>& layers,
                                 const std::string& origin) {
  return resolve_case(parse_case_layers(toml, module_keys(), layers, origin));
}

ResolvedCase resolve_text(const std::string& toml, const std::vector<std::string>& sets,
                          const std::string& origin) {
  return resolve_case(parse_case(toml, module_keys(), sets, origin));
}

namespace {

/// fem.integrator = "auto" with one integrator's own keys given is that
/// integrator (a setting is never silently unused); both integrators' keys
/// given leave the choice to the user.
void resolve_auto_integrator(const Case& c, fem::FemOptions& o) {
  if (o.integrator != fem::Integrator::automatic) return;
  auto given = [&](const auto& own) -> std::string {
    for (const char* k : own)
      if (c.options.count(k)) return k;
    return "";
  };
  const std::string ida = given(keys::kIdaOnlyKeys);
  const std::string newmark = given(keys::kNewmarkOnlyKeys);
  if (!ida.empty() && !newmark.empty())
    throw InputError(keys::kFemIntegrator,
                     fmt::format("\"auto\" cannot serve both {} (IDA) and {} (Newmark): give "
                                 "fem.integrator = \"ida\" or \"newmark\"",
                                 ida, newmark));
  if (!ida.empty()) o.integrator = fem::Integrator::ida;
}

}  // namespace

fem::FemOptions fem_options(const Case& c) {
  fem::FemOptions o;
  fem::options_table().fill(c.options, o);
  resolve_auto_integrator(c, o);
  fem::check(o);
  return o;
}

compare::GateOptions gate_options(const Case& c) {
  compare::GateOptions g;
  compare::gate_options_table().fill(c.options, g);
  return g;
}

compare::ExternalOptions external_options(const Case& c) {
  compare::ExternalOptions e;
  compare::external_options_table().fill(c.options, e);
  return e;
}

int external_periods(const compare::ExternalOptions& ext, const fem::FemOptions& o) {
  return ext.periods > 0 ? ext.periods : o.periods;
}

std::string case_text(const Case& c, const std::vector<std::pair<std::string, std::string>>& set,
                      const std::string& comment) {
  std::map<std::string, std::vector<std::string>> sections;
  for (const auto& line : c.resolved) {
    if (line.empty() || line[0] == '#') continue;
    const auto dot = line.find('.');
    const std::string section = line.substr(0, dot), rest = line.substr(dot + 1);
    const std::string key = section + "." + rest.substr(0, rest.find(' '));
    if (std::any_of(set.begin(), set.end(), [&](const auto& kv) { return kv.first == key; }))
      continue;
    sections[section].push_back(rest);
  }
  for (const auto& [key, text] : set) {
    const auto dot = key.find('.');
    sections[key.substr(0, dot)].push_back(key.substr(dot + 1) + " = " + text);
  }
  std::string line = comment;  // a comment: no line break may end it early
  for (char& ch : line)
    if (static_cast<unsigned char>(ch) < 0x20) ch = '?';
  std::string out = "# " + line + "\n";
  for (const auto& [sec, lines] : sections) {
    out += "\n[" + sec + "]\n";
    for (const auto& l : lines) out += l + "\n";
  }
  return out;
}

nlohmann::json fem_json(const fem::FemResult& r) {
  nlohmann::json j;
  const auto& s = r.stats;
  j["integrator"] = to_string(s.integrator);
  if (s.integrator == fem::Integrator::ida) j["ida_linear_solver"] = s.ida_linear_solver;
  if (s.integrator == fem::Integrator::newmark) j["rho_inf"] = s.rho_inf;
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
                 {"ramp", L.ramp},
                 {"shift_elements", L.shift_elements},
                 {"absorb_length_front", fem::front_layer_length(L)},
                 {"coarse_factor", L.coarse_factor},
                 {"coarse_length", L.coarse_length},
                 {"element_order", L.element_order},
                 {"buffer_front", r.setup.buffer_front},
                 {"buffer_rear", r.setup.buffer_rear},
                 {"buffer_level", r.setup.buffer_level}};
  // fem.buffer_level = auto: the probe's measure of the taken buffers (docs/fem.md, "Buffers and
  // layers"); null where nothing was probed.
  const auto& probe = r.setup.buffer_probe;
  j["layout"]["buffer_probe"] =
      std::isnan(probe[0])
          ? nlohmann::json(nullptr)
          : nlohmann::json{{"Phi", probe[0]}, {"Psi", probe[1]}, {"M", probe[2]}, {"V", probe[3]}};
  j["time"] = {{"t_sample", r.setup.t_sample},
               {"t_end", r.setup.t_end},
               {"sample_dt", r.setup.sample_dt},
               {"newmark_dt", r.setup.dt},
               {"samples_per_period", r.setup.samples_per_period}};
  j["plan"] = {{"dofs", r.setup.work.dofs},
               {"steps", r.setup.work.steps},
               {"predicted_seconds", r.setup.work.predicted_seconds}};
  // The cost model over the work this run did, against its measured time
  // (docs/fem.md, "The cost model").
  const fem::CostTerms& c = r.predicted;
  j["cost"] = {
      {"predicted_seconds", c.total()},
      {"measured_over_predicted",  // null when nothing was predicted (never NaN or inf)
       c.total() > 0 ? nlohmann::json(s.wall_seconds / c.total()) : nlohmann::json(nullptr)},
      {"terms", {{"steps", c.steps}, {"fit", c.fit}, {"checks", c.checks}, {"start", c.start}}}};
  const fem::SteadyStop& st = r.steady;
  const double v = r.setup.travel_speed;
  j["stop"] = {
      {"rule", to_string(r.setup.stop)},
      {"on_evidence", st.on_evidence},
      {"window_start", st.window_start},
      {"travel", v * st.window_start},
      {"planned_travel", v * r.setup.t_sample},
      {"work_capped", r.setup.work_capped},
      {"rule_t_sample",
       r.setup.work_capped ? nlohmann::json(r.setup.rule_t_sample) : nlohmann::json(nullptr)},
      {"rule_travel",
       r.setup.work_capped ? nlohmann::json(v * r.setup.rule_t_sample) : nlohmann::json(nullptr)},
      {"checks", st.checks},
      {"checks_planned", r.setup.checks.starts.size()},
      {"earliest_pass", r.setup.checks.earliest_pass},
      {"steady_tol", r.setup.checks.tol},
      {"bound",
       {{"Phi", st.bound[0]}, {"Psi", st.bound[1]}, {"M", st.bound[2]}, {"V", st.bound[3]}}},
      {"bound_time", st.bound_time},
      {"judged", st.judged}};
  j["notes"] = r.setup.notes;
  j["warnings"] = r.setup.warnings;
  return j;
}

}  // namespace tbeam::verify
