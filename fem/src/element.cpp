#include "tbeam/fem/element.hpp"

#include <cmath>

namespace tbeam::fem {

TimoshenkoElement::TimoshenkoElement(const Model& model, double h) : model_(model), h_(h) {
  phi_ = 12.0 * model.EI() / (model.kAG() * h * h);
  midpoint_shear_ = deflection_slope(0.5) - rotation(0.5);
  // 4-point Gauss–Legendre on [0, 1]: exact to degree 7.
  const double a = std::sqrt(3.0 / 7.0 - 2.0 / 7.0 * std::sqrt(6.0 / 5.0));
  const double b = std::sqrt(3.0 / 7.0 + 2.0 / 7.0 * std::sqrt(6.0 / 5.0));
  const double wa = (18.0 + std::sqrt(30.0)) / 36.0, wb = (18.0 - std::sqrt(30.0)) / 36.0;
  const double pts[4] = {-b, -a, a, b}, wts[4] = {wb, wa, wa, wb};
  K_.setZero();
  M_.setZero();
  W_.setZero();
  R_.setZero();
  G_.setZero();
  for (int q = 0; q < 4; ++q) {
    const double xi = 0.5 * (pts[q] + 1.0), w = 0.5 * wts[q] * h;
    const Vector4 Nw = deflection(xi), Nt = rotation(xi), dNw = deflection_slope(xi),
                  dNt = rotation_slope(xi);
    const Vector4 gamma = dNw - Nt;  // shear strain w' − θ
    K_ += w * (model.EI() * dNt * dNt.transpose() + model.kAG() * gamma * gamma.transpose());
    M_ += w * (model.m * Nw * Nw.transpose() + model.J * Nt * Nt.transpose());
    W_ += w * Nw * Nw.transpose();
    R_ += w * Nt * Nt.transpose();
    G_ += w * dNw * dNw.transpose();
  }
}

Vector4 TimoshenkoElement::deflection(double x) const {
  const double p = phi_, c = 1.0 / (1.0 + p), L = h_;
  return {c * (2 * x * x * x - 3 * x * x - p * x + 1 + p),
          c * L * (x * x * x - (2 + p / 2) * x * x + (1 + p / 2) * x),
          c * (-2 * x * x * x + 3 * x * x + p * x),
          c * L * (x * x * x - (1 - p / 2) * x * x - (p / 2) * x)};
}

Vector4 TimoshenkoElement::deflection_slope(double x) const {
  const double p = phi_, c = 1.0 / (1.0 + p), L = h_;
  return Vector4{c * (6 * x * x - 6 * x - p), c * L * (3 * x * x - (4 + p) * x + (1 + p / 2)),
                 c * (-6 * x * x + 6 * x + p), c * L * (3 * x * x - (2 - p) * x - p / 2)} /
         L;
}

Vector4 TimoshenkoElement::rotation(double x) const {
  const double p = phi_, c = 1.0 / (1.0 + p), L = h_;
  return {c * 6.0 / L * (x * x - x), c * (3 * x * x - (4 + p) * x + 1 + p),
          -c * 6.0 / L * (x * x - x), c * (3 * x * x - (2 - p) * x)};
}

Vector4 TimoshenkoElement::rotation_slope(double x) const {
  const double p = phi_, c = 1.0 / (1.0 + p), L = h_;
  return Vector4{c * 6.0 / L * (2 * x - 1), c * (6 * x - (4 + p)), -c * 6.0 / L * (2 * x - 1),
                 c * (6 * x - (2 - p))} /
         L;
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
