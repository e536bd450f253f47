#include "tbeam/fem/beam.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "tbeam/core/error.hpp"

namespace tbeam::fem {

FeBeam::FeBeam(const Model& model, const MovingLoad& load, const BeamLayout& layout)
    : model_(model), load_(load), layout_(layout), element_(model, layout.h) {
  const double ne_real = layout.length / layout.h;
  if (!(ne_real >= 1.0 && ne_real < 1e9))
    throw InputError("fem.h", fmt::format("fem.length = {} m over fem.h = {} m is {} elements; "
                                          "allowed range [1, 1e9)",
                                          layout.length, layout.h, ne_real));
  const auto ne = static_cast<int>(std::llround(ne_real));
  if (ne < 1 || std::abs(ne_real - ne) > 1e-9 * ne_real)
    throw InputError(
        "fem.h", fmt::format("fem.length = {} m must be a whole number of elements of fem.h = {} m",
                             layout.length, layout.h));
  nodes_ = ne + 1;
  const Matrix4 Ke =
      element_.stiffness() + model.ks * element_.winkler() - model.N * element_.geometric();
  const Matrix4 Me = element_.mass();
  const Matrix4 Wm = model.m * element_.winkler() + model.J * element_.rotary();  // m, J weighted
  std::vector<Eigen::Triplet<double>> tm, tc, tk;
  const auto entries = 16 * static_cast<std::size_t>(ne);
  tm.reserve(entries);
  tc.reserve(entries);
  tk.reserve(entries);
  for (int e = 0; e < ne; ++e) {
    const double a = absorbing_rate((e + 0.5) * layout.h);
    const Matrix4 Ce = model.cd * element_.winkler() + a * Wm;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        const int gi = 2 * e + i, gj = 2 * e + j;
        tm.emplace_back(gi, gj, Me(i, j));
        tk.emplace_back(gi, gj, Ke(i, j));
        tc.emplace_back(gi, gj, Ce(i, j));  // kept even where zero: one pattern for all three
      }
  }
  const int n = dofs();
  M_.resize(n, n);
  C_.resize(n, n);
  K_.resize(n, n);
  M_.setFromTriplets(tm.begin(), tm.end());
  C_.setFromTriplets(tc.begin(), tc.end());
  K_.setFromTriplets(tk.begin(), tk.end());
  if (layout.shift_elements > 0) clamp_last_node();
}

// A moving beam's front end is held at rest (w = θ = 0), the state the nodes
// added there by shift() start in: with a free end, each shift would put a
// new element between a moving node and one at rest — energy the shift adds —
// and Newmark (ρ∞ = 1, no numerical damping) grew that into an instability
// localised at the end node (measured: v = 200 m/s, ω = 4 ω_r, ×400 per
// 0.01 s). Held, the element added ahead is at rest and the shift only drops
// energy behind. The rows and columns become the identity's in K and M (zero
// in C), the pattern unchanged, so the held DOFs stay zero.
void FeBeam::clamp_last_node() {
  const int n = dofs();
  for (SparseMatrix* A : {&M_, &C_, &K_}) {
    const double diagonal = A == &C_ ? 0.0 : 1.0;
    for (int j = 0; j < n; ++j)
      for (SparseMatrix::InnerIterator it(*A, j); it; ++it)
        if (it.row() >= n - 2 || it.col() >= n - 2)
          it.valueRef() = it.row() == it.col() ? diagonal : 0.0;
  }
}

double absorbing_rate(const BeamLayout& layout, double x) {
  const double La = layout.absorb_length;
  if (!(La > 0.0)) return 0.0;
  const double depth = std::max(La - x, x - (layout.length - La));
  if (depth <= 0.0) return 0.0;
  const double s = std::min(depth / La, 1.0);
  return layout.absorb_strength * s * s * s;
}

double ramp_factor(const BeamLayout& layout, double t) {
  if (t <= 0.0) return 0.0;
  if (t >= layout.ramp) return 1.0;
  const double s = std::sin(0.5 * M_PI * t / layout.ramp);
  return s * s;
}

void FeBeam::load_vector(double t, Vector& f) const {
  f.setZero(dofs());
  int first = 0;
  Vector4 fe;
  if (element_load(t, first, fe)) f.segment<4>(first) = fe;
}

bool FeBeam::element_load(double t, int& first_dof, Vector4& fe) const {
  const double r = ramp(t);
  if (r == 0.0) return false;
  const double x = load_position(t) - origin();
  const double ne = nodes_ - 1;
  const double xi_global = x / layout_.h;
  if (!(xi_global >= 0.0 && xi_global <= ne))
    throw NumericalError(
        fmt::format("the load left the beam at t = {} s (x = {} m, beam [{}, {}] m)", t,
                    x + origin(), origin(), origin() + layout_.length));
  const int e = std::min(static_cast<int>(std::floor(xi_global)), nodes_ - 2);
  const double xi = xi_global - e;
  const double c = std::cos(load_.omega * t) * r;
  if (layout_.linear_load_split) {
    fe.setZero();
    fe(0) = load_.F0 * c * (1.0 - xi);
    fe(2) = load_.F0 * c * xi;
  } else {
    fe = load_.F0 * c * element_.deflection(xi);
  }
  fe += load_.M0 * c * element_.rotation(xi);
  first_dof = 2 * e;
  return true;
}

FeBeam::Field FeBeam::field(const Vector& u, double x) const {
  const double xi_global = (x - origin()) / layout_.h;
  const int e = std::clamp(static_cast<int>(std::floor(xi_global)), 0, nodes_ - 2);
  const double xi = xi_global - e;
  const Vector4 ue = u.segment<4>(2 * e);
  auto midpoint_gamma = [&](int k) { return element_.midpoint_shear().dot(u.segment<4>(2 * k)); };
  const int other = xi < 0.5 ? std::max(e - 1, 0) : std::min(e + 1, nodes_ - 2);
  double gamma = midpoint_gamma(e);
  if (other != e) {
    const double s = std::abs(xi - 0.5);  // distance to e's midpoint, in elements
    gamma = (1.0 - s) * gamma + s * midpoint_gamma(other);
  }
  return {element_.deflection(xi).dot(ue), element_.rotation(xi).dot(ue),
          element_.rotation_slope(xi).dot(ue), element_.deflection_slope(xi).dot(ue), gamma};
}

double FeBeam::next_shift_time(double t) const {
  if (layout_.shift_elements <= 0 || !(load_.v > 0)) return INFINITY;
  // The k-th shift is due when the load has run k shift lengths: v t = k L_s.
  const double Ls = layout_.shift_elements * layout_.h;
  const double k = std::floor(load_.v * t / Ls + 1e-9) + 1.0;
  return k * Ls / load_.v;
}

void shift_state(double* x, int dofs, int elements) {
  const int s = 2 * elements;
  if (s <= 0) return;
  if (s >= dofs) {
    std::fill(x, x + dofs, 0.0);
    return;
  }
  std::copy(x + s, x + dofs, x);
  std::fill(x + dofs - s, x + dofs, 0.0);
}

}  // namespace tbeam::fem
