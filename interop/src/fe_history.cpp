// interop/src/fe_history.cpp — the tbeam FE-history CSV, read and written
// (fe_history.hpp).
#include "tbeam/interop/fe_history.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <istream>
#include <map>
#include <ostream>
#include <sstream>

#include "tbeam/core/error.hpp"
#include "tbeam/core/input.hpp"
#include "tbeam/core/output.hpp"
#include "text_input.hpp"

namespace tbeam::interop {

using detail::bounded_getline;
using detail::fill_history;
using detail::finite_number;
using detail::Rows;

ExternalHistory read_external_history(const std::string& path) {
  InputFile file(path, "--fe-results");  // never waits on a FIFO (core/input.hpp)
  return read_external_history(file.stream(), path);
}

namespace {

constexpr const char* kFlag = "--fe-results";
enum Column { kT, kX, kW, kTheta, kM, kV };  // kFeHistoryColumns' order

std::string version_line() {
  return fmt::format("{} {}", kFeHistoryMagic, kFeHistoryVersion);
}

/// The version line, required first: kFeHistoryMagic and the version exactly.
void check_version_line(const std::string& line, const std::string& where) {
  const std::string magic = kFeHistoryMagic;
  if (line.rfind(magic, 0) != 0)
    throw InputError(kFlag, fmt::format("{}: the first line must be '{}' (the format's version "
                                        "line)",
                                        where, version_line()));
  std::string version = line.substr(magic.size());
  version.erase(0, version.find_first_not_of(" \t"));
  version.erase(version.find_last_not_of(" \t") + 1);
  if (version != std::to_string(kFeHistoryVersion))
    throw InputError(kFlag, fmt::format("{}: format version '{}' is not {}, the one this tbeam "
                                        "reads",
                                        where, version, kFeHistoryVersion));
}

using Columns = std::array<int, kFeHistoryColumns.size()>;  ///< cell index per column, −1: absent

/// The header row: t, x, w and optionally theta, M, V, each once, nothing else.
Columns header_columns(const std::vector<std::string>& cells, const std::string& where) {
  Columns c;
  c.fill(-1);
  const auto& n = kFeHistoryColumns;
  for (int k = 0; k < static_cast<int>(cells.size()); ++k) {
    const auto it = std::find(n.begin(), n.end(), cells[static_cast<std::size_t>(k)]);
    int* col = it == n.end() ? nullptr : &c[static_cast<std::size_t>(it - n.begin())];
    if (!col || *col >= 0)
      throw InputError(
          kFlag, fmt::format("{}: header column '{}' is {}; the columns are {}, {}, "
                             "{} and optionally {}, {}, {}, each once",
                             where, cells[static_cast<std::size_t>(k)],
                             col ? "given twice" : "unknown", n[0], n[1], n[2], n[3], n[4], n[5]));
    *col = k;
  }
  if (c[kT] < 0 || c[kX] < 0 || c[kW] < 0)
    throw InputError(kFlag, fmt::format("{}: header must name columns {}, {}, {} ({} optional)",
                                        where, n[0], n[1], n[2], n[3]));
  return c;
}

}  // namespace

namespace {

/// The reader's state over the file's lines, one method per kind of line.
struct Reader {
  explicit Reader(const std::string& p) : path(p) {}
  const std::string& path;
  ExternalHistory h;
  bool have_version = false, have_start = false, have_header = false;
  Columns col{};
  std::size_t header_cells = 0;
  long count = 0;
  Rows rows;

  bool have_h = false, have_dt = false;

  void comment(const std::string& line, const std::string& where) {
    if (stated(line, kFeHistoryElementSizeKey, have_h, h.h, where)) return;
    if (stated(line, kFeHistoryTimeStepKey, have_dt, h.dt, where)) return;
    const std::string key = kFeHistoryStartKey;
    const auto eq = line.find('='), at = line.find(key);
    if (eq == std::string::npos || at == std::string::npos || at > eq) return;
    if (have_header)
      throw InputError(kFlag, fmt::format("{}: {} must come before the header row", where, key));
    if (have_start) throw InputError(kFlag, fmt::format("{}: {} is given twice", where, key));
    h.x_start = finite_number(line.substr(eq + 1), fmt::format("{} ({})", where, key));
    have_start = true;
  }

  /// "# KEY = VALUE" with exactly `key`: the value (> 0) into `value`. False
  /// for any other comment.
  bool stated(const std::string& line, const std::string& key, bool& have, double& value,
              const std::string& where) {
    const auto eq = line.find('=');
    if (eq == std::string::npos) return false;
    std::string name = line.substr(1, eq - 1);
    name.erase(0, name.find_first_not_of(" \t"));
    name.erase(name.find_last_not_of(" \t") + 1);
    if (name != key) return false;
    if (have_header)
      throw InputError(kFlag, fmt::format("{}: {} must come before the header row", where, key));
    if (have) throw InputError(kFlag, fmt::format("{}: {} is given twice", where, key));
    value = finite_number(line.substr(eq + 1), fmt::format("{} ({})", where, key));
    if (!(value > 0))
      throw InputError(kFlag, fmt::format("{}: {} = {} must be > 0", where, key, value));
    have = true;
    return true;
  }

  void header(const std::vector<std::string>& cells, const std::string& where) {
    col = header_columns(cells, where);
    header_cells = cells.size();
    h.has_theta = col[kTheta] >= 0;
    h.has_M = col[kM] >= 0;
    h.has_V = col[kV] >= 0;
    have_header = true;
  }

  void row(std::vector<std::string> cells, const std::string& line, const std::string& where) {
    if (!line.empty() && line.back() == ',') cells.emplace_back();  // "1,2," has 3 cells
    if (cells.size() != header_cells)
      throw InputError(kFlag, fmt::format("{}: {} cells, the header names {} columns", where,
                                          cells.size(), header_cells));
    const auto num = [&](Column c, bool present = true) {
      return present ? finite_number(cells[static_cast<std::size_t>(col[c])], where) : 0.0;
    };
    if (++count > kMaxExternalRows)
      throw InputError(kFlag, fmt::format("{}: more than {:g} data rows", path,
                                          static_cast<double>(kMaxExternalRows)));
    rows[num(kT)].push_back(
        {num(kX), num(kW), num(kTheta, h.has_theta), num(kM, h.has_M), num(kV, h.has_V)});
  }

  void line(const std::string& text, const std::string& where) {
    if (!have_version) {
      check_version_line(text, where);
      have_version = true;
    } else if (text[0] == '#') {
      comment(text, where);
    } else {
      std::vector<std::string> cells;
      std::stringstream ss(text);
      for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
      if (have_header)
        row(std::move(cells), text, where);
      else
        header(cells, where);
    }
  }

  ExternalHistory finish() {
    if (!have_version)
      throw InputError(
          kFlag, fmt::format("{}: empty (the format's first line is '{}')", path, version_line()));
    if (!have_start)
      throw InputError(kFlag, fmt::format("{}: the header comment '# {} = <m>' is missing", path,
                                          kFeHistoryStartKey));
    if (rows.empty()) throw InputError(kFlag, fmt::format("{}: no data rows", path));
    fill_history(rows, path, h);
    return std::move(h);
  }
};

}  // namespace

ExternalHistory read_external_history(std::istream& in, const std::string& path) {
  Reader r(path);
  std::string line;
  long lineno = 0;
  while (bounded_getline(in, line, path, lineno + 1)) {
    ++lineno;
    if (lineno == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);  // UTF-8 BOM
    if (!line.empty() && line.back() == '\r') line.pop_back();                // CRLF
    if (!line.empty()) r.line(line, fmt::format("{}:{}", path, lineno));
  }
  if (in.bad()) throw InputError(kFlag, fmt::format("{}: read error", path));
  return r.finish();
}

bool starts_as_fe_history(std::string head) {
  if (head.rfind("\xEF\xBB\xBF", 0) == 0) head.erase(0, 3);
  return head.rfind(kFeHistoryMagic, 0) == 0;
}

void write_fe_history(std::ostream& out, const std::string& source, double x_start,
                      const std::vector<std::array<double, 4>>& rows,
                      const FeHistoryResolution& resolution) {
  out << version_line() << "\n";
  std::string comment = source;  // one comment line, whatever the path holds
  for (char& c : comment)
    if (static_cast<unsigned char>(c) < 0x20) c = '?';
  out << "# written by tbeam fem from " << comment << "\n";
  out << "# " << kFeHistoryStartKey << " = " << format_exact(x_start) << "\n";
  if (!std::isnan(resolution.h))
    out << "# " << kFeHistoryElementSizeKey << " = " << format_exact(resolution.h) << "\n";
  if (!std::isnan(resolution.dt))
    out << "# " << kFeHistoryTimeStepKey << " = " << format_exact(resolution.dt) << "\n";
  const auto& n = kFeHistoryColumns;
  out << n[kT] << ',' << n[kX] << ',' << n[kW] << ',' << n[kTheta] << '\n';
  for (const auto& row : rows)
    out << format_exact(row[0]) << ',' << format_exact(row[1]) << ',' << format_exact(row[2]) << ','
        << format_exact(row[3]) << '\n';
}

}  // namespace tbeam::interop
