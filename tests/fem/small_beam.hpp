// Helpers: small finite beams assembled from FeBeam, with nodal constraints.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "tbeam/fem/beam.hpp"
#include "uic60_rail.hpp"

namespace tbeam::test {

/// The paper's rail, undamped, on a foundation of stiffness ks (0: free beam).
inline Model rail_beam(double ks = 0.0) {
  return uic60_rail(Moduli::printed, ks, 0.0);
}

inline fem::FeBeam finite_beam(const Model& m, double length, int elements, int order = 1) {
  fem::BeamLayout b;
  b.length = length;
  b.h = length / elements;
  b.element_order = order;
  MovingLoad L;
  return fem::FeBeam(m, L, b);
}

/// Dense matrix with the listed DOFs removed (homogeneous constraints).
inline Eigen::MatrixXd reduce(const Eigen::SparseMatrix<double>& A, const std::vector<int>& fixed) {
  const Eigen::MatrixXd D(A);
  std::vector<int> keep;
  for (int i = 0; i < D.rows(); ++i)
    if (std::find(fixed.begin(), fixed.end(), i) == fixed.end()) keep.push_back(i);
  Eigen::MatrixXd R(keep.size(), keep.size());
  for (std::size_t i = 0; i < keep.size(); ++i)
    for (std::size_t j = 0; j < keep.size(); ++j) R(i, j) = D(keep[i], keep[j]);
  return R;
}

}  // namespace tbeam::test
