// verify/src/sweep_plan.cpp — a sweep's manifest: its points (sweep_points.hpp)
// each resolved and planned, and the --dry-run table (sweep.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "sweep_files.hpp"
#include "sweep_points.hpp"
#include "tbeam/core/error.hpp"
#include "tbeam/core/input.hpp"
#include "tbeam/core/json.hpp"
#include "tbeam/core/output.hpp"
#include "tbeam/core/range.hpp"
#include "tbeam/core/text.hpp"
#include "tbeam/fem/moving_load.hpp"
#include "tbeam/verify/case_keys.hpp"
#include "tbeam/verify/process.hpp"
#include "tbeam/verify/resolved_case.hpp"
#include "tbeam/verify/sweep.hpp"

namespace tbeam::verify {
namespace fs = std::filesystem;
namespace {

using detail::Axis;
using detail::KeyValues;

std::string substitute(std::string pattern, int index, const KeyValues& set) {
  auto replace = [&](const std::string& from, const std::string& to) {
    for (auto at = pattern.find(from); at != std::string::npos; at = pattern.find(from, at))
      pattern.replace(at, from.size(), to), at += to.size();
  };
  const std::string given = pattern;
  replace("{index}", fmt::format("{:05d}", index));
  for (const auto& [k, v] : set) replace("{" + k + "}", v);
  if (const auto open = pattern.find('{'); open != std::string::npos) {
    const auto close = pattern.find('}', open);
    throw InputError(
        "--fe-results-pattern",
        fmt::format("'{}': '{}' is not {{index}} nor a key of the point's (its keys: {})", given,
                    pattern.substr(open, close == std::string::npos ? close : close - open + 1),
                    [&] {
                      std::string keys;
                      for (const auto& kv : set) keys += (keys.empty() ? "" : ", ") + kv.first;
                      return keys.empty() ? std::string("none") : keys;
                    }()));
  }
  return pattern;
}

nlohmann::json plan_point(const SweepRequest& r, int index, const KeyValues& set) {
  nlohmann::json p = {{"index", index}, {"set", nlohmann::json::array()}};
  OverrideLayer point{"the sweep point", {}};
  std::string what;
  for (const auto& [k, v] : set) {
    p["set"].push_back({k, v});
    point.assignments.push_back(k + "=" + detail::override_value(k, v));
    what += (what.empty() ? "" : ", ") + k + " = " + v;
  }
  if (!r.fe_results_pattern.empty())
    p["fe_results"] = fs::absolute(substitute(r.fe_results_pattern, index, set)).string();
  try {
    const ResolvedCase rc = resolve_layers(r.case_path, {{"--set", r.sets}, point});
    p["case"] = case_text(rc.c, {},
                          fmt::format("tbeam sweep point {} of {}: {}", index, r.case_path,
                                      what.empty() ? "the base" : what));
    if (r.fe_results_pattern.empty()) {
      const auto setup = plan_fem(rc, fem_options(rc.c));
      const auto& w = setup.work;  // with the integrator that will run (auto resolved)
      p["planned"] = {{"dofs", w.dofs},
                      {"steps", w.steps},
                      {"predicted_seconds", w.predicted_seconds},
                      {"integrator", to_string(setup.integrator)}};
      p["over_budget"] = r.budget > 0 && w.predicted_seconds > r.budget;
    }
  } catch (const InputError& e) {
    p["refused"] = {{"field", e.field()}, {"message", e.what()}};
  }
  return p;
}

}  // namespace

void check(const SweepRequest& r) {
  if (r.grids.empty() && r.points_csv.empty())
    throw InputError("--grid", "give at least one --grid KEY=LIST or a --points file");
  if (!(r.point_timeout >= 0 && r.point_timeout <= 1e7))
    throw InputError("--point-timeout",
                     fmt::format("allowed range [0, 1e7] s (0: none); got {}", r.point_timeout));
  if (!(r.budget >= 0 && r.budget <= 1e9))
    throw InputError("--budget",
                     fmt::format("allowed range [0, 1e9] s (0: none); got {}", r.budget));
  if (!r.fe_results_pattern.empty() && r.what != SweepWhat::verify)
    throw InputError("--fe-results-pattern",
                     "judges another code's files: only with --what verify");
  if (r.tbeam.empty()) throw InputError("tbeam", "the path of the tbeam executable is unknown");
  // The manifest (JSON) keeps these and the points run from them: each must
  // read back as given.
  const std::string why = "a sweep keeps it in its manifest, which is JSON";
  require_utf8_text(r.case_path, "CASE", why);
  for (const auto& set : r.sets) require_utf8_text(set, "--set", why);
  require_utf8_text(r.points_csv, "--points", why);
  require_utf8_text(r.fe_results_pattern, "--fe-results-pattern", why);
  require_utf8_text(r.tbeam, "tbeam", why + " (the tbeam executable's path)");
  for (const auto& g : r.grids) require_utf8_text(g, "--grid", why);
}

nlohmann::json plan_sweep(const SweepRequest& r) {
  using detail::alternative_of;
  check(r);
  std::vector<Axis> axes;
  for (const auto& g : r.grids) {
    axes.push_back(detail::parse_grid(g));
    for (std::size_t i = 0; i + 1 < axes.size(); ++i)
      if (axes[i].key == axes.back().key)
        throw InputError("--grid", fmt::format("{} is given twice", axes.back().key));
  }
  const auto rows =
      r.points_csv.empty() ? std::vector<KeyValues>{{}} : detail::read_points(r.points_csv);
  for (const auto& a : axes) {
    for (const auto& b : axes)
      if (b.key == alternative_of(a.key))
        throw InputError("--grid", fmt::format("gives both '{}' and '{}': a point takes exactly "
                                               "one of the two",
                                               b.key, a.key));
    for (const auto& row : rows)
      for (const auto& kv : row)
        if (kv.first == a.key)
          throw InputError("--grid", fmt::format("{} is also a column of --points", a.key));
        else if (kv.first == alternative_of(a.key))
          throw InputError("--grid", fmt::format("{} is a grid axis and {} a column of --points: "
                                                 "a point takes exactly one of the two",
                                                 a.key, kv.first));
  }
  const auto points = detail::product(rows, axes);
  (void)resolve(r.case_path, r.sets);  // the base case itself must be good
  nlohmann::json m = {{"tbeam_sweep", 1},
                      {"case", r.case_path},
                      {"sets", r.sets},
                      {"points_file", r.points_csv},
                      {"what", to_string(r.what)},
                      {"point_timeout", r.point_timeout},
                      {"budget", r.budget},
                      {"tbeam", r.tbeam},
                      {"tbeam_id", executable_id(r.tbeam)},
                      {"axes", nlohmann::json::array()},
                      {"points", nlohmann::json::array()}};
  for (const auto& a : axes) m["axes"].push_back({{"key", a.key}, {"values", a.values}});
  for (std::size_t i = 0; i < points.size(); ++i)
    m["points"].push_back(plan_point(r, static_cast<int>(i), points[i]));
  return m;
}

std::string sweep_plan_table(const nlohmann::json& m) {
  std::string out = fmt::format("{:>6}  {:<44} {:>10} {:>10} {:>10}  {}\n", "point", "values",
                                "DOFs", "steps", "predicted", "note");
  double total = 0;
  int runnable = 0;
  for (const auto& p : m["points"]) {
    std::string values;
    for (const auto& kv : p["set"])
      values +=
          (values.empty() ? "" : " ") + kv[0].get<std::string>() + "=" + kv[1].get<std::string>();
    std::string note = p.contains("refused")
                           ? "refused: " + p["refused"]["message"].get<std::string>().substr(0, 120)
                       : p.value("over_budget", false) ? "over --budget: not run"
                                                       : "";
    if (p.contains("planned") && !p.contains("refused")) {
      const auto& w = p["planned"];
      const double t = w["predicted_seconds"].get<double>();
      if (!p.value("over_budget", false)) total += t, ++runnable;
      out += fmt::format("{:>6}  {:<44} {:>10.0f} {:>10.0f} {:>9.1f}s  {}\n", p["index"].get<int>(),
                         values, w["dofs"].get<double>(), w["steps"].get<double>(), t, note);
    } else {
      out += fmt::format("{:>6}  {:<44} {:>10} {:>10} {:>10}  {}\n", p["index"].get<int>(), values,
                         "-", "-", "-", note);
    }
  }
  out += fmt::format(
      "{} points, {} to run; predicted {:.0f} s of FE time in all ({:.2f} h on one "
      "core) to each run's planned end, from the cost model of docs/fem.md (a run "
      "that stops on evidence takes less)\n",
      m["points"].size(), runnable, total, total / 3600);
  return out;
}

}  // namespace tbeam::verify
