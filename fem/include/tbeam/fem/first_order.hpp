// tbeam/fem/first_order.hpp — the beam as the DAE IDA integrates.
//
// y = (u, w), w = u̇:  F(t, y, y') = ( u' − w ,  M w' + C w + K u − f(t) ) = 0.
// IDA's Newton matrix is J = dF/dy + cj dF/dy' = [[cj I, −I], [K, cj M + C]].
// Two ways to solve J x = b:
//   * jacobian(): J itself in CSC, one pattern built once, for SUNLinSol_KLU
//     on the 2n × 2n system;
//   * ReducedSolver: eliminate the velocity block. With x = (x_u, x_w),
//       row 1:  cj x_u − x_w = b_u               ⇒  x_w = cj x_u − b_u
//       row 2:  K x_u + (cj M + C) x_w = b_w      ⇒
//               (cj² M + cj C + K) x_u = b_w + (cj M + C) b_u,
//     an n × n sparse solve (KLU) with the matrix Newmark factors, plus one
//     sparse product and one vector update.
// K, M and C share one sparsity pattern (FeBeam assembles all three from the
// same element triplets); the constructor checks it.
#pragma once

#include <memory>

#include "tbeam/fem/beam.hpp"
#include "tbeam/fem/ida_solver.hpp"

namespace tbeam::fem {

class FirstOrderBeam {
 public:
  explicit FirstOrderBeam(const FeBeam& beam);
  int size() const { return 2 * n_; }
  const CscPattern& pattern() const { return pattern_; }
  /// F(t, y, y'), one pass over the shared pattern of K, M and C.
  void residual(double t, const double* y, const double* yp, double* r) const;
  /// J's values aligned with pattern().
  void jacobian(double cj, double* values) const;

  /// Solves J x = b through the n × n system above; factors once per setup().
  class ReducedSolver {
   public:
    explicit ReducedSolver(const FirstOrderBeam& dae);
    ~ReducedSolver();
    ReducedSolver(const ReducedSolver&) = delete;
    ReducedSolver& operator=(const ReducedSolver&) = delete;
    /// Factor cj² M + cj C + K (KLU: symbolic analysis once, then numeric
    /// refactorisations on the same pattern). Throws NumericalError if singular.
    void setup(double cj);
    /// x = J(cj)⁻¹ b with the cj of the last setup(); b and x have 2n entries.
    void solve(const double* b, double* x);
    double cj() const { return cj_; }

   private:
    struct Klu;
    const FirstOrderBeam& dae_;
    std::unique_ptr<Klu> klu_;
    double cj_ = 0.0;
  };

 private:
  const FeBeam& beam_;
  int n_;
  CscPattern pattern_;
};

}  // namespace tbeam::fem
