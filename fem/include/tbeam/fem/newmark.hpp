// tbeam/fem/newmark.hpp — Newmark average-acceleration (γ = 1/2, β = 1/4) for
//   M ü + C u̇ + K u = f(t)
// with constant step: K_eff = K + (γ/(β dt)) C + M/(β dt²) is factored once
// (sparse LDLᵀ); each step is two sparse products and one solve. Unconditionally
// stable, second order, no numerical damping; for C = 0 and f = 0 it conserves
// ½u̇ᵀMu̇ + ½uᵀKu to round-off.
#pragma once

#include <Eigen/Sparse>
#include <functional>
#include <vector>

namespace tbeam::fem {

struct NewmarkStats {
  long steps = 0;
  long load_evals = 0;
};

/// Integrates from t = 0 with u = u̇ = 0 (so ü(0) = M⁻¹ f(0)) with step dt up
/// to t_end. `load(t, f)` writes f(t); `observer(t, u, u̇)` is called after every
/// step whose time is within 1e-9 dt of one of `outputs` (which must lie on the
/// step grid).
NewmarkStats integrate_newmark(
    const Eigen::SparseMatrix<double>& M, const Eigen::SparseMatrix<double>& C,
    const Eigen::SparseMatrix<double>& K, const std::function<void(double, Eigen::VectorXd&)>& load,
    double dt, double t_end, const std::vector<double>& outputs,
    const std::function<void(double, const Eigen::VectorXd&, const Eigen::VectorXd&)>& observer,
    const std::function<void(double)>& progress = {});

}  // namespace tbeam::fem
