// tbeam/interop/calculix_run_info.hpp — the run-information file that comes
// with a CalculiX run, <stem>.tbeam.json next to its results.
//
// ccx writes no load position and no exact time per row, so a run comes with
// this file (written by `tbeam export calculix`, or by hand for one's own deck;
// docs/external-codes.md):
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
//    "h": 0.08,             optional: the deck's element size [m] (order studies)
//    "case": {"beam.E": 2e11, …}   optional: every physical value of the case the
//                           deck was exported from (case_fingerprint); results
//                           judged against a case that differs in any are refused
//    "section_forces": {"M": "SZX", "V": "-SXX"}}   optional: which components of
//                           the .frd's section-force block (*EL FILE, SECTION
//                           FORCES) are tbeam's M and V, with a sign
// Any other field is refused (a misspelt "section_forces" would drop M and V).
#pragma once

#include <array>
#include <iosfwd>
#include <limits>
#include <map>
#include <string>

#include "tbeam/core/model.hpp"
#include "tbeam/core/train.hpp"

namespace tbeam::interop {

struct CalculixRunInfo {
  double x_start = 0.0;
  double dt = 0.0;
  double t_min = kNotGiven;
  double t_end = kNotGiven;
  double v = kNotGiven, omega = kNotGiven;    ///< NaN: not given
  double output_dt = kNotGiven;               ///< the output interval (whole dt); NaN: not given
  double h = kNotGiven;                       ///< the deck's element size [m]; NaN: not given
  std::string M_component, V_component;       ///< "SZX", "-SXX", …; empty: not read
  std::map<std::string, double> case_values;  ///< "case": key → value; empty: not given
  static constexpr double kNotGiven = std::numeric_limits<double>::quiet_NaN();
};

/// The file's numeric fields, each declared here once: its name, its member,
/// and whether it is required (the others are kNotGiven when absent).
struct CalculixRunInfoNumber {
  const char* name;
  double CalculixRunInfo::*member;
  bool required;
};
inline constexpr std::array<CalculixRunInfoNumber, 8> kCalculixRunInfoNumbers = {{
    {"x_start", &CalculixRunInfo::x_start, true},
    {"dt", &CalculixRunInfo::dt, true},
    {"t_min", &CalculixRunInfo::t_min, false},
    {"t_end", &CalculixRunInfo::t_end, false},
    {"v", &CalculixRunInfo::v, false},
    {"omega", &CalculixRunInfo::omega, false},
    {"output_dt", &CalculixRunInfo::output_dt, false},
    {"h", &CalculixRunInfo::h, false},
}};

/// The physical values that identify a case, by case key: beam.E, G, A, I,
/// kappa, m, J, N, foundation.ks, cd, load.F0, M0, v, omega.
std::map<std::string, double> case_fingerprint(const Model& model, const MovingLoad& load);
/// The same with a train's loads (core/train.hpp): "load.offsets[i]",
/// "load.scales[i]", "load.phases[i]" for each (none for the single load).
std::map<std::string, double> case_fingerprint(const Model& model, const MovingLoad& load,
                                               const LoadTrain& train);

/// The relative difference above which a recorded physical value is another
/// case's. The run information is written round-trip exact and the case read
/// back is resolved by the same code, so one case agrees to the bit; 1e-9
/// leaves room for a value derived along another path (ω from omega_ratio,
/// c_d from ξ) and is 1e3 below the smallest edit a user makes to a value of
/// six significant digits.
inline constexpr double kFingerprintTolerance = 1e-9;

/// The first key whose value in `recorded` differs from `judged` (relative
/// kFingerprintTolerance) or is missing from it, with both values; empty when they agree.
std::string fingerprint_difference(const std::map<std::string, double>& recorded,
                                   const std::map<std::string, double>& judged);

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

}  // namespace tbeam::interop
