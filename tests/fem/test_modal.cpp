// Natural frequencies of a finite simply supported Timoshenko beam against the
// closed form, with the observed order of convergence.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <string>
#include <tuple>
#include <vector>

#include "small_beam.hpp"

using namespace tbeam;

namespace {

/// Closed form: w = sin(kx), θ = C cos(kx), k = nπ/ℓ satisfy w = M = 0 at both
/// ends; Ω² is the lower root of (k'AG k² + k_s − mΩ²)(EI k² + k'AG − JΩ²) = (k'AG k)².
double exact_omega(const Model& m, double ell, int mode) {
  const double k = mode * M_PI / ell;
  const double a = m.kAG() * k * k + m.ks, b = m.EI() * k * k + m.kAG();
  const double A = m.m * m.J, B = -(m.m * b + m.J * a), C = a * b - m.kAG() * m.kAG() * k * k;
  const double X = (-B - std::sqrt(B * B - 4 * A * C)) / (2 * A);
  return std::sqrt(X);
}

double fe_omega(const Model& m, double ell, int ne, int mode, int order = 1) {
  const auto beam = test::finite_beam(m, ell, ne, order);
  const int n = beam.dofs();
  const std::vector<int> fixed = {0, n - 2};  // w = 0 at both ends
  const Eigen::MatrixXd K = test::reduce(beam.K(), fixed), M = test::reduce(beam.M(), fixed);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(K, M, Eigen::EigenvaluesOnly);
  return std::sqrt(es.eigenvalues()(mode - 1));
}

}  // namespace

class Modal : public ::testing::TestWithParam<double> {};

TEST_P(Modal, FrequenciesConvergeAtTheElementsOrder) {
  // Friedman–Kosmatka interpolation ties θ to w through the *static* equations.
  // Below the shear length √(EI/k'AG) = 0.23 m (φ = 12EI/(k'AG h²) > 12) its
  // deflection basis is nearly linear and inertia makes the modes converge at
  // O(h²) (measured 2.17 → 2.05 for h = 0.75 → 0.19 m, both modes, with and
  // without foundation). Band [1.9, 2.4] on the observed order from mesh doubling.
  const Model m = test::rail_beam(GetParam());
  const double ell = 6.0;
  for (int mode : {1, 3}) {
    const double exact = exact_omega(m, ell, mode);
    double prev = 0;
    for (int ne : {8, 16, 32}) {
      const double err = std::abs(fe_omega(m, ell, ne, mode) - exact) / exact;
      if (prev > 0) {
        const double order = std::log2(prev / err);
        EXPECT_GT(order, 1.9) << "mode " << mode << " ne " << ne << " err " << err;
        EXPECT_LT(order, 2.4) << "mode " << mode << " ne " << ne;
      }
      prev = err;
    }
    EXPECT_LT(prev, mode == 1 ? 1e-5 : 1e-3) << "mode " << mode;  // measured 5.7e-6, 4.1e-4
  }
}

INSTANTIATE_TEST_SUITE_P(Foundation, Modal, ::testing::Values(0.0, 1.6e7),
                         [](const auto& i) { return i.param == 0.0 ? "free" : "on_winkler"; });

// The Lagrange elements (orders 2, 3, shear with p Gauss points): eigenvalue
// errors of a conforming element of degree p fall as h^2p, so the frequencies'
// as h^2p too (δω/ω = δλ/2λ). Measured (free and on the Winkler foundation,
// modes 1 and 3, ne = 2 → 4 → 8 elements on 6 m, h = 3 → 0.75 m): order 2
// 3.89–4.11 on the coarser pair, 3.80–3.97 on the finer; order 3 5.32–5.91,
// 5.79–5.98. Bands [2p − 0.3, 2p + 1] on the finer pair.
class ModalHigherOrder : public ::testing::TestWithParam<std::tuple<int, double>> {};

TEST_P(ModalHigherOrder, FrequenciesConvergeAtTwiceTheDegree) {
  const auto [order, ks] = GetParam();
  const Model m = test::rail_beam(ks);
  const double ell = 6.0;
  for (int mode : {1, 3}) {
    const double exact = exact_omega(m, ell, mode);
    std::vector<double> err;
    for (int ne : {2, 4, 8})
      err.push_back(std::abs(fe_omega(m, ell, ne, mode, order) - exact) / exact);
    const double observed = std::log2(err[1] / err[2]);
    EXPECT_GT(observed, 2 * order - 0.3) << "order " << order << " mode " << mode;
    EXPECT_LT(observed, 2 * order + 1.0) << "order " << order << " mode " << mode;
  }
}

INSTANTIATE_TEST_SUITE_P(Orders, ModalHigherOrder,
                         ::testing::Combine(::testing::Values(2, 3), ::testing::Values(0.0, 1.6e7)),
                         [](const auto& i) {
                           return "order" + std::to_string(std::get<0>(i.param)) +
                                  (std::get<1>(i.param) == 0.0 ? "_free" : "_on_winkler");
                         });
