// tbeam/fem/ida_solver.hpp — a thin C++ owner of SUNDIALS IDA for
// F(t, y, y') = 0, its Newton systems solved either by SUNLinSol_KLU on a sparse
// Jacobian or by a linear solver the caller supplies.
//
// It knows nothing of beams (after deal.II's SUNDIALS::IDA): the caller gives
// residual, Jacobian (dF/dy + cj dF/dy' into a fixed CSC pattern) or
// setup/solve, error-weight and observer callbacks. SUNDIALS handles are held by RAII owners, every
// return code is checked and reported with the function's name, and no
// exception crosses a C frame: a callback's exception is captured, IDA is told
// the failure is unrecoverable, and the exception is rethrown after IDASolve.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace tbeam::fem {

/// A compressed-sparse-column pattern (0-based), n × n.
struct CscPattern {
  int n = 0;
  std::vector<int> colptr;  ///< n + 1 entries
  std::vector<int> rowind;  ///< nnz entries
};

struct IdaOptions {
  double rtol = 1e-4;
  int max_order = 2;       ///< BDF orders 3–5 are unstable on lightly damped high modes
  double max_step = 0.0;   ///< 0: IDA's default (none)
  double init_step = 0.0;  ///< 0: IDA's estimate
  double delta_cj_lsetup =
      0.25;  ///< IDASetDeltaCjLSetup: refactor when cj changes by more than this
  long max_steps_between_outputs = 100000;
  /// Compiled vector kernels in place of Debian's unoptimised serial ones
  /// (nvector_kernels.hpp); false only to measure the difference.
  bool fast_vector_ops = true;
};

struct IdaStats {
  long steps = 0, residual_evals = 0, jacobian_evals = 0, linear_setups = 0, nonlinear_iters = 0,
       nonlinear_conv_fails = 0, error_test_fails = 0;
  int last_order = 0;
  double last_step = 0.0;
};

class IdaSolver {
 public:
  using Residual = std::function<void(double t, const double* y, const double* yp, double* r)>;
  /// Fill `values` (aligned with the pattern's rowind) with dF/dy + cj dF/dy'.
  using Jacobian =
      std::function<void(double t, double cj, const double* y, const double* yp, double* values)>;
  /// Error weights ewt_i (IDA: ||e|| = sqrt(mean((e_i ewt_i)²)); 0 excludes a component).
  using Weights = std::function<void(const double* y, double* ewt)>;
  using Observer = std::function<void(double t, const double* y, const double* yp)>;

  /// A linear solver of the caller's own for IDA's Newton systems (after
  /// deal.II's setup_jacobian / solve_with_jacobian): setup(t, cj) prepares
  /// J = dF/dy + cj dF/dy'; solve(b, x) writes x = J⁻¹ b for the J of the last
  /// setup (IDA itself rescales x when cj has moved since, as for any direct
  /// solver).
  struct LinearSolver {
    std::function<void(double t, double cj)> setup;
    std::function<void(const double* b, double* x)> solve;
  };

  /// Newton systems solved by SUNLinSol_KLU on the given sparse Jacobian.
  IdaSolver(CscPattern pattern, Residual residual, Jacobian jacobian, Weights weights,
            IdaOptions options);
  /// Newton systems solved by `linear` (n unknowns). IDA sees a direct solver
  /// with an opaque matrix: `linear.setup` runs where a Jacobian would be
  /// evaluated, and counts as one.
  IdaSolver(int n, Residual residual, LinearSolver linear, Weights weights, IdaOptions options);
  ~IdaSolver();
  IdaSolver(const IdaSolver&) = delete;
  IdaSolver& operator=(const IdaSolver&) = delete;

  /// Integrates from t0 with consistent (y0, yp0), calling `observer` at each of
  /// the ascending `outputs` (> t0). Throws NumericalError on IDA failure, with
  /// the time reached and IDA's flag. May be called again: each call starts
  /// afresh (IDAReInit) with the same callbacks and options; the statistics
  /// returned are those of that call. `init_step` > 0 replaces the options'
  /// first step for this call (a restart that knows its step size). `stop`,
  /// if given, is asked after each output: true ends the call there.
  IdaStats solve(double t0, const std::vector<double>& y0, const std::vector<double>& yp0,
                 const std::vector<double>& outputs, const Observer& observer,
                 double init_step = 0.0, const std::function<bool()>& stop = {});

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace tbeam::fem
