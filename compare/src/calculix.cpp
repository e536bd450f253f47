// compare/src/calculix.cpp — ccx .frd / .dat results and their run information
// as an external FE history (calculix.hpp).
#include "tbeam/compare/calculix.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <istream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tbeam/core/error.hpp"
#include "tbeam/core/json.hpp"

namespace tbeam::compare {
namespace {

constexpr const char* kFlag = "--fe-results";
constexpr const char* kRunFormat = "tbeam-calculix-run";

InputError bad(const std::string& where, const std::string& what) {
  return InputError(kFlag, fmt::format("{}: {}", where, what));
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

/// "SZX", "-SXX", "+SYY": one of the six section-force components, signed.
std::string component(const nlohmann::json& forces, const char* key, const std::string& path) {
  if (!forces.contains(key)) return "";
  if (!forces[key].is_string())
    throw bad(path, fmt::format("\"section_forces\".\"{}\" must be a string", key));
  const std::string c = forces[key].get<std::string>();
  const std::string bare = (!c.empty() && (c[0] == '-' || c[0] == '+')) ? c.substr(1) : c;
  static const char* kNames[] = {"SXX", "SYY", "SZZ", "SXY", "SYZ", "SZX"};
  if (std::find(std::begin(kNames), std::end(kNames), bare) == std::end(kNames))
    throw bad(path, fmt::format("\"section_forces\".\"{}\" = \"{}\"; allowed: one of SXX, SYY, "
                                "SZZ, SXY, SYZ, SZX, optionally signed (\"-SXX\")",
                                key, c));
  return c;
}

}  // namespace

CalculixRunInfo parse_calculix_run_info(const std::string& text, const std::string& path) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // parse_error, out_of_range (number overflow)
    throw bad(path, fmt::format("not JSON ({})", e.what()));
  }
  if (!j.is_object()) throw bad(path, "not a JSON object");
  if (!j.contains("format") || j["format"] != kRunFormat)
    throw bad(path, fmt::format("\"format\" must be \"{}\"", kRunFormat));
  if (!j.contains("version") || j["version"] != 1)
    throw bad(path, "\"version\" must be 1, the one this tbeam reads");
  CalculixRunInfo info;
  info.x_start = finite_field(j, "x_start", path, true);
  info.dt = finite_field(j, "dt", path, true);
  if (!(info.dt > 0.0)) throw bad(path, fmt::format("\"dt\" = {} s must be > 0", info.dt));
  info.t_min = finite_field(j, "t_min", path, false);
  info.v = finite_field(j, "v", path, false);
  info.omega = finite_field(j, "omega", path, false);
  if (j.contains("section_forces")) {
    if (!j["section_forces"].is_object()) throw bad(path, "\"section_forces\" must be an object");
    info.M_component = component(j["section_forces"], "M", path);
    info.V_component = component(j["section_forces"], "V", path);
  }
  return info;
}

CalculixRunInfo read_calculix_run_info(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(kFlag, fmt::format("cannot open '{}': the run information (x_start, dt) "
                                        "next to the results; `tbeam export calculix` writes "
                                        "it, docs/external-codes.md shows it for your own deck",
                                        path));
  std::string text;
  constexpr std::size_t kMaxRunInfo = 1 << 20;  // a few hundred bytes in practice
  text.resize(kMaxRunInfo + 1);
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxRunInfo) throw bad(path, "larger than 1 MiB: not a run-information file");
  return parse_calculix_run_info(text, path);
}

void write_calculix_run_info(std::ostream& out, const CalculixRunInfo& info) {
  nlohmann::json j;
  j["format"] = kRunFormat;
  j["version"] = 1;
  j["x_start"] = info.x_start;
  j["dt"] = info.dt;
  if (!std::isnan(info.t_min)) j["t_min"] = info.t_min;
  if (!std::isnan(info.v)) j["v"] = info.v;
  if (!std::isnan(info.omega)) j["omega"] = info.omega;
  if (!info.M_component.empty()) j["section_forces"]["M"] = info.M_component;
  if (!info.V_component.empty()) j["section_forces"]["V"] = info.V_component;
  out << dump_exact(j) << '\n';
}

std::string calculix_run_info_path(const std::string& results_path) {
  std::filesystem::path p(results_path);
  p.replace_extension(".tbeam.json");
  return p.string();
}

bool is_calculix_results(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".frd" || ext == ".dat";
}

namespace {

/// Bounded line reading (a binary .frd or /dev/zero is no endless line).
bool next_line(std::istream& in, std::string& line, const std::string& path, long& lineno) {
  constexpr std::size_t kMaxLine = 1 << 16;
  line.clear();
  int c;
  bool any = false;
  while ((c = in.get()) != EOF) {
    any = true;
    if (c == '\n') break;
    if (c == '\0') throw bad(fmt::format("{}:{}", path, lineno + 1), "binary data (write ASCII)");
    line.push_back(static_cast<char>(c));
    if (line.size() > kMaxLine) throw bad(fmt::format("{}:{}", path, lineno + 1), "line too long");
  }
  if (!any) return false;
  ++lineno;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return true;
}

double field_number(const std::string& s, const std::string& where) {
  std::size_t b = s.find_first_not_of(' '), e = s.find_last_not_of(' ');
  const std::string c = b == std::string::npos ? "" : s.substr(b, e - b + 1);
  char* end = nullptr;
  const double v = std::strtod(c.c_str(), &end);
  const bool decimal = c.find_first_not_of("0123456789+-.eE") == std::string::npos;
  if (c.empty() || !decimal || end != c.c_str() + c.size() || !std::isfinite(v))
    throw bad(where, fmt::format("'{}' is not a finite number", s));
  return v;
}

/// A printed time snapped to the increment grid k dt; refused when the
/// printed value is farther from it than its printed precision allows.
double snapped_time(double printed, double dt, int digits, const std::string& where) {
  const double k = std::round(printed / dt);
  const double precision = 0.5 * std::pow(10.0, 1 - digits) * std::abs(printed) + 1e-300;
  if (!(std::abs(printed - k * dt) <= precision + 1e-12 * dt))
    throw bad(where, fmt::format("time {} s is not a whole number of increments dt = {} s (the "
                                 "run information's dt): give the run's fixed increment",
                                 printed, dt));
  return k * dt;
}

/// Values per (time, node id): w, M, V.
struct NodalSeries {
  std::map<double, std::map<long, std::array<double, 3>>> at;
  long values = 0;
  void add(double t, long id, int q, double value, const std::string& where) {
    if (++values > 3 * kMaxExternalRows)
      throw bad(where, fmt::format("more than {:g} values", 3.0 * kMaxExternalRows));
    at[t][id][static_cast<std::size_t>(q)] = value;
  }
};

/// The history from nodal series and node coordinates (x per id).
ExternalHistory assemble(const NodalSeries& s, const std::map<long, double>& x_of,
                         const CalculixRunInfo& info, bool has_M, bool has_V,
                         const std::string& path) {
  if (s.at.empty()) throw bad(path, "no displacement results in the file");
  ExternalHistory h;
  h.x_start = info.x_start;
  h.has_M = has_M;
  h.has_V = has_V;
  for (const auto& [t, nodes] : s.at) {
    std::vector<std::array<double, 4>> rows;
    for (const auto& [id, q] : nodes) {
      const auto it = x_of.find(id);
      if (it == x_of.end()) throw bad(path, fmt::format("node {} has no coordinates", id));
      rows.push_back({it->second, q[0], q[1], q[2]});
    }
    std::sort(rows.begin(), rows.end());
    for (std::size_t i = 1; i < rows.size(); ++i)
      if (rows[i][0] == rows[i - 1][0])
        throw bad(path, fmt::format("two nodes at x = {} m at t = {} s (one beam line only)",
                                    rows[i][0], t));
    h.times.push_back(t);
    std::vector<double> x, w, m, v;
    for (const auto& r : rows)
      x.push_back(r[0]), w.push_back(r[1]), m.push_back(r[2]), v.push_back(r[3]);
    h.x.push_back(std::move(x));
    h.w.push_back(std::move(w));
    h.theta.push_back(std::vector<double>(h.x.back().size(), 0.0));
    h.M.push_back(std::move(m));
    h.V.push_back(std::move(v));
  }
  return h;
}

/// ".frd" fixed-width fields: " -1", the id (I10), then E12.5 values.
struct FrdRow {
  long id;
  std::array<double, 6> value;
  int count;
};

FrdRow frd_row(const std::string& line, const std::string& where) {
  if (line.size() < 25 || (line.size() - 13) % 12 != 0)
    throw bad(where,
              "not a data line of ccx's ASCII .frd (\" -1\", a 10-digit node id, "
              "12-character values)");
  FrdRow r{};
  r.id = static_cast<long>(field_number(line.substr(3, 10), where));
  r.count = static_cast<int>(std::min<std::size_t>((line.size() - 13) / 12, 6));
  for (int k = 0; k < r.count; ++k)
    r.value[static_cast<std::size_t>(k)] =
        field_number(line.substr(13 + 12 * static_cast<std::size_t>(k), 12), where);
  return r;
}

/// Which column of the section forces and its sign ("-SXX" → (0, −1)).
std::pair<int, double> force_column(const std::string& c) {
  if (c.empty()) return {-1, 0.0};
  const double sign = c[0] == '-' ? -1.0 : 1.0;
  const std::string bare = (c[0] == '-' || c[0] == '+') ? c.substr(1) : c;
  static const char* kNames[] = {"SXX", "SYY", "SZZ", "SXY", "SYZ", "SZX"};
  for (int k = 0; k < 6; ++k)
    if (bare == kNames[k]) return {k, sign};
  return {-1, 0.0};
}

/// Drops the times before the run information's t_min.
void drop_before(NodalSeries& s, const CalculixRunInfo& info, const std::string& path) {
  if (std::isnan(info.t_min)) return;
  const double last = s.at.empty() ? 0.0 : s.at.rbegin()->first;
  s.at.erase(s.at.begin(), s.at.lower_bound(info.t_min - 1e-9 * info.dt));  // t_min's round-off
  if (s.at.empty())
    throw bad(path, fmt::format("no results at or after t_min = {} s of the run information (the "
                                "last time is {} s): did the run finish?",
                                info.t_min, last));
}

}  // namespace

ExternalHistory read_calculix_frd(std::istream& in, const std::string& path,
                                  const CalculixRunInfo& info) {
  std::map<long, double> x_of;
  NodalSeries series;
  const auto [m_col, m_sign] = force_column(info.M_component);
  const auto [v_col, v_sign] = force_column(info.V_component);
  std::string line, block;
  long lineno = 0;
  double t = std::numeric_limits<double>::quiet_NaN();
  enum class In { none, nodes, disp, forces, other } state = In::none;
  while (next_line(in, line, path, lineno)) {
    const std::string where = fmt::format("{}:{}", path, lineno);
    if (line.rfind("    2C", 0) == 0) {
      state = In::nodes;
    } else if (line.rfind("  100C", 0) == 0) {
      if (line.size() < 24) throw bad(where, "a result header without a time");
      t = snapped_time(field_number(line.substr(12, 12), where), info.dt, 6, where);
      state = In::none;
    } else if (line.rfind(" -4", 0) == 0) {
      const std::string name = line.size() > 5 ? line.substr(5, 8) : "";
      if (std::isnan(t)) throw bad(where, "a result block before any time header");
      state = name.rfind("DISP", 0) == 0     ? In::disp
              : name.rfind("STRESS", 0) == 0 ? In::forces
                                             : In::other;
    } else if (line.rfind(" -3", 0) == 0) {
      state = In::none;
    } else if (line.rfind(" -1", 0) == 0 && state != In::none && state != In::other) {
      const FrdRow r = frd_row(line, where);
      if (state == In::nodes) {
        x_of[r.id] = r.value[0];
      } else if (state == In::disp) {
        if (r.count < 2) throw bad(where, "a displacement row without a y component");
        series.add(t, r.id, 0, r.value[1], where);
      } else {
        if (m_col >= 0 && m_col < r.count)
          series.add(t, r.id, 1, m_sign * r.value[static_cast<std::size_t>(m_col)], where);
        if (v_col >= 0 && v_col < r.count)
          series.add(t, r.id, 2, v_sign * r.value[static_cast<std::size_t>(v_col)], where);
      }
    }
  }
  if (in.bad()) throw bad(path, "read error");
  if (x_of.empty()) throw bad(path, "no node block (\"    2C\"): not an ASCII .frd of ccx");
  drop_before(series, info, path);
  return assemble(series, x_of, info, m_col >= 0, v_col >= 0, path);
}

namespace {

/// "*NODE" data lines of the deck (not *NODE PRINT / FILE / OUTPUT): id → x.
std::map<long, double> deck_nodes(std::istream& deck, const std::string& deck_path) {
  std::map<long, double> x_of;
  std::string line;
  long lineno = 0;
  bool in_nodes = false;
  while (next_line(deck, line, deck_path, lineno)) {
    if (line.rfind("**", 0) == 0) continue;
    if (!line.empty() && line[0] == '*') {
      std::string key = line.substr(
          1, line.find(',') == std::string::npos ? std::string::npos : line.find(',') - 1);
      key.erase(std::remove(key.begin(), key.end(), ' '), key.end());
      std::transform(key.begin(), key.end(), key.begin(),
                     [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
      if (key == "INCLUDE")
        throw bad(fmt::format("{}:{}", deck_path, lineno),
                  "*INCLUDE is not followed: give the nodes in the deck itself");
      in_nodes = key == "NODE";
      continue;
    }
    if (!in_nodes || line.find_first_not_of(" \t") == std::string::npos) continue;
    std::stringstream ss(line);
    std::string id, x;
    std::getline(ss, id, ',');
    std::getline(ss, x, ',');
    const std::string where = fmt::format("{}:{}", deck_path, lineno);
    x_of[static_cast<long>(field_number(id, where))] = field_number(x, where);
  }
  if (x_of.empty()) throw bad(deck_path, "no *NODE lines in the deck");
  return x_of;
}

}  // namespace

ExternalHistory read_calculix_dat(std::istream& in, const std::string& path, std::istream& deck,
                                  const std::string& deck_path, const CalculixRunInfo& info) {
  const auto x_of = deck_nodes(deck, deck_path);
  NodalSeries series;
  std::string line;
  long lineno = 0;
  double t = std::numeric_limits<double>::quiet_NaN();
  bool in_disp = false;
  while (next_line(in, line, path, lineno)) {
    const std::string where = fmt::format("{}:{}", path, lineno);
    const auto first = line.find_first_not_of(' ');
    if (first == std::string::npos) continue;
    if (std::isalpha(static_cast<unsigned char>(line[first]))) {  // a block header
      in_disp = line.compare(first, 13, "displacements") == 0;
      if (in_disp) {
        const auto at = line.rfind("time");
        if (at == std::string::npos) throw bad(where, "a displacement header without a time");
        t = snapped_time(field_number(line.substr(at + 4), where), info.dt, 7, where);
      }
      continue;
    }
    if (!in_disp) continue;
    std::stringstream ss(line);
    std::string id, vx, vy;
    ss >> id >> vx >> vy;
    series.add(t, static_cast<long>(field_number(id, where)), 0, field_number(vy, where), where);
  }
  if (in.bad()) throw bad(path, "read error");
  drop_before(series, info, path);
  return assemble(series, x_of, info, false, false, path);
}

ExternalHistory read_calculix_results(const std::string& path, const CalculixRunInfo& info) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(kFlag, fmt::format("cannot open '{}'", path));
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".frd") return read_calculix_frd(in, path, info);
  std::filesystem::path deck_path(path);
  deck_path.replace_extension(".inp");
  std::ifstream deck(deck_path, std::ios::binary);
  if (!deck)
    throw InputError(kFlag, fmt::format("cannot open the deck '{}': a .dat has no node "
                                        "coordinates, they are read from the deck's *NODE lines",
                                        deck_path.string()));
  return read_calculix_dat(in, path, deck, deck_path.string(), info);
}

}  // namespace tbeam::compare
