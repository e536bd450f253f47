#include "tbeam/core/range.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "tbeam/core/error.hpp"

namespace tbeam {
namespace {

double parse_number(const std::string& s, const std::string& field, const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(value))
    throw InputError(field,
                     fmt::format("'{}' is not of the form FROM:TO:STEP with finite numbers", text));
  return value;
}

/// Decimal places of the shortest decimal that reads back as `x` ("0.05" → 2,
/// "1e-4" → 4, "20" → 0); 99 when it needs more than 15.
int decimals(double x) {
  for (int d = 0; d <= 15; ++d) {
    const double scale = std::pow(10.0, d);
    if (std::abs(x * scale) < 0x1p52 && std::round(x * scale) / scale == x) return d;
  }
  return 99;
}

}  // namespace

std::vector<double> parse_range(const std::string& text, const std::string& field,
                                double max_points) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t pos; (pos = text.find(':', start)) != std::string::npos; start = pos + 1)
    parts.push_back(text.substr(start, pos - start));
  parts.push_back(text.substr(start));
  if (parts.size() == 1) return {parse_number(parts[0], field, text)};
  if (parts.size() != 3)
    throw InputError(field, fmt::format("'{}' is not of the form FROM:TO:STEP", text));
  const double from = parse_number(parts[0], field, text);
  const double to = parse_number(parts[1], field, text);
  const double step = parse_number(parts[2], field, text);
  if (!(step > 0.0)) throw InputError(field, fmt::format("STEP must be > 0 in '{}'", text));
  if (to < from) throw InputError(field, fmt::format("TO must be >= FROM in '{}'", text));
  const double span = to - from;
  if (!std::isfinite(span)) throw InputError(field, fmt::format("'{}': TO - FROM overflows", text));
  const double count = std::floor(span / step + 1e-9);
  if (!(count + 1 <= max_points))
    throw InputError(
        field, fmt::format("'{}' has {:.0f} points, more than the {:.0f} this command "
                           "allows (allowed STEP >= {:.9g})",
                           text, count + 1, max_points, span / std::max(max_points - 1, 1.0)));
  return decimal_grid(from, to, step);
}

std::vector<double> decimal_grid(double from, double to, double step) {
  const auto n = static_cast<std::size_t>(std::floor((to - from) / step + 1e-9)) + 1;
  std::vector<double> out;
  out.reserve(n);
  // from + k·step carries the binary error of step (−20 + 323·0.1 = 12.300000000000004):
  // snap each value to the decimals of from, to and step, when that is exact enough.
  const int d = std::max({decimals(from), decimals(to), decimals(step)});
  const double scale = std::pow(10.0, d);
  for (std::size_t k = 0; k < n; ++k) {
    const double x = from + static_cast<double>(k) * step;
    const double snapped = std::round(x * scale) / scale;
    const bool usable =
        d <= 15 && std::abs(x * scale) < 0x1p52 && std::abs(snapped - x) <= 1e-9 * step;
    out.push_back(usable ? snapped : x);
  }
  return out;
}

std::vector<double> parse_value_list(const std::string& text, const std::string& field,
                                     double max_points) {
  std::vector<double> values;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) {
    const auto r = parse_range(item, field, max_points);
    values.insert(values.end(), r.begin(), r.end());
  }
  return values;
}

}  // namespace tbeam
