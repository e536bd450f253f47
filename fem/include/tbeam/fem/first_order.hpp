// tbeam/fem/first_order.hpp — the beam as the DAE IDA integrates.
//
// y = (u, w), w = u̇:  F(t, y, y') = ( u' − w ,  M w' + C w + K u − f(t) ) = 0,
// Jacobian dF/dy + cj dF/dy' = [[cj I, −I], [K, cj M + C]] in CSC, one pattern
// built once (K, M and C share the element pattern).
#pragma once

#include "tbeam/fem/beam.hpp"
#include "tbeam/fem/ida_solver.hpp"

namespace tbeam::fem {

class FirstOrderBeam {
 public:
  explicit FirstOrderBeam(const FeBeam& beam);
  int size() const { return 2 * n_; }
  const CscPattern& pattern() const { return pattern_; }
  void residual(double t, const double* y, const double* yp, double* r) const;
  void jacobian(double cj, double* values) const;

 private:
  const FeBeam& beam_;
  int n_;
  CscPattern pattern_;
  mutable Vector f_;
};

}  // namespace tbeam::fem
