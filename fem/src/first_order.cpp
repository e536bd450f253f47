#include "tbeam/fem/first_order.hpp"

namespace tbeam::fem {

FirstOrderBeam::FirstOrderBeam(const FeBeam& beam) : beam_(beam), n_(beam.dofs()), f_(beam.dofs()) {
  const SparseMatrix& K = beam.K();
  const SparseMatrix& M = beam.M();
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
  Eigen::Map<const Vector> u(y, n_), w(y + n_, n_), up(yp, n_), wp(yp + n_, n_);
  Eigen::Map<Vector> ru(r, n_), rw(r + n_, n_);
  beam_.load_vector(t, f_);
  ru = up - w;
  rw = beam_.M() * wp + beam_.C() * w + beam_.K() * u - f_;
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
    SparseMatrix::InnerIterator im(M, j), ic(C, j);  // same pattern (FeBeam builds all three alike)
    for (; im; ++im, ++ic) values[k++] = cj * im.value() + ic.value();
  }
}

}  // namespace tbeam::fem
