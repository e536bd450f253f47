// tbeam/fem/moving_frame_start.hpp — the initial state of an FE run from the
// FE model's own moving-frame steady state (fem.start = "moving_frame";
// docs/fem.md, "The start").
//
// The semi-discrete beam M ü + C u̇ + K u = f(t) under a load F e^{iωt} at
// x_L(t) = x_start + v t has, on a mesh that moved with the load, the steady
// state u(t) = Re(U(x − v t) e^{iωt}), so u̇ = Re((iω − v ∂x) U e^{iωt}) and
//   [K + C (iω − v D) + M (iω − v D)²] U = F,                         (∗)
// with ∂x replaced by D, the nodal finite-difference derivative (five-point
// Fornberg weights, fourth order on the nodes' own spacing; D² has its own
// five-point weights). U is the FE's moving-frame steady state up to D's
// error; the run starts from u(0) = Re U, u̇(0) = Re((iω − v D) U) with the
// full load, and its time integration — not U — is what is fitted and judged:
// what (∗) misses is a start-up transient like any other, decaying in the run
// and bounded by the stop on evidence. Nothing here comes from the closed form.
#pragma once

#include "tbeam/fem/beam.hpp"

namespace tbeam::fem {

struct InitialState {
  Vector u, v;  ///< u(0), u̇(0) on the beam's DOFs
};

/// (∗) solved on `beam` at t = 0. Throws NumericalError if its matrix is singular.
InitialState moving_frame_start(const FeBeam& beam);

/// The finite-difference weights of the derivatives 0 … m at z from the
/// points x (Fornberg, Math. Comp. 51, 1988): w[k][j] weighs f(x_j) in f^(k)(z).
std::vector<std::vector<double>> fornberg_weights(double z, const std::vector<double>& x, int m);

}  // namespace tbeam::fem
