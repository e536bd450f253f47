// Integrators: energy conservation (Newmark to round-off, IDA to its tolerance),
// analytic Jacobian against finite differences, the one-pass residual and the
// reduced Newton solver against direct evaluations, failures reported with context.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <algorithm>

#include "small_beam.hpp"
#include "tbeam/core/error.hpp"
#include "tbeam/fem/first_order.hpp"
#include "tbeam/fem/ida_solver.hpp"
#include "tbeam/fem/newmark.hpp"

using namespace tbeam;
using namespace tbeam::fem;

namespace {

double energy(const FeBeam& b, const Vector& u, const Vector& v) {
  return 0.5 * v.dot(b.M() * v) + 0.5 * u.dot(b.K() * u);
}

/// A smooth initial shape (half sine in w over the beam, its slope in θ).
Vector initial_shape(const FeBeam& b) {
  Vector u(b.dofs());
  const double ell = b.layout().length;
  for (int i = 0; i < b.nodes(); ++i) {
    const double x = i * b.layout().h;
    u(2 * i) = 1e-3 * std::sin(M_PI * x / ell);
    u(2 * i + 1) = 1e-3 * M_PI / ell * std::cos(M_PI * x / ell);
  }
  return u;
}

}  // namespace

TEST(Newmark, ConservesEnergyToRoundOffWithoutDamping) {
  const auto beam = test::finite_beam(test::rail_beam(1.6e7), 12.0, 60);  // undamped, on springs
  const int n = beam.dofs();
  // A force pulse at mid-span for 2 ms, then free vibration.
  auto load = [&](double t, Vector& f) {
    f.setZero();
    if (t < 2e-3) f(n / 2 - 1) = 1e4 * std::sin(M_PI * t / 2e-3);
  };
  const double dt = 1e-4;
  std::vector<double> outputs;
  for (int k = 30; k <= 3000; k += 30) outputs.push_back(k * dt);
  std::vector<double> E;
  integrate_newmark(
      {beam.M(), beam.C(), beam.K(), load}, {dt, 0.3}, outputs,
      [&](double, const Vector& u, const Vector& v) { E.push_back(energy(beam, u, v)); });
  ASSERT_EQ(E.size(), outputs.size());
  const double E0 = E.front();
  double drift = 0;
  for (double e : E) drift = std::max(drift, std::abs(e - E0) / E0);
  EXPECT_GT(E0, 0.0);
  // Round-off accumulated over 3000 steps: measured 9.8e-14; the bound leaves two decades.
  EXPECT_LT(drift, 1e-11);
}

/// A single-DOF oscillator m ü + k u = f as 1 × 1 sparse matrices.
struct Oscillator {
  SparseMatrix M, C, K;
  explicit Oscillator(double omega) : M(1, 1), C(1, 1), K(1, 1) {
    M.insert(0, 0) = 1.0;
    C.insert(0, 0) = 0.0;
    K.insert(0, 0) = omega * omega;
    M.makeCompressed(), C.makeCompressed(), K.makeCompressed();
  }
};

TEST(GeneralizedAlpha, ParametersAreChungHulberts) {
  // Closed form (Chung & Hulbert 1993): αm = (2ρ−1)/(ρ+1), αf = ρ/(ρ+1),
  // γ = ½ − αm + αf, β = ¼ (1 − αm + αf)²; ρ∞ = 1 is average acceleration.
  const auto g1 = GeneralizedAlpha::from_rho_inf(1.0);
  EXPECT_EQ(g1.alpha_m, 0.0);
  EXPECT_EQ(g1.alpha_f, 0.0);
  EXPECT_EQ(g1.gamma, 0.5);
  EXPECT_EQ(g1.beta, 0.25);
  const auto g = GeneralizedAlpha::from_rho_inf(0.5);
  EXPECT_DOUBLE_EQ(g.alpha_m, 0.0);
  EXPECT_DOUBLE_EQ(g.alpha_f, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(g.gamma, 5.0 / 6.0);
  EXPECT_DOUBLE_EQ(g.beta, 4.0 / 9.0);
  EXPECT_THROW(GeneralizedAlpha::from_rho_inf(1.1), std::invalid_argument);
  EXPECT_THROW(GeneralizedAlpha::from_rho_inf(-0.1), std::invalid_argument);
}

TEST(GeneralizedAlpha, DampsUnresolvedFrequenciesByRhoInfPerStep) {
  // ω dt = 1e6: far above resolution. The scheme's spectral radius tends to ρ∞
  // there (its design property), so the free response shrinks by ρ∞ per step.
  // At the limit the amplification matrix has the triple eigenvalue −ρ∞
  // (Chung & Hulbert's choice), so |u_k| ∝ k² ρ∞^k: the rate measured over steps
  // k0 … 2 k0 carries a bias 2^(2/k0) − 1, and the finite ω dt splits the triple
  // eigenvalue by ~(ω dt)^(−2/3) = 1e-4. Tolerance: twice the bias plus 1e-3.
  // k0 keeps ρ∞^(2 k0) far above the smallest double.
  const double omega = 1e6, dt = 1.0;
  const Oscillator o(omega);
  auto kick = [](double t, Vector& f) {
    f.setZero(1);
    if (t == 0.0) f(0) = 1.0;  // a0 = 1, then free vibration
  };
  std::vector<double> outputs;
  for (int k = 1; k <= 2000; ++k) outputs.push_back(k * dt);
  for (auto [rho, k0] : {std::pair{0.3, 200}, {0.6, 500}, {0.9, 1000}}) {
    std::vector<double> u;
    integrate_newmark({o.M, o.C, o.K, kick}, {dt, 2 * k0 * dt, rho}, outputs,
                      [&](double, const Vector& x, const Vector&) { u.push_back(std::abs(x(0))); });
    ASSERT_EQ(u.size(), static_cast<std::size_t>(2 * k0));
    // u alternates in sign with (−ρ∞)^k: take the envelope over neighbouring pairs.
    const double a = std::max(u[k0 - 2], u[k0 - 1]), b = std::max(u[2 * k0 - 2], u[2 * k0 - 1]);
    ASSERT_GT(b, 0.0) << "rho_inf " << rho;
    const double rate = std::pow(b / a, 1.0 / k0);
    const double tol = 2.0 * (std::pow(2.0, 2.0 / k0) - 1.0) + 1e-3;
    EXPECT_NEAR(rate / rho, 1.0, tol) << "rho_inf " << rho;
  }
  {
    // ρ∞ = 1 keeps the energy however large ω dt is; ρ∞ = 0 annihilates the
    // response within a few steps (measured against the undamped amplitude).
    std::vector<double> e, undamped, annihilated;
    integrate_newmark({o.M, o.C, o.K, kick}, {dt, 400 * dt, 1.0}, outputs,
                      [&](double, const Vector& x, const Vector& v) {
                        e.push_back(0.5 * v(0) * v(0) + 0.5 * omega * omega * x(0) * x(0));
                        undamped.push_back(std::abs(x(0)));
                      });
    // Round-off only: measured 1.6e-11 relative over 400 steps at ω dt = 1e6; bound 1e-9.
    EXPECT_NEAR(e.back(), e.front(), 1e-9 * e.front());
    integrate_newmark(
        {o.M, o.C, o.K, kick}, {dt, 10 * dt, 0.0}, outputs,
        [&](double, const Vector& x, const Vector&) { annihilated.push_back(std::abs(x(0))); });
    const double scale = *std::max_element(undamped.begin(), undamped.end());
    ASSERT_GT(scale, 0.0);
    EXPECT_LT(annihilated.back(), 1e-12 * scale);
  }
}

TEST(GeneralizedAlpha, IsSecondOrderAtResolvedFrequencies) {
  // ü + u = sin 2t from rest: u = (2 sin t − sin 2t)/3 (closed form; a load
  // that varies, so that where the load is evaluated matters). Error at t = 1
  // for dt = 6.25e-3, 3.125e-3, 1.5625e-3. The observed order tends to 2 with a
  // deviation that halves with dt (measured from dt = 0.05 down: ρ∞ = 0
  // +0.18, +0.12, +0.068, +0.037, +0.019; ρ∞ = 0.5 −0.071, −0.036, −0.018,
  // −0.009, −0.004); on this range it is below 0.04: band 2 ± 0.05. Evaluating
  // the load at t_{n+1} instead of interpolating it drops the order to 1.
  const Oscillator o(1.0);
  auto load = [](double t, Vector& f) { f.setConstant(1, std::sin(2.0 * t)); };
  for (double rho : {1.0, 0.8, 0.5, 0.0}) {
    double err[3];
    int i = 0;
    for (double dt : {6.25e-3, 3.125e-3, 1.5625e-3}) {
      double u1 = 0;
      integrate_newmark({o.M, o.C, o.K, load}, {dt, 1.0, rho}, {1.0},
                        [&](double, const Vector& x, const Vector&) { u1 = x(0); });
      err[i++] = std::abs(u1 - (2.0 * std::sin(1.0) - std::sin(2.0)) / 3.0);
    }
    for (int k = 0; k < 2; ++k) {
      const double order = std::log2(err[k] / err[k + 1]);
      EXPECT_NEAR(order, 2.0, 0.05) << "rho_inf " << rho << ", refinement " << k;
    }
  }
}

TEST(Newmark, InterpolatesOutputsBetweenStepsToTheSchemesAccuracy) {
  // ü + u = sin 2t from rest, u = (2 sin t − sin 2t)/3 (closed form). Outputs
  // off the step grid come from the cubic Hermite interpolant of (u, u̇), whose
  // own error for the exact solution is O(dt⁴) (≤ dt⁴/384 max |d⁴u/dt⁴| ≈ 1e-10
  // here), far below the scheme's O(dt²) error (~1e-5). So an off-grid u must be
  // as accurate as the steps around it (within 10 %: the step error varies
  // slowly), and off-grid u and u̇ errors must fall at order 2 (2 ± 0.1) as dt
  // halves (u̇ inherits the scheme's O(dt²) mismatch between its u and u̇).
  const Oscillator o(1.0);
  auto load = [](double t, Vector& f) { f.setConstant(1, std::sin(2.0 * t)); };
  auto exact = [](double t) { return (2.0 * std::sin(t) - std::sin(2.0 * t)) / 3.0; };
  auto exact_v = [](double t) { return (2.0 * std::cos(t) - 2.0 * std::cos(2.0 * t)) / 3.0; };
  double max_off[2][2] = {{0, 0}, {0, 0}};  // [dt][u, u̇]
  int level = 0;
  for (double dt : {0.01, 0.005}) {
    std::vector<double> outputs;
    for (int k = 50; k <= 150; ++k) {
      outputs.push_back(k * 0.01);
      outputs.push_back(k * 0.01 + 0.37 * dt);
    }
    std::vector<double> t_out, err, err_v;
    integrate_newmark({o.M, o.C, o.K, load}, {dt, 2.0}, outputs,
                      [&](double t, const Vector& x, const Vector& v) {
                        t_out.push_back(t);
                        err.push_back(std::abs(x(0) - exact(t)));
                        err_v.push_back(std::abs(v(0) - exact_v(t)));
                      });
    ASSERT_EQ(t_out.size(), outputs.size());
    for (std::size_t i = 1; i + 1 < t_out.size(); i += 2) {
      EXPECT_DOUBLE_EQ(t_out[i], outputs[i]);
      if (level == 0) {
        EXPECT_LT(err[i], 1.1 * std::max(err[i - 1], err[i + 1])) << "t = " << t_out[i];
      }
      max_off[level][0] = std::max(max_off[level][0], err[i]);
      max_off[level][1] = std::max(max_off[level][1], err_v[i]);
    }
    ++level;
  }
  EXPECT_NEAR(std::log2(max_off[0][0] / max_off[1][0]), 2.0, 0.1);
  EXPECT_NEAR(std::log2(max_off[0][1] / max_off[1][1]), 2.0, 0.1);
}

TEST(Ida, ConservesEnergyToItsTolerance) {
  // BDF2 is dissipative: the energy lost over the run must shrink with rtol
  // (measured: drift = 0.13 × rtol at rtol = 1e-6 and 1e-7 on this beam); the bound is rtol.
  const auto beam = test::finite_beam(test::rail_beam(1.6e7), 12.0, 40);
  const FirstOrderBeam dae(beam);
  const int n = beam.dofs();
  const Vector u0 = initial_shape(beam);
  Eigen::SimplicialLDLT<SparseMatrix> mass(beam.M());
  const Vector a0 = mass.solve(-(beam.K() * u0));
  std::vector<double> y0(2 * n, 0.0), yp0(2 * n, 0.0);
  for (int i = 0; i < n; ++i) {
    y0[i] = u0(i);
    yp0[n + i] = a0(i);
  }
  const double E0 = energy(beam, u0, Vector::Zero(n));
  double previous_drift = 1.0;
  for (double rtol : {1e-6, 1e-7}) {
    IdaOptions o;
    o.rtol = rtol;
    IdaSolver ida(
        dae.pattern(),
        [&](double t, const double* y, const double* yp, double* r) { dae.residual(t, y, yp, r); },
        [&](double, double cj, const double*, const double*, double* v) { dae.jacobian(cj, v); },
        [&](const double* y, double* ewt) {
          for (int i = 0; i < 2 * n; ++i) ewt[i] = 1.0 / (rtol * std::abs(y[i]) + rtol * 1e-3);
        },
        o);
    std::vector<double> outputs;
    for (int k = 1; k <= 20; ++k) outputs.push_back(0.01 * k);
    double drift = 0;
    ida.solve(0.0, y0, yp0, outputs, [&](double, const double* y, const double*) {
      Eigen::Map<const Vector> u(y, n), v(y + n, n);
      drift = std::max(drift, std::abs(energy(beam, u, v) - E0) / E0);
    });
    EXPECT_LT(drift, rtol) << "rtol " << rtol;
    EXPECT_LT(drift, previous_drift);
    previous_drift = drift;
  }
}

/// A short beam with every term switched on: damping, axial force, absorbing
/// layer, a force and a couple part-way through the ramp.
FeBeam everything_beam() {
  Model m = test::rail_beam(1.6e7);
  m.cd = 5000;
  m.N = 2e5;
  BeamLayout b;
  b.length = 3.0;
  b.h = 0.25;
  b.absorb_length = 1.0;
  b.absorb_strength = 300;
  b.ramp = 1e-3;
  b.x_start = 1.1;
  MovingLoad L;
  L.F0 = -1e4;
  L.M0 = 500;
  L.v = 100;
  L.omega = 300;
  return FeBeam(m, L, b);
}

TEST(FirstOrderBeam, ResidualIsTheSemiDiscreteEquation) {
  // The one-pass residual against F written with Eigen's products (an
  // independent evaluation of the same formula): equal to round-off.
  const FeBeam beam = everything_beam();
  const FirstOrderBeam dae(beam);
  const int n = beam.dofs();
  std::vector<double> y(2 * n), yp(2 * n), r(2 * n);
  for (int i = 0; i < 2 * n; ++i) y[i] = 1e-4 * std::sin(i + 1.0), yp[i] = 1e-2 * std::cos(3.0 * i);
  const double t = 7e-4;  // inside the ramp, load part-way along an element
  dae.residual(t, y.data(), yp.data(), r.data());
  Eigen::Map<const Vector> u(y.data(), n), w(y.data() + n, n), up(yp.data(), n),
      wp(yp.data() + n, n);
  Vector f;
  beam.load_vector(t, f);
  ASSERT_GT(f.cwiseAbs().maxCoeff(), 0.0);
  const Vector rw = beam.M() * wp + beam.C() * w + beam.K() * u - f;
  const Vector ru = up - w;
  double scale = 0, err = 0;
  for (int i = 0; i < n; ++i) {
    scale = std::max({scale, std::abs(rw(i)), std::abs(ru(i))});
    err = std::max({err, std::abs(r[i] - ru(i)), std::abs(r[n + i] - rw(i))});
  }
  EXPECT_LT(err, 1e-13 * scale);  // round-off of sums of ~18 terms
}

TEST(FirstOrderBeam, ReducedSolverSolvesTheFullNewtonSystem) {
  // x from the n × n elimination must satisfy the 2n × 2n system J x = b,
  // J from jacobian() (itself checked against finite differences below), for
  // a first factorisation and a refactorisation at another cj.
  const FeBeam beam = everything_beam();
  const FirstOrderBeam dae(beam);
  const int N = dae.size();
  const auto& p = dae.pattern();
  FirstOrderBeam::ReducedSolver solver(dae);
  for (double cj : {2.0e4, 3.1e5}) {
    std::vector<double> values(p.rowind.size());
    dae.jacobian(cj, values.data());
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(N, N);
    for (int j = 0; j < N; ++j)
      for (int k = p.colptr[j]; k < p.colptr[j + 1]; ++k) J(p.rowind[k], j) += values[k];
    Vector b(N), x(N);
    for (int i = 0; i < N; ++i) b(i) = std::cos(0.7 * i) * (i < N / 2 ? 1e-3 : 1e3);
    solver.setup(cj);
    EXPECT_EQ(solver.cj(), cj);
    solver.solve(b.data(), x.data());
    const Vector x_dense = J.lu().solve(b);
    // Both are backward stable; their difference is bounded by cond(J) ε ‖x‖.
    const double cond = J.lu().rcond() > 0 ? 1.0 / J.lu().rcond() : 1e300;
    EXPECT_LT((J * x - b).norm(), 1e-12 * (J.norm() * x.norm())) << "cj " << cj;
    EXPECT_LT((x - x_dense).norm(), 10 * cond * 2.2e-16 * x_dense.norm()) << "cj " << cj;
  }
}

TEST(Ida, ReducedAndFullLinearSolversGiveTheSameRun) {
  // The same DAE, IDA's Newton systems solved by the n × n elimination (user
  // linear solver) or by SUNLinSol_KLU on J: the solutions differ by round-off
  // only, so IDA takes the same steps and ends at the same state.
  const FeBeam beam = everything_beam();
  const FirstOrderBeam dae(beam);
  const int N = dae.size();
  auto residual = [&](double t, const double* y, const double* yp, double* r) {
    dae.residual(t, y, yp, r);
  };
  auto weights = [&](const double*, double* ewt) {
    for (int i = 0; i < N; ++i) ewt[i] = i < N / 2 ? 1.0 / (1e-6 * 1e-4) : 0.0;
  };
  IdaOptions o;
  o.rtol = 1e-6;
  std::vector<double> outputs{5e-4, 1e-3, 2e-3}, zero(N, 0.0), end[2];
  long steps[2] = {0, 0};
  {
    IdaSolver full(
        dae.pattern(), residual,
        [&](double, double cj, const double*, const double*, double* v) { dae.jacobian(cj, v); },
        weights, o);
    steps[0] = full.solve(0.0, zero, zero, outputs,
                          [&](double, const double* y, const double*) { end[0].assign(y, y + N); })
                   .steps;
  }
  {
    FirstOrderBeam::ReducedSolver reduced(dae);
    IdaSolver::LinearSolver linear{[&](double, double cj) { reduced.setup(cj); },
                                   [&](const double* b, double* x) { reduced.solve(b, x); }};
    IdaSolver ida(N, residual, linear, weights, o);
    const auto st =
        ida.solve(0.0, zero, zero, outputs,
                  [&](double, const double* y, const double*) { end[1].assign(y, y + N); });
    steps[1] = st.steps;
    EXPECT_GT(st.jacobian_evals, 0);  // setups are counted as Jacobian evaluations
  }
  EXPECT_EQ(steps[0], steps[1]);
  double scale = 0, diff = 0;
  for (int i = 0; i < N / 2; ++i) {
    scale = std::max(scale, std::abs(end[0][i]));
    diff = std::max(diff, std::abs(end[0][i] - end[1][i]));
  }
  ASSERT_GT(scale, 0.0);
  EXPECT_LT(diff, 1e-9 * scale);  // round-off, amplified over the run: far below rtol
}

TEST(Ida, UserLinearSolverExceptionsAreRethrown) {
  IdaSolver::LinearSolver linear{
      [](double, double) {},
      [](const double*, double*) { throw NumericalError("thrown inside the linear solve"); }};
  IdaSolver ida(
      1, [](double, const double* y, const double* yp, double* r) { r[0] = yp[0] + y[0] - 1.0; },
      linear, [](const double*, double* w) { w[0] = 1.0; }, IdaOptions{});
  try {
    ida.solve(0.0, {0.0}, {1.0}, {1.0}, [](double, const double*, const double*) {});
    FAIL();
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("thrown inside the linear solve"), std::string::npos);
  }
}

TEST(FirstOrderBeam, AnalyticJacobianMatchesFiniteDifferences) {
  const FeBeam beam = everything_beam();
  const FirstOrderBeam dae(beam);
  const int N = dae.size();
  const auto& p = dae.pattern();
  const double cj = 1234.5, t = 2e-3;
  std::vector<double> values(p.rowind.size());
  dae.jacobian(cj, values.data());
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(N, N);
  for (int j = 0; j < N; ++j)
    for (int k = p.colptr[j]; k < p.colptr[j + 1]; ++k) J(p.rowind[k], j) += values[k];
  // Residual is linear in (y, y'): central differences are exact up to round-off.
  std::vector<double> y(N), yp(N), r1(N), r2(N);
  for (int i = 0; i < N; ++i) y[i] = 1e-4 * std::sin(i), yp[i] = 1e-3 * std::cos(i);
  Eigen::MatrixXd Jfd(N, N);
  for (int j = 0; j < N; ++j) {
    const double eps = 1e-6;
    auto a = y, ap = yp, bb = y, bp = yp;
    a[j] += eps, ap[j] += cj * eps, bb[j] -= eps, bp[j] -= cj * eps;  // d/dy + cj d/dy'
    dae.residual(t, a.data(), ap.data(), r1.data());
    dae.residual(t, bb.data(), bp.data(), r2.data());
    for (int i = 0; i < N; ++i) Jfd(i, j) = (r1[i] - r2[i]) / (2 * eps);
  }
  EXPECT_LT((J - Jfd).cwiseAbs().maxCoeff(), 1e-6 * J.cwiseAbs().maxCoeff());
}

TEST(Ida, CallbackExceptionsAreRethrownNotSwallowed) {
  CscPattern p;
  p.n = 1;
  p.colptr = {0, 1};
  p.rowind = {0};
  IdaSolver ida(
      p,
      [](double t, const double*, const double*, double*) {
        if (t > 0.0) throw InputError("test.field", "thrown inside the residual");
      },
      [](double, double cj, const double*, const double*, double* v) { v[0] = cj; },
      [](const double*, double* w) { w[0] = 1.0; }, IdaOptions{});
  EXPECT_THROW(ida.solve(0.0, {0.0}, {0.0}, {1.0}, [](double, const double*, const double*) {}),
               InputError);
}

TEST(Ida, FailureIsANumericalErrorWithTheTimeReached) {
  // y' = −1e6 (y − sin 1e4 t) at an absurd tolerance, 5 steps per output: IDA gives up.
  CscPattern p;
  p.n = 1;
  p.colptr = {0, 1};
  p.rowind = {0};
  IdaOptions o;
  o.max_steps_between_outputs = 5;
  IdaSolver ida(
      p,
      [](double t, const double* y, const double* yp, double* r) {
        r[0] = yp[0] + 1e6 * (y[0] - std::sin(1e4 * t));
      },
      [](double, double cj, const double*, const double*, double* v) { v[0] = cj + 1e6; },
      [](const double* y, double* w) { w[0] = 1.0 / (1e-8 * std::abs(y[0]) + 1e-12); }, o);
  try {
    ida.solve(0.0, {0.0}, {0.0}, {1.0}, [](double, const double*, const double*) {});
    FAIL();
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("IDASolve failed"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("at t = "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("IDA_"), std::string::npos)
        << e.what();  // IDA's flag name
  }
}

TEST(Ida, ASecondSolveStartsAfreshAndRepeatsTheFirst) {
  // The wrapper re-initialises IDA (IDAReInit) on a second call: same
  // callbacks, same options, the same answer and step count to the bit.
  const int N = 2;
  auto residual = [](double, const double* y, const double* yp, double* r) {
    r[0] = yp[0] - y[1];
    r[1] = yp[1] + y[0];
  };
  auto jacobian = [](double, double cj, const double*, const double*, double* values) {
    // CSC of [[cj, -1], [1, cj]]: column 0 rows {0, 1}, column 1 rows {0, 1}
    values[0] = cj;
    values[1] = 1.0;
    values[2] = -1.0;
    values[3] = cj;
  };
  auto weights = [](const double*, double* w) { w[0] = w[1] = 1e6; };
  CscPattern pattern;
  pattern.n = N;
  pattern.colptr = {0, 2, 4};
  pattern.rowind = {0, 1, 0, 1};
  IdaOptions o;
  o.rtol = 1e-6;
  IdaSolver ida(pattern, residual, jacobian, weights, o);
  auto run = [&] {
    double last = 0;
    const auto st = ida.solve(0.0, {1.0, 0.0}, {0.0, -1.0}, {1.0, 2.0},
                              [&](double, const double* y, const double*) { last = y[0]; });
    return std::make_pair(last, st.steps);
  };
  const auto first = run(), second = run();
  EXPECT_EQ(first.first, second.first);
  EXPECT_EQ(first.second, second.second);
  EXPECT_NEAR(first.first, std::cos(2.0), 1e-3);  // a sanity bound, not the point of the test
}
