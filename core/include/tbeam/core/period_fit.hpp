// tbeam/core/period_fit.hpp — least-squares steady state over whole load periods.
//
// At each of many points j, samples q_j(t_k) are fitted to
//   q(t) = A + Re(Q e^{iωt}) = A + Q_re cos ωt − Q_im sin ωt,
// so Q is the complex amplitude of the e^{iωt} convention used throughout
// (for ω = 0: Q = the time average, Q_im = 0). Fitting whole periods removes
// ripple (e.g. node crossing) that two snapshots would keep. Used by the FE
// model on its own run and by the comparison on another code's time history.
#pragma once

#include <Eigen/Dense>
#include <array>
#include <complex>
#include <vector>

namespace tbeam {

template <int Q>
class PeriodFit {
 public:
  PeriodFit(std::size_t points, double omega)
      : omega_(omega), sums_(points, Eigen::Matrix<double, 3, Q>::Zero()) {}

  /// Adds the samples of all Q quantities at point j, time t. Call for every j at each t.
  void add(double t, std::size_t j, const double* q) {
    const Eigen::Vector3d basis(1.0, std::cos(omega_ * t), std::sin(omega_ * t));
    if (j == 0) {
      G_ += basis * basis.transpose();
      ++samples_;
    }
    for (int k = 0; k < Q; ++k) sums_[j].col(k) += basis * q[k];
  }
  std::size_t samples() const { return samples_; }
  /// The fitted constant A at point j (ω > 0; for ω = 0 it is the result itself).
  std::array<double, Q> offset(std::size_t j) const {
    std::array<double, Q> out{};
    if (omega_ == 0.0) return out;
    const Eigen::Matrix<double, 3, Q> c = G_.ldlt().solve(sums_[j]);
    for (int k = 0; k < Q; ++k) out[k] = c(0, k);
    return out;
  }

  std::array<std::complex<double>, Q> result(std::size_t j) const {
    std::array<std::complex<double>, Q> out;
    if (omega_ == 0.0) {
      for (int k = 0; k < Q; ++k) out[k] = sums_[j](0, k) / G_(0, 0);
      return out;
    }
    const Eigen::Matrix<double, 3, Q> c = G_.ldlt().solve(sums_[j]);
    for (int k = 0; k < Q; ++k)
      out[k] = {c(1, k), -c(2, k)};  // Re(Q e^{iωt}) = Q_re cos − Q_im sin
    return out;
  }

 private:
  double omega_;
  Eigen::Matrix3d G_ = Eigen::Matrix3d::Zero();
  std::size_t samples_ = 0;
  std::vector<Eigen::Matrix<double, 3, Q>> sums_;
};

}  // namespace tbeam
