// tbeam/fem/moving_frame_start.hpp — the initial state of an FE run from the
// FE model's own moving-frame steady state (fem.start = "moving_frame";
// docs/fem.md, "The start").
//
// The semi-discrete beam M ü + C u̇ + K u = f(t) under a load F e^{iωt} at
// x_L(t) = x_start + v t has, on a mesh that moved with the load, the steady
// state u(t) = Re(U(x − v t) e^{iωt}), so u̇ = Re((iω − v ∂x) U e^{iωt}) and
//   [K + C (iω − v D) + M (iω − v D)²] U = F,                         (∗)
// with ∂x replaced by D, the nodal finite-difference derivative (Fornberg
// weights over five nodes for the two-node element, over seven nodes of the
// node's own class — every p-th node — for the Lagrange elements; D² has its
// own weights on the same points). U is the FE's moving-frame steady state up to D's
// error; the run starts from u(0) = Re U, u̇(0) = Re((iω − v D) U) with the
// full load, and its time integration — not U — is what is fitted and judged:
// what (∗) misses is a start-up transient like any other, decaying in the run
// and bounded by the stop on evidence. Nothing here comes from the closed form.
#pragma once

#include <Eigen/Core>

#include "tbeam/fem/beam.hpp"

namespace tbeam::fem {

struct InitialState {
  Vector u, v;  ///< u(0), u̇(0) on the beam's DOFs
};

/// (∗) solved on `beam` at t = 0. Throws NumericalError if its matrix is singular.
InitialState moving_frame_start(const FeBeam& beam);

/// U of (∗) on `beam`: the DOFs' complex amplitudes, u(t) = Re(U e^{iωt}) in
/// the frame of the load at t = 0 (the planner's buffer probe compares it on
/// two beams, docs/fem.md, "Buffers and layers"). Throws NumericalError if its
/// matrix is singular or U is not finite.
Eigen::VectorXcd moving_frame_field(const FeBeam& beam);

/// The finite-difference weights of the derivatives 0 … m at z from the
/// points x (Fornberg, Math. Comp. 51, 1988): w[k][j] weighs f(x_j) in f^(k)(z).
std::vector<std::vector<double>> fornberg_weights(double z, const std::vector<double>& x, int m);

}  // namespace tbeam::fem
