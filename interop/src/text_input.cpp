#include "text_input.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "tbeam/core/error.hpp"

namespace tbeam::interop::detail {

bool bounded_getline(std::istream& in, std::string& line, const std::string& path, long lineno) {
  line.clear();
  int c;
  while ((c = in.get()) != EOF) {
    if (c == '\n') return true;
    line.push_back(static_cast<char>(c));
    if (line.size() > kMaxLine)
      throw InputError("--fe-results",
                       fmt::format("{}:{}: line longer than {} bytes", path, lineno, kMaxLine));
  }
  return !line.empty();
}

std::string trimmed(const std::string& s) {
  const std::size_t b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

double finite_number(const std::string& cell, const std::string& where) {
  const std::string c = trimmed(cell);
  char* end = nullptr;
  const double v = std::strtod(c.c_str(), &end);
  const bool decimal = c.find_first_not_of("0123456789+-.eE") == std::string::npos;
  if (c.empty() || !decimal || end != c.c_str() + c.size() || !std::isfinite(v))
    throw InputError("--fe-results", fmt::format("{}: '{}' is not a finite number", where, cell));
  return v;
}

std::vector<double> finite_row(const std::vector<std::string>& cells, const std::string& where,
                               int first_column) {
  std::vector<double> v;
  v.reserve(cells.size());
  for (const auto& c : cells)
    v.push_back(finite_number(
        c, fmt::format("{}: column {}", where, first_column + static_cast<int>(v.size()))));
  return v;
}

std::vector<std::string> blank_fields(const std::string& line) {
  std::vector<std::string> f;
  std::size_t b = 0;
  while ((b = line.find_first_not_of(" \t", b)) != std::string::npos) {
    const std::size_t e = std::min(line.find_first_of(" \t", b), line.size());
    f.push_back(line.substr(b, e - b));
    b = e;
  }
  return f;
}

void fill_history(Rows& rows, const std::string& path, ExternalHistory& h, const std::string& key) {
  for (auto& [t, r] : rows) {
    std::sort(r.begin(), r.end(), [](const auto& a, const auto& b) { return a[0] < b[0]; });
    for (std::size_t i = 1; i < r.size(); ++i)
      if (r[i][0] == r[i - 1][0])
        throw InputError(
            key, fmt::format("{}: node x = {} m appears twice at t = {} s", path, r[i][0], t));
    h.times.push_back(t);
    std::vector<double> x, w, th, m, v;
    for (const auto& e : r)
      x.push_back(e[0]), w.push_back(e[1]), th.push_back(e[2]), m.push_back(e[3]),
          v.push_back(e[4]);
    h.x.push_back(std::move(x));
    h.w.push_back(std::move(w));
    h.theta.push_back(std::move(th));
    h.M.push_back(std::move(m));
    h.V.push_back(std::move(v));
  }
}

}  // namespace tbeam::interop::detail
