// interop/src/calculix_text.cpp — the ccx readers' shared fields and series
// (calculix_text.hpp).
#include "calculix_text.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "tbeam/interop/calculix_format.hpp"
#include "text_input.hpp"

namespace tbeam::interop::detail {

InputError bad(const std::string& where, const std::string& what) {
  return InputError(kFlag, fmt::format("{}: {}", where, what));
}

std::pair<int, double> force_column(const std::string& c) {
  if (c.empty()) return {-1, 0.0};
  const double sign = c[0] == '-' ? -1.0 : 1.0;
  const std::string bare = (c[0] == '-' || c[0] == '+') ? c.substr(1) : c;
  const auto& names = kCalculixForceNames;
  const auto it = std::find(names.begin(), names.end(), bare);
  if (it != names.end()) return {static_cast<int>(it - names.begin()), sign};
  return {-1, 0.0};
}

std::string upper(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return s;
}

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

/// Fortran's E format without its E: a mantissa with a point (an optional
/// sign, digits, '.', digits; a digit on at least one side of the point),
/// then the exponent's sign and exactly three digits ("-1.231589-137",
/// ".123457+101"). The position of that sign, or npos for any other text.
std::size_t fortran_exponent_sign(const std::string& c) {
  const auto digits = [&c](std::size_t from, std::size_t to) {
    return from < to &&
           std::all_of(c.begin() + static_cast<long>(from), c.begin() + static_cast<long>(to),
                       [](unsigned char d) { return std::isdigit(d) != 0; });
  };
  if (c.size() < 6) return std::string::npos;  // ".1-100"
  const std::size_t sign = c.size() - 4, start = (c[0] == '-' || c[0] == '+') ? 1 : 0;
  const std::size_t point = c.find('.', start);
  if ((c[sign] != '-' && c[sign] != '+') || !digits(sign + 1, c.size()) ||
      point == std::string::npos || point >= sign)
    return std::string::npos;
  const bool before = point == start || digits(start, point),
             after = point + 1 == sign || digits(point + 1, sign);
  return before && after && sign - start > 1 ? sign : std::string::npos;
}

/// Every value of a ccx row as a finite number (detail::finite_row). Fortran
/// drops the E of a three-digit exponent ("1.234567-100"): that form alone is
/// given its E back; anything else is read as it is.
std::vector<double> ccx_values(std::vector<std::string> cells, const std::string& where,
                               int first_column) {
  for (auto& c : cells) {
    c = detail::trimmed(c);
    if (const auto sign = fortran_exponent_sign(c); sign != std::string::npos) c.insert(sign, "E");
  }
  return detail::finite_row(cells, where, first_column);
}

void NodalSeries::add(double t, long id, int q, double value, const std::string& where) {
  static constexpr const char* kNames[] = {"Phi", "M", "V"};  // as the gate names them
  auto& nodes = at[t];
  auto [it, fresh] = nodes.try_emplace(id);
  if (fresh && static_cast<double>(++entries) > kMaxCalculixEntries)
    throw bad(where, fmt::format("more than {:g} (time, node) results", kMaxCalculixEntries));
  const unsigned bit = 1u << q;
  if (it->second.set & bit)
    throw bad(where, fmt::format("node {} has a second {} at t = {} s (a result block written "
                                 "twice, or two outputs on one increment)",
                                 id, kNames[q], t));
  it->second.set |= bit;
  it->second.value[static_cast<std::size_t>(q)] = value;
}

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
  h.h = info.h;
  h.dt = info.dt;
  h.has_M = has_M;
  h.has_V = has_V;
  detail::fill_history(rows, path, h);
  return h;
}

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

}  // namespace tbeam::interop::detail
