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
#include "tbeam/core/options.hpp"
#include "text_input.hpp"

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

/// The six section-force components of a .frd, in column order.
const std::vector<std::string> kForceNames = {"SXX", "SYY", "SZZ", "SXY", "SYZ", "SZX"};

/// "SZX", "-SXX", "+SYY" → (column, sign); (-1, 0) for anything else.
std::pair<int, double> force_column(const std::string& c) {
  if (c.empty()) return {-1, 0.0};
  const double sign = c[0] == '-' ? -1.0 : 1.0;
  const std::string bare = (c[0] == '-' || c[0] == '+') ? c.substr(1) : c;
  const auto it = std::find(kForceNames.begin(), kForceNames.end(), bare);
  if (it != kForceNames.end()) return {static_cast<int>(it - kForceNames.begin()), sign};
  return {-1, 0.0};
}

/// One of the six section-force components, signed; "" when not given.
std::string component(const nlohmann::json& forces, const char* key, const std::string& path) {
  if (!forces.contains(key)) return "";
  if (!forces[key].is_string())
    throw bad(path, fmt::format("\"section_forces\".\"{}\" must be a string", key));
  const std::string c = forces[key].get<std::string>();
  if (force_column(c).first < 0)
    throw bad(path, fmt::format("\"section_forces\".\"{}\" = \"{}\"; allowed: one of {}, "
                                "optionally signed (\"-SXX\")",
                                key, c, quoted_list(kForceNames)));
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
  static const std::vector<std::string> kFields = {
      "format", "version", "x_start", "dt", "t_min", "t_end", "v", "omega", "section_forces"};
  for (const auto& item : j.items())
    if (std::find(kFields.begin(), kFields.end(), item.key()) == kFields.end())
      throw bad(path, fmt::format("unknown field \"{}\"; the fields are {}", item.key(),
                                  quoted_list(kFields)));
  CalculixRunInfo info;
  info.x_start = finite_field(j, "x_start", path, true);
  info.dt = finite_field(j, "dt", path, true);
  if (!(info.dt > 0.0)) throw bad(path, fmt::format("\"dt\" = {} s must be > 0", info.dt));
  info.t_min = finite_field(j, "t_min", path, false);
  info.t_end = finite_field(j, "t_end", path, false);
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
  if (!std::isnan(info.t_end)) j["t_end"] = info.t_end;
  if (!std::isnan(info.v)) j["v"] = info.v;
  if (!std::isnan(info.omega)) j["omega"] = info.omega;
  if (!info.M_component.empty()) j["section_forces"]["M"] = info.M_component;
  if (!info.V_component.empty()) j["section_forces"]["V"] = info.V_component;
  out << dump_exact(j) << '\n';
}

std::string calculix_run_info_path(const std::string& results_path) {
  return std::filesystem::path(results_path).replace_extension(".tbeam.json").string();
}

std::string calculix_deck_path(const std::string& results_path) {
  return std::filesystem::path(results_path).replace_extension(".inp").string();
}

namespace {

/// One line (bounded, detail::bounded_getline) with its number counted, a CR
/// dropped, and NUL refused (a binary .frd is not ccx's ASCII output).
bool next_line(std::istream& in, std::string& line, const std::string& path, long& lineno) {
  if (!detail::bounded_getline(in, line, path, lineno + 1)) return false;
  ++lineno;
  if (line.find('\0') != std::string::npos)
    throw bad(fmt::format("{}:{}", path, lineno), "binary data (write ASCII)");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return true;
}

/// Half a unit in the last printed digit of a number as ccx writes it
/// ("1.83894E-01": 5e-7; "0.1838940E+00": 5e-8).
double printed_precision(const std::string& field) {
  const std::string f = detail::trimmed(field);
  const auto e = f.find_first_of("eE");
  const std::string mantissa = f.substr(0, e);
  const auto point = mantissa.find('.');
  const int decimals =
      point == std::string::npos ? 0 : static_cast<int>(mantissa.size() - point - 1);
  const int exponent = e == std::string::npos ? 0 : std::atoi(f.c_str() + e + 1);
  return 0.5 * std::pow(10.0, exponent - decimals);
}

/// A printed time snapped to the increment grid k dt. Refused when the
/// printed value is farther from k dt than its printed precision allows (the
/// dt given is wrong), and when the precision cannot tell neighbouring
/// increments apart (a quarter of dt or coarser: the snap would be a guess).
double snapped_time(const std::string& field, double dt, const std::string& where) {
  const double printed = detail::finite_number(field, where), precision = printed_precision(field);
  if (!(precision < 0.25 * dt))
    throw bad(where, fmt::format("time '{}' is printed to ±{:.3g} s, too coarse to tell "
                                 "increments of dt = {} s apart: output less often or over a "
                                 "shorter run",
                                 field, precision, dt));
  const double k = std::round(printed / dt);
  if (!(std::abs(printed - k * dt) <= precision * (1 + 1e-9) + 1e-12 * dt))
    throw bad(where, fmt::format("time {} s is not a whole number of increments dt = {} s (the "
                                 "run information's dt): give the run's fixed increment",
                                 printed, dt));
  return k * dt;
}

/// A node id: a whole positive number, nothing else.
long node_id(const std::string& field, const std::string& where) {
  const std::string f = detail::trimmed(field);
  if (f.empty() || f.size() > 10 || f.find_first_not_of("0123456789") != std::string::npos)
    throw bad(where, fmt::format("'{}' is not a node id (a whole number)", field));
  return std::stol(f);
}

/// Values per (time, node id): w, M, V, each given at most once.
struct NodalSeries {
  struct Entry {
    std::array<double, 3> value{};
    unsigned set = 0;  ///< bit q: quantity q given
  };
  std::map<double, std::map<long, Entry>> at;
  long entries = 0;
  void add(double t, long id, int q, double value, const std::string& where) {
    auto& nodes = at[t];
    auto [it, fresh] = nodes.try_emplace(id);
    if (fresh && static_cast<double>(++entries) > kMaxCalculixEntries)
      throw bad(where, fmt::format("more than {:g} (time, node) results", kMaxCalculixEntries));
    const unsigned bit = 1u << q;
    if (it->second.set & bit)
      throw bad(where, fmt::format("node {} has a second {} at t = {} s (a result block written "
                                   "twice, or two outputs on one increment)",
                                   id, kQuantityNames[q == 0 ? 0 : q + 1], t));
    it->second.set |= bit;
    it->second.value[static_cast<std::size_t>(q)] = value;
  }
};

/// The history from nodal series and node coordinates (x per id); every
/// (time, node) must carry w, and M and V when they are read.
ExternalHistory assemble(const NodalSeries& s, const std::map<long, double>& x_of,
                         const CalculixRunInfo& info, bool has_M, bool has_V,
                         const std::string& path) {
  if (s.at.empty()) throw bad(path, "no displacement results in the file");
  const unsigned needed = 1u | (has_M ? 2u : 0u) | (has_V ? 4u : 0u);
  detail::Rows rows;
  for (const auto& [t, nodes] : s.at) {
    auto& at_t = rows[t];
    for (const auto& [id, e] : nodes) {
      if ((e.set & needed) != needed)
        throw bad(path, fmt::format("node {} at t = {} s has no {}", id, t,
                                    !(e.set & 1u)              ? "displacement"
                                    : (has_M && !(e.set & 2u)) ? "section force for M"
                                                               : "section force for V"));
      const auto it = x_of.find(id);
      if (it == x_of.end()) throw bad(path, fmt::format("node {} has no coordinates", id));
      at_t.push_back({it->second, e.value[0], 0.0, e.value[1], e.value[2]});  // no θ from B31
    }
  }
  ExternalHistory h;
  h.x_start = info.x_start;
  h.has_M = has_M;
  h.has_V = has_V;
  detail::fill_history(rows, path, h);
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
  r.id = node_id(line.substr(3, 10), where);
  r.count = static_cast<int>(std::min<std::size_t>((line.size() - 13) / 12, 6));
  for (int k = 0; k < r.count; ++k)
    r.value[static_cast<std::size_t>(k)] =
        detail::finite_number(line.substr(13 + 12 * static_cast<std::size_t>(k), 12), where);
  return r;
}

/// Drops the times before the run information's t_min; checks that the file
/// ends where the run does (t_end, when given).
void trim_to_run(NodalSeries& s, const CalculixRunInfo& info, const std::string& path) {
  if (s.at.empty()) return;
  const double last = s.at.rbegin()->first;
  if (!std::isnan(info.t_end) && !(std::abs(last - info.t_end) <= 0.5 * info.dt))
    throw bad(path, fmt::format("the results end at t = {} s, the run information's t_end is {} "
                                "s: an unfinished run, or the results of another deck",
                                last, info.t_end));
  if (std::isnan(info.t_min)) return;
  s.at.erase(s.at.begin(), s.at.lower_bound(info.t_min - 1e-9 * info.dt));  // t_min's round-off
  if (s.at.empty())
    throw bad(path, fmt::format("no results at or after t_min = {} s of the run information (the "
                                "last time is {} s): did the run finish?",
                                info.t_min, last));
}

/// Node coordinates of the .frd's node block ("    2C"): once, each id once.
void add_frd_node(std::map<long, double>& x_of, const FrdRow& r, const std::string& where) {
  if (!x_of.emplace(r.id, r.value[0]).second)
    throw bad(where, fmt::format("node {} is given twice in the node block", r.id));
}

/// With the deck's coordinates (14 digits) the .frd's (6 digits) are checked
/// and replaced: a mismatch means the results are not this deck's.
void use_deck_coordinates(std::map<long, double>& x_of, const std::map<long, double>& deck,
                          const std::string& path, const std::string& deck_path) {
  for (auto& [id, x] : x_of) {
    const auto it = deck.find(id);
    if (it == deck.end()) continue;  // a node of the results' mesh that is not the deck's
    if (!(std::abs(it->second - x) <= 1e-5 * std::max(1.0, std::abs(x))))  // E12.5: 5e-6
      throw bad(path, fmt::format("node {} is at x = {} m in the results and at {} m in {}: "
                                  "the results are not this deck's",
                                  id, x, it->second, deck_path));
    x = it->second;
  }
}

}  // namespace

ExternalHistory read_calculix_frd(std::istream& in, const std::string& path,
                                  const CalculixRunInfo& info, const std::map<long, double>* deck,
                                  const std::string& deck_path) {
  std::map<long, double> x_of;
  NodalSeries series;
  const auto [m_col, m_sign] = force_column(info.M_component);
  const auto [v_col, v_sign] = force_column(info.V_component);
  std::string line;
  long lineno = 0, node_blocks = 0;
  double t = std::numeric_limits<double>::quiet_NaN();
  enum class In { none, nodes, disp, forces, other } state = In::none;
  while (next_line(in, line, path, lineno)) {
    const std::string where = fmt::format("{}:{}", path, lineno);
    if (line.rfind("    2C", 0) == 0) {
      if (++node_blocks > 1) throw bad(where, "a second node block (one mesh per file)");
      state = In::nodes;
    } else if (line.rfind("  100C", 0) == 0) {
      if (line.size() < 24) throw bad(where, "a result header without a time");
      t = snapped_time(line.substr(12, 12), info.dt, where);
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
        add_frd_node(x_of, r, where);
      } else if (state == In::disp) {
        if (r.count < 2) throw bad(where, "a displacement row without a y component");
        series.add(t, r.id, 0, r.value[1], where);
      } else {
        if (m_col >= r.count || v_col >= r.count)
          throw bad(where,
                    "a section-force row with fewer components than the run "
                    "information names");
        if (m_col >= 0)
          series.add(t, r.id, 1, m_sign * r.value[static_cast<std::size_t>(m_col)], where);
        if (v_col >= 0)
          series.add(t, r.id, 2, v_sign * r.value[static_cast<std::size_t>(v_col)], where);
      }
    }
  }
  if (in.bad()) throw bad(path, "read error");
  if (x_of.empty()) throw bad(path, "no node block (\"    2C\"): not an ASCII .frd of ccx");
  if (deck) use_deck_coordinates(x_of, *deck, path, deck_path);
  trim_to_run(series, info, path);
  return assemble(series, x_of, info, m_col >= 0, v_col >= 0, path);
}

namespace {

/// The keyword of a deck line ("*NODE, NSET=…" → "NODE"), upper case, no blanks.
std::string deck_keyword(const std::string& line) {
  std::string key =
      line.substr(1, line.find(',') == std::string::npos ? std::string::npos : line.find(',') - 1);
  key.erase(std::remove(key.begin(), key.end(), ' '), key.end());
  std::transform(key.begin(), key.end(), key.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return key;
}

}  // namespace

std::map<long, double> read_deck_nodes(std::istream& deck, const std::string& deck_path) {
  std::map<long, double> x_of;
  std::string line;
  long lineno = 0;
  bool in_nodes = false;
  while (next_line(deck, line, deck_path, lineno)) {
    if (line.rfind("**", 0) == 0) continue;
    const std::string where = fmt::format("{}:{}", deck_path, lineno);
    if (!line.empty() && line[0] == '*') {
      const std::string key = deck_keyword(line);
      if (key == "INCLUDE")
        throw bad(where, "*INCLUDE is not followed: give the nodes in the deck");
      in_nodes = key == "NODE";
      continue;
    }
    if (!in_nodes || line.find_first_not_of(" \t") == std::string::npos) continue;
    std::stringstream ss(line);
    std::string id, x;
    std::getline(ss, id, ',');
    std::getline(ss, x, ',');
    if (!x_of.emplace(node_id(id, where), detail::finite_number(x, where)).second)
      throw bad(where, fmt::format("node {} is defined twice", id));
  }
  if (x_of.empty()) throw bad(deck_path, "no *NODE lines in the deck");
  return x_of;
}

ExternalHistory read_calculix_dat(std::istream& in, const std::string& path, std::istream& deck,
                                  const std::string& deck_path, const CalculixRunInfo& info) {
  const auto x_of = read_deck_nodes(deck, deck_path);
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
        t = snapped_time(line.substr(at + 4), info.dt, where);
      }
      continue;
    }
    if (!in_disp) continue;
    std::stringstream ss(line);
    std::string id, vx, vy;
    ss >> id >> vx >> vy;
    series.add(t, node_id(id, where), 0, detail::finite_number(vy, where), where);
  }
  if (in.bad()) throw bad(path, "read error");
  trim_to_run(series, info, path);
  return assemble(series, x_of, info, false, false, path);
}

namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

/// Results older than their deck are another run's (the deck was rewritten).
void check_not_older(const std::string& path, const std::string& deck_path) {
  std::error_code ec1, ec2;
  const auto results = std::filesystem::last_write_time(path, ec1);
  const auto deck = std::filesystem::last_write_time(deck_path, ec2);
  if (!ec1 && !ec2 && results < deck)
    throw InputError(kFlag, fmt::format("'{}' is older than its deck '{}': the deck was "
                                        "written again after the run; run ccx again",
                                        path, deck_path));
}

}  // namespace

bool is_calculix_results(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".frd") return true;
  if (ext != ".dat") return false;
  std::ifstream in(path, std::ios::binary);  // a tbeam FE history may be named *.dat
  std::string head(32, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(std::max<std::streamsize>(in.gcount(), 0)));
  if (head.rfind("\xEF\xBB\xBF", 0) == 0) head.erase(0, 3);
  return head.rfind("# tbeam-fe-history", 0) != 0;
}

ExternalHistory read_calculix_results(const std::string& path, const CalculixRunInfo& info) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(kFlag, fmt::format("cannot open '{}'", path));
  const std::string deck_path = calculix_deck_path(path);
  std::ifstream deck(deck_path, std::ios::binary);
  if (lower_extension(path) == ".frd") {
    if (!deck) return read_calculix_frd(in, path, info);
    check_not_older(path, deck_path);
    const auto nodes = read_deck_nodes(deck, deck_path);
    return read_calculix_frd(in, path, info, &nodes, deck_path);
  }
  if (!deck)
    throw InputError(kFlag, fmt::format("cannot open the deck '{}': a .dat has no node "
                                        "coordinates, they are read from the deck's *NODE lines",
                                        deck_path));
  check_not_older(path, deck_path);
  return read_calculix_dat(in, path, deck, deck_path, info);
}

}  // namespace tbeam::compare
