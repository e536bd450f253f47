// tbeam/fem/newmark.hpp — Newmark's method in the generalized-α form of
// Chung & Hulbert (J. Appl. Mech. 60, 1993) for
//   M ü + C u̇ + K u = f(t),
// constant step dt. Balance at n+1−α:
//   M a_{n+1−αm} + C v_{n+1−αf} + K u_{n+1−αf} = (1−αf) f_{n+1} + αf f_n,
//   x_{n+1−α} = (1−α) x_{n+1} + α x_n,
//   u_{n+1} = u_n + dt v_n + dt² ((½ − β) a_n + β a_{n+1}),
//   v_{n+1} = v_n + dt ((1 − γ) a_n + γ a_{n+1}),
// with αm = (2ρ∞ − 1)/(ρ∞ + 1), αf = ρ∞/(ρ∞ + 1), γ = ½ − αm + αf,
// β = ¼ (1 − αm + αf)²: second order, unconditionally stable, and the spectral
// radius of one step tends to ρ∞ as ω dt → ∞ (high-frequency damping) while it
// is 1 − O((ω dt)⁴) for resolved frequencies (docs/verification.md, "Convergence
// studies", gives the damping per step measured for ρ∞ = 0.5). ρ∞ = 1 is the average-acceleration
// rule (αm = αf = 0, γ = ½, β = ¼; the Chung–Hulbert formulas at ρ∞ = 1 give
// the same steps): no numerical damping, and for C = 0, f = 0 it conserves
// ½u̇ᵀMu̇ + ½uᵀKu to round-off. The effective matrix
//   K_eff = (1−αf) K + (1−αf) γ/(β dt) C + (1−αm)/(β dt²) M
// is factored once (sparse LDLᵀ); a step is one fused product pass and one solve.
#pragma once

#include <Eigen/Sparse>
#include <functional>
#include <vector>

namespace tbeam::fem {

/// The scheme's parameters for a given ρ∞ ∈ [0, 1] (std::invalid_argument outside).
struct GeneralizedAlpha {
  double rho_inf = 1.0, alpha_m = 0.0, alpha_f = 0.0, gamma = 0.5, beta = 0.25;
  static GeneralizedAlpha from_rho_inf(double rho_inf);
};

struct NewmarkStats {
  long steps = 0;
  long load_evals = 0;
};

/// M ü + C u̇ + K u = f(t); `load(t, f)` writes f(t). The matrices are held
/// by reference for the duration of the call.
struct NewmarkProblem {
  const Eigen::SparseMatrix<double>& M;
  const Eigen::SparseMatrix<double>& C;
  const Eigen::SparseMatrix<double>& K;
  std::function<void(double, Eigen::VectorXd&)> load;
  /// Optional, after each step and its outputs: after_step(t, u, u̇, ü) may
  /// move the state (a mesh that follows the load re-indexes it; the matrices
  /// must be the same in the new indexing) and returns true when it did, so
  /// that f(t), where the next step reads it (α_f ≠ 0), is evaluated again in
  /// the new indexing.
  std::function<bool(double, Eigen::VectorXd&, Eigen::VectorXd&, Eigen::VectorXd&)> after_step =
      nullptr;
  /// Optional, after each step, its outputs and after_step: stop(t) true ends
  /// the integration at t (before t_end).
  std::function<bool(double)> stop = nullptr;
  /// Optional: the state (u, u̇) at t = 0, of M.rows() entries each; null:
  /// rest. ü(0) = M⁻¹ (f(0) − C u̇ − K u).
  const Eigen::VectorXd* u0 = nullptr;
  const Eigen::VectorXd* v0 = nullptr;
};

struct NewmarkOptions {
  double dt = 0.0;       ///< step [s]
  double t_end = 0.0;    ///< last time [s]
  double rho_inf = 1.0;  ///< generalized-α spectral radius at ω dt → ∞, [0, 1]
};

using NewmarkObserver = std::function<void(double, const Eigen::VectorXd&, const Eigen::VectorXd&)>;

/// Integrates from t = 0 with u = u̇ = 0 (so ü(0) = M⁻¹ f(0)), or from the
/// problem's u0, v0, with step dt up
/// to t_end. `observer(t, u, u̇)` is called for each of the ascending `outputs`
/// in (0, t_end]: at a step when the output is within 1e-9 dt of it, otherwise
/// from the cubic Hermite interpolant of (u, u̇) over the step that contains it.
NewmarkStats integrate_newmark(const NewmarkProblem& problem, const NewmarkOptions& options,
                               const std::vector<double>& outputs, const NewmarkObserver& observer,
                               const std::function<void(double)>& progress = {});

}  // namespace tbeam::fem
