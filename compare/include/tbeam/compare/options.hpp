// tbeam/compare/options.hpp — the options of a comparison: the case keys
// compare.*, each declared once (compare/src/options.cpp) with its range,
// help and default.
#pragma once

#include <array>
#include <string>

#include "tbeam/compare/metrics.hpp"
#include "tbeam/core/options.hpp"

/// The [compare] case keys, each named here once (compare.tol_<q> are made
/// from the quantities' names; compare/src/options.cpp declares them all).
namespace tbeam::keys {
inline constexpr const char* kCompareNorm = "compare.norm";
inline constexpr const char* kCompareWindow = "compare.window";
inline constexpr const char* kCompareExcludeElements = "compare.exclude_elements";
inline constexpr const char* kCompareXStart = "compare.x_start";
inline constexpr const char* kComparePeriods = "compare.periods";
inline constexpr const char* kCompareTMin = "compare.t_min";
inline constexpr const char* kCompareQuantities = "compare.quantities";
}  // namespace tbeam::keys

namespace tbeam::compare {

inline constexpr double kMinTolerance =
    1e-12;                                    ///< compare.tol_*: below, round-off of the reference
inline constexpr double kMaxTolerance = 1.0;  ///< compare.tol_*: above, any result passes

/// The gated norm: the largest pointwise error, or the L2 error, each relative
/// to max |reference| on the window (metrics.hpp).
enum class Norm { rel_max, rel_l2 };
inline constexpr Choice<Norm> kNorms[] = {{"rel_max", Norm::rel_max}, {"rel_l2", Norm::rel_l2}};
/// The gated window: away from the load (|x1| ≥ exclude) or all of it.
enum class Window { away, full };
inline constexpr Choice<Window> kWindows[] = {{"away", Window::away}, {"full", Window::full}};

inline const char* to_string(Norm x) {
  return choice_name(kNorms, x);
}
inline const char* to_string(Window x) {
  return choice_name(kWindows, x);
}

/// Where the 1 % default comes from: gate.hpp.
struct GateOptions {
  std::array<double, kQuantities> tol = {1e-2, 1e-2, 1e-2, 1e-2};  ///< Φ, Ψ, M, V
  Norm norm = Norm::rel_max;
  Window window = Window::away;
  double exclude_elements = 3.0;  ///< half-width of the excluded zone, in element lengths
  /// compare.quantities: the quantities the gate judges (Φ, Ψ, M, V); one
  /// left out takes no part in the verdict, and the reports name it.
  std::array<bool, kQuantities> judged = {true, true, true, true};
};

/// compare.quantities' value, "Phi,M" (the judged quantities in their order).
std::string judged_quantities_text(const GateOptions& g);

/// How another code's history is read (external.hpp).
struct ExternalOptions {
  double x_start = kAutomatic;  ///< load position at t = 0 [m]; NaN: the file's
  int periods = 0;              ///< load periods fitted; 0: fem.periods
  double t_min = kAutomatic;    ///< rows before this time [s] are not used; NaN: all rows
};

/// The case keys compare.tol_*, norm, window, exclude_elements, quantities.
const OptionTable<GateOptions>& gate_options_table();
/// The case keys compare.x_start, compare.periods, compare.t_min.
const OptionTable<ExternalOptions>& external_options_table();

/// Throws InputError naming the bad compare.* field.
void check(const GateOptions& g);

}  // namespace tbeam::compare
