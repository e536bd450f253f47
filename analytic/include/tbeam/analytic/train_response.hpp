// tbeam/analytic/train_response.hpp — the steady state of a train of loads
// (core/train.hpp) by superposition of the single load's closed form:
//   Φ(x1) = Σ_i s_i e^{iφ_i} Φ₁(x1 − o_i),   Ψ, M, V alike,
// exact for the linear problem at one speed and frequency (docs/theory.md,
// "Load trains"). Each term takes the single load's convention at its own
// load (the front-side limit 0⁺), so at a load x1 = o_i the sum is the
// front-side value there: V jumps at every load, M at every couple.
#pragma once

#include <vector>

#include "tbeam/analytic/response.hpp"
#include "tbeam/core/train.hpp"

namespace tbeam::analytic {

class TrainSolution {
 public:
  TrainSolution(const Model& model, const MovingLoad& load, const LoadTrain& train,
                Formulation formulation);

  /// The single reference load's solution (F0, M0 at x1 = 0, phase 0).
  const MovingLoadSolution& single() const { return one_; }
  const LoadTrain& train() const { return train_; }
  /// The train's response at x1; a single train's is the single load's, bit for bit.
  ResponsePoint at(double x1) const;
  std::vector<ResponsePoint> sample(const std::vector<double>& x1) const;

 private:
  MovingLoadSolution one_;
  LoadTrain train_;
};

}  // namespace tbeam::analytic
