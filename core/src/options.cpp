#include "tbeam/core/options.hpp"

#include <cstdlib>

#include "tbeam/core/output.hpp"

namespace tbeam {

std::string Interval::text() const {
  auto end = [](double x) {
    return std::isinf(x) ? std::string(x < 0 ? "-inf" : "inf") : option_number_text(x);
  };
  return fmt::format("{}{}, {}{}", lo_open ? "(" : "[", end(lo), end(hi), hi_open ? ")" : "]");
}

std::string quoted_list(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "\"" : ", \"") + n + "\"";
  return out;
}

std::string option_number_text(double x) {
  if (!std::isfinite(x) || x == 0.0) return format_exact(x);
  // The fewest significant digits that read back to x, as mantissa e exponent.
  std::string mantissa;
  int exponent = 0;
  for (int digits = 1; digits <= 17; ++digits) {
    const std::string s = fmt::format("{:.{}e}", x, digits - 1);
    if (std::strtod(s.c_str(), nullptr) != x) continue;
    const auto e = s.find('e');
    mantissa = s.substr(0, e);
    exponent = std::atoi(s.c_str() + e + 1);
    break;
  }
  // Plain decimals for people where they are short (0.001 … 99999).
  if (exponent >= -3 && exponent < 5) return format_exact(x);
  return fmt::format("{}e{}", mantissa, exponent);
}

}  // namespace tbeam
