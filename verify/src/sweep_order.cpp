// A sweep collected as order studies (`tbeam collect DIR --study h`): the
// points grouped by every swept key but fem.<param>, each group an order
// study of its runs (study.hpp, compare/order_gate.hpp): the order map of a
// code over the parameter space (docs/sweeps.md, "Order maps").
#include <fmt/format.h>

#include <map>

#include "sweep_files.hpp"
#include "tbeam/core/error.hpp"
#include "tbeam/core/json.hpp"
#include "tbeam/core/output.hpp"
#include "tbeam/verify/study.hpp"
#include "tbeam/verify/sweep.hpp"

namespace tbeam::verify {
namespace {

using compare::kQuantities;
using compare::kQuantityNames;

/// One group: its values of the other keys, and its rows.
struct Group {
  std::vector<std::pair<std::string, std::string>> at;
  std::vector<StudyRow> rows;
};

/// A point's row: its verify result at the swept value, or one that cannot be
/// judged with the reason (no result, another status, a JSON without errors).
StudyRow point_row(const std::string& dir, const nlohmann::json& m, const nlohmann::json& p,
                   double value, StudyParameter param) {
  const auto index = p["index"].get<std::size_t>();
  const std::string path = fmt::format("{}/points/p{:05d}.json", dir, index);
  StudyRow row{};
  row.param = value;
  row.source = path;
  row.verdict = compare::to_string(compare::Verdict::cannot_judge);
  std::string why;
  const auto found = read_point_result(path, m, index, why);
  if (!found) {
    row.reason = why.empty() ? "not run" : why;
    return row;
  }
  const SweepStatus status = result_status(*found);
  if (status != SweepStatus::pass && status != SweepStatus::fail) {
    row.reason = fmt::format("the point's status is {}", to_string(status));
    return row;
  }
  try {
    const nlohmann::json& result = (*found)["result"];
    StudyRow r = row_from_json(result, param, path);
    // The value the run states (the step Newmark ran, fem.dt rounded to whole
    // steps per sample; another code's stated resolution), else the swept one.
    const auto& fem = result.contains("fem") ? result["fem"] : nlohmann::json();
    const char* name = to_string(param);
    const bool stated =
        fem.is_object() && fem.contains("resolution") && fem["resolution"].contains(name);
    if (stated)
      r.param = fem["resolution"][name].get<double>();
    else if (!(param == StudyParameter::dt && fem.is_object() && fem.contains("time")))
      r.param = value;
    r.source = path;
    r.verdict = compare::to_string(status == SweepStatus::pass ? compare::Verdict::pass
                                                               : compare::Verdict::fail);
    return r;
  } catch (const InputError& e) {
    row.reason = e.what();
    return row;
  }
}

std::vector<Group> groups_of(const std::string& dir, const nlohmann::json& m,
                             const std::string& key, StudyParameter param) {
  std::map<std::string, Group> by;
  bool swept = false;
  for (const auto& p : m["points"]) {
    Group at;
    double value = std::nan("");
    for (const auto& kv : p["set"]) {
      const std::string k = kv[0].get<std::string>(), v = kv[1].get<std::string>();
      if (k == key) {
        char* end = nullptr;
        value = std::strtod(v.c_str(), &end);
        if (end != v.c_str() + v.size()) value = std::nan("");
        swept = true;
      } else {
        at.at.emplace_back(k, v);
      }
    }
    std::string id;
    for (const auto& [k, v] : at.at) id += k + "=" + v + "\n";
    auto& g = by[id];
    g.at = at.at;
    g.rows.push_back(point_row(dir, m, p, value, param));
  }
  if (!swept)
    throw InputError("--study", fmt::format("the sweep does not vary {} (its --grid or --points "
                                            "must, for an order study per point)",
                                            key));
  std::vector<Group> out;
  for (auto& [id, g] : by) out.push_back(std::move(g));
  return out;
}

std::string at_text(const Group& g) {
  std::string s;
  for (const auto& [k, v] : g.at) s += (s.empty() ? "" : ", ") + k + " = " + v;
  return s.empty() ? "(one group)" : s;
}

}  // namespace

std::vector<std::string> sweep_order_files() {
  return {"orders.csv", "orders.json"};
}

std::string collect_sweep_orders(const std::string& dir, StudyParameter param,
                                 const compare::OrderGateOptions& order, ExitCode& exit_code) {
  const nlohmann::json m = read_manifest(dir);
  for (const auto& f : sweep_order_files()) require_own_file(dir + "/" + f);
  const std::string key = std::string("fem.") + to_string(param);
  const auto groups = groups_of(dir, m, key, param);
  std::vector<std::string> header;
  for (const auto& [k, v] : groups.front().at) header.push_back(k);
  for (int k = 0; k < kQuantities; ++k) header.push_back(std::string(kQuantityNames[k]) + "_order");
  header.insert(header.end(), {"verdict", "reason"});
  std::string csv = fmt::format("{}\n", fmt::join(header, ","));
  nlohmann::json j = {{"parameter", to_string(param)}, {"groups", nlohmann::json::array()}};
  std::string text = fmt::format("Order map in {} ({} groups):\n", key, groups.size());
  int fails = 0, cannot = 0;
  for (const auto& g : groups) {
    const Study s = analyse_study(g.rows, param, order);
    const auto& o = *s.order;
    std::vector<std::string> cells;
    for (const auto& [k, v] : g.at) cells.push_back(v);
    nlohmann::json gj = {{"at", nlohmann::json::object()}, {"study", study_json(s)}};
    for (const auto& [k, v] : g.at) gj["at"][k] = v;
    for (int k = 0; k < kQuantities; ++k)
      cells.push_back(o.q[k].judged ? format_exact(o.q[k].observed) : "");
    cells.push_back(compare::to_string(o.verdict));
    std::string reason = o.reason;
    for (char& c : reason)
      if (c == ',' || c == '\n') c = ';';
    cells.push_back(reason);
    csv += fmt::format("{}\n", fmt::join(cells, ","));
    j["groups"].push_back(gj);
    fails += o.verdict == compare::Verdict::fail;
    cannot += o.verdict == compare::Verdict::cannot_judge;
    text += fmt::format("  {}: {}{}\n", at_text(g), compare::to_string(o.verdict),
                        o.reason.empty() ? "" : " — " + o.reason);
  }
  write_output(dir + "/orders.csv", [&](std::ostream& out) { out << csv; });
  write_json(dir + "/orders.json", j);
  exit_code = fails ? ExitCode::gate_failed : cannot ? ExitCode::cannot_judge : ExitCode::ok;
  return text + fmt::format("  {} pass, {} fail, {} cannot judge; {}/orders.csv, orders.json\n",
                            groups.size() - static_cast<std::size_t>(fails + cannot), fails, cannot,
                            dir);
}

}  // namespace tbeam::verify
