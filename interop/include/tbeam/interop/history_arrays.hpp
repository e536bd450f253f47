// tbeam/interop/history_arrays.hpp — another code's time history handed over
// in memory (the Python module's `tbeam.verify(case, history=…)`): the same
// rows as the tbeam FE-history CSV (fe_history.hpp), one per (time, node), and
// the same rules: every value finite, x_start given, a node at most once per
// time, at most kMaxExternalRows rows, the producer's h and dt > 0 when stated.
#pragma once

#include <string>
#include <vector>

#include "tbeam/interop/fe_history.hpp"

namespace tbeam::interop {

/// Column arrays of equal length, one entry per (time, node); theta, M and V
/// empty when not given. x_start is the load's position at t = 0 [m].
struct HistoryArrays {
  double x_start = ExternalHistory::kNotStated;
  std::vector<double> t, x, w, theta, M, V;
  double h = ExternalHistory::kNotStated, dt = ExternalHistory::kNotStated;
};

/// The history the CSV reader would build from the same rows; InputError
/// naming `origin`.column (e.g. "history.w") and the first bad row on any
/// problem.
ExternalHistory history_from_arrays(const HistoryArrays& a, const std::string& origin);

}  // namespace tbeam::interop
