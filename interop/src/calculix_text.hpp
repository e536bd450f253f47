// interop/src/calculix_text.hpp — what the ccx readers (.frd, .dat, the deck)
// share: ccx's number and time fields, the per-(time, node) series with its
// completeness checks, and the history assembled from it. Private to interop.
#pragma once

#include <array>
#include <istream>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "tbeam/core/error.hpp"
#include "tbeam/interop/calculix_results.hpp"

namespace tbeam::interop::detail {

/// Every ccx reader's errors name this flag (the path and line in the text).
inline constexpr const char* kFlag = "--fe-results";

InputError bad(const std::string& where, const std::string& what);

/// "path:lineno".
std::string at_line(const std::string& path, long lineno);

/// One line (bounded, detail::bounded_getline) with its number counted, a CR
/// dropped, and NUL refused (a binary .frd is not ccx's ASCII output).
bool next_line(std::istream& in, std::string& line, const std::string& path, long& lineno);

/// A printed time snapped to the increment grid k dt. Refused when the
/// printed value is farther from k dt than its printed precision allows (the
/// dt given is wrong), and when the precision cannot tell neighbouring
/// increments apart (a quarter of dt or coarser: the snap would be a guess).
double snapped_time(const std::string& field, double dt, const std::string& where);

/// A whole non-negative number (a node id, a count), nothing else.
long whole_number(const std::string& field, const std::string& where, const char* what);
long node_id(const std::string& field, const std::string& where);

/// Every value of a ccx row as a finite number (detail::finite_row). Fortran
/// drops the E of a three-digit exponent ("1.234567-100"): exactly that form
/// (a mantissa with a point, the exponent's sign, three digits) is read as the
/// number it is; any other cell must be a plain decimal (finite_number).
std::vector<double> ccx_values(std::vector<std::string> cells, const std::string& where,
                               int first_column);

/// `s` in upper case.
std::string upper(std::string s);

/// The six section-force components of a .frd, in column order
/// (calculix_format.hpp names them).
/// "SZX", "-SXX", "+SYY" → (column, sign); (-1, 0) for anything else.
std::pair<int, double> force_column(const std::string& c);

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
  /// Quantity q (0 w, 1 M, 2 V) of node `id` at `t`; a second value is refused.
  void add(double t, long id, int q, double value, const std::string& where);
};

/// A row's node must be one of the nodes every block lists (`expected`,
/// sorted; `set` names them).
void check_listed(long id, const std::vector<long>& expected, const std::string& where,
                  const std::string& set);

/// A result block's nodes (`ids`, in file order) must be exactly `expected`
/// (sorted), each once; `block` is the block's header line.
void check_block_nodes(std::vector<long> ids, const std::vector<long>& expected,
                       const std::string& block, const std::string& set);

/// The times read must be every output time of the run: each spacing the run
/// information's output_dt, or without it the first spacing (whole increments
/// dt: the times are snapped); the first no more than one spacing after t_min.
void check_time_set(const std::map<double, long>& first_line, const CalculixRunInfo& info,
                    const std::string& path);

/// Drops the times before the run information's t_min; checks that the file
/// ends where the run does (t_end, when given).
void trim_to_run(NodalSeries& s, const CalculixRunInfo& info, const std::string& path);

/// The history from nodal series and node coordinates (x per id); every
/// (time, node) must carry w, and M and V when they are read.
ExternalHistory assemble(const NodalSeries& s, const std::map<long, double>& x_of,
                         const CalculixRunInfo& info, bool has_M, bool has_V,
                         const std::string& path);

}  // namespace tbeam::interop::detail
