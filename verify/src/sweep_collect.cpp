// A sweep's outputs from its finished points: the tidy table (CSV, JSON), the
// Markdown report and the maps (plots/sweep_map.py).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "sweep_files.hpp"
#include "tbeam/compare/metrics.hpp"
#include "tbeam/core/error.hpp"
#include "tbeam/core/json.hpp"
#include "tbeam/core/output.hpp"
#include "tbeam/verify/plots.hpp"
#include "tbeam/verify/sweep.hpp"

namespace tbeam::verify {
namespace {

using compare::kQuantities;
using compare::kQuantityNames;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// One row of the tidy table.
struct Row {
  int index = 0;
  SweepStatus status = SweepStatus::not_run;
  std::string integrator, message;
  std::map<std::string, std::string> values;  ///< case key → value text
  std::array<double, kQuantities> gated = {kNaN, kNaN, kNaN, kNaN}, tol = {kNaN, kNaN, kNaN, kNaN};
  double exit_code = kNaN, worst_ratio = kNaN, dofs = kNaN, steps = kNaN, planned_dofs = kNaN,
         planned_steps = kNaN, predicted = kNaN, wall = kNaN, fe_wall = kNaN,
         run_predicted = kNaN;  ///< the cost model over the work the run did
  std::string stop;             ///< "evidence" or "planned": where tbeam's run ended
};

double number(const nlohmann::json& j, const char* key) {
  return j.is_object() && j.contains(key) && j[key].is_number() ? j[key].get<double>() : kNaN;
}

/// The gated norm and tolerance of each quantity from a verify JSON.
void read_errors(const nlohmann::json& v, Row& r) {
  if (!v.is_object() || !v.contains("quantities") || !v.contains("gate")) return;
  const std::string norm = v["gate"].value("norm", "rel_max"),
                    window = v["gate"].value("window", "away");
  for (int k = 0; k < kQuantities; ++k) {
    const auto& q = v["quantities"];
    if (!q.contains(kQuantityNames[k])) continue;
    const auto& e = q[kQuantityNames[k]];
    r.gated[k] = e.contains(window) ? number(e[window], norm.c_str()) : kNaN;
    r.tol[k] = number(e, "tol");
    const double ratio = r.gated[k] / r.tol[k];
    if (std::isfinite(ratio) && !(ratio <= r.worst_ratio)) r.worst_ratio = ratio;
  }
}

Row read_row(const std::string& dir, const nlohmann::json& m, const nlohmann::json& p) {
  Row r;
  r.index = p["index"].get<int>();
  for (const auto& kv : p["set"]) r.values[kv[0].get<std::string>()] = kv[1].get<std::string>();
  if (p.contains("planned")) {
    r.planned_dofs = number(p["planned"], "dofs");
    r.planned_steps = number(p["planned"], "steps");
    r.predicted = number(p["planned"], "predicted_seconds");
  }
  std::string why;
  const auto found = read_point_result(fmt::format("{}/points/p{:05d}.json", dir, r.index), m,
                                       static_cast<std::size_t>(r.index), why);
  if (!found) {  // none yet, or not a result of this point: not run, with the reason
    r.message = why;
    return r;
  }
  const nlohmann::json& j = *found;
  r.status = result_status(j);
  r.message = j.value("message", "");
  r.exit_code = number(j, "exit_code");
  r.wall = number(j, "wall_seconds");
  const auto& out = j.contains("result") ? j["result"] : nlohmann::json();
  const auto& stats = out.is_object() && out.contains("fem") ? out["fem"] : out;
  r.dofs = number(stats, "dofs");
  r.steps = number(stats, "steps");
  r.fe_wall = number(stats, "wall_seconds");
  if (stats.is_object()) r.integrator = stats.value("integrator", "");
  if (stats.is_object() && stats.contains("cost"))
    r.run_predicted = number(stats["cost"], "predicted_seconds");
  if (stats.is_object() && stats.contains("stop") && stats["stop"].is_object())
    r.stop = stats["stop"].value("on_evidence", false) ? "evidence" : "planned";
  read_errors(out, r);
  return r;
}

std::vector<std::string> grid_keys(const nlohmann::json& m) {
  std::vector<std::string> keys;
  for (const auto& p : m["points"])
    for (const auto& kv : p["set"]) {
      const std::string k = kv[0].get<std::string>();
      if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
    }
  return keys;
}

std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  return out + "\"";
}

std::string num(double x) {
  return std::isnan(x) ? "" : format_exact(x);
}

/// The tidy CSV: one row per point; the grid columns are named by the case keys.
void write_csv(const std::string& path, const std::vector<std::string>& keys,
               const std::vector<Row>& rows) {
  write_output(path, [&](std::ostream& o) {
    o << "index,status,exit_code";
    for (const auto& k : keys) o << ',' << k;
    for (const auto* q : kQuantityNames) o << ',' << q;
    o << ",worst_ratio,dofs,steps,planned_dofs,planned_steps,predicted_seconds,fe_seconds,"
         "wall_seconds,integrator,message,run_predicted_seconds,stop\n";
    for (const auto& r : rows) {
      o << r.index << ',' << to_string(r.status) << ',' << num(r.exit_code);
      for (const auto& k : keys) o << ',' << csv_cell(r.values.count(k) ? r.values.at(k) : "");
      for (double g : r.gated) o << ',' << num(g);
      o << ',' << num(r.worst_ratio) << ',' << num(r.dofs) << ',' << num(r.steps) << ','
        << num(r.planned_dofs) << ',' << num(r.planned_steps) << ',' << num(r.predicted) << ','
        << num(r.fe_wall) << ',' << num(r.wall) << ',' << csv_cell(r.integrator) << ','
        << csv_cell(r.message) << ',' << num(r.run_predicted) << ',' << r.stop << '\n';
    }
  });
}

nlohmann::json to_json(const nlohmann::json& m, const std::vector<std::string>& keys,
                       const std::vector<Row>& rows) {
  auto opt = [](double x) { return std::isnan(x) ? nlohmann::json(nullptr) : nlohmann::json(x); };
  nlohmann::json j = {{"case", m["case"]}, {"what", m["what"]}, {"keys", keys}, {"points", {}}};
  for (const auto& r : rows) {
    nlohmann::json p = {{"index", r.index},
                        {"status", to_string(r.status)},
                        {"exit_code", opt(r.exit_code)},
                        {"values", r.values},
                        {"worst_ratio", opt(r.worst_ratio)},
                        {"dofs", opt(r.dofs)},
                        {"steps", opt(r.steps)},
                        {"planned_dofs", opt(r.planned_dofs)},
                        {"planned_steps", opt(r.planned_steps)},
                        {"predicted_seconds", opt(r.predicted)},
                        {"fe_seconds", opt(r.fe_wall)},
                        {"wall_seconds", opt(r.wall)},
                        {"integrator", r.integrator},
                        {"message", r.message},
                        {"run_predicted_seconds", opt(r.run_predicted)},
                        {"stop", r.stop}};
    for (int k = 0; k < kQuantities; ++k)
      p["quantities"][kQuantityNames[k]] = {{"gated", opt(r.gated[k])}, {"tol", opt(r.tol[k])}};
    j["points"].push_back(p);
  }
  return j;
}

/// Points per status, by status name (the summary lists them in name order).
std::map<std::string, int> status_counts(const std::vector<Row>& rows) {
  std::map<std::string, int> n;
  for (const auto& r : rows) ++n[to_string(r.status)];
  return n;
}

/// The points that did what was asked (passed, or --what fem: ran).
int good_points(const std::vector<Row>& rows) {
  return static_cast<int>(
      std::count_if(rows.begin(), rows.end(), [](const Row& r) { return good(r.status); }));
}

/// Measured FE time over a prediction, over the points that ran: median, min, max.
struct CostRatios {
  double median = kNaN, min = kNaN, max = kNaN;
};
CostRatios cost_ratios(const std::vector<Row>& rows, double Row::*predicted) {
  std::vector<double> q;
  for (const auto& r : rows)
    if (std::isfinite(r.fe_wall / (r.*predicted)) && r.*predicted > 0)
      q.push_back(r.fe_wall / (r.*predicted));
  if (q.empty()) return {};
  std::sort(q.begin(), q.end());
  return {q[q.size() / 2], q.front(), q.back()};
}

/// "; FE time measured / predicted …": against the cost model over the work
/// each run did, and against the plan's (the planned end, the bound).
std::string cost_summary(const std::vector<Row>& rows) {
  const CostRatios run = cost_ratios(rows, &Row::run_predicted),
                   bound = cost_ratios(rows, &Row::predicted);
  std::string out;
  if (!std::isnan(run.median))
    out += fmt::format(
        "; FE time measured / predicted for the work run: median {:.2f} ({:.2f}–{:.2f})",
        run.median, run.min, run.max);
  if (!std::isnan(bound.median))
    out += fmt::format(
        "; measured / the plan's prediction to the planned end: median {:.2f} "
        "({:.2f}–{:.2f})",
        bound.median, bound.min, bound.max);
  return out;
}

std::string summary(const nlohmann::json& m, const std::vector<Row>& rows) {
  const auto n = status_counts(rows);
  const int ok = good_points(rows);
  double wall = 0;
  for (const auto& r : rows)
    if (std::isfinite(r.wall)) wall += r.wall;
  std::string counts;
  for (const auto& [s, c] : n) counts += fmt::format("{}{} {}", counts.empty() ? "" : ", ", c, s);
  const std::string cost = cost_summary(rows);
  return fmt::format(
      "sweep of {} ({}): {} points — {}; {} fraction {}/{} = {:.1f} %; {:.0f} s of point wall "
      "time{}\n",
      m["case"].get<std::string>(), to_string(sweep_what(m)), rows.size(), counts,
      sweep_what(m) == SweepWhat::fem ? "finished (FE only, nothing judged)" : "pass", ok,
      rows.size(), 100.0 * ok / static_cast<double>(std::max<std::size_t>(1, rows.size())), wall,
      cost);
}

std::string report(const nlohmann::json& m, const std::vector<std::string>& keys,
                   const std::vector<Row>& rows, bool maps) {
  std::string out = "# tbeam sweep\n\n" + summary(m, rows) + "\n";
  if (maps) out += "![status](map_status.png)\n\n![worst error / tolerance](map_error.png)\n\n";
  out += "| point |";
  for (const auto& k : keys) out += " `" + k + "` |";
  out += " status | worst error/tol | DOFs | steps | wall [s] | predicted [s] | message |\n|";
  for (std::size_t i = 0; i < keys.size() + 8; ++i) out += " --- |";
  out += "\n";
  for (const auto& r : rows) {
    out += fmt::format("| {} |", r.index);
    for (const auto& k : keys) out += " " + (r.values.count(k) ? r.values.at(k) : "") + " |";
    std::string msg = r.message;
    std::replace(msg.begin(), msg.end(), '|', '/');
    out +=
        fmt::format(" {} | {:.3g} | {:.0f} | {:.0f} | {:.1f} | {:.1f} | {} |\n",
                    to_string(r.status), r.worst_ratio, r.dofs, r.steps, r.wall, r.predicted, msg);
  }
  return out;
}

}  // namespace

std::vector<std::string> sweep_output_files() {
  return {"results.csv", "results.json", "report.md", "map_status.png", "map_error.png"};
}

void check_map_axes(const nlohmann::json& m, const std::vector<std::string>& map_axes) {
  const auto keys = grid_keys(m);
  if (map_axes.size() == 2 && map_axes[0] == map_axes[1])
    throw InputError("--map",
                     fmt::format("'{}' is given twice: a map is over two keys", map_axes[0]));
  for (const auto& a : map_axes)
    if (std::find(keys.begin(), keys.end(), a) == keys.end()) {
      std::string known;
      for (const auto& k : keys) known += (known.empty() ? "" : ", ") + k;
      throw InputError("--map", fmt::format("'{}' is not a key of the sweep (its keys: {})", a,
                                            known.empty() ? "none" : known));
    }
}

std::string collect_sweep(const std::string& dir, const std::vector<std::string>& map_axes,
                          ExitCode& exit_code, std::vector<std::string>& warnings) {
  const nlohmann::json m = read_manifest(dir);
  const auto keys = grid_keys(m);
  check_map_axes(m, map_axes);
  for (const auto& f : sweep_output_files()) require_own_file(dir + "/" + f);
  std::vector<Row> rows;
  for (const auto& p : m["points"]) rows.push_back(read_row(dir, m, p));
  write_csv(dir + "/results.csv", keys, rows);
  write_output(dir + "/results.json",
               [&](std::ostream& o) { o << dump_exact(to_json(m, keys, rows), 1); });
  std::vector<std::string> axes = map_axes;
  for (std::size_t i = 0; axes.size() < 2 && i < keys.size(); ++i)
    if (std::find(axes.begin(), axes.end(), keys[i]) == axes.end()) axes.push_back(keys[i]);
  bool maps = false;
  if (axes.size() == 2) {
    std::string shown;
    maps =
        run_plot_script(sweep_plot_script(), {dir + "/results.csv", axes[0], axes[1], dir}, &shown);
    if (!maps) warnings.push_back("sweep maps not rendered (" + shown + ")");
  }
  write_output(dir + "/report.md", [&](std::ostream& o) { o << report(m, keys, rows, maps); });
  const bool failed = std::any_of(rows.begin(), rows.end(),
                                  [](const Row& r) { return r.status == SweepStatus::fail; });
  exit_code = good_points(rows) == static_cast<int>(rows.size()) ? ExitCode::ok
              : failed                                           ? ExitCode::gate_failed
                                                                 : ExitCode::cannot_judge;
  return summary(m, rows);
}

}  // namespace tbeam::verify
