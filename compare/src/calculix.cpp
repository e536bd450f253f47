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
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tbeam/core/error.hpp"
#include "tbeam/core/input.hpp"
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
  // Strict: a NUL byte and what follows it are not ignored (core/json.hpp).
  const nlohmann::json j = parse_json_text(text, kFlag, path);
  if (!j.is_object()) throw bad(path, "not a JSON object");
  if (!j.contains("format") || j["format"] != kRunFormat)
    throw bad(path, fmt::format("\"format\" must be \"{}\"", kRunFormat));
  if (!j.contains("version") || j["version"] != 1)
    throw bad(path, "\"version\" must be 1, the one this tbeam reads");
  static const std::vector<std::string> kFields = {"format",    "version",       "x_start", "dt",
                                                   "t_min",     "t_end",         "v",       "omega",
                                                   "output_dt", "section_forces"};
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
  info.output_dt = finite_field(j, "output_dt", path, false);
  if (!std::isnan(info.output_dt)) {
    const double stride = info.output_dt / info.dt;
    if (!(stride >= 1.0 - 1e-9 && std::abs(stride - std::round(stride)) <= 1e-9 * stride))
      throw bad(path, fmt::format("\"output_dt\" = {} s must be a whole number of increments "
                                  "dt = {} s",
                                  info.output_dt, info.dt));
  }
  if (j.contains("section_forces")) {
    if (!j["section_forces"].is_object()) throw bad(path, "\"section_forces\" must be an object");
    info.M_component = component(j["section_forces"], "M", path);
    info.V_component = component(j["section_forces"], "V", path);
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
  j["version"] = 1;
  j["x_start"] = info.x_start;
  j["dt"] = info.dt;
  if (!std::isnan(info.t_min)) j["t_min"] = info.t_min;
  if (!std::isnan(info.t_end)) j["t_end"] = info.t_end;
  if (!std::isnan(info.v)) j["v"] = info.v;
  if (!std::isnan(info.omega)) j["omega"] = info.omega;
  if (!std::isnan(info.output_dt)) j["output_dt"] = info.output_dt;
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

std::string at_line(const std::string& path, long lineno) {
  return fmt::format("{}:{}", path, lineno);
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

/// A whole non-negative number (a node id, a count), nothing else.
long whole_number(const std::string& field, const std::string& where, const char* what) {
  const std::string f = detail::trimmed(field);
  if (f.empty() || f.size() > 10 || f.find_first_not_of("0123456789") != std::string::npos)
    throw bad(where, fmt::format("'{}' is not {} (a whole number)", field, what));
  return std::stol(f);
}

long node_id(const std::string& field, const std::string& where) {
  return whole_number(field, where, "a node id");
}

/// Every value of a ccx row as a finite number (detail::finite_row). Fortran
/// drops the E of a three-digit exponent ("1.234567-100"): put it back.
std::vector<double> ccx_values(std::vector<std::string> cells, const std::string& where,
                               int first_column) {
  for (auto& c : cells) {
    c = detail::trimmed(c);
    const auto sign = c.find_last_of("+-");
    if (c.find_first_of("eE") == std::string::npos && sign != std::string::npos && sign > 0 &&
        std::isdigit(static_cast<unsigned char>(c[sign - 1])))
      c.insert(sign, "E");
  }
  return detail::finite_row(cells, where, first_column);
}

/// Values per (time, node id): w, M, V, each given at most once; the line of
/// each time's first block read.
struct NodalSeries {
  struct Entry {
    std::array<double, 3> value{};
    unsigned set = 0;  ///< bit q: quantity q given
  };
  std::map<double, std::map<long, Entry>> at;
  std::map<double, long> first_line;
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

/// A row's node must be one of the nodes every block lists (`expected`,
/// sorted; `set` names them).
void check_listed(long id, const std::vector<long>& expected, const std::string& where,
                  const std::string& set) {
  if (!std::binary_search(expected.begin(), expected.end(), id))
    throw bad(where, fmt::format("node {} is not one of {}", id, set));
}

/// A result block's nodes (`ids`, in file order) must be exactly `expected`
/// (sorted), each once; `block` is the block's header line.
void check_block_nodes(std::vector<long> ids, const std::vector<long>& expected,
                       const std::string& block, const std::string& set) {
  std::sort(ids.begin(), ids.end());
  const auto twice = std::adjacent_find(ids.begin(), ids.end());
  if (twice != ids.end())
    throw bad(block, fmt::format("node {} is listed twice in this block", *twice));
  if (ids == expected) return;
  auto e = expected.begin();
  for (auto i = ids.begin(); e != expected.end() && i != ids.end() && *e == *i; ++e, ++i) {
  }
  throw bad(block, fmt::format("this block lists {} nodes, {} has {}: node {} is missing (every "
                               "node at every time)",
                               ids.size(), set, expected.size(),
                               e != expected.end() ? *e : expected.back()));
}

/// The times read must be every output time of the run: each spacing the run
/// information's output_dt, or without it the first spacing (whole increments
/// dt: the times are snapped); the first no more than one spacing after t_min.
void check_time_set(const std::map<double, long>& first_line, const CalculixRunInfo& info,
                    const std::string& path) {
  if (first_line.empty()) return;
  const auto increments = [&](double a, double b) { return std::llround((b - a) / info.dt); };
  const bool given = !std::isnan(info.output_dt);
  long long stride = given ? std::llround(info.output_dt / info.dt) : 0;
  const std::string rule =
      given ? fmt::format("the run information's output_dt = {} s", info.output_dt)
            : "as the first two times: the run information gives no output_dt";
  for (auto b = std::next(first_line.begin()); b != first_line.end(); ++b) {
    const auto a = std::prev(b);
    const long long step = increments(a->first, b->first);
    if (stride == 0) stride = step;
    if (step == stride) continue;
    const double out = static_cast<double>(stride) * info.dt;
    throw bad(at_line(path, b->second),
              step > stride && step % stride == 0
                  ? fmt::format("t = {} s follows t = {} s ({}): {} output time(s) every {} s "
                                "missing between them ({})",
                                b->first, a->first, at_line(path, a->second), step / stride - 1,
                                out, rule)
                  : fmt::format("t = {} s follows t = {} s ({}) after {} s, not the output "
                                "interval {} s ({}): a time missing or irregular output",
                                b->first, a->first, at_line(path, a->second),
                                static_cast<double>(step) * info.dt, out, rule));
  }
  const auto first = first_line.begin();
  if (!std::isnan(info.t_min) && stride > 0 && increments(info.t_min, first->first) > stride)
    throw bad(at_line(path, first->second),
              fmt::format("the results begin at t = {} s, more than one output interval ({} s) "
                          "after the run information's t_min = {} s: the first output times "
                          "of the sampling are missing",
                          first->first, static_cast<double>(stride) * info.dt, info.t_min));
}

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

/// ".frd" fixed-width data row: " -1", the id (I10), then exactly `values`
/// E12.5 values.
struct FrdRow {
  long id;
  std::vector<double> value;
};

FrdRow frd_row(const std::string& line, std::size_t values, const std::string& where) {
  if (line.size() != 13 + 12 * values)
    throw bad(where, fmt::format("a data row of this block is \" -1\", a 10-character node id and "
                                 "{} values of 12 characters ({} characters); this line has {}",
                                 values, 13 + 12 * values, line.size()));
  std::vector<std::string> cells;
  for (std::size_t k = 0; k < values; ++k) cells.push_back(line.substr(13 + 12 * k, 12));
  return {node_id(line.substr(3, 10), where), ccx_values(cells, where, 2)};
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
  if (static_cast<double>(x_of.size()) >= kMaxCalculixEntries)
    throw bad(where, fmt::format("more than {:g} nodes", kMaxCalculixEntries));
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

/// One block of a .frd: the node block ("    2C"), the element block
/// ("    3C"), or a result block ("  100C" header, " -4" name, " -5"
/// components, " -1" rows, " -3" end). `count` is the rows its header declares.
struct FrdBlock {
  enum class Kind { none, nodes, elements, header, disp, forces, other } kind = Kind::none;
  long header_line = 0, count = 0, rows = 0;
  std::vector<long> ids;  ///< the rows' nodes (blocks read)
};

}  // namespace

ExternalHistory read_calculix_frd(std::istream& in, const std::string& path,
                                  const CalculixRunInfo& info, const std::map<long, double>* deck,
                                  const std::string& deck_path,
                                  const std::vector<long>* output_set) {
  using Kind = FrdBlock::Kind;
  std::map<long, double> x_of;
  NodalSeries series;
  const auto [m_col, m_sign] = force_column(info.M_component);
  const auto [v_col, v_sign] = force_column(info.V_component);
  const bool forces = m_col >= 0 || v_col >= 0;
  std::string line;
  long lineno = 0, node_blocks = 0;
  double t = std::numeric_limits<double>::quiet_NaN();
  FrdBlock b;
  // The deck's output set, else the first block read's: every block read lists them.
  std::vector<long> result_nodes = output_set ? *output_set : std::vector<long>();
  std::string result_set =
      output_set ? fmt::format("the output set of {}'s *NODE FILE", deck_path) : std::string();
  const auto declared = [&](std::size_t at, const std::string& where) {
    if (line.size() < at + 12) throw bad(where, "a block header without its count (I12)");
    return whole_number(line.substr(at, 12), where, "a count");
  };
  while (next_line(in, line, path, lineno)) {
    const std::string where = at_line(path, lineno);
    const std::string opened = at_line(path, b.header_line);
    if (b.kind == Kind::header) {  // "  100C" is followed by its " -4"
      if (line.rfind(" -4", 0) != 0)
        throw bad(where, fmt::format("expected the \" -4\" line of the result block opened at {}",
                                     opened));
      const std::string name = line.size() > 5 ? line.substr(5, 8) : "";
      b.kind = name.rfind("DISP", 0) == 0               ? Kind::disp
               : name.rfind("STRESS", 0) == 0 && forces ? Kind::forces
                                                        : Kind::other;
      continue;
    }
    if (b.kind != Kind::none) {
      const bool result = b.kind == Kind::disp || b.kind == Kind::forces || b.kind == Kind::other;
      if (line.rfind(" -3", 0) == 0 && detail::trimmed(line) == "-3") {
        if (b.kind == Kind::disp || b.kind == Kind::forces) {
          if (b.ids.empty()) throw bad(opened, "a result block without rows");
          if (result_nodes.empty()) {
            result_nodes = b.ids;
            std::sort(result_nodes.begin(), result_nodes.end());
            result_set = fmt::format("the first result block read ({})", opened);
          }
          check_block_nodes(b.ids, result_nodes, opened, result_set);
        }
        if (b.rows != b.count)
          throw bad(where, fmt::format("the block opened at {} has {} rows, its header declares "
                                       "{} (every node at every time)",
                                       opened, b.rows, b.count));
        b = FrdBlock{};
      } else if (line.rfind(" -5", 0) == 0 && result && b.rows == 0) {
        // a component line before the rows
      } else if (line.rfind(" -2", 0) == 0 && (b.kind == Kind::elements || b.kind == Kind::other)) {
        // an element's nodes, a continuation of a row not read
      } else if (line.rfind(" -1", 0) == 0) {
        if (static_cast<double>(++b.rows) > kMaxCalculixEntries)
          throw bad(where, fmt::format("more than {:g} rows in one block", kMaxCalculixEntries));
        if (b.kind == Kind::nodes) {
          add_frd_node(x_of, frd_row(line, 3, where), where);
        } else if (b.kind == Kind::disp || b.kind == Kind::forces) {
          const FrdRow r = frd_row(line, b.kind == Kind::disp ? 3 : kForceNames.size(), where);
          if (!x_of.count(r.id))
            throw bad(where, fmt::format("node {} is not in the node block", r.id));
          if (!result_nodes.empty()) check_listed(r.id, result_nodes, where, result_set);
          b.ids.push_back(r.id);
          series.first_line.emplace(t, b.header_line);
          if (b.kind == Kind::disp) {
            series.add(t, r.id, 0, r.value[1], where);
          } else {
            if (m_col >= 0)
              series.add(t, r.id, 1, m_sign * r.value[static_cast<std::size_t>(m_col)], where);
            if (v_col >= 0)
              series.add(t, r.id, 2, v_sign * r.value[static_cast<std::size_t>(v_col)], where);
          }
        }
      } else {
        throw bad(where,
                  fmt::format("neither a data row (\" -1\"){} nor the \" -3\" end of the "
                              "block opened at {}",
                              result ? ", a \" -5\" component line before the rows" : "", opened));
      }
      continue;
    }
    if (line.rfind("    2C", 0) == 0) {
      if (++node_blocks > 1) throw bad(where, "a second node block (one mesh per file)");
      b = {Kind::nodes, lineno, declared(24, where), 0, {}};
    } else if (line.rfind("    3C", 0) == 0) {
      b = {Kind::elements, lineno, declared(24, where), 0, {}};
    } else if (line.rfind("  100C", 0) == 0) {
      if (line.size() < 24) throw bad(where, "a result header without a time");
      t = snapped_time(line.substr(12, 12), info.dt, where);
      b = {Kind::header, lineno, declared(24, where), 0, {}};
    } else if (line.rfind(" -", 0) == 0) {
      throw bad(where,
                "a data or framing line outside any block (a block's header line is "
                "missing or corrupt)");
    }
  }
  if (in.bad()) throw bad(path, "read error");
  if (b.kind != Kind::none)
    throw bad(path, fmt::format("the file ends inside the block opened at {} (no \" -3\")",
                                at_line(path, b.header_line)));
  if (x_of.empty()) throw bad(path, "no node block (\"    2C\"): not an ASCII .frd of ccx");
  if (deck) use_deck_coordinates(x_of, *deck, path, deck_path);
  check_time_set(series.first_line, info, path);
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

std::string upper(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return s;
}

/// A keyword line's parameters after the keyword ("NSET=NOUT", "GENERATE"),
/// upper case, without blanks: name → value ("" for a flag).
std::map<std::string, std::string> deck_parameters(const std::string& line) {
  std::map<std::string, std::string> p;
  std::stringstream ss(line);
  std::string item;
  std::getline(ss, item, ',');  // the keyword
  while (std::getline(ss, item, ',')) {
    item.erase(
        std::remove_if(item.begin(), item.end(), [](unsigned char c) { return std::isspace(c); }),
        item.end());
    const auto eq = item.find('=');
    p[upper(item.substr(0, eq))] = eq == std::string::npos ? "" : upper(item.substr(eq + 1));
  }
  return p;
}

/// What a deck's node sets are made of (*NODE, NSET=; *NSET, NSET= with ids,
/// earlier sets' names, or GENERATE ranges first, last[, step]).
struct SetItem {
  long first = 0, last = 0, step = 1;
  std::string set;  ///< another set's name, instead of a range
  long line = 0;
};

struct Deck {
  std::map<long, double> x_of;
  std::map<std::string, std::vector<SetItem>> sets;
  std::string node_file_set;  ///< NSET= of the *NODE FILE line: the nodes a .frd lists
};

Deck read_deck(std::istream& deck, const std::string& deck_path) {
  Deck d;
  std::string line;
  long lineno = 0, items = 0;
  enum class In { other, nodes, nset, generate } state = In::other;
  std::vector<SetItem>* set = nullptr;
  const auto add = [&](SetItem item, const std::string& where) {
    if (static_cast<double>(++items) > kMaxCalculixEntries)
      throw bad(where, fmt::format("more than {:g} node-set entries", kMaxCalculixEntries));
    item.line = lineno;
    set->push_back(std::move(item));
  };
  while (next_line(deck, line, deck_path, lineno)) {
    if (line.rfind("**", 0) == 0) continue;
    const std::string where = at_line(deck_path, lineno);
    if (!line.empty() && line[0] == '*') {
      const std::string key = deck_keyword(line);
      if (key == "INCLUDE")
        throw bad(where, "*INCLUDE is not followed: give the nodes in the deck");
      const auto p = deck_parameters(line);
      const auto name = p.find("NSET");
      if (key == "NODEFILE" && name != p.end()) d.node_file_set = name->second;
      state = In::other;
      if (key == "NODE" || key == "NSET") {
        state = key == "NODE" ? In::nodes : p.count("GENERATE") ? In::generate : In::nset;
        set = name == p.end() || name->second.empty() ? nullptr : &d.sets[name->second];
        if (key == "NSET" && !set) throw bad(where, "*NSET without NSET=<name>");
      }
      continue;
    }
    if (state == In::other || line.find_first_not_of(" \t") == std::string::npos) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(detail::trimmed(cell));
    if (!cells.empty() && cells.back().empty()) cells.pop_back();  // a trailing comma
    if (state == In::nodes) {
      if (cells.size() < 2) throw bad(where, "a *NODE line is 'id, x[, y, z]'");
      const long id = node_id(cells[0], where);
      if (static_cast<double>(d.x_of.size()) >= kMaxCalculixEntries)
        throw bad(where, fmt::format("more than {:g} nodes", kMaxCalculixEntries));
      if (!d.x_of.emplace(id, detail::finite_number(cells[1], where)).second)
        throw bad(where, fmt::format("node {} is defined twice", id));
      if (set) add({id, id, 1, "", 0}, where);
    } else if (state == In::generate) {
      if (cells.size() != 2 && cells.size() != 3)
        throw bad(where, "a *NSET, GENERATE line is 'first, last[, step]'");
      SetItem r{node_id(cells[0], where), node_id(cells[1], where),
                cells.size() == 3 ? node_id(cells[2], where) : 1, "", 0};
      if (r.last < r.first || r.step < 1)
        throw bad(where, "a *NSET, GENERATE range needs first <= last and step >= 1");
      add(r, where);
    } else {
      for (const auto& c : cells) {
        if (!c.empty() && std::isalpha(static_cast<unsigned char>(c[0]))) {
          add({0, 0, 1, upper(c), 0}, where);
        } else {
          const long id = node_id(c, where);
          add({id, id, 1, "", 0}, where);
        }
      }
    }
  }
  if (d.x_of.empty()) throw bad(deck_path, "no *NODE lines in the deck");
  return d;
}

/// The deck's nodes of set `name`, sorted, each once (ids of no *NODE left
/// out). Bounded: kMaxCalculixEntries ids visited, sets nested 32 deep.
void collect_set(const Deck& d, const std::string& name, const std::string& deck_path,
                 std::vector<long>& out, long& visited, int depth) {
  const auto it = d.sets.find(name);
  if (it == d.sets.end())
    throw bad(deck_path, fmt::format("the node set {} is not defined in the deck", name));
  if (depth > 32) throw bad(deck_path, fmt::format("node set {} nested deeper than 32", name));
  for (const auto& item : it->second) {
    // Every item counts, a set reference too: sets that name each other
    // twice over would otherwise visit 2^depth items at no cost.
    if (static_cast<double>(++visited) > kMaxCalculixEntries)
      throw bad(deck_path,
                fmt::format("node set {} has more than {:g} entries", name, kMaxCalculixEntries));
    if (!item.set.empty()) {
      collect_set(d, item.set, at_line(deck_path, item.line), out, visited, depth + 1);
      continue;
    }
    for (auto n = d.x_of.lower_bound(item.first); n != d.x_of.end() && n->first <= item.last; ++n) {
      if (static_cast<double>(++visited) > kMaxCalculixEntries)
        throw bad(deck_path,
                  fmt::format("node set {} has more than {:g} entries", name, kMaxCalculixEntries));
      if ((n->first - item.first) % item.step == 0) out.push_back(n->first);
    }
  }
}

std::vector<long> set_nodes(const Deck& d, const std::string& name, const std::string& deck_path) {
  std::vector<long> ids;
  long visited = 0;
  collect_set(d, name, deck_path, ids, visited, 0);
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  if (ids.empty())
    throw bad(deck_path, fmt::format("the node set {} has no nodes of the deck", name));
  return ids;
}

}  // namespace

std::map<long, double> read_deck_nodes(std::istream& deck, const std::string& deck_path) {
  return read_deck(deck, deck_path).x_of;
}

ExternalHistory read_calculix_dat(std::istream& in, const std::string& path, std::istream& deck,
                                  const std::string& deck_path, const CalculixRunInfo& info) {
  const Deck d = read_deck(deck, deck_path);
  std::map<std::string, std::vector<long>> set_cache;
  NodalSeries series;
  std::string line;
  long lineno = 0, header_line = 0;
  double t = std::numeric_limits<double>::quiet_NaN();
  // ccx's layout: a header, a blank line, the rows, a blank line.
  enum class In { start, disp_head, disp_rows, after, other } state = In::start;
  const std::vector<long>* expected = nullptr;
  std::string set;
  std::vector<long> ids;
  const auto end_block = [&] {
    check_block_nodes(ids, *expected, at_line(path, header_line), set);
    ids.clear();
  };
  while (next_line(in, line, path, lineno)) {
    const std::string where = at_line(path, lineno);
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos) {
      if (state == In::disp_rows) end_block(), state = In::after;
      continue;
    }
    const bool header = std::isalpha(static_cast<unsigned char>(line[first]));
    if (header && state != In::disp_rows) {
      if (state == In::disp_head) end_block();  // a displacement block without rows
      state = In::other;
      if (line.compare(first, 13, "displacements") != 0) continue;
      const auto at = line.rfind(" and time");
      const auto s = line.find(" for set ");
      if (at == std::string::npos || s == std::string::npos || s > at)
        throw bad(where, "a displacement header without 'for set NAME and time T'");
      t = snapped_time(line.substr(at + 9), info.dt, where);
      const std::string name = upper(detail::trimmed(line.substr(s + 9, at - s - 9)));
      auto cached = set_cache.find(name);
      if (cached == set_cache.end())
        cached = set_cache.emplace(name, set_nodes(d, name, deck_path)).first;
      expected = &cached->second;
      set = fmt::format("the deck's set {}", name);
      header_line = lineno;
      state = In::disp_head;
      continue;
    }
    if (state == In::other) continue;
    if (state == In::start || state == In::after)
      throw bad(where, "a line outside any block (a block is a header, a blank line, its rows)");
    const auto cells = detail::blank_fields(line);
    if (cells.size() != 4)
      throw bad(where, fmt::format("expected a displacement row 'id vx vy vz' (4 fields; a block "
                                   "ends with a blank line), found {} field(s)",
                                   cells.size()));
    const long id = node_id(cells[0], where);
    const auto v = ccx_values({cells.begin() + 1, cells.end()}, where, 2);
    check_listed(id, *expected, where, set);
    ids.push_back(id);
    series.first_line.emplace(t, header_line);
    series.add(t, id, 0, v[1], where);
    state = In::disp_rows;
  }
  if (in.bad()) throw bad(path, "read error");
  if (state == In::disp_head || state == In::disp_rows) end_block();
  check_time_set(series.first_line, info, path);
  trim_to_run(series, info, path);
  return assemble(series, d.x_of, info, false, false, path);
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
  std::error_code ec;  // a pipe is not read twice: it is read as a tbeam history
  const auto type = std::filesystem::status(path, ec).type();
  if (type != std::filesystem::file_type::regular && type != std::filesystem::file_type::not_found)
    return false;
  std::ifstream in(path, std::ios::binary);  // a tbeam FE history may be named *.dat
  std::string head(32, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(std::max<std::streamsize>(in.gcount(), 0)));
  if (head.rfind("\xEF\xBB\xBF", 0) == 0) head.erase(0, 3);
  return head.rfind("# tbeam-fe-history", 0) != 0;
}

ExternalHistory read_calculix_results(const std::string& path, const CalculixRunInfo& info) {
  // Regular files only: their dates are compared, and a FIFO is never waited on.
  InputFile results(path, kFlag, true);
  std::istream& in = results.stream();
  const std::string deck_path = calculix_deck_path(path);
  std::error_code ec;
  const bool has_deck = std::filesystem::exists(deck_path, ec);
  const auto deck = has_deck ? std::make_unique<InputFile>(deck_path, kFlag, true) : nullptr;
  if (lower_extension(path) == ".frd") {
    if (!deck) return read_calculix_frd(in, path, info);
    check_not_older(path, deck_path);
    const Deck d = read_deck(deck->stream(), deck_path);
    // The .frd must list exactly the nodes the deck asked for (a node taken
    // out of every block is otherwise a smaller, self-consistent mesh).
    const auto output =
        d.node_file_set.empty() ? std::vector<long>() : set_nodes(d, d.node_file_set, deck_path);
    return read_calculix_frd(in, path, info, &d.x_of, deck_path,
                             output.empty() ? nullptr : &output);
  }
  if (!deck)
    throw InputError(kFlag, fmt::format("cannot open the deck '{}': a .dat has no node "
                                        "coordinates, they are read from the deck's *NODE lines",
                                        deck_path));
  check_not_older(path, deck_path);
  return read_calculix_dat(in, path, deck->stream(), deck_path, info);
}

}  // namespace tbeam::compare
