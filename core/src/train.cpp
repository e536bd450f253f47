// A train of loads: its checks (core/train.hpp).
#include "tbeam/core/train.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "tbeam/core/error.hpp"
#include "tbeam/core/model_keys.hpp"
#include "tbeam/core/output.hpp"

namespace tbeam {
namespace {

void require_finite(const std::vector<double>& values, const char* key) {
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i]))
      throw InputError(
          key, fmt::format("element {} is {}: every value must be finite", i + 1, values[i]));
}

void require_length(const std::vector<double>& values, std::size_t n, const char* key) {
  if (!values.empty() && values.size() != n)
    throw InputError(key, fmt::format("has {} values, load.offsets {}: give one per load (or "
                                      "leave it out)",
                                      values.size(), n));
}

void require_apart(const std::vector<double>& offsets) {
  std::vector<std::size_t> order(offsets.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return offsets[a] < offsets[b]; });
  for (std::size_t k = 1; k < order.size(); ++k) {
    const double a = offsets[order[k - 1]], b = offsets[order[k]];
    if (b - a < kMinLoadSeparation)
      throw InputError(keys::kLoadOffsets,
                       fmt::format("loads {} and {} are at {} and {} m, closer than {:g} m: "
                                   "coincident loads are one load (sum their scales)",
                                   order[k - 1] + 1, order[k] + 1, format_exact(a), format_exact(b),
                                   kMinLoadSeparation));
  }
}

}  // namespace

double LoadTrain::min_offset() const {
  double lo = 0.0;
  for (std::size_t i = 0; i < loads.size(); ++i)
    lo = i == 0 ? loads[i].offset : std::min(lo, loads[i].offset);
  return lo;
}

double LoadTrain::max_offset() const {
  double hi = 0.0;
  for (std::size_t i = 0; i < loads.size(); ++i)
    hi = i == 0 ? loads[i].offset : std::max(hi, loads[i].offset);
  return hi;
}

double irregularity_phase(double offset, double omega, double v) {
  return omega * offset / v;
}

LoadTrain make_train(const std::vector<double>& offsets, const std::vector<double>& scales,
                     const std::vector<double>& phases) {
  if (offsets.empty())
    throw InputError(keys::kLoadOffsets, "is empty: give at least one load's offset (e.g. [0])");
  if (offsets.size() > kMaxTrainLoads)
    throw InputError(keys::kLoadOffsets,
                     fmt::format("has {} loads, more than {}", offsets.size(), kMaxTrainLoads));
  require_length(scales, offsets.size(), keys::kLoadScales);
  require_length(phases, offsets.size(), keys::kLoadPhases);
  require_finite(offsets, keys::kLoadOffsets);
  require_finite(scales, keys::kLoadScales);
  require_finite(phases, keys::kLoadPhases);
  for (std::size_t i = 0; i < offsets.size(); ++i)
    if (!(std::abs(offsets[i]) <= kMaxTrainOffset))
      throw InputError(keys::kLoadOffsets,
                       fmt::format("element {} is {} m: allowed range [-{:g}, {:g}] m", i + 1,
                                   format_exact(offsets[i]), kMaxTrainOffset, kMaxTrainOffset));
  require_apart(offsets);
  LoadTrain t;
  for (std::size_t i = 0; i < offsets.size(); ++i)
    t.loads.push_back(
        {offsets[i], scales.empty() ? 1.0 : scales[i], phases.empty() ? 0.0 : phases[i]});
  const TrainLoad& only = t.loads.front();
  if (t.loads.size() == 1 && only.offset == 0.0 && only.scale == 1.0 && only.phase == 0.0)
    t.loads.clear();  // the single load, computed as it always was
  return t;
}

}  // namespace tbeam
