// A sweep directory's files read back: the manifest and the point results,
// each a regular file of bounded size (core/input.hpp), strict JSON of bounded
// depth, checked field by field before anything uses a field. A file that is
// not what tbeam wrote is refused (the manifest: InputError naming the file
// and the field) or not taken as a result (a point file: the point is run
// again, or collected as not run with the reason) — never a pass.
#include "sweep_files.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "tbeam/core/error.hpp"
#include "tbeam/core/input.hpp"
#include "tbeam/core/json.hpp"
#include "tbeam/verify/sweep.hpp"

namespace tbeam::verify {
namespace {

using json = nlohmann::json;

/// Far above tbeam's own nesting (a manifest is 5 deep, a point result 6).
constexpr int kMaxJsonDepth = 32;

/// A manifest holds each point's case text and plan (docs/sweeps.md gives
/// its size at kMaxSweepPoints); the cap leaves room for long case texts and
/// keeps the parse within seconds.
constexpr std::size_t kMaxManifestBytes = std::size_t{48} << 20;
/// A point result holds the verify JSON of one run (~10 kB).
constexpr std::size_t kMaxPointResultBytes = std::size_t{16} << 20;

/// `what` at `field` is wrong: the problem as text.
std::string wrong(const std::string& field, const std::string& what) {
  return fmt::format("\"{}\" {}", field, what);
}

/// "\"verify\" or \"fem\"": the names a field may hold.
std::string one_of(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i)
    out += fmt::format("{}\"{}\"", i == 0 ? "" : i + 1 == names.size() ? " or " : ", ", names[i]);
  return out;
}

bool is_string_pair(const json& kv) {
  return kv.is_array() && kv.size() == 2 && kv[0].is_string() && kv[1].is_string();
}

/// "" when every key of `j` is one of `known`, else the first unknown one.
std::string unknown_key(const json& j, const std::vector<std::string>& known,
                        const std::string& at) {
  for (const auto& item : j.items())
    if (std::find(known.begin(), known.end(), item.key()) == known.end())
      return wrong(at + item.key(), "is not a field tbeam writes");
  return "";
}

/// "" when `p` is the manifest's point `i`, else the problem.
std::string point_problem(const json& p, std::size_t i) {
  const std::string at = fmt::format("points[{}]", i);
  if (!p.is_object()) return wrong(at, "is not an object");
  if (auto why = unknown_key(
          p, {"index", "set", "case", "fe_results", "planned", "over_budget", "refused"}, at + ".");
      !why.empty())
    return why;
  if (!p.contains("index") || !p["index"].is_number_integer() ||
      p["index"].get<long>() != static_cast<long>(i))
    return wrong(at + ".index", fmt::format("must be the integer {}", i));
  if (!p.contains("set") || !p["set"].is_array() ||
      !std::all_of(p["set"].begin(), p["set"].end(), is_string_pair))
    return wrong(at + ".set", "must be a list of [key, value] strings");
  for (const char* key : {"case", "fe_results"})
    if (p.contains(key) && !p[key].is_string()) return wrong(at + "." + key, "must be a string");
  if (!p.contains("case") && !p.contains("refused"))
    return wrong(at, "has neither \"case\" nor \"refused\"");
  if (p.contains("refused") && (!p["refused"].is_object() || !p["refused"].contains("message") ||
                                !p["refused"]["message"].is_string()))
    return wrong(at + ".refused", "must be an object with a \"message\" string");
  if (p.contains("over_budget") && !p["over_budget"].is_boolean())
    return wrong(at + ".over_budget", "must be true or false");
  if (p.value("over_budget", false) && !p.contains("planned"))
    return wrong(at + ".over_budget", "is true without a \"planned\" cost");
  if (p.contains("planned")) {
    const auto& w = p["planned"];
    if (!w.is_object()) return wrong(at + ".planned", "is not an object");
    for (const char* key : {"dofs", "steps", "predicted_seconds"})
      if (!w.contains(key) || !w[key].is_number() || !(w[key].get<double>() >= 0))
        return wrong(at + ".planned." + key, "must be a number >= 0");
    if (!w.contains("integrator") || !w["integrator"].is_string())
      return wrong(at + ".planned.integrator", "must be a string");
  }
  return "";
}

/// "" when `m` has every field of a sweep manifest, of its type, else the problem.
std::string manifest_problem(const json& m) {
  if (!m.is_object()) return "is not a JSON object";
  if (auto why = unknown_key(m,
                             {"tbeam_sweep", "case", "sets", "points_file", "what", "point_timeout",
                              "budget", "tbeam", "tbeam_id", "axes", "points"},
                             "");
      !why.empty())
    return why;
  if (m.value("tbeam_sweep", json()) != 1) return wrong("tbeam_sweep", "must be 1");
  for (const char* key : {"case", "points_file", "tbeam", "tbeam_id"})
    if (!m.contains(key) || !m[key].is_string()) return wrong(key, "must be a string");
  if (!m.contains("what") || !m["what"].is_string() ||
      !find_choice(kSweepWhat, m["what"].get<std::string>()))
    return wrong("what", "must be " + one_of(choice_names(kSweepWhat)));
  for (const char* key : {"point_timeout", "budget"})
    if (!m.contains(key) || !m[key].is_number() || !(m[key].get<double>() >= 0))
      return wrong(key, "must be a number >= 0");
  if (!m.contains("sets") || !m["sets"].is_array() ||
      !std::all_of(m["sets"].begin(), m["sets"].end(), [](const json& s) { return s.is_string(); }))
    return wrong("sets", "must be a list of strings");
  if (!m.contains("axes") || !m["axes"].is_array()) return wrong("axes", "must be a list");
  for (const auto& a : m["axes"])
    if (!a.is_object() || !a.contains("key") || !a["key"].is_string() || !a.contains("values") ||
        !a["values"].is_array())
      return wrong("axes", "must hold {\"key\": string, \"values\": list} objects");
  if (!m.contains("points") || !m["points"].is_array() || m["points"].empty())
    return wrong("points", "must be a non-empty list");
  if (m["points"].size() > kMaxSweepPoints)
    return wrong("points",
                 fmt::format("holds {} points, more than {}", m["points"].size(), kMaxSweepPoints));
  for (std::size_t i = 0; i < m["points"].size(); ++i)
    if (auto why = point_problem(m["points"][i], i); !why.empty()) return why;
  return "";
}

/// "" when every quantity of a verify result agrees with `pass` (each judged
/// quantity's flag, and its gated norm against its tolerance; a quantity
/// whose own verdict is cannot_judge passes in no case), else why not.
std::string quantities_problem(const json& out, bool pass) {
  if (!out.contains("quantities") || !out["quantities"].is_object() || out["quantities"].empty())
    return "has no judged quantity";
  const std::string norm = out.contains("gate") && out["gate"].contains("norm")
                               ? out["gate"]["norm"].get<std::string>()
                               : "rel_max";
  bool all = true;
  for (const auto& [q, e] : out["quantities"].items()) {
    const bool flag = e.value("pass", json()) == true;
    const json verdict = e.value("verdict", json());
    if (verdict == "cannot_judge") {
      if (flag || pass) return fmt::format("says {} passed though it could not be judged", q);
      all = false;
      continue;
    }
    if (!verdict.is_null() && (verdict == "pass") != flag)
      return fmt::format("says {}'s verdict is {} while its pass flag disagrees", q,
                         verdict.dump());
    const bool within = e.contains(norm) && e[norm].is_number() && e.contains("tol") &&
                        e["tol"].is_number() && e[norm].get<double>() <= e["tol"].get<double>();
    if (flag != within) return fmt::format("says {} passed while its {} and tol disagree", q, norm);
    all = all && flag;
  }
  if (all != pass)
    return pass ? "says pass over a quantity that failed" : "says fail with none failed";
  return "";
}

/// The status a result file may carry given how the child ended and what
/// it wrote (sweep_point.cpp status_of): "" when consistent, else why not.
std::string status_problem(const json& j, SweepStatus status) {
  const json& code = j["exit_code"];
  const int ok = verify::code(ExitCode::ok), gate_failed = verify::code(ExitCode::gate_failed);
  const json& out = j.contains("result") ? j["result"] : json();
  const std::string verdict =
      out.is_object() && out.contains("verdict") && out["verdict"].is_string()
          ? out["verdict"].get<std::string>()
          : "";
  const bool pass = status == SweepStatus::pass;
  if (pass && !(code == ok && verdict == "pass" && out.value("pass", json()) == true))
    return "says pass without an exit code 0 and a result whose verdict is pass";
  if (status == SweepStatus::fail && !(code == gate_failed && verdict == "fail"))
    return "says fail without an exit code 1 and a result whose verdict is fail";
  if (pass || status == SweepStatus::fail) return quantities_problem(out, pass);
  if (status == SweepStatus::ok && !(code == ok && out.is_object()))
    return "says ok without an exit code 0 and a result";
  return "";
}

/// The result object's parts that collect reads, of their types.
std::string result_shape_problem(const json& out) {
  if (out.is_null()) return "";
  if (!out.is_object()) return wrong("result", "is not an object");
  if (out.contains("gate")) {
    const auto& g = out["gate"];
    if (!g.is_object()) return wrong("result.gate", "is not an object");
    for (const char* key : {"norm", "window"})
      if (g.contains(key) && !g[key].is_string())
        return wrong("result.gate." + std::string(key), "must be a string");
  }
  if (out.contains("quantities")) {
    if (!out["quantities"].is_object()) return wrong("result.quantities", "is not an object");
    for (const auto& [q, e] : out["quantities"].items())
      if (!e.is_object()) return wrong("result.quantities." + q, "is not an object");
  }
  // null: a run that ended with no FE result (numerical trouble, or not shown steady)
  if (out.contains("fem") && !out["fem"].is_object() && !out["fem"].is_null())
    return wrong("result.fem", "is not an object or null");
  if (out.contains("integrator") && !out["integrator"].is_string())
    return wrong("result.integrator", "must be a string");
  if (out.contains("fem") && out["fem"].is_object() && out["fem"].contains("integrator") &&
      !out["fem"]["integrator"].is_string())
    return wrong("result.fem.integrator", "must be a string");
  return "";
}

}  // namespace

std::string content_id(std::istream& in) {
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a 64
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    for (std::streamsize i = 0; i < in.gcount(); ++i)
      h = (h ^ static_cast<unsigned char>(buf[i])) * 1099511628211ULL;
    if (!in) break;
  }
  return fmt::format("{:016x}", h);
}

std::string case_id(const std::string& case_text) {
  std::istringstream in(case_text);
  return content_id(in);
}

json parse_sweep_json(const std::string& text, const std::string& where) {
  return parse_json_text(text, "DIR", where, kMaxJsonDepth);
}

json parse_manifest(const std::string& text, const std::string& where) {
  json m = parse_sweep_json(text, where);
  if (const auto why = manifest_problem(m); !why.empty())
    throw InputError("DIR", fmt::format("{} is not a tbeam sweep manifest: {}", where, why));
  return m;
}

json read_manifest(const std::string& dir) {
  const std::string path = (std::filesystem::path(dir) / "manifest.json").string();
  const auto text = read_regular_file_if_present(path, kMaxManifestBytes, "DIR");
  if (!text)
    throw InputError("DIR", fmt::format("'{}' is not a sweep directory (no manifest.json)", dir));
  return parse_manifest(*text, path);
}

bool is_sweep_directory(const std::string& dir) {
  return std::filesystem::exists(std::filesystem::path(dir) / "manifest.json");
}

SweepWhat sweep_what(const json& m) {
  return find_choice(kSweepWhat, m["what"].get<std::string>()).value();
}

std::string file_stamp(const std::string& path) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) return "";
  const auto t = std::filesystem::last_write_time(path, ec).time_since_epoch().count();
  return fmt::format("{}:{}", size, t);
}

std::string point_result_problem(const json& j, const json& m, std::size_t index) {
  const json& point = m["points"][index];
  if (!j.is_object()) return "is not a JSON object";
  if (!j.contains("index") || j["index"] != point["index"])
    return wrong("index", "is not the point's");
  if (!j.contains("set") || j["set"] != point["set"])
    return "belongs to another point (its \"set\" differs)";
  const auto named = j.contains("status") && j["status"].is_string()
                         ? parse_sweep_status(j["status"].get<std::string>())
                         : std::nullopt;
  if (!named || !recorded(*named)) return wrong("status", "is not one of tbeam's point statuses");
  if (!j.contains("exit_code") || !(j["exit_code"].is_null() || j["exit_code"].is_number_integer()))
    return wrong("exit_code", "must be an integer or null");
  if (!j.contains("message") || !j["message"].is_string())
    return wrong("message", "must be a string");
  if (!j.contains("wall_seconds") || !j["wall_seconds"].is_number())
    return wrong("wall_seconds", "must be a number");
  for (const char* key : {"tbeam_id", "fe_results_stamp"})
    if (j.contains(key) && !j[key].is_string()) return wrong(key, "must be a string");
  // The case the result was computed from must be the point's (a result
  // copied from another sweep of other settings is not this point's).
  if (point.contains("case") &&
      j.value("case_id", json()) != case_id(point["case"].get<std::string>()))
    return "was computed from another case than the point's (its \"case_id\" differs)";
  if (const auto why = result_shape_problem(j.contains("result") ? j["result"] : json());
      !why.empty())
    return why;
  const SweepStatus status = *named;
  const char* name = to_string(status);
  // What the point is decides what its result can be: a refused point only
  // bad_input, one over the budget only over_budget, a verify sweep's point
  // no "ok" (a --what fem result of the same case judged nothing).
  if (point.contains("refused") && status != SweepStatus::bad_input)
    return fmt::format("says {} for a point refused when planned", name);
  if (point.value("over_budget", false) && !point.contains("refused") &&
      status != SweepStatus::over_budget)
    return fmt::format("says {} for a point over the budget", name);
  const SweepWhat what = sweep_what(m);
  const bool judged = status == SweepStatus::pass || status == SweepStatus::fail ||
                      status == SweepStatus::cannot_judge;
  if (what == SweepWhat::fem ? judged : status == SweepStatus::ok)
    return fmt::format("says {}, which a --what {} sweep's point cannot be", name, to_string(what));
  // Made by this sweep's build, from the other code's file as it is now.
  if (j.contains("result") && j.value("tbeam_id", "") != m["tbeam_id"].get<std::string>())
    return "was made by another tbeam build";
  if (point.contains("fe_results") && j.contains("result") &&
      j.value("fe_results_stamp", "") != file_stamp(point["fe_results"].get<std::string>()))
    return "judged another code's file that has changed since";
  return status_problem(j, status);
}

std::optional<json> read_point_result(const std::string& path, const json& m, std::size_t index,
                                      std::string& why) {
  why.clear();
  std::error_code ec;
  if (std::filesystem::is_symlink(std::filesystem::symlink_status(path, ec))) {
    why = fmt::format("{} is a symbolic link, not a result tbeam wrote", path);
    return std::nullopt;
  }
  try {
    const auto text = read_regular_file_if_present(path, kMaxPointResultBytes, "DIR");
    if (!text) return std::nullopt;
    json j = parse_sweep_json(*text, path);
    why = point_result_problem(j, m, index);
    if (!why.empty()) {
      why = fmt::format("{} {}", path, why);
      return std::nullopt;
    }
    return j;
  } catch (const InputError& e) {
    why = e.what();
    return std::nullopt;
  }
}

void require_own_file(const std::string& path) {
  std::error_code ec;
  const auto st = std::filesystem::symlink_status(path, ec);  // a link is not followed
  if (ec || st.type() == std::filesystem::file_type::not_found ||
      st.type() == std::filesystem::file_type::regular)
    return;
  throw InputError("DIR", fmt::format("'{}' is {}, where tbeam keeps one of its own files: "
                                      "remove it",
                                      path,
                                      st.type() == std::filesystem::file_type::symlink
                                          ? "a symbolic link (written through, it would "
                                            "replace what it points to)"
                                          : "not a regular file"));
}

}  // namespace tbeam::verify
