// interop/src/history_arrays.cpp — an in-memory history checked by the CSV
// reader's rules and built by the same code (history_arrays.hpp).
#include "tbeam/interop/history_arrays.hpp"

#include <fmt/format.h>

#include <cmath>

#include "tbeam/core/error.hpp"
#include "text_input.hpp"

namespace tbeam::interop {
namespace {

/// `column` of `origin`: as long as t (or empty where `optional`), every value finite.
void check_column(const std::vector<double>& c, std::size_t rows, bool optional,
                  const std::string& origin, const char* column) {
  const std::string key = origin + "." + column;
  if (c.empty() && optional) return;
  if (c.size() != rows)
    throw InputError(key,
                     fmt::format("{} values, t has {}: one per (time, node) row", c.size(), rows));
  for (std::size_t i = 0; i < c.size(); ++i)
    if (!std::isfinite(c[i]))
      throw InputError(key, fmt::format("row {} is {}: every value must be finite", i, c[i]));
}

/// A stated resolution (h or dt): NaN (not stated) or > 0 and finite.
void check_stated(double value, const std::string& origin, const char* name) {
  if (std::isnan(value)) return;
  if (!(value > 0) || !std::isfinite(value))
    throw InputError(origin + "." + name,
                     fmt::format("{} is out of range: allowed (0, inf)", value));
}

}  // namespace

ExternalHistory history_from_arrays(const HistoryArrays& a, const std::string& origin) {
  if (!std::isfinite(a.x_start))
    throw InputError(
        origin + "." + kFeHistoryStartKey,
        fmt::format("{}: the load's position at t = 0 [m] must be given, finite", a.x_start));
  const std::size_t rows = a.t.size();
  if (rows == 0) throw InputError(origin + ".t", "no rows: at least one time and node");
  if (static_cast<double>(rows) > static_cast<double>(kMaxExternalRows))
    throw InputError(origin + ".t", fmt::format("{} rows, more than {:g}", rows,
                                                static_cast<double>(kMaxExternalRows)));
  check_column(a.t, rows, false, origin, "t");
  check_column(a.x, rows, false, origin, "x");
  check_column(a.w, rows, false, origin, "w");
  check_column(a.theta, rows, true, origin, "theta");
  check_column(a.M, rows, true, origin, "M");
  check_column(a.V, rows, true, origin, "V");
  check_stated(a.h, origin, kFeHistoryElementSizeKey);
  check_stated(a.dt, origin, kFeHistoryTimeStepKey);
  ExternalHistory h;
  h.x_start = a.x_start;
  h.h = a.h;
  h.dt = a.dt;
  h.has_theta = !a.theta.empty();
  h.has_M = !a.M.empty();
  h.has_V = !a.V.empty();
  detail::Rows by_time;
  const auto at = [](const std::vector<double>& c, std::size_t i) {
    return c.empty() ? 0.0 : c[i];
  };
  for (std::size_t i = 0; i < rows; ++i)
    by_time[a.t[i]].push_back({a.x[i], a.w[i], at(a.theta, i), at(a.M, i), at(a.V, i)});
  detail::fill_history(by_time, origin, h, origin + ".x");
  return h;
}

}  // namespace tbeam::interop
