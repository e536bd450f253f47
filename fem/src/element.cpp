#include "tbeam/fem/element.hpp"

#include <cmath>
#include <stdexcept>

namespace tbeam::fem {

namespace {

/// n-point Gauss–Legendre on [0, 1] (n = 1 … 4): exact to degree 2n − 1.
void gauss(int n, double* x, double* w) {
  static const double s35 = std::sqrt(3.0 / 5.0), s13 = std::sqrt(1.0 / 3.0);
  const double a = std::sqrt(3.0 / 7.0 - 2.0 / 7.0 * std::sqrt(6.0 / 5.0));
  const double b = std::sqrt(3.0 / 7.0 + 2.0 / 7.0 * std::sqrt(6.0 / 5.0));
  const double wa = (18.0 + std::sqrt(30.0)) / 36.0, wb = (18.0 - std::sqrt(30.0)) / 36.0;
  const double p1[1] = {0}, w1[1] = {2}, p2[2] = {-s13, s13}, w2[2] = {1, 1};
  const double p3[3] = {-s35, 0, s35}, w3[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
  const double p4[4] = {-b, -a, a, b}, w4[4] = {wb, wa, wa, wb};
  const double* P[4] = {p1, p2, p3, p4};
  const double* W[4] = {w1, w2, w3, w4};
  for (int q = 0; q < n; ++q) {
    x[q] = 0.5 * (P[n - 1][q] + 1.0);
    w[q] = 0.5 * W[n - 1][q];
  }
}

}  // namespace

TimoshenkoElement::TimoshenkoElement(const Model& model, double h, int order)
    : model_(model), h_(h), order_(order) {
  if (order < 1 || order > kMaxElementOrder)
    throw std::logic_error("TimoshenkoElement: order must be 1, 2 or 3");
  phi_ = 12.0 * model.EI() / (model.kAG() * h * h);
  const int n = dofs();
  K_.setZero(n, n);
  M_.setZero(n, n);
  W_.setZero(n, n);
  R_.setZero(n, n);
  G_.setZero(n, n);
  // Order 1 (FK): integrands of degree ≤ 6, 4 points exact, shear included.
  // Order p: integrands of degree ≤ 2p, p + 1 points exact; the shear term
  // with p points (its projection onto degree p − 1).
  const int nq = order == 1 ? 4 : order + 1;
  const int ns = order == 1 ? 0 : order;  // order 1's shear is in the loop below
  double xq[4], wq[4], xs[4], ws[4];
  gauss(nq, xq, wq);
  if (ns > 0) gauss(ns, xs, ws);
  for (int q = 0; q < nq; ++q) {
    const double xi = xq[q], w = wq[q] * h;
    const ElementVector Nw = deflection(xi), Nt = rotation(xi), dNw = deflection_slope(xi),
                        dNt = rotation_slope(xi);
    if (order == 1) {  // as it always summed: the bundled cases' digits unchanged
      const ElementVector gamma = dNw - Nt;
      K_ += w * (model.EI() * dNt * dNt.transpose() + model.kAG() * gamma * gamma.transpose());
    } else {
      K_ += w * model.EI() * dNt * dNt.transpose();
    }
    M_ += w * (model.m * Nw * Nw.transpose() + model.J * Nt * Nt.transpose());
    W_ += w * Nw * Nw.transpose();
    R_ += w * Nt * Nt.transpose();
    G_ += w * dNw * dNw.transpose();
  }
  for (int q = 0; q < ns; ++q) {
    const ElementVector gamma = deflection_slope(xs[q]) - rotation(xs[q]);  // w' − θ
    K_ += ws[q] * h * model.kAG() * gamma * gamma.transpose();
    shear_points_[q] = xs[q];
    shear_at_[q] = gamma;
  }
  midpoint_shear_ = deflection_slope(0.5) - rotation(0.5);
}

void TimoshenkoElement::lagrange(double xi, double* value, double* slope) const {
  const int p = order_;
  for (int j = 0; j <= p; ++j) {
    double v = 1.0, d = 0.0;
    for (int m = 0; m <= p; ++m) {
      if (m == j) continue;
      const double f = (xi - static_cast<double>(m) / p) / (static_cast<double>(j - m) / p);
      d = d * f + v / (static_cast<double>(j - m) / p);  // product rule, factor by factor
      v *= f;
    }
    value[j] = v;
    slope[j] = d;
  }
}

ElementVector TimoshenkoElement::lagrange_dofs(double xi, bool slope, int offset) const {
  double v[kMaxElementOrder + 1], d[kMaxElementOrder + 1];
  lagrange(xi, v, d);
  ElementVector N = ElementVector::Zero(dofs());
  for (int j = 0; j <= order_; ++j) N(2 * j + offset) = slope ? d[j] / h_ : v[j];
  return N;
}

ElementVector TimoshenkoElement::deflection(double x) const {
  if (order_ > 1) return lagrange_dofs(x, false, 0);
  const double p = phi_, c = 1.0 / (1.0 + p), L = h_;
  return Vector4{c * (2 * x * x * x - 3 * x * x - p * x + 1 + p),
                 c * L * (x * x * x - (2 + p / 2) * x * x + (1 + p / 2) * x),
                 c * (-2 * x * x * x + 3 * x * x + p * x),
                 c * L * (x * x * x - (1 - p / 2) * x * x - (p / 2) * x)};
}

ElementVector TimoshenkoElement::deflection_slope(double x) const {
  if (order_ > 1) return lagrange_dofs(x, true, 0);
  const double p = phi_, c = 1.0 / (1.0 + p), L = h_;
  return Vector4{c * (6 * x * x - 6 * x - p), c * L * (3 * x * x - (4 + p) * x + (1 + p / 2)),
                 c * (-6 * x * x + 6 * x + p), c * L * (3 * x * x - (2 - p) * x - p / 2)} /
         L;
}

ElementVector TimoshenkoElement::rotation(double x) const {
  if (order_ > 1) return lagrange_dofs(x, false, 1);
  const double p = phi_, c = 1.0 / (1.0 + p), L = h_;
  return Vector4{c * 6.0 / L * (x * x - x), c * (3 * x * x - (4 + p) * x + 1 + p),
                 -c * 6.0 / L * (x * x - x), c * (3 * x * x - (2 - p) * x)};
}

ElementVector TimoshenkoElement::rotation_slope(double x) const {
  if (order_ > 1) return lagrange_dofs(x, true, 1);
  const double p = phi_, c = 1.0 / (1.0 + p), L = h_;
  return Vector4{c * 6.0 / L * (2 * x - 1), c * (6 * x - (4 + p)), -c * 6.0 / L * (2 * x - 1),
                 c * (6 * x - (2 - p))} /
         L;
}

ElementVector TimoshenkoElement::shear(double xi) const {
  if (order_ == 1) return midpoint_shear_;
  // Interpolation through the p Gauss points (degree p − 1).
  ElementVector g = ElementVector::Zero(dofs());
  for (int q = 0; q < order_; ++q) {
    double l = 1.0;  // the Lagrange polynomial through the Gauss points that is 1 at point q
    for (int m = 0; m < order_; ++m)
      if (m != q) l *= (xi - shear_points_[m]) / (shear_points_[q] - shear_points_[m]);
    g += l * shear_at_[q];
  }
  return g;
}

void TimoshenkoElement::interpolate(double xi, const double* ue, double out[5]) const {
  double v[kMaxElementOrder + 1], d[kMaxElementOrder + 1];
  lagrange(xi, v, d);
  double w = 0, th = 0, dth = 0, dw = 0;
  for (int j = 0; j <= order_; ++j) {
    w += v[j] * ue[2 * j];
    th += v[j] * ue[2 * j + 1];
    dw += d[j] * ue[2 * j];
    dth += d[j] * ue[2 * j + 1];
  }
  out[0] = w, out[1] = th, out[2] = dth / h_, out[3] = dw / h_;
  out[4] = shear(xi).dot(Eigen::Map<const Eigen::VectorXd>(ue, dofs()));
}

Matrix4 TimoshenkoElement::closed_form_stiffness() const {
  const double L = h_, p = phi_, k = model_.EI() / ((1 + p) * L * L * L);
  Matrix4 K;
  K << 12, 6 * L, -12, 6 * L,                           //
      6 * L, (4 + p) * L * L, -6 * L, (2 - p) * L * L,  //
      -12, -6 * L, 12, -6 * L,                          //
      6 * L, (2 - p) * L * L, -6 * L, (4 + p) * L * L;
  return k * K;
}

}  // namespace tbeam::fem
