// interop/src/calculix_run_info.cpp — the run-information file next to ccx's
// results (calculix_run_info.hpp).
#include "tbeam/interop/calculix_run_info.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>
#include <vector>

#include "calculix_text.hpp"
#include "tbeam/core/input.hpp"
#include "tbeam/core/json.hpp"
#include "tbeam/core/model_keys.hpp"
#include "tbeam/core/options.hpp"
#include "tbeam/interop/calculix_format.hpp"

namespace tbeam::interop {
namespace {

using detail::bad;
using detail::kFlag;

constexpr const char* kRunFormat = "tbeam-calculix-run";
constexpr int kRunVersion = 1;
constexpr const char* kSectionForces = "section_forces";
constexpr const char* kMomentKey = "M";
constexpr const char* kShearKey = "V";

/// Every field name, numeric ones from kCalculixRunInfoNumbers.
constexpr const char* kCaseValues = "case";

std::vector<std::string> field_names() {
  std::vector<std::string> names = {"format", "version"};
  for (const auto& f : kCalculixRunInfoNumbers) names.emplace_back(f.name);
  names.emplace_back(kSectionForces);
  names.emplace_back(kCaseValues);
  return names;
}

/// The "case" object: each key one of case_fingerprint's, each value finite.
std::map<std::string, double> case_values(const nlohmann::json& c, const std::string& path) {
  if (!c.is_object()) throw bad(path, fmt::format("\"{}\" must be an object", kCaseValues));
  const auto known = case_fingerprint(Model{}, MovingLoad{});
  static const std::regex train_key(R"(load\.(offsets|scales|phases)\[[0-9]{1,2}\])");
  std::map<std::string, double> out;
  for (const auto& item : c.items()) {
    if (!known.count(item.key()) && !std::regex_match(item.key(), train_key))
      throw bad(path, fmt::format("\"{}\": unknown key \"{}\"", kCaseValues, item.key()));
    if (!item.value().is_number() || !std::isfinite(item.value().get<double>()))
      throw bad(path,
                fmt::format("\"{}\".\"{}\" must be a finite number", kCaseValues, item.key()));
    out[item.key()] = item.value().get<double>();
  }
  return out;
}

double finite_field(const nlohmann::json& j, const char* key, const std::string& path,
                    bool required) {
  if (!j.contains(key)) {
    if (required) throw bad(path, fmt::format("the field \"{}\" is missing", key));
    return CalculixRunInfo::kNotGiven;
  }
  if (!j[key].is_number() || !std::isfinite(j[key].get<double>()))
    throw bad(path, fmt::format("\"{}\" must be a finite number", key));
  return j[key].get<double>();
}

/// One of the six section-force components, signed; "" when not given.
std::string component(const nlohmann::json& forces, const char* key, const std::string& path) {
  if (!forces.contains(key)) return "";
  if (!forces[key].is_string())
    throw bad(path, fmt::format("\"{}\".\"{}\" must be a string", kSectionForces, key));
  const std::string c = forces[key].get<std::string>();
  if (detail::force_column(c).first < 0)
    throw bad(path, fmt::format("\"{}\".\"{}\" = \"{}\"; allowed: one of {}, optionally signed "
                                "(\"{}\")",
                                kSectionForces, key, c,
                                quoted_list(std::vector<std::string>(kCalculixForceNames.begin(),
                                                                     kCalculixForceNames.end())),
                                calculix_force_name(kCalculixShear)));
  return c;
}

void check_header(const nlohmann::json& j, const std::string& path) {
  if (!j.is_object()) throw bad(path, "not a JSON object");
  if (!j.contains("format") || j["format"] != kRunFormat)
    throw bad(path, fmt::format("\"format\" must be \"{}\"", kRunFormat));
  if (!j.contains("version") || j["version"] != kRunVersion)
    throw bad(path, fmt::format("\"version\" must be {}, the one this tbeam reads", kRunVersion));
  const auto names = field_names();
  for (const auto& item : j.items())
    if (std::find(names.begin(), names.end(), item.key()) == names.end())
      throw bad(path, fmt::format("unknown field \"{}\"; the fields are {}", item.key(),
                                  quoted_list(names)));
}

void check_output_interval(const CalculixRunInfo& info, const std::string& path) {
  if (std::isnan(info.output_dt)) return;
  const double stride = info.output_dt / info.dt;
  if (!(stride >= 1.0 - 1e-9 && std::abs(stride - std::round(stride)) <= 1e-9 * stride))
    throw bad(path, fmt::format("\"output_dt\" = {} s must be a whole number of increments "
                                "dt = {} s",
                                info.output_dt, info.dt));
}

}  // namespace

std::map<std::string, double> case_fingerprint(const Model& md, const MovingLoad& L) {
  return {{keys::kBeamE, md.E},         {keys::kBeamG, md.G},         {keys::kBeamA, md.A},
          {keys::kBeamI, md.I},         {keys::kBeamKappa, md.kappa}, {keys::kBeamM, md.m},
          {keys::kBeamJ, md.J},         {keys::kBeamN, md.N},         {keys::kFoundationKs, md.ks},
          {keys::kFoundationCd, md.cd}, {keys::kLoadF0, L.F0},        {keys::kLoadM0, L.M0},
          {keys::kLoadV, L.v},          {keys::kLoadOmega, L.omega}};
}

std::map<std::string, double> case_fingerprint(const Model& md, const MovingLoad& L,
                                               const LoadTrain& train) {
  auto out = case_fingerprint(md, L);
  for (std::size_t i = 0; i < train.loads.size(); ++i) {
    out[fmt::format("load.offsets[{}]", i)] = train.loads[i].offset;
    out[fmt::format("load.scales[{}]", i)] = train.loads[i].scale;
    out[fmt::format("load.phases[{}]", i)] = train.loads[i].phase;
  }
  return out;
}

std::string fingerprint_difference(const std::map<std::string, double>& recorded,
                                   const std::map<std::string, double>& judged) {
  if (recorded.empty()) return {};  // run information written without it (by hand)
  // a train recorded and not judged (or a longer one): another case's results
  for (const auto& [key, value] : recorded)
    if (!judged.count(key))
      return fmt::format("{} = {} there, not in the case judged (another train)", key, value);
  for (const auto& [key, value] : judged) {
    const auto it = recorded.find(key);
    if (it == recorded.end()) return fmt::format("{} is not recorded", key);
    const double r = it->second;
    if (!(std::abs(r - value) <= kFingerprintTolerance * std::max(std::abs(r), std::abs(value))))
      return fmt::format("{} = {} there, {} in the case judged", key, r, value);
  }
  return {};
}

std::string calculix_force_name(CalculixForce f) {
  return (f.sign < 0 ? "-" : "") +
         std::string(kCalculixForceNames[static_cast<std::size_t>(f.column)]);
}

CalculixRunInfo parse_calculix_run_info(const std::string& text, const std::string& path) {
  // Strict: a NUL byte and what follows it are not ignored (core/json.hpp).
  const nlohmann::json j = parse_json_text(text, kFlag, path);
  check_header(j, path);
  CalculixRunInfo info;
  for (const auto& f : kCalculixRunInfoNumbers) {
    info.*f.member = finite_field(j, f.name, path, f.required);
    if (f.member == &CalculixRunInfo::dt && !(info.dt > 0.0))  // before the optional fields
      throw bad(path, fmt::format("\"dt\" = {} s must be > 0", info.dt));
    if (f.member == &CalculixRunInfo::h && !std::isnan(info.h) && !(info.h > 0.0))
      throw bad(path, fmt::format("\"h\" = {} m must be > 0", info.h));
  }
  check_output_interval(info, path);
  if (j.contains(kCaseValues)) info.case_values = case_values(j[kCaseValues], path);
  if (j.contains(kSectionForces)) {
    const auto& forces = j[kSectionForces];
    if (!forces.is_object())
      throw bad(path, fmt::format("\"{}\" must be an object", kSectionForces));
    info.M_component = component(forces, kMomentKey, path);
    info.V_component = component(forces, kShearKey, path);
  }
  return info;
}

CalculixRunInfo read_calculix_run_info(const std::string& path) {
  constexpr std::size_t kMaxRunInfo = 1 << 20;  // a few hundred bytes in practice
  const auto text = read_regular_file_if_present(path, kMaxRunInfo, kFlag);
  if (!text)
    throw InputError(kFlag, fmt::format("cannot open '{}': the run information (x_start, dt) "
                                        "next to the results; `tbeam export calculix` writes "
                                        "it, docs/external-codes.md shows it for your own deck",
                                        path));
  return parse_calculix_run_info(*text, path);
}

void write_calculix_run_info(std::ostream& out, const CalculixRunInfo& info) {
  nlohmann::json j;
  j["format"] = kRunFormat;
  j["version"] = kRunVersion;
  for (const auto& f : kCalculixRunInfoNumbers)
    if (f.required || !std::isnan(info.*f.member)) j[f.name] = info.*f.member;
  if (!info.M_component.empty()) j[kSectionForces][kMomentKey] = info.M_component;
  if (!info.V_component.empty()) j[kSectionForces][kShearKey] = info.V_component;
  for (const auto& [key, value] : info.case_values) j[kCaseValues][key] = value;
  out << dump_exact(j) << '\n';
}

std::string calculix_run_info_path(const std::string& results_path) {
  return std::filesystem::path(results_path).replace_extension(".tbeam.json").string();
}

std::string calculix_deck_path(const std::string& results_path) {
  return std::filesystem::path(results_path).replace_extension(".inp").string();
}

}  // namespace tbeam::interop
