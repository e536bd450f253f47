// tbeam/fem/beam.hpp — the long fixed-frame beam: mesh, global matrices, loads.
//
// Semi-discrete equations (fixed frame, eqs 1–2 of the paper):
//   M ü + C u̇ + K u = f(t),  u = (w_0, θ_0, w_1, θ_1, …) node by node
// (element e of order p has the nodes p e … p e + p; tbeam/fem/element.hpp)
//   M = Σ ∫ m N_wᵀN_w + J N_θᵀN_θ
//   K = Σ ∫ EI θ'θ' + k'AG γγ + k_s N_wᵀN_w − N N_w'ᵀN_w'      (N > 0 compression)
//   C = Σ ∫ c_d N_wᵀN_w + a(x) (m N_wᵀN_w + J N_θᵀN_θ)
// a(x) is the absorbing layer at both ends: mass-proportional damping growing
// smoothly from 0 to a_max over absorb_length (a = a_max s³, s the depth into the
// layer), which damps every wave the same per unit time and reflects little when
// the layer is several wavelengths long. The ends are free.
// Moving load: F(t) = F0 cos(ωt) r(t) at x_L(t) = x_start + v t and a couple
// M0 cos(ωt) r(t) (sense of +θ), distributed consistently with the element's own
// shape functions, f_e = F N_w(ξ_L) + M N_θ(ξ_L); r(t) is a smooth ramp.
#pragma once

#include <Eigen/Sparse>
#include <array>
#include <functional>
#include <vector>

#include "tbeam/core/model.hpp"
#include "tbeam/core/train.hpp"
#include "tbeam/fem/element.hpp"

namespace tbeam::fem {

using SparseMatrix = Eigen::SparseMatrix<double>;
using Vector = Eigen::VectorXd;

/// Test only: where a load snapped to the mesh goes (FemOptions::defect).
enum class LoadSnap { none, rear_node, nearest_node };

struct BeamLayout {
  double length = 0.0;         ///< total length [m]
  double h = 0.0;              ///< element size [m] (an element of order p spans p node spacings)
  int element_order = 1;       ///< 1: Friedman–Kosmatka; 2, 3: Lagrange (element.hpp)
  double absorb_length = 0.0;  ///< the rear end's layer, and the front's unless below [m]
  /// The front end's layer [m] when it is shorter than the rear's (a moving
  /// beam: only waves faster than the load reach its front end); 0: absorb_length.
  double absorb_length_front = 0.0;
  double absorb_strength = 0.0;  ///< a_max [1/s]
  double x_start = 0.0;          ///< load position at t = 0 [m]
  /// A train (core/train.hpp): the loads, each at x_L(t) + offset with
  /// s_i F0 cos(ωt + φ_i) (and M0 alike); empty: the single load at x_L(t).
  std::vector<TrainLoad> train;
  double ramp = 0.0;  ///< ramp duration [s]; 0: none, the full load from t = 0
  /// Test only (FemOptions::defect): the point force split linearly onto the two
  /// deflection DOFs, a deliberately worse load model for the gate's own test.
  bool linear_load_split = false;
  /// Test only (FemOptions::defect): the whole load at one end node of the
  /// element it is on, a load snapped to the mesh.
  LoadSnap load_snap = LoadSnap::none;
  /// A domain that follows the load (fem.domain): each time the load has
  /// crossed this many elements the beam drops as many behind it and adds as
  /// many, at rest, ahead (FeBeam::shift); 0: a fixed beam.
  int shift_elements = 0;
  /// A graded moving beam: the rear part [0, coarse_length) — the rear buffer
  /// and layer, behind the window, where only the rear's longer waves live — is
  /// meshed with elements coarse_factor × h; the rest with h. coarse_length is
  /// a whole number of coarse elements; shift_elements a multiple of
  /// coarse_factor (a shift moves the junction by whole coarse elements).
  int coarse_factor = 1;
  double coarse_length = 0.0;
};

/// The node count of the layout (both zones).
long layout_nodes(const BeamLayout& layout);
/// The front end's layer length [m]: absorb_length_front, or absorb_length.
double front_layer_length(const BeamLayout& layout);

/// Absorbing-layer damping rate a(x) [1/s] of the layout (a_max s³, s the
/// depth into the layer over its length, each end its own length).
double absorbing_rate(const BeamLayout& layout, double x);
/// The load's ramp r(t) = sin²(π t / 2 t_ramp) for t < t_ramp, 1 after; with
/// t_ramp = 0, 1 from t = 0 on (a run started from a steady state).
double ramp_factor(const BeamLayout& layout, double t);

class FeBeam {
 public:
  FeBeam(const Model& model, const MovingLoad& load, const BeamLayout& layout);

  int nodes() const { return nodes_; }
  int dofs() const { return 2 * nodes_; }
  int order() const { return layout_.element_order; }
  int elements() const { return (nodes_ - 1) / order(); }
  /// Element e's first DOF (its DOFs are first … first + element(e).dofs() − 1).
  int first_dof(int e) const { return 2 * order() * e; }
  /// Node i's position on the beam (from its first node) [m].
  double node_x(int i) const;
  /// The element containing x (from the beam's first node; the last element
  /// for its right end) and the local coordinate ξ ∈ [0, 1] in it.
  int element_at(double x, double& xi) const;
  /// The node at x (from the beam's first node, within a tenth of a node
  /// spacing), or −1 where there is none.
  int node_at(double x) const;
  /// Element e's interpolation (the coarse zone's or the fine one's).
  const TimoshenkoElement& element(int e) const {
    return e < coarse_elements_ ? coarse_ : element_;
  }
  const SparseMatrix& M() const { return M_; }
  const SparseMatrix& C() const { return C_; }
  const SparseMatrix& K() const { return K_; }
  const BeamLayout& layout() const { return layout_; }
  const Model& model() const { return model_; }
  const MovingLoad& load() const { return load_; }

  /// The load's position at t, in the fixed frame (x = 0 the beam's first
  /// node at t = 0).
  double load_position(double t) const { return layout_.x_start + load_.v * t; }
  /// Where the beam's first node is now [m]: 0 until shift() moves it.
  double origin() const { return static_cast<double>(origin_elements_) * layout_.h; }
  /// Moves the beam `elements` (of size h) forward: node i now stands where
  /// node i + elements stood (in a graded beam, where the node at that place
  /// stood: the fine nodes the junction passes are dropped). The matrices are
  /// the same (whole elements); the state is moved by shift_state.
  void shift(int elements) { origin_elements_ += elements; }
  /// The state's move for shift(elements), on one nodal vector of dofs()
  /// values (called for u, u̇ and ü each): each node takes the values of the
  /// node that stood where it now stands, a node beyond the old beam's end
  /// zero (the beam ahead is at rest).
  void shift_state(double* x, int elements) const;
  /// When the load has crossed layout().shift_elements elements since the
  /// last shift (+inf for a fixed beam): the time of the next shift after t.
  double next_shift_time(double t) const;
  double ramp(double t) const { return ramp_factor(layout_, t); }
  /// f(t) into `f` (resized to dofs() and zeroed first).
  void load_vector(double t, Vector& f) const;
  /// f += sign × f(t) on a vector of dofs() values, touching only the
  /// elements the loads are on (every load of a train).
  void add_load(double t, double* f, double sign = 1.0) const;
  /// The loads: the train's, or the single load (offset 0, scale 1, phase 0).
  const std::vector<TrainLoad>& loads() const { return loads_; }
  /// The load's distribution at x (from the beam's first node) at unit time
  /// factor: F0 and M0 through the element's shape functions (or as
  /// layout().load_snap / linear_load_split say).
  void load_shape(double x, int& first_dof, ElementVector& fe) const;
  /// Absorbing-layer damping rate a(x) [1/s], x from the beam's first node.
  double absorbing_rate(double x) const { return fem::absorbing_rate(layout_, x); }

  /// Field values at x (fixed frame) from the nodal vector u: w, θ, θ' and w'
  /// (element interpolation).
  struct Field {
    double w, theta, dtheta, dw;
    double gamma;  ///< shear strain w' − θ as recovered by field() (order 1: from midpoints)
  };
  /// w, θ, θ' and w' interpolate within the element containing x. Order 1:
  /// the element's shear strain is constant and exact to O(h²) only at its
  /// midpoint, so γ is interpolated linearly (in x) between the midpoints of
  /// the two nearest elements (superconvergent recovery; O(h²) instead of
  /// O(h)). Orders 2, 3: γ is the element's own (TimoshenkoElement::shear).
  Field field(const Vector& u, double x) const;
  /// Φ, Ψ, M, V of a field value: w, θ, EI θ' and V = k'AG(θ − w') + N w' =
  /// −k'AG γ + N w' (eq 16), γ as field() recovers it.
  std::array<double, 4> quantities(const Field& f) const;

 private:
  Model model_;
  MovingLoad load_;
  BeamLayout layout_;
  std::vector<TrainLoad> loads_;
  TimoshenkoElement element_, coarse_;
  void assemble();
  void clamp_last_node();

  int nodes_, coarse_elements_ = 0;
  long origin_elements_ = 0;
  SparseMatrix M_, C_, K_;
};

/// The state's move for a uniform beam's shift by `nodes` node spacings, on one
/// nodal vector of `dofs` values: x_i ← x_{i + 2 nodes}, the last 2 nodes
/// values zero (the beam ahead is at rest).
void shift_state(double* x, int dofs, int nodes);

}  // namespace tbeam::fem
