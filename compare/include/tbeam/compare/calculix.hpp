// tbeam/compare/calculix.hpp — CalculiX (ccx) results read as an external FE
// history (external.hpp), so that `verify --fe-results run.frd` gates them.
//
// ccx writes no load position and no exact time per row, so a run comes with a
// run-information file <stem>.tbeam.json next to it (written by `tbeam export
// calculix`, or by hand for one's own deck; docs/external-codes.md):
//   {"format": "tbeam-calculix-run", "version": 1,
//    "x_start": 61.55,      load position at t = 0 [m] (required)
//    "dt": 1.2e-4,          the fixed increment [s] (required): printed times are
//                           snapped to whole increments (ccx prints 6–7 digits;
//                           at ω = 400 rad/s a 2.5e-6 s error is a 1e-3 phase error)
//    "t_min": 0.1789,       optional: rows before this time [s] are dropped (the
//                           exported deck writes from the start; sampling begins here)
//    "t_end": 0.2108,       optional: the run's end [s]; the results must end there
//    "v": 200, "omega": 391.5,   optional: checked against the case judged
//    "output_dt": 2.5e-4,   optional: the output interval [s], a whole number of
//                           dt; the times read must be every one of them
//    "section_forces": {"M": "SZX", "V": "-SXX"}}   optional: which components of
//                           the .frd's section-force block (*EL FILE, SECTION
//                           FORCES) are tbeam's M and V, with a sign
// Any other field is refused (a misspelt "section_forces" would drop M and V).
// The readers:
//   * .frd (ASCII, ccx's default): node coordinates from its node block (6
//     digits; replaced by the deck's <stem>.inp when it is there, after a check
//     that they agree), w from DISP (component 2, +y), M and V from the
//     section forces when named — every (time, node) must carry each of them;
//   * .dat: w from the "displacements … for set … and time" blocks, node
//     coordinates from the *NODE lines of the deck <stem>.inp, the set's
//     nodes from its *NODE, NSET= and *NSET lines.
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
#include <limits>
#include <map>
#include <string>

#include "tbeam/compare/external.hpp"

namespace tbeam::compare {

struct CalculixRunInfo {
  double x_start = 0.0;
  double dt = 0.0;
  double t_min = kNotGiven;
  double t_end = kNotGiven;
  double v = kNotGiven, omega = kNotGiven;  ///< NaN: not given
  double output_dt = kNotGiven;             ///< the output interval (whole dt); NaN: not given
  std::string M_component, V_component;     ///< "SZX", "-SXX", …; empty: not read
  static constexpr double kNotGiven = std::numeric_limits<double>::quiet_NaN();
};

/// Reads <stem>.tbeam.json; InputError naming the file and the bad field.
CalculixRunInfo read_calculix_run_info(const std::string& path);
/// The same from text; `path` names it in errors.
CalculixRunInfo parse_calculix_run_info(const std::string& text, const std::string& path);
/// The file read_calculix_run_info reads (JSON, round-trip exact numbers).
void write_calculix_run_info(std::ostream& out, const CalculixRunInfo& info);

/// The run-information file next to a .frd or .dat: <stem>.tbeam.json.
std::string calculix_run_info_path(const std::string& results_path);
/// The deck next to a .frd or .dat: <stem>.inp (node coordinates; its age).
std::string calculix_deck_path(const std::string& results_path);
/// True for a path ending in .frd, or in .dat unless the file is a tbeam FE
/// history (case-insensitive).
bool is_calculix_results(const std::string& path);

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

}  // namespace tbeam::compare
