// tbeam/interop/fe_history.hpp — another FE code's time history, as tbeam
// reads it: the "tbeam FE history" CSV (its reader and writer), and the
// in-memory history every reader of other codes' results produces
// (calculix_results.hpp). compare/external.hpp reduces it to the moving-frame
// steady state.
//
// File format ("tbeam FE history", CSV, documented in docs/verification.md):
//   # tbeam-fe-history 1
//   # x_start = 61.55            load position at t = 0 [m] (fixed frame); required
//   # h = 0.08                   optional: the element size [m] of the run
//   # dt = 5e-5                  optional: its fixed time step [s] (order studies)
//   t,x,w[,theta][,M][,V]        one header row, columns in any order
//   0.1788,50.0,-1.2e-05,3e-06   one row per (time, node), any order
// t [s], x [m] node position, w [m] deflection (+y up); optional: theta [rad]
// rotation (counter-clockwise positive, the sense of Ψ: w' = θ for a shear-rigid
// beam), M [N m] bending moment = EI θ', V [N] shear force = k'AG(θ − w') + N w'
// (tbeam's conventions, docs/verification.md). The load is at x_L(t) = x_start + v t with v and ω
// from the case. The last `periods` load periods in the file are fitted (all times for ω = 0); at
// each time w (and θ) are interpolated to x_L(t) + x1 by 4-point Lagrange interpolation over the
// nodes (O(h⁴) for smooth fields).
#pragma once

#include <array>
#include <iosfwd>
#include <limits>
#include <string>
#include <vector>

namespace tbeam::interop {

struct ExternalHistory {
  double x_start = 0.0;
  std::vector<double> times;                           ///< ascending
  std::vector<std::vector<double>> x, w, theta, M, V;  ///< per time: nodes sorted by x
  bool has_theta = false, has_M = false, has_V = false;
  /// The run's resolution as its producer states it (an order study's
  /// parameter when the command line gives none); NaN: not stated.
  double h = kNotStated, dt = kNotStated;
  static constexpr double kNotStated = std::numeric_limits<double>::quiet_NaN();
};

/// The format's first line is kFeHistoryMagic, a blank and kFeHistoryVersion;
/// then the load-start comment "# x_start = <m>" and the header row of columns.
inline constexpr const char* kFeHistoryMagic = "# tbeam-fe-history";
inline constexpr int kFeHistoryVersion = 1;
inline constexpr const char* kFeHistoryStartKey = "x_start";
/// Optional comments "# h = <m>" and "# dt = <s>" before the header row.
inline constexpr const char* kFeHistoryElementSizeKey = "h";
inline constexpr const char* kFeHistoryTimeStepKey = "dt";
inline constexpr std::array<const char*, 6> kFeHistoryColumns = {"t", "x", "w", "theta", "M", "V"};

/// At most this many data rows are read (~1.2 GB in memory; a 143 MB ccx
/// result reduced to this format has ~2e6).
inline constexpr long kMaxExternalRows = 50'000'000;

/// Reads the file; InputError (naming the file and line) on any format problem:
/// a missing or non-finite x_start, a cell that is not wholly a finite number,
/// a node given twice at one time. A UTF-8 BOM and CRLF line ends are accepted.
ExternalHistory read_external_history(const std::string& path);
/// The same from a stream; `path` names it in errors.
ExternalHistory read_external_history(std::istream& in, const std::string& path);

/// True when `head` (a file's first bytes, a UTF-8 BOM allowed) opens a tbeam
/// FE history.
bool starts_as_fe_history(std::string head);

/// The run's resolution as write_fe_history states it (NaN: not stated).
struct FeHistoryResolution {
  double h = ExternalHistory::kNotStated, dt = ExternalHistory::kNotStated;
};

/// Writes the format with columns t, x, w, theta (round-trip exact numbers);
/// `source` goes on a comment line, control characters replaced by '?'.
void write_fe_history(std::ostream& out, const std::string& source, double x_start,
                      const std::vector<std::array<double, 4>>& rows,
                      const FeHistoryResolution& resolution = {});

}  // namespace tbeam::interop
