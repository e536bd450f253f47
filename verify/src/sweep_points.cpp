// verify/src/sweep_points.cpp — a sweep's points from --grid and --points
// (sweep_points.hpp).
#include "sweep_points.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "tbeam/core/error.hpp"
#include "tbeam/core/input.hpp"
#include "tbeam/core/json.hpp"
#include "tbeam/core/output.hpp"
#include "tbeam/core/range.hpp"
#include "tbeam/core/text.hpp"
#include "tbeam/verify/case_keys.hpp"
#include "tbeam/verify/process.hpp"
#include "tbeam/verify/resolved_case.hpp"
#include "tbeam/verify/sweep.hpp"

namespace tbeam::verify::detail {
namespace {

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
                                        "values, without brackets (a list key's value is its "
                                        "numbers separated by ';', e.g. 0;-2.5)",
                                        v));
}

}  // namespace

/// KEY=V1,V2,… or KEY=FROM:TO:STEP.
Axis parse_grid(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--grid", fmt::format("'{}' is not KEY=V1,V2,… or KEY=FROM:TO:STEP", text));
  Axis a{trim(text.substr(0, eq)), {}};
  require_case_key(a.key, "--grid");
  const std::string list = text.substr(eq + 1), field = "--grid " + a.key;
  if (list.find(':') != std::string::npos && list.find(',') == std::string::npos &&
      list.find(';') == std::string::npos) {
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

namespace {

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

}  // namespace

std::string override_value(const std::string& key, const std::string& value) {
  const auto keys = all_case_keys();
  const auto k =
      std::find_if(keys.begin(), keys.end(), [&](const auto& i) { return i.key == key; });
  if (k == keys.end() || k->kind != OptionKind::number_list) return value;
  std::string out;
  std::stringstream ss(value);
  for (std::string item; std::getline(ss, item, ';');)
    out += (out.empty() ? "" : ", ") + trim(item);
  return "[" + out + "]";
}

/// The key that `key` is exclusive with ("load.omega" ↔ "load.omega_ratio"), or "".
std::string alternative_of(const std::string& key) {
  for (const auto& k : all_case_keys())
    if (k.key == key) return k.exclusive_with;
  return "";
}

namespace {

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

}  // namespace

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

}  // namespace tbeam::verify::detail
