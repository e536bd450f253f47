// A sweep's points: the grid product, each point resolved and planned, and the
// sweep directory that GNU parallel, Slurm or `tbeam sweep` runs.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "sweep_files.hpp"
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

using KeyValues = std::vector<std::pair<std::string, std::string>>;

struct Axis {
  std::string key;
  std::vector<std::string> values;  ///< TOML value text, as --set takes it
};

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

void require_case_key(const std::string& key, const std::string& field) {
  for (const auto& k : all_case_keys())
    if (k.key == key) return;
  throw InputError(field, fmt::format("'{}' is not a case key (`tbeam keys` lists them)", key));
}

/// A grid or points value: one TOML scalar as --set takes it, UTF-8 (the
/// manifest is JSON). A bracket means an array split at its commas.
void require_point_value(const std::string& v, const std::string& field) {
  require_utf8_text(v, field, "a sweep's values are kept in its manifest, which is JSON");
  for (const unsigned char c : v)
    if (c < 0x20 || c == 0x7F)
      throw InputError(field, fmt::format("a value holds the control character U+{:04X}",
                                          static_cast<unsigned>(c)));
  if (v.find_first_of("[]{}") != std::string::npos)
    throw InputError(field, fmt::format("'{}' is not a value: a list is KEY=V1,V2,… of single "
                                        "values, without brackets",
                                        v));
}

/// KEY=V1,V2,… or KEY=FROM:TO:STEP.
Axis parse_grid(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--grid", fmt::format("'{}' is not KEY=V1,V2,… or KEY=FROM:TO:STEP", text));
  Axis a{trim(text.substr(0, eq)), {}};
  require_case_key(a.key, "--grid");
  const std::string list = text.substr(eq + 1), field = "--grid " + a.key;
  if (list.find(':') != std::string::npos && list.find(',') == std::string::npos) {
    for (double x : parse_range(list, field, static_cast<double>(kMaxSweepPoints)))
      a.values.push_back(format_exact(x));
  } else {
    std::stringstream ss(list);
    for (std::string item; std::getline(ss, item, ',');) {
      if (trim(item).empty())
        throw InputError(field, fmt::format("'{}' has an empty value (two commas, or one at an "
                                            "end)",
                                            list));
      a.values.push_back(trim(item));
    }
  }
  std::map<std::string, std::string> seen;  // a value's canonical text → as given
  for (const auto& v : a.values) {          // 1,1 or 1e2,100: one point twice
    char* end = nullptr;
    const double x = std::strtod(v.c_str(), &end);
    const std::string canonical = *end == '\0' ? format_exact(x) : v;
    if (const auto [it, fresh] = seen.emplace(canonical, v); !fresh)
      throw InputError(field, fmt::format("gives one value twice ('{}' and '{}')", it->second, v));
  }
  for (const auto& v : a.values) require_point_value(v, field);
  if (a.values.empty()) throw InputError(field, "gives no value");
  if (a.values.size() > kMaxSweepPoints)
    throw InputError(field, fmt::format("more than {} values", kMaxSweepPoints));
  return a;
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  for (std::string c; std::getline(ss, c, ',');) cells.push_back(trim(c));
  if (!line.empty() && line.back() == ',') cells.push_back("");
  return cells;
}

/// --points: a header of case keys, then one point a row (an empty cell
/// keeps the base value). Values are TOML value text without commas.
/// The file's text: a regular file of at most 1 MiB (10 000 rows of a few
/// values; a device or a huge file is refused before it is read).
/// A UTF-8 byte-order mark (spreadsheets write one) is dropped.
std::string points_text(const std::string& path) {
  std::string text = read_regular_file(path, std::size_t{1} << 20, "--points");
  if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);
  return text;
}

/// The key that `key` is exclusive with ("load.omega" ↔ "load.omega_ratio"), or "".
std::string alternative_of(const std::string& key) {
  for (const auto& k : all_case_keys())
    if (k.key == key) return k.exclusive_with;
  return "";
}

/// One point's values are one layer of overrides (casefile OverrideLayer):
/// both keys of an exclusive pair in it are refused, naming both.
void require_one_of_each_pair(const KeyValues& set, const std::string& field) {
  for (const auto& [k, v] : set) {
    const std::string other = alternative_of(k);
    if (!other.empty() &&
        std::any_of(set.begin(), set.end(), [&](const auto& kv) { return kv.first == other; }))
      throw InputError(field, fmt::format("gives both '{}' and '{}' to one point: give exactly one "
                                          "of the two",
                                          other, k));
  }
}

std::vector<KeyValues> read_points(const std::string& path) {
  std::istringstream in(points_text(path));
  std::string line;
  std::vector<std::string> header;
  std::vector<KeyValues> rows;
  for (std::size_t n = 1; std::getline(in, line); ++n) {
    const std::string where = fmt::format("{}:{}", path, n);
    if (line.size() > 4096) throw InputError("--points", fmt::format("{}: line too long", where));
    require_utf8_text(line, "--points " + where,
                      "a sweep's values are kept in its manifest (JSON)");
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    const auto cells = split_csv_line(line);
    if (header.empty()) {
      for (std::size_t i = 0; i < cells.size(); ++i) {
        require_case_key(cells[i], "--points");
        if (std::find(cells.begin(), cells.begin() + static_cast<long>(i), cells[i]) !=
            cells.begin() + static_cast<long>(i))
          throw InputError("--points", fmt::format("{} is a column twice", cells[i]));
      }
      header = cells;
      continue;
    }
    if (cells.size() != header.size())
      throw InputError("--points", fmt::format("{}: {} cells, the header has {}", where,
                                               cells.size(), header.size()));
    KeyValues row;
    for (std::size_t i = 0; i < cells.size(); ++i)
      if (!cells[i].empty()) {
        require_point_value(cells[i], fmt::format("--points {} ({})", where, header[i]));
        row.emplace_back(header[i], cells[i]);
      }
    require_one_of_each_pair(row, "--points " + where);
    rows.push_back(row);
    if (rows.size() > kMaxSweepPoints)
      throw InputError("--points", fmt::format("more than {} points", kMaxSweepPoints));
  }
  if (rows.empty()) throw InputError("--points", fmt::format("'{}' holds no point", path));
  return rows;
}

/// The product of the points rows (or one empty row) and the axes, in order:
/// the last axis varies fastest.
std::vector<KeyValues> product(const std::vector<KeyValues>& rows, const std::vector<Axis>& axes) {
  double count = static_cast<double>(rows.size());
  for (const auto& a : axes) count *= static_cast<double>(a.values.size());
  if (count > static_cast<double>(kMaxSweepPoints))
    throw InputError(
        "--grid", fmt::format("the sweep has {:g} points, more than {}", count, kMaxSweepPoints));
  std::vector<KeyValues> points = rows;
  for (const auto& a : axes) {
    std::vector<KeyValues> next;
    for (const auto& p : points)
      for (const auto& v : a.values) {
        KeyValues q = p;
        q.emplace_back(a.key, v);
        next.push_back(q);
      }
    points = next;
  }
  return points;
}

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
    point.assignments.push_back(k + "=" + v);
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
      const auto setup = fem::plan(rc.c.model, rc.load, fem_options(rc.c));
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
  check(r);
  std::vector<Axis> axes;
  for (const auto& g : r.grids) {
    axes.push_back(parse_grid(g));
    for (std::size_t i = 0; i + 1 < axes.size(); ++i)
      if (axes[i].key == axes.back().key)
        throw InputError("--grid", fmt::format("{} is given twice", axes.back().key));
  }
  const auto rows = r.points_csv.empty() ? std::vector<KeyValues>{{}} : read_points(r.points_csv);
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
  const auto points = product(rows, axes);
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

namespace {

std::string point_stem(int index) {
  return fmt::format("points/p{:05d}", index);
}

/// The Slurm array script: one point per task; the time limit is the point
/// timeout (plus the kill grace), else 4 × the largest predicted time + 5 min;
/// memory ~1 kB per DOF (twice IDA's, docs/verification.md, work bounds) + 200 MB.
std::string slurm_script(const nlohmann::json& m, const std::string& dir) {
  double worst = 0, dofs = 0;
  for (const auto& p : m["points"])
    if (p.contains("planned")) {
      worst = std::max(worst, p["planned"]["predicted_seconds"].get<double>());
      dofs = std::max(dofs, p["planned"]["dofs"].get<double>());
    }
  const double timeout = m["point_timeout"].get<double>();
  const double seconds = timeout > 0 ? timeout + 60 : 4 * worst + 300;
  const long minutes = static_cast<long>(std::ceil(seconds / 60));
  const long mb = static_cast<long>(std::ceil(dofs * 1e3 / 1e6)) + 200;
  const std::size_t n = m["points"].size();
  // Slurm's default MaxArraySize is 1001: larger sweeps are submitted in
  // chunks, TBEAM_OFFSET added to the task id. The paths are in the script's
  // body, shell-quoted: an #SBATCH line cannot quote (a space or % in the
  // directory would break --output).
  const std::size_t first = std::min<std::size_t>(n, 1000);
  return fmt::format(
      "#!/bin/bash\n"
      "# tbeam sweep of {5} points, one per array task: sbatch sweep.sbatch, then\n"
      "# tbeam collect on the sweep directory. A finished point is not run again.\n"
      "# %16: at most 16 tasks at once (edit to suit the cluster). Past 1000 points\n"
      "# (Slurm's default MaxArraySize is 1001) submit the rest in chunks:\n"
      "#   sbatch --array=0-999 --export=ALL,TBEAM_OFFSET=1000 sweep.sbatch\n"
      "#SBATCH --job-name=tbeam-sweep\n"
      "#SBATCH --array=0-{0}%16\n"
      "#SBATCH --ntasks=1\n"
      "#SBATCH --cpus-per-task=1\n"
      "#SBATCH --time={1}\n"
      "#SBATCH --mem={2}M\n"
      "#SBATCH --output=/dev/null\n"
      "point=$((SLURM_ARRAY_TASK_ID + ${{TBEAM_OFFSET:-0}}))\n"
      "exec >{3}/points/slurm-\"$SLURM_ARRAY_JOB_ID\"_\"$point\".out 2>&1\n"
      "exec {4} sweep-point {3} \"$point\"\n",
      first - 1, minutes, mb, shell_word(dir), shell_word(m["tbeam"].get<std::string>()), n);
}

/// The manifest without what may differ between two runs of the same sweep.
nlohmann::json identity(nlohmann::json m) {
  m.erase("tbeam");
  return m;
}

}  // namespace

int write_sweep(const nlohmann::json& m, const std::string& dir_in, const std::string& flag) {
  if (dir_in.find_first_of("\n\r") != std::string::npos)
    throw InputError(flag, "the directory name contains a line break");
  const std::string dir = fs::absolute(dir_in).lexically_normal().string();
  std::error_code ec;
  if (fs::exists(fs::path(dir) / "manifest.json", ec)) {
    const auto old = identity(read_manifest(dir)), now = identity(m);
    if (old != now) {
      std::string what;
      for (const auto& [k, v] : now.items())
        if (!old.contains(k) || old[k] != v) what += (what.empty() ? "" : ", ") + k;
      throw InputError(flag, fmt::format("'{}' holds a different sweep (its manifest.json differs "
                                         "in: {}); give a new directory",
                                         dir_in, what));
    }
  } else if (fs::is_directory(dir, ec) && !fs::is_empty(dir, ec)) {
    throw InputError(flag, fmt::format("'{}' is not empty and holds no sweep: give a new or "
                                       "empty directory",
                                       dir_in));
  }
  for (const char* f : {"manifest.json", "jobs.txt", "sweep.sbatch"})
    require_own_file(dir + "/" + f);
  for (const auto& p : m["points"])  // before any file is written or any point runs
    for (const char* ext : {".toml", ".json", ".log", ".lock"})
      require_own_file(dir + "/" + point_stem(p["index"].get<int>()) + ext);
  fs::create_directories(fs::path(dir) / "points");
  write_output(dir + "/manifest.json", [&](std::ostream& o) { o << dump_exact(m, 1); });
  std::string jobs;
  int finished = 0;
  for (const auto& p : m["points"]) {
    const int i = p["index"].get<int>();
    if (p.contains("case"))
      write_output(dir + "/" + point_stem(i) + ".toml",
                   [&](std::ostream& o) { o << p["case"].get<std::string>(); });
    jobs += fmt::format("{} sweep-point {} {}\n", shell_word(m["tbeam"].get<std::string>()),
                        shell_word(dir), i);
    finished += point_finished(dir, m, i);
  }
  write_output(dir + "/jobs.txt", [&](std::ostream& o) { o << jobs; });
  write_output(dir + "/sweep.sbatch", [&](std::ostream& o) { o << slurm_script(m, dir); });
  return finished;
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
      "core), from the measured wall time per planned DOF-step (IDA {:g} ns, "
      "Newmark {:g} ns)\n",
      m["points"].size(), runnable, total, total / 3600, fem::kSecondsPerPlannedDofStepIda * 1e9,
      fem::kSecondsPerPlannedDofStepNewmark * 1e9);
  return out;
}

}  // namespace tbeam::verify
