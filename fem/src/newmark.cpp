// Newmark / generalized-α (Chung & Hulbert 1993) with constant step; the
// scheme is stated in tbeam/fem/newmark.hpp.
#include "tbeam/fem/newmark.hpp"

#include <fmt/format.h>

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tbeam/core/error.hpp"

namespace tbeam::fem {
namespace {

bool same_pattern(const Eigen::SparseMatrix<double>& a, const Eigen::SparseMatrix<double>& b) {
  return a.isCompressed() && b.isCompressed() && a.cols() == b.cols() &&
         a.nonZeros() == b.nonZeros() &&
         std::equal(a.outerIndexPtr(), a.outerIndexPtr() + a.cols() + 1, b.outerIndexPtr()) &&
         std::equal(a.innerIndexPtr(), a.innerIndexPtr() + a.nonZeros(), b.innerIndexPtr());
}

}  // namespace

GeneralizedAlpha GeneralizedAlpha::from_rho_inf(double rho_inf) {
  if (!(rho_inf >= 0.0 && rho_inf <= 1.0))
    throw std::invalid_argument(fmt::format("rho_inf = {} outside [0, 1]", rho_inf));
  GeneralizedAlpha g;
  g.rho_inf = rho_inf;
  if (rho_inf < 1.0) {
    g.alpha_m = (2.0 * rho_inf - 1.0) / (rho_inf + 1.0);
    g.alpha_f = rho_inf / (rho_inf + 1.0);
  }  // ρ∞ = 1: α_m = α_f = 0, the average-acceleration rule
  g.gamma = 0.5 - g.alpha_m + g.alpha_f;
  g.beta = 0.25 * (1.0 - g.alpha_m + g.alpha_f) * (1.0 - g.alpha_m + g.alpha_f);
  return g;
}

namespace {

/// rhs += M p + C q − αf K u, in one pass over the shared pattern when `fused`.
void add_products(const NewmarkProblem& pr, bool fused, double af, const Eigen::VectorXd& p,
                  const Eigen::VectorXd& q, const Eigen::VectorXd& u, Eigen::VectorXd& rhs) {
  if (!fused) {
    rhs += pr.M * p + pr.C * q;
    if (af != 0.0) rhs -= af * (pr.K * u);
    return;
  }
  const Eigen::Index n = pr.M.rows();
  const int* colptr = pr.M.outerIndexPtr();
  const int* row = pr.M.innerIndexPtr();
  const double *mv = pr.M.valuePtr(), *cv = pr.C.valuePtr(), *kv = pr.K.valuePtr();
  if (af == 0.0) {
    for (Eigen::Index j = 0; j < n; ++j) {
      const double pj = p[j], qj = q[j];
      for (int i = colptr[j]; i < colptr[j + 1]; ++i) rhs[row[i]] += mv[i] * pj + cv[i] * qj;
    }
    return;
  }
  for (Eigen::Index j = 0; j < n; ++j) {
    const double pj = p[j], qj = q[j], rj = -af * u[j];
    for (int i = colptr[j]; i < colptr[j + 1]; ++i)
      rhs[row[i]] += mv[i] * pj + cv[i] * qj + kv[i] * rj;
  }
}

/// An output at t_out = t_n + s dt inside a step: cubic Hermite on (u, v) at
/// both ends, O(dt⁴) locally, below the scheme's O(dt²).
void observe_hermite(double t_out, double s, double dt, const Eigen::VectorXd& u,
                     const Eigen::VectorXd& v, const Eigen::VectorXd& un, const Eigen::VectorXd& vn,
                     Eigen::VectorXd& ui, Eigen::VectorXd& vi, const NewmarkObserver& observer) {
  const double s2 = s * s, s3 = s2 * s;
  ui = (2 * s3 - 3 * s2 + 1) * u + (dt * (s3 - 2 * s2 + s)) * v + (3 * s2 - 2 * s3) * un +
       (dt * (s3 - s2)) * vn;
  vi = ((6 * s2 - 6 * s) / dt) * (u - un) + (3 * s2 - 4 * s + 1) * v + (3 * s2 - 2 * s) * vn;
  observer(t_out, ui, vi);
}

}  // namespace

NewmarkStats integrate_newmark(const NewmarkProblem& problem, const NewmarkOptions& options,
                               const std::vector<double>& outputs, const NewmarkObserver& observer,
                               const std::function<void(double)>& progress) {
  const auto& M = problem.M;
  const auto& C = problem.C;
  const auto& K = problem.K;
  const auto& load = problem.load;
  const double dt = options.dt, t_end = options.t_end;
  const GeneralizedAlpha g = GeneralizedAlpha::from_rho_inf(options.rho_inf);
  const double am = g.alpha_m, af = g.alpha_f, gamma = g.gamma, beta = g.beta;
  const Eigen::Index n = M.rows();
  Eigen::VectorXd u = Eigen::VectorXd::Zero(n), v = Eigen::VectorXd::Zero(n), a(n), f(n), f_old(n),
                  rhs(n);
  NewmarkStats st;
  if (problem.u0) u = *problem.u0;
  if (problem.v0) v = *problem.v0;
  load(0.0, f);
  ++st.load_evals;
  {
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> mass(M);
    a = mass.solve(f - C * v - K * u);  // consistent start: M a0 = f(0) − C v0 − K u0
  }
  // Newmark coefficients: a_{n+1} = c0 (u_{n+1} − u_n) − c2 v_n − c3 a_n,
  // v_{n+1} = c1 (u_{n+1} − u_n) − c4 v_n − c5 a_n.
  const double c0 = 1.0 / (beta * dt * dt), c1 = gamma / (beta * dt), c2 = 1.0 / (beta * dt),
               c3 = 0.5 / beta - 1.0, c4 = gamma / beta - 1.0, c5 = dt * (0.5 * gamma / beta - 1.0);
  const Eigen::SparseMatrix<double> Keff =
      (1.0 - af) * K + ((1.0 - af) * c1) * C + ((1.0 - am) * c0) * M;
  // The mesh numbers DOFs along the beam: K_eff is banded and the natural order
  // has no fill (AMD measured no better).
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::NaturalOrdering<int>>
      solver(Keff);
  if (solver.info() != Eigen::Success)
    throw NumericalError(fmt::format(
        "Newmark: factorisation of the effective stiffness failed (dt = {} s, rho_inf = {})", dt,
        options.rho_inf));
  // M, C (and K) share one compressed pattern on the FE beam: the products in
  // one pass (as the IDA residual does); otherwise Eigen's products.
  const bool fused = same_pattern(M, C) && (af == 0.0 || same_pattern(M, K));
  Eigen::VectorXd p(n), q(n), un(n), vn(n), an(n), ui(n), vi(n);
  const long nsteps = static_cast<long>(std::ceil(t_end / dt - 1e-9));
  const long progress_every = std::max(1L, nsteps / 100);
  std::size_t next = 0;
  for (long k = 1; k <= nsteps; ++k) {
    const double t = static_cast<double>(k) * dt;
    if (af != 0.0) f_old = f;
    load(t, f);
    ++st.load_evals;
    // Balance at n+1−α: M a_{n+1−αm} + C v_{n+1−αf} + K u_{n+1−αf} = (1−αf) f_{n+1} + αf f_n,
    // x_{n+1−α} = (1−α) x_{n+1} + α x_n, solved for u_{n+1}:
    //   K_eff u_{n+1} = f_α + M p + C q − αf K u_n,
    //   p = (1−αm)(c0 u + c2 v + c3 a) − αm a,  q = (1−αf)(c1 u + c4 v + c5 a) − αf v.
    p = (1.0 - am) * (c0 * u + c2 * v + c3 * a) - am * a;
    q = (1.0 - af) * (c1 * u + c4 * v + c5 * a) - af * v;
    if (af != 0.0)
      rhs = (1.0 - af) * f + af * f_old;
    else
      rhs = f;
    add_products(problem, fused, af, p, q, u, rhs);
    un = solver.solve(rhs);
    an = c0 * (un - u) - c2 * v - c3 * a;
    vn = v + dt * ((1.0 - gamma) * a + gamma * an);
    // Outputs inside (t − dt, t): cubic Hermite on (u, v) at both ends, O(dt⁴)
    // locally, below the scheme's O(dt²); outputs on the step are the step.
    while (next < outputs.size() && outputs[next] < t - 1e-9 * dt) {
      const double s_in = (outputs[next] - (t - dt)) / dt;
      // (an output at or before the previous step was passed already)
      if (s_in > 1e-9) observe_hermite(outputs[next], s_in, dt, u, v, un, vn, ui, vi, observer);
      ++next;
    }
    u.swap(un);
    v.swap(vn);
    a.swap(an);
    ++st.steps;
    if (next < outputs.size() && std::abs(outputs[next] - t) <= 1e-9 * dt) {
      observer(t, u, v);
      ++next;
    }
    if (problem.after_step && problem.after_step(t, u, v, a) && af != 0.0) {
      load(t, f);  // f_n in the new indexing, for the next step's balance (f_old)
      ++st.load_evals;
    }
    if (progress && k % progress_every == 0) progress(t);
    if (problem.stop && problem.stop(t)) break;
  }
  return st;
}

}  // namespace tbeam::fem
