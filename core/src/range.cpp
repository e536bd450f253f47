#include "tbeam/core/range.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>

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

}  // namespace

std::vector<double> parse_range(const std::string& text, const std::string& field) {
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
  const double count = std::floor((to - from) / step + 1e-9);
  constexpr double kMaxPoints = 1e7;
  if (count + 1 > kMaxPoints)
    throw InputError(field, fmt::format("'{}' has more than {} points", text, kMaxPoints));
  std::vector<double> out;
  const auto n = static_cast<std::size_t>(count) + 1;
  out.reserve(n);
  for (std::size_t k = 0; k < n; ++k) out.push_back(from + static_cast<double>(k) * step);
  return out;
}

}  // namespace tbeam
