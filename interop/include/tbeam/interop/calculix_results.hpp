// tbeam/interop/calculix_results.hpp — CalculiX (ccx) results read as an FE
// history (fe_history.hpp), so that `verify --fe-results run.frd` gates them.
// The run information next to them (calculix_run_info.hpp) gives the load's
// start and the increment.
//
// The readers:
//   * .frd (ASCII, ccx's default): node coordinates from its node block (6
//     digits; replaced by the deck's <stem>.inp when it is there, after a check
//     that they agree), w from DISP (component 2, +y), M and V from the
//     section forces when named — every (time, node) must carry each of them;
//   * .dat: w from the "displacements … for set … and time" blocks, node
//     coordinates from the *NODE lines of the deck <stem>.inp, the set's
//     nodes from its *NODE, NSET= and *NSET lines.
// With the deck beside them, every *DYNAMIC increment of the deck must be the
// run information's dt.
// Results older than their deck, a value given twice for one (time, node),
// and a time whose printed digits cannot tell increments apart are refused.
// A file that is not what its format says is refused naming file:line, not
// partly read: every value of every row read must be a finite number (no
// column ignored, none extra), a line inside a block must be a row or the
// block's framing, every block must list the same nodes (.frd: as many as its
// header declares, the first block's; .dat: the deck's set the header names),
// and the times must be every output time (each spacing output_dt, or without
// it the first spacing; no more than one spacing after t_min).
// Rotations are not read: B31 nodes carry none of their own.
#pragma once

#include <iosfwd>
#include <map>
#include <string>
#include <vector>

#include "tbeam/interop/calculix_run_info.hpp"
#include "tbeam/interop/fe_history.hpp"

namespace tbeam::interop {

/// True for a path ending in .frd, or in .dat unless the file is a tbeam FE
/// history (case-insensitive).
bool is_calculix_results(const std::string& path);

/// True for ccx results read by the .dat reader (is_calculix_results, not .frd):
/// U only, no section forces.
bool is_calculix_dat(const std::string& path);

/// Every file `verify --fe-results path` reads: the path, and for ccx results
/// its run information and its deck.
std::vector<std::string> fe_results_inputs(const std::string& path);

/// A .frd or .dat with its run information as an external history. InputError
/// naming the file and line on any format problem, a time off the increment
/// grid, or more than kMaxExternalRows values.
ExternalHistory read_calculix_results(const std::string& path, const CalculixRunInfo& info);

/// At most this many (time, node) results are read (~2 GB of maps).
inline constexpr double kMaxCalculixEntries = 2e7;

/// The deck's *NODE lines: id → x (each id once; *INCLUDE is refused; the
/// *NSET lines, which the .dat reader resolves, are checked too).
std::map<long, double> read_deck_nodes(std::istream& deck, const std::string& deck_path);

/// Parsers on streams (`path` names them in errors; `deck` is the .inp for .dat;
/// for .frd, `deck_nodes` when given replace and check the file's coordinates,
/// and `output_set` when given (the sorted ids of the deck's *NODE FILE set)
/// is the node list every result block must have).
ExternalHistory read_calculix_frd(std::istream& in, const std::string& path,
                                  const CalculixRunInfo& info,
                                  const std::map<long, double>* deck_nodes = nullptr,
                                  const std::string& deck_path = "",
                                  const std::vector<long>* output_set = nullptr);
ExternalHistory read_calculix_dat(std::istream& in, const std::string& path, std::istream& deck,
                                  const std::string& deck_path, const CalculixRunInfo& info);

}  // namespace tbeam::interop
