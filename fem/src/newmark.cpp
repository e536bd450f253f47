#include "tbeam/fem/newmark.hpp"

#include <fmt/format.h>

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>

#include "tbeam/core/error.hpp"

namespace tbeam::fem {

NewmarkStats integrate_newmark(
    const Eigen::SparseMatrix<double>& M, const Eigen::SparseMatrix<double>& C,
    const Eigen::SparseMatrix<double>& K, const std::function<void(double, Eigen::VectorXd&)>& load,
    double dt, double t_end, const std::vector<double>& outputs,
    const std::function<void(double, const Eigen::VectorXd&, const Eigen::VectorXd&)>& observer,
    const std::function<void(double)>& progress) {
  constexpr double gamma = 0.5, beta = 0.25;
  const Eigen::Index n = M.rows();
  Eigen::VectorXd u = Eigen::VectorXd::Zero(n), v = Eigen::VectorXd::Zero(n), a(n), f(n), rhs(n);
  NewmarkStats st;
  load(0.0, f);
  ++st.load_evals;
  {
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> mass(M);
    a = mass.solve(f);
  }
  const Eigen::SparseMatrix<double> Keff =
      K + (gamma / (beta * dt)) * C + (1.0 / (beta * dt * dt)) * M;
  // The mesh numbers DOFs along the beam: K_eff is banded and the natural order
  // has no fill (AMD measured no better).
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::NaturalOrdering<int>>
      solver(Keff);
  if (solver.info() != Eigen::Success)
    throw NumericalError(
        fmt::format("Newmark: factorisation of K + 2C/dt + 4M/dt² failed (dt = {} s)", dt));
  // M and C share one compressed pattern on the FE beam: both products in one
  // pass (as the IDA residual does); otherwise two Eigen products.
  const bool fused =
      M.isCompressed() && C.isCompressed() && M.nonZeros() == C.nonZeros() &&
      std::equal(M.outerIndexPtr(), M.outerIndexPtr() + n + 1, C.outerIndexPtr()) &&
      std::equal(M.innerIndexPtr(), M.innerIndexPtr() + M.nonZeros(), C.innerIndexPtr());
  const double a0 = 1.0 / (beta * dt * dt), a1 = gamma / (beta * dt), a2 = 1.0 / (beta * dt),
               a3 = 0.5 / beta - 1.0, a4 = gamma / beta - 1.0, a5 = dt * (0.5 * gamma / beta - 1.0);
  Eigen::VectorXd p(n), q(n), un(n), an(n);
  const long nsteps = static_cast<long>(std::ceil(t_end / dt - 1e-9));
  const long progress_every = std::max(1L, nsteps / 100);
  std::size_t next = 0;
  for (long k = 1; k <= nsteps; ++k) {
    const double t = static_cast<double>(k) * dt;
    load(t, f);
    ++st.load_evals;
    // rhs = f + M (a0 u + a2 v + a3 a) + C (a1 u + a4 v + a5 a)
    p = a0 * u + a2 * v + a3 * a;
    q = a1 * u + a4 * v + a5 * a;
    if (fused) {
      rhs = f;
      const int* colptr = M.outerIndexPtr();
      const int* row = M.innerIndexPtr();
      const double *mv = M.valuePtr(), *cv = C.valuePtr();
      for (Eigen::Index j = 0; j < n; ++j) {
        const double pj = p[j], qj = q[j];
        for (int i = colptr[j]; i < colptr[j + 1]; ++i) rhs[row[i]] += mv[i] * pj + cv[i] * qj;
      }
    } else {
      rhs = f + M * p + C * q;
    }
    un = solver.solve(rhs);
    an = a0 * (un - u) - a2 * v - a3 * a;
    v += dt * ((1.0 - gamma) * a + gamma * an);
    u.swap(un);
    a.swap(an);
    ++st.steps;
    while (next < outputs.size() && outputs[next] < t - 1e-9 * dt) ++next;
    if (next < outputs.size() && std::abs(outputs[next] - t) <= 1e-9 * dt) {
      observer(t, u, v);
      ++next;
    }
    if (progress && k % progress_every == 0) progress(t);
  }
  return st;
}

}  // namespace tbeam::fem
