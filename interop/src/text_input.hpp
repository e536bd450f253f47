// interop/src/text_input.hpp — what the readers of other codes' files share
// (fe_history.cpp: the tbeam FE-history CSV; calculix_*.cpp: ccx's .frd, .dat and
// deck): bounded lines, whole-cell numbers, and the history built from rows.
// Private to interop.
#pragma once

#include <array>
#include <cstddef>
#include <istream>
#include <map>
#include <string>
#include <vector>

#include "tbeam/interop/fe_history.hpp"

namespace tbeam::interop::detail {

/// No line of these formats is near this long; /dev/zero is one endless line.
inline constexpr std::size_t kMaxLine = 1 << 16;

/// getline with kMaxLine as bound (InputError naming path:lineno past it).
bool bounded_getline(std::istream& in, std::string& line, const std::string& path, long lineno);

/// `s` without leading and trailing blanks and tabs.
std::string trimmed(const std::string& s);

/// A whole cell as a finite decimal number, or InputError (--fe-results)
/// naming `where`: strtod alone would also take hex floats and "infinity".
double finite_number(const std::string& cell, const std::string& where);

/// Every cell of a row as a finite number (finite_number): the InputError
/// names `where` and the cell's column, `first_column` for cells[0].
std::vector<double> finite_row(const std::vector<std::string>& cells, const std::string& where,
                               int first_column);

/// The blank- (or tab-) separated fields of a line.
std::vector<std::string> blank_fields(const std::string& line);

/// Rows per time: (x, w, θ, M, V) for each node.
using Rows = std::map<double, std::vector<std::array<double, 5>>>;

/// The history's per-time vectors from `rows`, each time's nodes sorted by x;
/// a node given twice at one time is an InputError of `key` naming `path`.
void fill_history(Rows& rows, const std::string& path, ExternalHistory& h,
                  const std::string& key = "--fe-results");

}  // namespace tbeam::interop::detail
