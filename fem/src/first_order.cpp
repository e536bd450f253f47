// The beam's first-order DAE for IDA and the two ways of solving IDA's Newton
// system with it; the equations are in tbeam/fem/first_order.hpp.
#include "tbeam/fem/first_order.hpp"

#include <fmt/format.h>
#include <klu.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "tbeam/core/error.hpp"

namespace tbeam::fem {
namespace {

bool same_pattern(const SparseMatrix& a, const SparseMatrix& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() && a.isCompressed() && b.isCompressed() &&
         a.nonZeros() == b.nonZeros() &&
         std::equal(a.outerIndexPtr(), a.outerIndexPtr() + a.cols() + 1, b.outerIndexPtr()) &&
         std::equal(a.innerIndexPtr(), a.innerIndexPtr() + a.nonZeros(), b.innerIndexPtr());
}

}  // namespace

FirstOrderBeam::FirstOrderBeam(const FeBeam& beam) : beam_(beam), n_(beam.dofs()) {
  const SparseMatrix& K = beam.K();
  const SparseMatrix& M = beam.M();
  if (!same_pattern(K, M) || !same_pattern(K, beam.C()))
    throw std::logic_error("FirstOrderBeam: K, M and C must share one compressed pattern");
  pattern_.n = 2 * n_;
  pattern_.colptr.push_back(0);
  for (int j = 0; j < n_; ++j) {  // columns of u: cj I (row j), K (rows n + …)
    pattern_.rowind.push_back(j);
    for (SparseMatrix::InnerIterator it(K, j); it; ++it)
      pattern_.rowind.push_back(n_ + static_cast<int>(it.row()));
    pattern_.colptr.push_back(static_cast<int>(pattern_.rowind.size()));
  }
  for (int j = 0; j < n_; ++j) {  // columns of w: −I (row j), cj M + C (rows n + …)
    pattern_.rowind.push_back(j);
    for (SparseMatrix::InnerIterator it(M, j); it; ++it)
      pattern_.rowind.push_back(n_ + static_cast<int>(it.row()));
    pattern_.colptr.push_back(static_cast<int>(pattern_.rowind.size()));
  }
}

void FirstOrderBeam::residual(double t, const double* y, const double* yp, double* r) const {
  const double *u = y, *w = y + n_, *up = yp, *wp = yp + n_;
  double *ru = r, *rw = r + n_;
  for (int i = 0; i < n_; ++i) {
    ru[i] = up[i] - w[i];
    rw[i] = 0.0;
  }
  // rw = K u + C w + M w' in one pass over the shared pattern (column scatter).
  const SparseMatrix &K = beam_.K(), &C = beam_.C(), &M = beam_.M();
  const int* colptr = K.outerIndexPtr();
  const int* row = K.innerIndexPtr();
  const double *kv = K.valuePtr(), *cv = C.valuePtr(), *mv = M.valuePtr();
  for (int j = 0; j < n_; ++j) {
    const double uj = u[j], wj = w[j], wpj = wp[j];
    for (int k = colptr[j]; k < colptr[j + 1]; ++k)
      rw[row[k]] += kv[k] * uj + cv[k] * wj + mv[k] * wpj;
  }
  beam_.add_load(t, rw, -1.0);
}

void FirstOrderBeam::jacobian(double cj, double* values) const {
  const SparseMatrix& K = beam_.K();
  const SparseMatrix& M = beam_.M();
  const SparseMatrix& C = beam_.C();
  std::size_t k = 0;
  for (int j = 0; j < n_; ++j) {
    values[k++] = cj;
    for (SparseMatrix::InnerIterator it(K, j); it; ++it) values[k++] = it.value();
  }
  for (int j = 0; j < n_; ++j) {
    values[k++] = -1.0;
    SparseMatrix::InnerIterator im(M, j), ic(C, j);  // one pattern (checked in the constructor)
    for (; im; ++im, ++ic) values[k++] = cj * im.value() + ic.value();
  }
}

// KLU objects for the n × n matrix S = cj² M + cj C + K, freed by the owner.
struct FirstOrderBeam::ReducedSolver::Klu {
  klu_common common{};
  klu_symbolic* symbolic = nullptr;
  klu_numeric* numeric = nullptr;
  std::vector<double> s_values;   ///< S on the shared pattern
  std::vector<double> a1_values;  ///< cj M + C on the shared pattern
  ~Klu() {
    if (numeric) klu_free_numeric(&numeric, &common);
    if (symbolic) klu_free_symbolic(&symbolic, &common);
  }
};

FirstOrderBeam::ReducedSolver::ReducedSolver(const FirstOrderBeam& dae)
    : dae_(dae), klu_(std::make_unique<Klu>()) {
  klu_defaults(&klu_->common);
  const SparseMatrix& K = dae.beam_.K();
  klu_->s_values.resize(static_cast<std::size_t>(K.nonZeros()));
  klu_->a1_values.resize(static_cast<std::size_t>(K.nonZeros()));
  // The mesh numbers DOFs along the beam, so S is banded (half-bandwidth 2p + 1, p the element
  // order) and the natural order has no fill; KLU's default AMD ordering costs ~2x in every solve
  // here (measured). No BTF: a beam is one irreducible block. KLU's interface takes non-const
  // pointers but does not write the pattern.
  klu_->common.btf = 0;
  klu_->symbolic =
      klu_analyze_given(dae.n_, const_cast<int*>(K.outerIndexPtr()),
                        const_cast<int*>(K.innerIndexPtr()), nullptr, nullptr, &klu_->common);
  if (!klu_->symbolic)
    throw NumericalError(
        fmt::format("KLU: klu_analyze of the reduced {0} x {0} matrix failed (status {1})", dae.n_,
                    klu_->common.status));
}

FirstOrderBeam::ReducedSolver::~ReducedSolver() = default;

void FirstOrderBeam::ReducedSolver::setup(double cj) {
  const SparseMatrix &K = dae_.beam_.K(), &C = dae_.beam_.C(), &M = dae_.beam_.M();
  const auto nnz = static_cast<std::size_t>(K.nonZeros());
  const double *kv = K.valuePtr(), *cv = C.valuePtr(), *mv = M.valuePtr();
  for (std::size_t k = 0; k < nnz; ++k) {
    klu_->a1_values[k] = cj * mv[k] + cv[k];
    klu_->s_values[k] = cj * klu_->a1_values[k] + kv[k];
  }
  int* colptr = const_cast<int*>(K.outerIndexPtr());
  int* row = const_cast<int*>(K.innerIndexPtr());
  bool ok = false;
  if (klu_->numeric) {
    // Same pattern, same pivot order. S is symmetric positive definite for
    // every cj > 0, so the old pivots stay stable; refactor from scratch
    // anyway if the reciprocal pivot growth says otherwise.
    ok = klu_refactor(colptr, row, klu_->s_values.data(), klu_->symbolic, klu_->numeric,
                      &klu_->common) &&
         klu_rcond(klu_->symbolic, klu_->numeric, &klu_->common) &&
         klu_->common.rcond > 1e3 * 2.2e-16;
    if (!ok) klu_free_numeric(&klu_->numeric, &klu_->common);
  }
  if (!ok) {
    klu_->numeric = klu_factor(colptr, row, klu_->s_values.data(), klu_->symbolic, &klu_->common);
    if (!klu_->numeric || klu_->common.status != KLU_OK)
      throw NumericalError(
          fmt::format("KLU: factorisation of cj² M + cj C + K failed (cj = {} 1/s, status {})", cj,
                      klu_->common.status));
  }
  cj_ = cj;
}

void FirstOrderBeam::ReducedSolver::solve(const double* b, double* x) {
  if (!klu_->numeric) throw std::logic_error("ReducedSolver::solve before setup");
  const int n = dae_.n_;
  const double *bu = b, *bw = b + n;
  double *xu = x, *xw = x + n;
  // x_u ← b_w + (cj M + C) b_u (column scatter), then S x_u = that.
  std::copy(bw, bw + n, xu);
  const SparseMatrix& K = dae_.beam_.K();
  const int* colptr = K.outerIndexPtr();
  const int* row = K.innerIndexPtr();
  const double* a1 = klu_->a1_values.data();
  for (int j = 0; j < n; ++j) {
    const double bj = bu[j];
    for (int k = colptr[j]; k < colptr[j + 1]; ++k) xu[row[k]] += a1[k] * bj;
  }
  if (!klu_solve(klu_->symbolic, klu_->numeric, n, 1, xu, &klu_->common))
    throw NumericalError(fmt::format("KLU: klu_solve failed (status {})", klu_->common.status));
  for (int i = 0; i < n; ++i) xw[i] = cj_ * xu[i] - bu[i];
}

}  // namespace tbeam::fem
