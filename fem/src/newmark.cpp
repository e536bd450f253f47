#include "tbeam/fem/newmark.hpp"

#include <fmt/format.h>

#include <Eigen/SparseCholesky>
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
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(Keff);
  if (solver.info() != Eigen::Success)
    throw NumericalError(
        fmt::format("Newmark: factorisation of K + 2C/dt + 4M/dt² failed (dt = {} s)", dt));
  const long nsteps = static_cast<long>(std::ceil(t_end / dt - 1e-9));
  const long progress_every = std::max(1L, nsteps / 100);
  std::size_t next = 0;
  for (long k = 1; k <= nsteps; ++k) {
    const double t = static_cast<double>(k) * dt;
    load(t, f);
    ++st.load_evals;
    rhs = f + M * (u / (beta * dt * dt) + v / (beta * dt) + (0.5 / beta - 1.0) * a) +
          C * ((gamma / (beta * dt)) * u + (gamma / beta - 1.0) * v +
               dt * (0.5 * gamma / beta - 1.0) * a);
    Eigen::VectorXd un = solver.solve(rhs);
    Eigen::VectorXd an = (un - u) / (beta * dt * dt) - v / (beta * dt) - (0.5 / beta - 1.0) * a;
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
