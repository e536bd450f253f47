#include "tbeam/fem/beam.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "tbeam/core/error.hpp"
#include "tbeam/fem/options.hpp"

namespace tbeam::fem {

namespace {

/// Whole elements of `h_name` = h in `what` = length (at least `min`), or an
/// InputError naming fem.h.
long whole_elements(double length, double h, const char* what, const char* h_name, double min) {
  const double ne_real = length / h;
  if (!(ne_real >= min && ne_real < 1e9))
    throw InputError(keys::kFemH,
                     fmt::format("{} = {} m over {} = {} m is {} elements; allowed range "
                                 "[{}, 1e9)",
                                 what, length, h_name, h, ne_real, min));
  const long ne = std::lround(ne_real);
  if ((min > 0 && ne < 1) || std::abs(ne_real - static_cast<double>(ne)) > 1e-9 * ne_real)
    throw InputError(keys::kFemH,
                     fmt::format("{} = {} m must be a whole number of elements of {} = "
                                 "{} m",
                                 what, length, h_name, h));
  return ne;
}

}  // namespace

long layout_nodes(const BeamLayout& b) {
  const int r = std::max(b.coarse_factor, 1);
  const long coarse = b.coarse_length > 0 ? std::lround(b.coarse_length / (r * b.h)) : 0;
  return (coarse + std::lround((b.length - b.coarse_length) / b.h)) * b.element_order + 1;
}

double front_layer_length(const BeamLayout& b) {
  return b.absorb_length_front > 0 ? b.absorb_length_front : b.absorb_length;
}

FeBeam::FeBeam(const Model& model, const MovingLoad& load, const BeamLayout& layout)
    : model_(model),
      load_(load),
      layout_(layout),
      loads_(layout.train.empty() ? std::vector<TrainLoad>{TrainLoad{}} : layout.train),
      element_(model, layout.h, layout.element_order),
      coarse_(model, std::max(layout.coarse_factor, 1) * layout.h, layout.element_order) {
  const int r = layout.coarse_factor;  // (element_order: checked by the elements above)
  if (r < 1 || (r > 1 && layout.shift_elements % r != 0) || !(layout.coarse_length >= 0.0) ||
      (layout.coarse_length > 0 && !(layout.coarse_length < layout.length)))
    throw std::logic_error(
        "FeBeam: a graded layout needs coarse_factor >= 1, shift_elements a "
        "multiple of it and 0 <= coarse_length < length");
  const long coarse = whole_elements(layout.coarse_length, r * layout.h, "the coarse zone",
                                     "coarse_factor × fem.h", 0.0);
  const long fine = whole_elements(layout.length - layout.coarse_length, layout.h, keys::kFemLength,
                                   keys::kFemH, 1.0);
  coarse_elements_ = static_cast<int>(coarse);
  nodes_ = static_cast<int>((coarse + fine) * layout.element_order + 1);
  assemble();
  if (layout.shift_elements > 0) clamp_last_node();
}

// Element matrices of each zone scattered onto DOFs first_dof(e) … (2 (p + 1) each).
void FeBeam::assemble() {
  const Model& model = model_;
  auto stiffness = [&](const TimoshenkoElement& el) -> ElementMatrix {
    return el.stiffness() + model.ks * el.winkler() - model.N * el.geometric();
  };
  auto weighted = [&](const TimoshenkoElement& el) -> ElementMatrix {  // m, J weighted
    return model.m * el.winkler() + model.J * el.rotary();
  };
  const ElementMatrix Ke[2] = {stiffness(element_), stiffness(coarse_)};
  const ElementMatrix Me[2] = {element_.mass(), coarse_.mass()};
  const ElementMatrix Wm[2] = {weighted(element_), weighted(coarse_)};
  const ElementMatrix We[2] = {element_.winkler(), coarse_.winkler()};
  std::vector<Eigen::Triplet<double>> tm, tc, tk;
  const int ne = elements(), nd = element_.dofs();
  const auto entries = static_cast<std::size_t>(nd * nd) * static_cast<std::size_t>(ne);
  tm.reserve(entries);
  tc.reserve(entries);
  tk.reserve(entries);
  for (int e = 0; e < ne; ++e) {
    const int z = e < coarse_elements_ ? 1 : 0;
    const double a = absorbing_rate(node_x(order() * e) + 0.5 * element(e).length());
    const ElementMatrix Ce = model.cd * We[z] + a * Wm[z];
    for (int i = 0; i < nd; ++i)
      for (int j = 0; j < nd; ++j) {
        const int gi = first_dof(e) + i, gj = first_dof(e) + j;
        tm.emplace_back(gi, gj, Me[z](i, j));
        tk.emplace_back(gi, gj, Ke[z](i, j));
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
}

double FeBeam::node_x(int i) const {
  // (For order 1 the division by p = 1 is exact: the positions are unchanged.)
  const int p = order(), coarse_nodes = coarse_elements_ * p;
  if (i <= coarse_nodes) return i * coarse_.length() / p;
  return layout_.coarse_length + (i - coarse_nodes) * layout_.h / p;
}

int FeBeam::element_at(double x, double& xi) const {
  if (coarse_elements_ > 0 && x < layout_.coarse_length) {
    const double g = x / coarse_.length();
    const int e = std::clamp(static_cast<int>(std::floor(g)), 0, coarse_elements_ - 1);
    xi = g - e;
    return e;
  }
  const double g = (x - layout_.coarse_length) / layout_.h;
  const int k = std::clamp(static_cast<int>(std::floor(g)), 0, elements() - coarse_elements_ - 1);
  xi = g - k;
  return coarse_elements_ + k;
}

// A moving beam's front end is held at rest (w = θ = 0), the state the nodes
// added there by shift() start in: with a free end, each shift would put a
// new element between a moving node and one at rest — energy the shift adds —
// and Newmark (ρ∞ = 1, no numerical damping) grows that into an instability
// localised at the end node (docs/fem.md, "Absorbing layers, the moving
// domain, grading", gives the run that showed it). Held, the element added
// ahead is at rest and the shift only drops energy behind. The rows and columns become the
// identity's in K and M (zero in C), the pattern unchanged, so the held DOFs stay zero.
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
  // Each layer a_max s³ over its own length, a_max scaled by rear/front so that
  // both attenuate alike (∫a dx = a_max La/4).
  const double rear = layout.absorb_length;
  const double front = front_layer_length(layout);
  if (!(rear > 0.0)) return 0.0;
  auto rate = [&](double depth, double La) {
    if (depth <= 0.0) return 0.0;
    const double s = std::min(depth / La, 1.0);
    return layout.absorb_strength * (rear / La) * s * s * s;
  };
  return std::max(rate(rear - x, rear), rate(x - (layout.length - front), front));
}

double ramp_factor(const BeamLayout& layout, double t) {
  if (layout.ramp == 0.0) return 1.0;  // no ramp: the full load from t = 0
  if (t <= 0.0) return 0.0;
  if (t >= layout.ramp) return 1.0;
  const double s = std::sin(0.5 * M_PI * t / layout.ramp);
  return s * s;
}

void FeBeam::load_vector(double t, Vector& f) const {
  f.setZero(dofs());
  add_load(t, f.data());
}

void FeBeam::add_load(double t, double* f, double sign) const {
  const double r = ramp(t);
  if (r == 0.0) return;
  int first = 0;
  ElementVector fe;
  for (const TrainLoad& l : loads_) {
    const double x = load_position(t) + l.offset - origin();
    if (!(x >= 0.0 && x <= node_x(nodes_ - 1)))
      throw NumericalError(
          fmt::format("the load at offset {} m left the beam at t = {} s (x = {} m, beam [{}, "
                      "{}] m)",
                      l.offset, t, x + origin(), origin(), origin() + layout_.length));
    load_shape(x, first, fe);
    // s_i F0 cos(ωt + φ_i) r(t); the single load's factor is cos(ωt) r(t) exactly
    const double factor = l.phase == 0.0 && l.scale == 1.0
                              ? std::cos(load_.omega * t) * r
                              : l.scale * std::cos(load_.omega * t + l.phase) * r;
    for (int i = 0; i < fe.size(); ++i) f[first + i] += sign * (factor * fe(i));
  }
}

void FeBeam::load_shape(double x, int& first_dof, ElementVector& fe) const {
  double xi = 0.0;
  const int e = element_at(x, xi);
  const TimoshenkoElement& el = element(e);
  first_dof = this->first_dof(e);
  if (layout_.load_snap != LoadSnap::none) {  // one end node of the element, any order
    fe.setZero(el.dofs());
    const bool rear = layout_.load_snap == LoadSnap::rear_node || xi < 0.5;
    const int node = rear ? 0 : el.dofs() - 2;  // its deflection DOF; the rotation's next
    fe(node) = load_.F0;
    fe(node + 1) = load_.M0;
    return;
  }
  if (layout_.linear_load_split) {  // the element's end nodes only, for any order
    fe.setZero(el.dofs());
    fe(0) = load_.F0 * (1.0 - xi);
    fe(el.dofs() - 2) = load_.F0 * xi;
  } else {
    fe = load_.F0 * el.deflection(xi);
  }
  fe += load_.M0 * el.rotation(xi);
}

FeBeam::Field FeBeam::field(const Vector& u, double x) const {
  const double xb = x - origin();
  double xi = 0.0;
  const int e = element_at(xb, xi);
  const TimoshenkoElement& el = element(e);
  if (order() > 1) {
    double q[5];
    el.interpolate(xi, u.data() + first_dof(e), q);
    return {q[0], q[1], q[2], q[3], q[4]};
  }
  // Order 1 in fixed-size vectors: the same reductions, so the same digits.
  auto midpoint = [&](int k) { return node_x(k) + 0.5 * element(k).length(); };
  auto midpoint_gamma = [&](int k) {
    return Vector4(element(k).midpoint_shear()).dot(u.segment<4>(first_dof(k)));
  };
  const int other = xi < 0.5 ? std::max(e - 1, 0) : std::min(e + 1, elements() - 1);
  double gamma = midpoint_gamma(e);
  if (other != e) {
    const double s = (xb - midpoint(e)) / (midpoint(other) - midpoint(e));
    gamma = (1.0 - s) * gamma + s * midpoint_gamma(other);
  }
  const Vector4 u4 = u.segment<4>(first_dof(e));
  return {Vector4(el.deflection(xi)).dot(u4), Vector4(el.rotation(xi)).dot(u4),
          Vector4(el.rotation_slope(xi)).dot(u4), Vector4(el.deflection_slope(xi)).dot(u4), gamma};
}

int FeBeam::node_at(double x) const {
  double xi = 0.0;
  const int e = element_at(x, xi), p = order();
  const double tol = 0.1 * layout_.h / p;
  for (int j = 0; j <= p; ++j)
    if (std::abs(x - node_x(p * e + j)) <= tol) return p * e + j;
  return -1;
}

void FeBeam::shift_state(double* x, int elements) const {
  if (coarse_elements_ == 0) return fem::shift_state(x, dofs(), elements * order());
  // Node i now stands where the old beam had node_x(i) + elements h: a node
  // of the old beam stands there (whole coarse elements), ahead of i, so the
  // copy runs forward in place; beyond the old beam's end the state is zero.
  const double d = elements * layout_.h;
  for (int i = 0; i < nodes_; ++i) {
    const int j = node_at(node_x(i) + d);
    for (int k = 0; k < 2; ++k) x[2 * i + k] = j >= 0 ? x[2 * j + k] : 0.0;
  }
}

double FeBeam::next_shift_time(double t) const {
  if (layout_.shift_elements <= 0 || !(load_.v > 0)) return INFINITY;
  // The k-th shift is due when the load has run k shift lengths: v t = k L_s.
  const double Ls = layout_.shift_elements * layout_.h;
  const double k = std::floor(load_.v * t / Ls + 1e-9) + 1.0;
  return k * Ls / load_.v;
}

void shift_state(double* x, int dofs, int nodes) {
  const int s = 2 * nodes;
  if (s <= 0) return;
  if (s >= dofs) {
    std::fill(x, x + dofs, 0.0);
    return;
  }
  std::copy(x + s, x + dofs, x);
  std::fill(x + dofs - s, x + dofs, 0.0);
}

std::array<double, 4> FeBeam::quantities(const Field& f) const {
  return {f.w, f.theta, model_.EI() * f.dtheta, -model_.kAG() * f.gamma + model_.N * f.dw};
}

}  // namespace tbeam::fem
