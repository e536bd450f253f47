#include "tbeam/fem/moving_frame_start.hpp"

#include <fmt/format.h>
#include <klu.h>

#include <Eigen/SparseCore>
#include <algorithm>
#include <complex>

#include "tbeam/core/error.hpp"

namespace tbeam::fem {

using cplx = std::complex<double>;
using CSparse = Eigen::SparseMatrix<cplx>;

std::vector<std::vector<double>> fornberg_weights(double z, const std::vector<double>& x, int m) {
  const int n = static_cast<int>(x.size()) - 1;
  std::vector<std::vector<double>> c(static_cast<std::size_t>(m + 1),
                                     std::vector<double>(x.size(), 0.0));
  double c1 = 1.0, c4 = x[0] - z;
  c[0][0] = 1.0;
  for (int i = 1; i <= n; ++i) {
    const int mn = std::min(i, m);
    double c2 = 1.0;
    const double c5 = c4;
    c4 = x[static_cast<std::size_t>(i)] - z;
    for (int j = 0; j < i; ++j) {
      const double c3 = x[static_cast<std::size_t>(i)] - x[static_cast<std::size_t>(j)];
      c2 *= c3;
      if (j == i - 1)
        for (int k = mn; k >= 1; --k) c[k][i] = c1 * (k * c[k - 1][i - 1] - c5 * c[k][i - 1]) / c2;
      if (j == i - 1) c[0][i] = -c1 * c5 * c[0][i - 1] / c2;
      for (int k = mn; k >= 1; --k) c[k][j] = (c4 * c[k][j] - k * c[k - 1][j]) / c3;
      c[0][j] = c4 * c[0][j] / c3;
    }
    c1 = c2;
  }
  return c;
}

namespace {

/// Points of D's stencil: five for the two-node element (D fourth order,
/// D² third, fourth on a uniform spacing), seven for the Lagrange elements,
/// whose stencil is on every p-th node (a spacing of one element, p node
/// spacings; D sixth order).
int stencil_points(int order) {
  return order == 1 ? 5 : 7;
}

/// D and D² on the beam's DOFs.
struct FrameDerivatives {
  SparseMatrix D, D2;
};

/// D and D² on the beam's DOFs. On a mesh of elements of p node spacings,
/// translating by one element maps the semi-discrete beam onto itself, so in
/// the steady state each class of node (its place r = 0 … p − 1 in its
/// element) follows a field of its own, U_r(x − vt), which are not one field
/// (a Lagrange element's vertex and interior nodes respond unlike): each
/// node's w and θ are differentiated over the nearest nodes of its own class
/// (every p-th node; shifted inwards at the ends). For p = 1 that is every node.
FrameDerivatives frame_derivatives(const FeBeam& beam) {
  const int nodes = beam.nodes(), n = beam.dofs(), p = beam.order();
  const int points = stencil_points(p);
  std::vector<Eigen::Triplet<double>> t1, t2;
  for (int i = 0; i < nodes; ++i) {
    const int r = i % p, in_class = (nodes - 1 - r) / p + 1, m = (i - r) / p;
    const int first = std::clamp(m - points / 2, 0, std::max(0, in_class - points));
    std::vector<int> at;
    for (int j = first; j < std::min(first + points, in_class); ++j) at.push_back(r + p * j);
    std::vector<double> x;
    for (int j : at) x.push_back(beam.node_x(j));
    const auto w = fornberg_weights(beam.node_x(i), x, 2);
    for (std::size_t j = 0; j < x.size(); ++j)
      for (int d = 0; d < 2; ++d) {
        const int row = 2 * i + d, col = 2 * at[j] + d;
        t1.emplace_back(row, col, w[1][j]);
        t2.emplace_back(row, col, w[2][j]);
      }
  }
  FrameDerivatives d;
  d.D.resize(n, n);
  d.D2.resize(n, n);
  d.D.setFromTriplets(t1.begin(), t1.end());
  d.D2.setFromTriplets(t2.begin(), t2.end());
  return d;
}

/// The loads' complex amplitude on the DOFs at t = 0: F0, M0 at x_L(0) + o_i,
/// times s_i e^{iφ_i} (a train; the single load: 1).
Eigen::VectorXcd load_amplitude(const FeBeam& beam) {
  Eigen::VectorXcd f = Eigen::VectorXcd::Zero(beam.dofs());
  int first = 0;
  ElementVector fe;
  for (const TrainLoad& l : beam.loads()) {
    beam.load_shape(beam.load_position(0.0) + l.offset - beam.origin(), first, fe);
    const cplx c = l.scale * std::polar(1.0, l.phase);
    for (int i = 0; i < fe.size(); ++i) f(first + i) += c * fe(i);
  }
  return f;
}

/// The matrix of (∗), K + C (iω − vD) + M (iω − vD)², with
/// (iω − vD)² = −ω² I − 2iωv D + v² D²: its real part K − ω² M − v C D +
/// v² M D² and its imaginary part ω C − 2ωv M D, each from real products.
CSparse frame_matrix(const FeBeam& beam, const FrameDerivatives& d) {
  const double v = beam.load().v, w = beam.load().omega;
  const SparseMatrix &M = beam.M(), &C = beam.C(), &K = beam.K();
  const SparseMatrix CD = C * d.D, MD = M * d.D, MD2 = M * d.D2;
  const SparseMatrix re = K - (w * w) * M - v * CD + (v * v) * MD2;
  const SparseMatrix im = w * C - (2.0 * w * v) * MD;
  return re.cast<cplx>() + cplx(0.0, 1.0) * im.cast<cplx>();
}

/// KLU (SuiteSparse, as IDA's Newton systems) on a complex matrix, its handles
/// freed on every path.
struct KluComplex {
  klu_common common{};
  klu_symbolic* symbolic = nullptr;
  klu_numeric* numeric = nullptr;
  KluComplex() { klu_defaults(&common); }
  KluComplex(const KluComplex&) = delete;
  KluComplex& operator=(const KluComplex&) = delete;
  ~KluComplex() {
    if (numeric) klu_z_free_numeric(&numeric, &common);
    if (symbolic) klu_free_symbolic(&symbolic, &common);
  }
  /// x ← A⁻¹ x for compressed (column-major) A; false if A is singular.
  bool solve(CSparse& A, Eigen::VectorXcd& x) {
    const int n = static_cast<int>(A.rows());
    symbolic = klu_analyze(n, A.outerIndexPtr(), A.innerIndexPtr(), &common);
    if (!symbolic) return false;
    // std::complex<double> is two doubles (re, im): KLU's complex layout
    numeric = klu_z_factor(A.outerIndexPtr(), A.innerIndexPtr(),
                           reinterpret_cast<double*>(A.valuePtr()), symbolic, &common);
    if (!numeric || common.status != KLU_OK) return false;
    return klu_z_solve(symbolic, numeric, n, 1, reinterpret_cast<double*>(x.data()), &common) != 0;
  }
};

Eigen::VectorXcd solve_frame(const FeBeam& beam, const FrameDerivatives& d) {
  const int n = beam.dofs();
  const double v = beam.load().v, w = beam.load().omega;
  CSparse A = frame_matrix(beam, d);
  Eigen::VectorXcd F = load_amplitude(beam);
  if (beam.layout().shift_elements > 0) {  // the moving beam's held front node (FeBeam)
    A.prune([n](Eigen::Index r, Eigen::Index c, const cplx&) { return r < n - 2 || r == c; });
    for (int k = n - 2; k < n; ++k) {
      A.coeffRef(k, k) = 1.0;
      F(k) = 0.0;
    }
  }
  A.makeCompressed();
  Eigen::VectorXcd U = F;
  KluComplex lu;
  if (!lu.solve(A, U))
    throw NumericalError(fmt::format(
        "the moving-frame steady state: its matrix is singular (v = {} m/s, omega = {} rad/s, "
        "{} DOFs; KLU status {}); give fem.start = \"rest\"",
        v, w, n, lu.common.status));
  if (!U.allFinite())
    throw NumericalError(fmt::format(
        "the moving-frame steady state is not finite (v = {} m/s, omega = {} rad/s, {} DOFs); "
        "give fem.start = \"rest\"",
        v, w, n));
  return U;
}

}  // namespace

Eigen::VectorXcd moving_frame_field(const FeBeam& beam) {
  return solve_frame(beam, frame_derivatives(beam));
}

InitialState moving_frame_start(const FeBeam& beam) {
  const FrameDerivatives d = frame_derivatives(beam);
  const Eigen::VectorXcd U = solve_frame(beam, d);
  InitialState s;
  s.u = U.real();
  // u̇(0) = Re((iω − vD) U) = −ω Im U − v D Re U
  s.v = -beam.load().omega * U.imag() - beam.load().v * (d.D * s.u);
  if (!s.v.allFinite())
    throw NumericalError(fmt::format(
        "the moving-frame start is not finite (v = {} m/s, omega = {} rad/s, {} DOFs); give "
        "fem.start = \"rest\"",
        beam.load().v, beam.load().omega, beam.dofs()));
  return s;
}

}  // namespace tbeam::fem
