// tbeam/core/train.hpp — a train of harmonic loads moving together.
//
// Loads i = 1 … n at moving-frame positions o_i (relative to x1 = 0), each
// with an amplitude factor s_i on F0 and M0 and a phase φ_i, all at the one
// speed v and frequency ω: in the fixed frame
//   Σ_i s_i F0 e^{i(ωt + φ_i)} δ(x − vt − o_i)   (and the couples M0 alike).
// The problem is linear, so the moving-frame steady state is exact by
// superposition of the single load's (docs/theory.md, "Load trains"):
//   Φ(x1) = Σ_i s_i e^{iφ_i} Φ₁(x1 − o_i),   and Ψ, M, V alike.
// The irregularity rule: wheels passing one periodic rail irregularity see
// the same force delayed by their spacing over the speed, φ_i = ω o_i / v
// (a trailing wheel, o_i < 0, lags).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace tbeam {

/// One load of a train.
struct TrainLoad {
  double offset = 0.0;  ///< moving-frame position o_i [m] (+: ahead of x1 = 0)
  double scale = 1.0;   ///< amplitude factor s_i on F0 and M0
  double phase = 0.0;   ///< φ_i [rad]: the load is s_i F0 e^{i(ωt + φ_i)}
};

/// The loads of a case. No loads: the single reference load (offset 0,
/// scale 1, phase 0), today's problem, computed exactly as before.
struct LoadTrain {
  std::vector<TrainLoad> loads;
  bool single() const { return loads.empty(); }
  /// The loads, or the reference load alone.
  std::vector<TrainLoad> members() const {
    return loads.empty() ? std::vector<TrainLoad>{TrainLoad{}} : loads;
  }
  double min_offset() const;  ///< 0 for the single load
  double max_offset() const;
};

/// At most this many loads (a train of 16 four-axle cars; every response
/// point sums them all).
inline constexpr std::size_t kMaxTrainLoads = 64;
/// Offsets are at most this far from x1 = 0 [m] (a long train).
inline constexpr double kMaxTrainOffset = 1e4;
/// Two loads closer than this [m] are coincident (give one load of the sum).
inline constexpr double kMinLoadSeparation = 1e-6;

/// The irregularity rule's phase of a load at `offset`: ω o / v (v > 0).
double irregularity_phase(double offset, double omega, double v);

/// A train of `offsets`, `scales` (empty: all 1) and `phases` (empty: all 0),
/// checked: lengths equal, at most kMaxTrainLoads, every value finite,
/// offsets within ±kMaxTrainOffset and no two within kMinLoadSeparation
/// (InputError naming load.offsets, load.scales or load.phases). One load at
/// 0 of scale 1 and phase 0 is the single load (no loads).
LoadTrain make_train(const std::vector<double>& offsets, const std::vector<double>& scales,
                     const std::vector<double>& phases);

}  // namespace tbeam
