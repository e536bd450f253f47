#include "tbeam/analytic/coefficients.hpp"

#include <limits>

#include "tbeam/core/error.hpp"

namespace tbeam::analytic {

Coefficients coefficients(const Model& model, double v, double omega) {
  MovingLoad probe;
  probe.v = v;
  probe.omega = omega;
  validate(model, probe);  // trap 5: S > 0 and B > 0, else a named InputError

  Coefficients k;
  const cplx I(0.0, 1.0);
  k.kAG = model.kAG();
  k.EI = model.EI();
  k.N = model.N;
  k.v = v;
  k.omega = omega;
  k.m = model.m;
  k.J = model.J;
  k.S = k.kAG - model.N - model.m * v * v;
  k.B = k.EI - v * v * model.J;
  // eq (9)
  k.c = cplx(model.m * omega * omega - model.ks, -model.cd * omega) / k.S;
  k.d = k.kAG / k.S;
  k.e = k.kAG / k.B;
  k.f = cplx(model.cd, 2.0 * model.m * omega) * v / k.S;
  k.g = I * (2.0 * model.J * omega * v / k.B);
  k.h = (model.J * omega * omega - k.kAG) / k.B;  // = b/c, computed directly (trap 4)
  k.b = k.c * k.h;
  constexpr double eps = std::numeric_limits<double>::epsilon();
  k.c_roundoff = eps * (model.m * omega * omega + model.ks + model.cd * omega) / std::abs(k.S);
  k.h_roundoff = eps * (model.J * omega * omega + k.kAG) / std::abs(k.B);
  k.A1 = k.f + k.g;
  k.a = k.c + k.h + k.d * k.e + k.f * k.g;
  k.A2 = k.c * k.g + k.h * k.f;
  return k;
}

cplx Coefficients::characteristic(cplx p) const {
  return (((p + A1) * p + a) * p + A2) * p + b;  // eq (13)
}

double Coefficients::characteristic_roundoff(cplx p) const {
  constexpr double eps = std::numeric_limits<double>::epsilon();
  const double r = std::abs(p);
  const double terms = r * r * r * r + std::abs(A1) * r * r * r + std::abs(a) * r * r +
                       std::abs(A2) * r + std::abs(b);
  const double left = std::abs((p + f) * p + c), right = std::abs(Q(p));
  return 8.0 * eps * terms + c_roundoff * right + h_roundoff * left;
}

cplx Coefficients::characteristic_derivative(cplx p) const {
  return ((4.0 * p + 3.0 * A1) * p + 2.0 * a) * p + A2;
}

cplx Coefficients::characteristic_damping_derivative(cplx p) const {
  // ∂f/∂c_d = v/S, ∂c/∂c_d = −iω/S; the other coefficients do not contain c_d.
  return cplx(p.real() * v, p.imag() * v - omega) / S * Q(p);
}

}  // namespace tbeam::analytic
